#pragma once
// Exponential and logarithm maps between rotation vectors and unit quaternions.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace evtol::rigid {

// exp(θ): the unit quaternion of a rotation by |θ| about θ/|θ| (exact, series near θ = 0).
Eigen::Quaterniond quaternion_exp(const Eigen::Vector3d& theta);

// log(q): the rotation vector θ with |θ| <= π such that quaternion_exp(θ) = ±q (q unit).
Eigen::Vector3d quaternion_log(const Eigen::Quaterniond& q);

}  // namespace evtol::rigid
