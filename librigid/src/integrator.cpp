#include "rigid/integrator.hpp"

#include <cmath>
#include <stdexcept>

#include "rigid/dynamics.hpp"
#include "rigid/so3.hpp"

namespace evtol::rigid {
namespace {

// The rates at one stage. The orientation's rate is kept as the body angular velocity: the
// Lie-algebra rate θ' is formed from it with dexp^{-1} at the stage's algebra offset.
struct StageRates {
  Eigen::Vector3d velocity;              // dx/dt
  Eigen::Vector3d acceleration;          // dv/dt
  Eigen::Vector3d angular_velocity;      // body ω (the SO(3) velocity, body trivialisation)
  Eigen::Vector3d angular_acceleration;  // dω/dt
};

StageRates evaluate(const Model& model, const State& s, const Wrench& wrench) {
  const Eigen::Vector3d force_world = to_world(wrench, s.orientation).force;
  const Eigen::Vector3d torque_body = to_body(wrench, s.orientation).torque;
  return StageRates{s.velocity, force_world / model.mass(), s.angular_velocity,
                    angular_acceleration(model, s.angular_velocity, torque_body)};
}

// For q(t) = q0 ⊗ exp(u(t)) with body rate ω, u' = dexp_{-u}^{-1}(ω)
//   = ω + ½ u × ω + (1/12) u × (u × ω) + O(|u|^4 |ω|).
// Munthe-Kaas: for an order-4 method the series may stop after the double commutator.
Eigen::Vector3d dexp_inv_body(const Eigen::Vector3d& u, const Eigen::Vector3d& omega) {
  const Eigen::Vector3d u_cross_omega = u.cross(omega);
  return omega + 0.5 * u_cross_omega + u.cross(u_cross_omega) / 12.0;
}

// The stage state y0 + a·h·k: vector parts by addition, the orientation by q0 ⊗ exp(u).
State stage_state(const State& s0, double ah, const StageRates& k, const Eigen::Vector3d& u) {
  State s;
  s.position = s0.position + ah * k.velocity;
  s.velocity = s0.velocity + ah * k.acceleration;
  s.orientation = s0.orientation * quaternion_exp(u);
  s.angular_velocity = s0.angular_velocity + ah * k.angular_acceleration;
  return s;
}

}  // namespace

State step(const Model& model, const State& state, double t, double dt, const WrenchFunction& wrench) {
  if (!std::isfinite(t) || !std::isfinite(dt)) {
    throw std::invalid_argument("evtol::rigid::step: time and time step must be finite");
  }
  if (!wrench) throw std::invalid_argument("evtol::rigid::step: empty wrench function");
  const double half = 0.5 * dt;

  // Classical RK4 tableau; the algebra offsets u_i play the role of the stage increments of
  // the orientation, and θ_i = dexp^{-1}_{u_i}(ω_i) are its stage rates.
  const StageRates k1 = evaluate(model, state, wrench(t, state));
  const Eigen::Vector3d theta1 = k1.angular_velocity;  // dexp^{-1} at u = 0 is the identity

  const Eigen::Vector3d u2 = half * theta1;
  const State s2 = stage_state(state, half, k1, u2);
  const StageRates k2 = evaluate(model, s2, wrench(t + half, s2));
  const Eigen::Vector3d theta2 = dexp_inv_body(u2, k2.angular_velocity);

  const Eigen::Vector3d u3 = half * theta2;
  const State s3 = stage_state(state, half, k2, u3);
  const StageRates k3 = evaluate(model, s3, wrench(t + half, s3));
  const Eigen::Vector3d theta3 = dexp_inv_body(u3, k3.angular_velocity);

  const Eigen::Vector3d u4 = dt * theta3;
  const State s4 = stage_state(state, dt, k3, u4);
  const StageRates k4 = evaluate(model, s4, wrench(t + dt, s4));
  const Eigen::Vector3d theta4 = dexp_inv_body(u4, k4.angular_velocity);

  const double w = dt / 6.0;
  State next;
  next.position = state.position + w * (k1.velocity + 2.0 * k2.velocity + 2.0 * k3.velocity + k4.velocity);
  next.velocity =
      state.velocity + w * (k1.acceleration + 2.0 * k2.acceleration + 2.0 * k3.acceleration + k4.acceleration);
  next.angular_velocity = state.angular_velocity + w * (k1.angular_acceleration + 2.0 * k2.angular_acceleration +
                                                        2.0 * k3.angular_acceleration + k4.angular_acceleration);
  next.orientation = state.orientation * quaternion_exp(w * (theta1 + 2.0 * theta2 + 2.0 * theta3 + theta4));
  // exp keeps the norm exactly; this only removes the round-off of the products.
  next.orientation.normalize();
  return next;
}

State step(const Model& model, const State& state, double dt, const Wrench& wrench) {
  return step(model, state, 0.0, dt, [&wrench](double, const State&) { return wrench; });
}

}  // namespace evtol::rigid
