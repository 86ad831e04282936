#pragma once
// Shared fixtures of the librigid tests: a non-trivial rotation and error measures.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace rigid_test {

// A rotation with no special axis, so that a diagonal tensor rotated by it is full.
inline Eigen::Matrix3d generic_rotation() {
  const Eigen::AngleAxisd a(1.1, Eigen::Vector3d(1.0, 2.0, 3.0).normalized());
  const Eigen::AngleAxisd b(0.4, Eigen::Vector3d(-2.0, 1.0, 0.5).normalized());
  return (a * b).toRotationMatrix();
}

// Largest entry of |a − b| relative to the largest entry of |b|.
inline double relative_max_error(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff();
}

}  // namespace rigid_test
