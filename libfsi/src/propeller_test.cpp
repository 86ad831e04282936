#include "fsi/propeller_test.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

#include "fsi/domain_motion.hpp"
#include "fsi/aircraft_tree.hpp"
#include "fsi/spinup_ramp.hpp"

namespace evtol::fsi {
namespace {

using Clock = std::chrono::steady_clock;

evtol::sliding::TreeConditions propeller_conditions(const evtol::mgfv::Primitive& still) {
  const evtol::mgfv::BoundaryCondition wall{evtol::mgfv::BoundaryKind::slip_wall, still};
  evtol::sliding::TreeConditions c(2);
  c[0]["far_field"] = evtol::mgfv::BoundaryCondition{evtol::mgfv::BoundaryKind::far_field, still};
  c[0]["hub"] = wall;
  c[1]["hub"] = wall;
  c[1]["blades"] = wall;
  return c;
}

evtol::sliding::TreeFlow make_flow(evtol::sliding::DomainTree tree, const evtol::mgfv::OperatorSettings& settings) {
  return evtol::sliding::TreeFlow(std::move(tree), propeller_conditions(evtol::mgfv::still_air(settings.gas)), settings);
}

double mean(const std::vector<PropellerStep>& s, std::size_t begin, std::size_t end, double PropellerStep::*field) {
  double sum = 0.0;
  for (std::size_t i = begin; i < end; ++i) sum += s[i].*field;
  return end > begin ? sum / static_cast<double>(end - begin) : 0.0;
}

}  // namespace

evtol::sliding::DomainTree propeller_tree(const std::filesystem::path& dir, double length_m, const Eigen::Vector3d& centre_m,
                                   const Eigen::Vector3d& axis) {
  evtol::sliding::DomainTree tree;
  tree.add_root("farfield", read_scaled(dir / "farfield.msh", length_m));
  tree.add_child("prop", read_scaled(dir / "prop.msh", length_m), 0, evtol::sliding::DomainShape::cylinder,
                 centre_m / length_m, axis, "interface_parent", "interface_prop");
  return tree;
}

PropellerTest::PropellerTest(evtol::sliding::DomainTree tree, const Eigen::Vector3d& centre_m, const Eigen::Vector3d& spin_axis,
                             const PropellerTestSettings& settings)
    : settings_(settings),
      centre_m_(centre_m),
      axis_(spin_axis.normalized()),
      flow_(make_flow(std::move(tree), settings.flow)) {
  const PropellerTestSettings& s = settings_;
  if (!(s.rotor_turn_deg > 0.0 && s.rotor_turn_deg <= 90.0)) {
    throw std::invalid_argument("the rotor turn per flow step must lie in (0, 90] deg");
  }
  if (!(s.spinup_revolutions >= 0.0)) throw std::invalid_argument("the spin-up must be >= 0 revolutions");
  if (!(s.average_revolutions > 0.0)) throw std::invalid_argument("the revolutions averaged must be positive");
  if (!(s.revolutions >= s.spinup_revolutions + s.average_revolutions)) {
    throw std::invalid_argument(fmt::format("{:g} revolutions cannot hold the {:g} of the spin-up and the {:g} averaged",
                                            s.revolutions, s.spinup_revolutions, s.average_revolutions));
  }
  blades_tag_ = flow_.grid().global_tag(1, "blades");
  q_.resize(5, cells());
}

double PropellerTest::spinup_time_s(double omega) const {
  // The ramp turns the rotor by w T / 2 over its time T.
  return 2.0 * settings_.spinup_revolutions * 2.0 * std::numbers::pi / omega;
}

double PropellerTest::step_s(double omega) const { return settings_.rotor_turn_deg * std::numbers::pi / 180.0 / omega; }

int PropellerTest::steps_for(double omega) const {
  const double dt = step_s(omega);
  const double end = spinup_time_s(omega) +
                     (settings_.revolutions - settings_.spinup_revolutions) * 2.0 * std::numbers::pi / omega;
  return static_cast<int>(std::lround(end / dt));
}

evtol::sliding::RelativeMotions PropellerTest::motions(double angle_rad) const {
  return {evtol::sliding::RigidMotion{}, to_solver(evtol::sliding::rotation_about(centre_m_, axis_, angle_rad), settings_.units.length_m)};
}

Eigen::Matrix3Xd PropellerTest::nodes(double angle_rad) const {
  return flow_.nodes(motions(angle_rad)) * settings_.units.length_m;
}

SpeedResult PropellerTest::run(double omega, const std::function<void(const PropellerStep&, int, int)>& progress) {
  if (!(omega > 0.0)) throw std::invalid_argument("a propeller test speed must be positive");
  const auto start = Clock::now();
  const PropellerTestSettings& s = settings_;
  const FlowUnits& u = s.units;
  SpeedResult r;
  r.omega_radps = omega;
  r.dt_s = step_s(omega);
  const int steps = steps_for(omega);
  const double spinup_s = spinup_time_s(omega);
  // The angle turned by t: the ramp's (spinup_ramp.hpp), then w t - w T / 2.
  const auto angle = [&](double t) {
    if (t >= spinup_s) return omega * (t - 0.5 * spinup_s);
    return spinup_turn(omega, spinup_s, t / spinup_s);
  };
  const auto speed = [&](double t) { return t >= spinup_s ? omega : spinup_speed(omega, t / spinup_s); };
  q_.colwise() = s.flow.gas.conserved(evtol::mgfv::still_air(s.flow.gas));
  const Eigen::Vector3d centre = centre_m_ / u.length_m;
  for (int n = 0; n < steps; ++n) {
    const double t0 = n * r.dt_s, t1 = (n + 1) * r.dt_s;
    flow_.begin_step(motions(angle(t0)), motions(angle(t1)), r.dt_s / u.time_s(), q_);
    const evtol::mgfv::InnerReport inner = evtol::mgfv::solve_step(flow_.op(), q_, s.inner);
    // The loads act at the step's half level, where the blades stand at the mid-step angle.
    const evtol::mgfv::EulerOperator::Loads l = flow_.op().wall_loads(blades_tag_, centre);
    PropellerStep p;
    p.t_s = t1;
    p.omega_radps = speed(t1);
    p.angle_rad = angle(t1);
    p.thrust_N = l.force.y() * u.force_N();
    p.torque_Nm = -l.moment.dot(axis_) * u.moment_Nm();
    p.inner_iterations = inner.iterations;
    p.first_residual = inner.first_residual;
    p.final_residual = inner.final_residual;
    r.steps.push_back(p);
    if (progress) progress(p, n + 1, steps);
  }
  const auto per_rev = static_cast<std::size_t>(std::lround(360.0 / s.rotor_turn_deg));
  const auto averaged = static_cast<std::size_t>(std::lround(s.average_revolutions * 360.0 / s.rotor_turn_deg));
  const std::size_t end = r.steps.size();
  const std::size_t begin = end - std::min(end, std::max<std::size_t>(1, averaged));
  r.thrust_N = mean(r.steps, begin, end, &PropellerStep::thrust_N);
  r.torque_Nm = mean(r.steps, begin, end, &PropellerStep::torque_Nm);
  if (end >= 2 * per_rev) {
    const auto change = [&](double PropellerStep::*f) {
      const double last = mean(r.steps, end - per_rev, end, f), before = mean(r.steps, end - 2 * per_rev, end - per_rev, f);
      return std::abs(last) > 0.0 ? (last - before) / std::abs(last) : 0.0;
    };
    r.thrust_change = change(&PropellerStep::thrust_N);
    r.torque_change = change(&PropellerStep::torque_Nm);
  }
  r.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  return r;
}

PropellerLawFit fit_propeller_law(const std::vector<SpeedResult>& runs, const FlowUnits& u) {
  if (runs.empty()) throw std::invalid_argument("the propeller law needs at least one run");
  double w4 = 0.0, tw2 = 0.0, qw2 = 0.0;
  for (const SpeedResult& r : runs) {
    if (!(r.thrust_N > 0.0)) {
      throw std::invalid_argument(fmt::format("the run at {:g} rad/s has no thrust ({:g} N)", r.omega_radps, r.thrust_N));
    }
    const double w2 = r.omega_radps * r.omega_radps;
    w4 += w2 * w2;
    tw2 += r.thrust_N * w2;
    qw2 += r.torque_Nm * w2;
  }
  PropellerLawFit f;
  f.thrust_coeff_Ns2 = tw2 / w4;
  f.torque_coeff_Nms2 = qw2 / w4;
  f.thrust_coeff = f.thrust_coeff_Ns2 / (u.density_kgpm3 * std::pow(u.length_m, 4));
  f.torque_coeff = f.torque_coeff_Nms2 / (u.density_kgpm3 * std::pow(u.length_m, 5));
  for (const SpeedResult& r : runs) {
    const double w2 = r.omega_radps * r.omega_radps;
    f.thrust_worst_deviation = std::max(f.thrust_worst_deviation, std::abs(r.thrust_N / (f.thrust_coeff_Ns2 * w2) - 1.0));
    if (f.torque_coeff_Nms2 != 0.0) {
      f.torque_worst_deviation =
          std::max(f.torque_worst_deviation, std::abs(r.torque_Nm / (f.torque_coeff_Nms2 * w2) - 1.0));
    }
  }
  return f;
}

}  // namespace evtol::fsi
