#include "flight/flight_sim.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "control/propeller_wrench.hpp"
#include "rigid/integrator.hpp"

namespace evtol::flight {
namespace {

// Rotor speeds over one interval, from `start` towards `command` with time constant `lag`
// (exact solution of the first-order lag; lag 0: the command from the interval's start on).
struct RotorSpeeds {
  control::PropellerSpeeds start{}, command{};
  double lag_s = 0.0;

  [[nodiscard]] control::PropellerSpeeds at(double tau) const {
    if (lag_s <= 0.0) return command;
    const double decay = std::exp(-tau / lag_s);
    control::PropellerSpeeds w{};
    for (std::size_t i = 0; i < w.size(); ++i) w[i] = command[i] + (start[i] - command[i]) * decay;
    return w;
  }
  [[nodiscard]] control::PropellerSpeeds rate_at(double tau) const {
    control::PropellerSpeeds r{};
    if (lag_s <= 0.0) return r;
    const double decay = std::exp(-tau / lag_s) / lag_s;
    for (std::size_t i = 0; i < r.size(); ++i) r[i] = (command[i] - start[i]) * decay;
    return r;
  }
};

// The rotors' angular momentum in the body frame: each spins about +y or -y (its spin vector is
// opposite to the sense in which its reaction yaws the body).
Eigen::Vector3d rotor_momentum(const Airframe& a, const control::PropellerSpeeds& w) {
  // rotor_acceleration_torque(J, dw) = -d(h)/dt for the spin-up; with dw -> w it gives -h.
  return -control::rotor_acceleration_torque(a.layout, a.rotor_inertia_kgm2, w);
}

void check_finite(const rigid::State& s, double t) {
  if (!(s.position.allFinite() && s.velocity.allFinite() && s.orientation.coeffs().allFinite() &&
        s.angular_velocity.allFinite())) {
    throw std::runtime_error(fmt::format("the flight state stopped being finite at t = {:.4f} s", t));
  }
}

}  // namespace

std::vector<FlightSample> simulate(const Airframe& airframe, const FlightSettings& settings,
                                   const AerodynamicModel& aero, TargetSchedule& schedule,
                                   const rigid::State& initial, const FlightProgress& progress) {
  if (!(settings.interval_s > 0.0) || !(settings.end_time_s > 0.0) || settings.motor_lag_s < 0.0) {
    throw std::invalid_argument("flight settings: the interval and end time must be positive, the lag >= 0");
  }
  control::Controller controller(settings.controller);
  const rigid::Wrench weight = rigid::gravity(airframe.body.mass(), airframe.g);
  const double dt = settings.interval_s;
  const auto steps = static_cast<long>(std::llround(settings.end_time_s / dt));

  rigid::State state = initial;
  RotorSpeeds rotors;
  rotors.lag_s = settings.motor_lag_s;
  rotors.start.fill(settings.controller.hover_omega_radps);
  rotors.command = rotors.start;

  std::vector<FlightSample> history;
  history.reserve(static_cast<std::size_t>(steps) + 1);
  for (long k = 0; k <= steps; ++k) {
    const double t = static_cast<double>(k) * dt;
    FlightSample row;
    row.t_s = t;

    const control::RateTargets targets = schedule.targets(t, state);
    const Eigen::Vector3d& w = state.angular_velocity;
    const control::ControlOutput out =
        controller.update(targets, control::RateMeasurement{state.velocity.y(), w.x(), w.y(), w.z()});
    row.handling = out.demanded;
    row.unallocated = out.allocation.unallocated;
    row.target_altitude_m = schedule.target_altitude_m();
    row.yawing = schedule.yawing();

    rotors.start = rotors.at(dt);  // where the last interval left the rotors
    rotors.command = out.allocation.omega_radps;
    if (rotors.lag_s <= 0.0) {
      // An instant change of rotor speed is an angular impulse on the body: I dw = -dh.
      control::PropellerSpeeds jump{};
      for (std::size_t i = 0; i < jump.size(); ++i) jump[i] = rotors.command[i] - rotors.start[i];
      const Eigen::Vector3d impulse = control::rotor_acceleration_torque(airframe.layout, airframe.rotor_inertia_kgm2, jump);
      state.angular_velocity += airframe.body.solve_inertia(impulse);
    }
    row.state = state;  // after any instant spin change, so that body and rotors agree
    row.omega_radps = rotors.at(0.0);

    const rigid::Wrench loads0 = rigid::to_body(aero.loads(t, state, row.omega_radps), state.orientation);
    row.aero_force_world_N = state.orientation * loads0.force;
    row.aero_torque_body_Nm = loads0.torque;
    row.rotor_torque_y_Nm = control::rotor_acceleration_torque(airframe.layout, airframe.rotor_inertia_kgm2,
                                                               rotors.rate_at(0.0)).y();
    history.push_back(row);
    if (k == steps) break;

    // Everything that acts during the interval, at the integrator's stage times.
    const auto wrench = [&](double ts, const rigid::State& s) {
      const double tau = ts - t;
      const control::PropellerSpeeds wr = rotors.at(tau);
      rigid::Wrench body = rigid::to_body(aero.loads(ts, s, wr), s.orientation);
      // Rotors: the reaction of their spin-up, and the gyroscopic term -w x h of their momentum.
      body.torque += control::rotor_acceleration_torque(airframe.layout, airframe.rotor_inertia_kgm2, rotors.rate_at(tau));
      body.torque -= s.angular_velocity.cross(rotor_momentum(airframe, wr));
      return rigid::add(body, weight, s.orientation);
    };
    state = rigid::step(airframe.body, state, t, dt, wrench);
    check_finite(state, t + dt);
    if (progress && k % 500 == 0 && !progress(t + dt)) break;
  }
  return history;
}

}  // namespace evtol::flight
