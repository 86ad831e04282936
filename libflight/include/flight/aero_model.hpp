#pragma once
// The aerodynamic model of a flight: the loads on the aircraft for its state and the
// propeller speeds at a time. `model` (the propeller law) is the first implementation; the CFD
// models (actuator disks, resolved blades) plug in behind the same interface.
#include <string_view>

#include "control/layout.hpp"
#include "control/propeller_law.hpp"
#include "control/propeller_wrench.hpp"
#include "rigid/state.hpp"
#include "rigid/wrench.hpp"

namespace evtol::flight {

class AerodynamicModel {
 public:
  virtual ~AerodynamicModel() = default;
  [[nodiscard]] virtual std::string_view name() const = 0;
  /// Aerodynamic force and moment about the centre of mass (gravity and rotor inertia are not
  /// aerodynamic and are added by the flight loop).
  [[nodiscard]] virtual evtol::rigid::Wrench loads(double t_s, const evtol::rigid::State& state,
                                            const evtol::control::PropellerSpeeds& omega_radps) const = 0;
};

/// Optional drag of the whole body: F = -1/2 rho CdA |v| v on the centre of mass, against the
/// velocity relative to still air. Off when cd_area_m2 = 0 (the paper has none in its model).
struct BodyDrag {
  double cd_area_m2 = 0.0;
  double air_density_kgpm3 = 1.25;
};

/// The propeller law (Eqs. 15-16): thrust A w^2 along each rotor axis and reaction torque B w^2,
/// plus the optional body drag.
class PropellerLawModel final : public AerodynamicModel {
 public:
  PropellerLawModel(evtol::control::Layout layout, evtol::control::PropellerLaw law, BodyDrag drag = {})
      : layout_(layout), law_(law), drag_(drag) {}
  [[nodiscard]] std::string_view name() const override { return "model"; }
  [[nodiscard]] evtol::rigid::Wrench loads(double t_s, const evtol::rigid::State& state,
                                    const evtol::control::PropellerSpeeds& omega_radps) const override;

 private:
  evtol::control::Layout layout_;
  evtol::control::PropellerLaw law_;
  BodyDrag drag_;
};

}  // namespace evtol::flight
