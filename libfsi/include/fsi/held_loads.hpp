#pragma once
// The aerodynamic model a coupled CFD flight hands to the flight loop between flow steps:
// the loads of the last flow step held (explicit staggered coupling), on top of the propeller
// law in `disk` mode (the rotors' thrust A w^2 and torque B w^2 at the controller's speeds;
// the disks give the same loads to the air) and alone in `blades` mode (the flow carries the
// blades' loads too).
#include <optional>

#include "flight/aero_model.hpp"

namespace evtol::fsi {

/// Loads of a flow step, SI: the force in the world frame, the moment about the centre of mass
/// in the body frame (so that it turns with the aircraft while held).
struct HeldWrench {
  Eigen::Vector3d force_world_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d torque_body_Nm = Eigen::Vector3d::Zero();
};

class HeldLoadsModel final : public flight::AerodynamicModel {
 public:
  explicit HeldLoadsModel(std::optional<flight::PropellerLawModel> rotors) : rotors_(std::move(rotors)) {}
  [[nodiscard]] std::string_view name() const override { return rotors_ ? "disk" : "blades"; }
  [[nodiscard]] evtol::rigid::Wrench loads(double t_s, const evtol::rigid::State& state,
                                    const evtol::control::PropellerSpeeds& omega_radps) const override;
  void hold(const HeldWrench& w) { held_ = w; }
  [[nodiscard]] const HeldWrench& held() const { return held_; }

 private:
  std::optional<flight::PropellerLawModel> rotors_;
  HeldWrench held_;
};

}  // namespace evtol::fsi
