#pragma once
// Energy and momenta of a rigid body: what the dynamics conserves in the absence of wrenches.

#include <Eigen/Core>

#include "rigid/model.hpp"
#include "rigid/state.hpp"

namespace evtol::rigid {

double translational_kinetic_energy(const Model& model, const State& state);  // ½ m v² [J]
double rotational_kinetic_energy(const Model& model, const State& state);     // ½ ω·Iω [J]
double kinetic_energy(const Model& model, const State& state);                // sum [J]

Eigen::Vector3d linear_momentum(const Model& model, const State& state);  // m v, world [kg m/s]

// Angular momentum about the centre of mass, world components: R I ω_body [kg m^2/s].
Eigen::Vector3d angular_momentum_world(const Model& model, const State& state);

// Angular momentum about a fixed world point: R I ω + (x − point) × m v [kg m^2/s].
Eigen::Vector3d angular_momentum_about(const Model& model, const State& state, const Eigen::Vector3d& point);

}  // namespace evtol::rigid
