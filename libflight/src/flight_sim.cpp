#include "flight/flight_sim.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "control/propeller_wrench.hpp"
#include "rigid/integrator.hpp"

namespace evtol::flight {
namespace {

// The rotors' angular momentum in the body frame: each spins about +y or -y (its spin vector is
// opposite to the sense in which its reaction yaws the body).
Eigen::Vector3d rotor_momentum(const Airframe& a, const evtol::control::PropellerSpeeds& w) {
  // rotor_acceleration_torque(J, dw) = -d(h)/dt for the spin-up; with dw -> w it gives -h.
  return -evtol::control::rotor_acceleration_torque(a.layout, a.rotor_inertia_kgm2, w);
}

void check_finite(const evtol::rigid::State& s, double t) {
  if (!(s.position.allFinite() && s.velocity.allFinite() && s.orientation.coeffs().allFinite() &&
        s.angular_velocity.allFinite())) {
    throw std::runtime_error(fmt::format("the flight state stopped being finite at t = {:.4f} s", t));
  }
}

}  // namespace

evtol::control::PropellerSpeeds RotorSpeeds::at(double tau) const {
  if (lag_s <= 0.0) return command;
  const double decay = std::exp(-tau / lag_s);
  evtol::control::PropellerSpeeds w(command.size());
  for (std::size_t i = 0; i < w.size(); ++i) w[i] = command[i] + (start[i] - command[i]) * decay;
  return w;
}

evtol::control::PropellerSpeeds RotorSpeeds::rate_at(double tau) const {
  evtol::control::PropellerSpeeds r(command.size());
  if (lag_s <= 0.0) return r;
  const double decay = std::exp(-tau / lag_s) / lag_s;
  for (std::size_t i = 0; i < r.size(); ++i) r[i] = (command[i] - start[i]) * decay;
  return r;
}

evtol::control::PropellerSpeeds RotorSpeeds::turn(double tau) const {
  evtol::control::PropellerSpeeds a(command.size());
  // lag 0: the command all along; else command tau + (start - command) lag (1 - e^{-tau/lag}).
  const double approach = lag_s <= 0.0 ? 0.0 : lag_s * -std::expm1(-tau / lag_s);
  for (std::size_t i = 0; i < a.size(); ++i) a[i] = command[i] * tau + (start[i] - command[i]) * approach;
  return a;
}

FlightStepper::FlightStepper(const Airframe& airframe, const FlightSettings& settings, TargetSchedule& schedule,
                             const evtol::rigid::State& initial)
    : airframe_(&airframe), settings_(settings), schedule_(&schedule), controller_(settings.controller), state_(initial) {
  if (!(settings.interval_s > 0.0) || settings.motor_lag_s < 0.0) {
    throw std::invalid_argument("flight settings: the interval must be positive, the lag >= 0");
  }
  rotors_.lag_s = settings.motor_lag_s;
  rotors_.start.assign(airframe.layout.propellers.size(), settings.controller.hover_omega_radps);
  rotors_.command = rotors_.start;
}

const FlightSample& FlightStepper::sample(const AerodynamicModel& aero) {
  const double t = time(), dt = settings_.interval_s;
  FlightSample& row = row_;
  row = FlightSample{};
  row.t_s = t;

  const evtol::control::RateTargets targets = schedule_->targets(t, state_);
  const Eigen::Vector3d& w = state_.angular_velocity;
  const evtol::control::ControlOutput out =
      controller_.update(targets, evtol::control::RateMeasurement{state_.velocity.y(), w.x(), w.y(), w.z()});
  row.handling = out.demanded;
  row.unallocated = out.allocation.unallocated;
  row.target_altitude_m = schedule_->target_altitude_m();
  row.yawing = schedule_->yawing();

  rotors_.start = rotors_.at(dt);  // where the last interval left the rotors
  rotors_.command = out.allocation.omega_radps;
  if (rotors_.lag_s <= 0.0) {
    // An instant change of rotor speed is an angular impulse on the body: I dw = -dh.
    evtol::control::PropellerSpeeds jump(rotors_.command.size());
    for (std::size_t i = 0; i < jump.size(); ++i) jump[i] = rotors_.command[i] - rotors_.start[i];
    const Eigen::Vector3d impulse = evtol::control::rotor_acceleration_torque(airframe_->layout, airframe_->rotor_inertia_kgm2, jump);
    state_.angular_velocity += airframe_->body.solve_inertia(impulse);
  }
  row.state = state_;  // after any instant spin change, so that body and rotors agree
  row.omega_radps = rotors_.at(0.0);

  const evtol::rigid::Wrench loads0 = evtol::rigid::to_body(aero.loads(t, state_, row.omega_radps), state_.orientation);
  row.aero_force_world_N = state_.orientation * loads0.force;
  row.aero_torque_body_Nm = loads0.torque;
  row.rotor_torque_y_Nm =
      evtol::control::rotor_acceleration_torque(airframe_->layout, airframe_->rotor_inertia_kgm2, rotors_.rate_at(0.0)).y();
  sampled_ = true;
  return row;
}

void FlightStepper::advance(const AerodynamicModel& aero) {
  if (!sampled_) throw std::logic_error("FlightStepper::advance without sample()");
  sampled_ = false;
  const double t = time(), dt = settings_.interval_s;
  const evtol::rigid::Wrench weight = evtol::rigid::gravity(airframe_->body.mass(), airframe_->g);
  // Everything that acts during the interval, at the integrator's stage times.
  const auto wrench = [&](double ts, const evtol::rigid::State& s) {
    const double tau = ts - t;
    const evtol::control::PropellerSpeeds wr = rotors_.at(tau);
    evtol::rigid::Wrench body = evtol::rigid::to_body(aero.loads(ts, s, wr), s.orientation);
    // Rotors: the reaction of their spin-up, and the gyroscopic term -w x h of their momentum.
    body.torque += evtol::control::rotor_acceleration_torque(airframe_->layout, airframe_->rotor_inertia_kgm2, rotors_.rate_at(tau));
    body.torque -= s.angular_velocity.cross(rotor_momentum(*airframe_, wr));
    return evtol::rigid::add(body, weight, s.orientation);
  };
  state_ = evtol::rigid::step(airframe_->body, state_, t, dt, wrench);
  ++intervals_;
  check_finite(state_, time());
}

std::vector<FlightSample> simulate(const Airframe& airframe, const FlightSettings& settings,
                                   const AerodynamicModel& aero, TargetSchedule& schedule,
                                   const evtol::rigid::State& initial, const FlightProgress& progress) {
  if (!(settings.end_time_s > 0.0)) throw std::invalid_argument("flight settings: the end time must be positive");
  FlightStepper stepper(airframe, settings, schedule, initial);  // checks the interval and the lag
  const auto steps = static_cast<long>(std::llround(settings.end_time_s / settings.interval_s));
  std::vector<FlightSample> history;
  history.reserve(static_cast<std::size_t>(steps) + 1);
  for (long k = 0; k <= steps; ++k) {
    history.push_back(stepper.sample(aero));
    if (k == steps) break;
    stepper.advance(aero);
    if (progress && k % 500 == 0 && !progress(stepper.time())) break;
  }
  return history;
}

}  // namespace evtol::flight
