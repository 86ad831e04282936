#pragma once
// Newton–Euler equations of a free rigid body (paper Eqs. 4–5):
//   m dv/dt = F (world frame),   I dω/dt + ω × Iω = T (body frame, full tensor I).

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "rigid/model.hpp"
#include "rigid/state.hpp"
#include "rigid/wrench.hpp"

namespace evtol::rigid {

// Time derivative of a State.
struct StateDerivative {
  Eigen::Vector3d velocity;              // dx/dt, world [m/s]
  Eigen::Vector3d acceleration;          // dv/dt, world [m/s^2]
  Eigen::Quaterniond orientation_rate;   // dq/dt = ½ q ⊗ (0, ω_body) (not a unit quaternion)
  Eigen::Vector3d angular_acceleration;  // dω/dt, body [rad/s^2]
};

// dω/dt from I dω/dt = T − ω × Iω, solved with the full tensor; ω and T in the body frame.
Eigen::Vector3d angular_acceleration(const Model& model, const Eigen::Vector3d& omega_body,
                                     const Eigen::Vector3d& torque_body);

// dq/dt = ½ q ⊗ (0, ω_body) for the body -> world quaternion q.
Eigen::Quaterniond quaternion_rate(const Eigen::Quaterniond& q, const Eigen::Vector3d& omega_body);

// The whole derivative, with the wrench converted to the frame each equation needs using the
// state's orientation.
StateDerivative derivative(const Model& model, const State& state, const Wrench& wrench);

}  // namespace evtol::rigid
