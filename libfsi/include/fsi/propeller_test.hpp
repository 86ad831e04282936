#pragma once
// The standalone propeller test of the paper (Sec. 2.2, Eqs. 15-16): one propeller domain with
// resolved blades turning inside a far-field domain in still air, at several speeds, each run
// from rest; the thrust and torque on the blades, averaged over the last revolutions, fit
// T = A w^2 and Q = B w^2 (least squares through the origin in w^2). `evtol propcal` runs it on
// the grid of grid/propeller_grid.hpp; the library part prints nothing.
//
// Each run: still air, the rotor spun up while it turns `spinup_revolutions` (w = w_i (3 s^2 -
// 2 s^3), as the flight's spin-up), then held at w_i to `revolutions` in all; flow steps of
// `rotor_turn_deg` of turn at w_i, the inner loop and flow operator of the [cfd] table. The
// thrust is the blades' pressure force along the rotor's +y (up), the torque the moment about
// the rotor centre that the motor must supply against the air (positive, along the spin axis).
#include <filesystem>
#include <functional>
#include <vector>

#include <Eigen/Core>

#include "fsi/cfd_settings.hpp"
#include "mgfv/dual_time.hpp"
#include "sliding/domain_tree.hpp"
#include "sliding/tree_flow.hpp"

namespace evtol::fsi {

struct PropellerTestSettings {
  FlowUnits units;
  evtol::mgfv::OperatorSettings flow;
  evtol::mgfv::DualTimeSettings inner;
  double rotor_turn_deg = 10.0;      // per flow step, at the run's speed
  double spinup_revolutions = 1.0;
  double revolutions = 8.0;          // in all, the spin-up included
  double average_revolutions = 2.0;  // the last ones, averaged
};

struct PropellerStep {
  double t_s = 0.0, omega_radps = 0.0, angle_rad = 0.0;
  double thrust_N = 0.0, torque_Nm = 0.0;
  int inner_iterations = 0;
  double first_residual = 0.0, final_residual = 0.0;
};

struct SpeedResult {
  double omega_radps = 0.0;
  double dt_s = 0.0;
  std::vector<PropellerStep> steps;
  double thrust_N = 0.0, torque_Nm = 0.0;  // means over the last average_revolutions
  // How settled: the mean of the last revolution against the one before, relative.
  double thrust_change = 0.0, torque_change = 0.0;
  double wall_s = 0.0;
};

/// The fit of Eqs. 15-16 and how well w^2 describes the runs.
struct PropellerLawFit {
  double thrust_coeff_Ns2 = 0.0, torque_coeff_Nms2 = 0.0;     // A, B in SI
  double thrust_coeff = 0.0, torque_coeff = 0.0;               // A / (rho L^4), B / (rho L^5), the paper's
  double thrust_worst_deviation = 0.0, torque_worst_deviation = 0.0;  // max |T_i / (A w_i^2) - 1|
};

/// Reads DIR/farfield.msh and DIR/prop.msh (grid/propeller_grid.hpp), scaled to solver units,
/// as the tree farfield <- prop (a cylinder about `axis` through `centre_m`).
[[nodiscard]] evtol::sliding::DomainTree propeller_tree(const std::filesystem::path& dir, double length_m,
                                                 const Eigen::Vector3d& centre_m, const Eigen::Vector3d& axis);

class PropellerTest {
 public:
  /// `spin_axis`: the rotor turns right-handed about it (grid::spin_axis). Throws
  /// std::invalid_argument for settings that cannot work, evtol::sliding::TreeError for a grid whose
  /// tags do not fit.
  PropellerTest(evtol::sliding::DomainTree tree, const Eigen::Vector3d& centre_m, const Eigen::Vector3d& spin_axis,
                const PropellerTestSettings& settings);

  /// The flow step at w (rad/s): `rotor_turn_deg` of turn at that speed.
  [[nodiscard]] double step_s(double omega_radps) const;
  /// Flow steps of a run at w (rad/s): the rotor turns `revolutions` in all.
  [[nodiscard]] int steps_for(double omega_radps) const;
  /// The spin-up's time at w: the ramp turns the rotor `spinup_revolutions` in twice the time
  /// the final speed would.
  [[nodiscard]] double spinup_time_s(double omega_radps) const;
  /// One run from still air. `progress` (may be empty) is called after every flow step. Throws
  /// evtol::mgfv::FlowError when the flow turns unphysical.
  SpeedResult run(double omega_radps, const std::function<void(const PropellerStep&, int step, int steps)>& progress);

  [[nodiscard]] const evtol::mgfv::States& state() const { return q_; }
  [[nodiscard]] const evtol::sliding::TreeFlow& flow() const { return flow_; }
  [[nodiscard]] std::int32_t cells() const { return flow_.grid().topology.cells; }
  [[nodiscard]] const PropellerTestSettings& settings() const { return settings_; }
  /// The composite node positions at a rotor angle.
  [[nodiscard]] Eigen::Matrix3Xd nodes(double angle_rad) const;

 private:
  [[nodiscard]] evtol::sliding::RelativeMotions motions(double angle_rad) const;

  PropellerTestSettings settings_;
  Eigen::Vector3d centre_m_, axis_;
  evtol::sliding::TreeFlow flow_;
  std::int32_t blades_tag_ = -1;
  evtol::mgfv::States q_;
};

/// Throws std::invalid_argument for fewer than one run or a run without thrust.
[[nodiscard]] PropellerLawFit fit_propeller_law(const std::vector<SpeedResult>& runs, const FlowUnits& units);

}  // namespace evtol::fsi
