#include "rigid/dynamics.hpp"

namespace evtol::rigid {

Eigen::Vector3d angular_acceleration(const Model& model, const Eigen::Vector3d& omega_body,
                                     const Eigen::Vector3d& torque_body) {
  // Euler's equation (Eq. 5) with the gyroscopic term, solved with the full tensor.
  const Eigen::Vector3d momentum = model.inertia() * omega_body;
  return model.solve_inertia(torque_body - omega_body.cross(momentum));
}

Eigen::Quaterniond quaternion_rate(const Eigen::Quaterniond& q, const Eigen::Vector3d& omega_body) {
  // Body-frame rate: right multiplication by the pure quaternion (0, ω).
  const Eigen::Quaterniond omega(0.0, omega_body.x(), omega_body.y(), omega_body.z());
  const Eigen::Quaterniond product = q * omega;
  return Eigen::Quaterniond(0.5 * product.coeffs());
}

StateDerivative derivative(const Model& model, const State& state, const Wrench& wrench) {
  const Eigen::Vector3d force_world = to_world(wrench, state.orientation).force;
  const Eigen::Vector3d torque_body = to_body(wrench, state.orientation).torque;
  return StateDerivative{
      state.velocity,
      force_world / model.mass(),  // Newton (Eq. 4)
      quaternion_rate(state.orientation, state.angular_velocity),
      angular_acceleration(model, state.angular_velocity, torque_body),
  };
}

}  // namespace evtol::rigid
