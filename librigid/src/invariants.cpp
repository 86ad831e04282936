#include "rigid/invariants.hpp"

namespace evtol::rigid {

double translational_kinetic_energy(const Model& model, const State& state) {
  return 0.5 * model.mass() * state.velocity.squaredNorm();
}

double rotational_kinetic_energy(const Model& model, const State& state) {
  return 0.5 * state.angular_velocity.dot(model.inertia() * state.angular_velocity);
}

double kinetic_energy(const Model& model, const State& state) {
  return translational_kinetic_energy(model, state) + rotational_kinetic_energy(model, state);
}

Eigen::Vector3d linear_momentum(const Model& model, const State& state) { return model.mass() * state.velocity; }

Eigen::Vector3d angular_momentum_world(const Model& model, const State& state) {
  return state.orientation * (model.inertia() * state.angular_velocity);
}

Eigen::Vector3d angular_momentum_about(const Model& model, const State& state, const Eigen::Vector3d& point) {
  return angular_momentum_world(model, state) + (state.position - point).cross(linear_momentum(model, state));
}

}  // namespace evtol::rigid
