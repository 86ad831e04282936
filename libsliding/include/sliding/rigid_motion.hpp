#pragma once
// Rigid motions of domains relative to their parents. A child domain's pose composes its
// parent's with a rotation about the child's own centre and axis (docs/method-notes.md §6):
//   M_k(t) = M_parent(t) T(c_k) Rot(a_k, theta_k(t)) T(-c_k).
// Every domain's node positions at t^n and t^{n+1} follow from such compositions.
#include <Eigen/Core>

namespace evtol::sliding {

/// A proper rigid motion x -> R x + t (R orthonormal, det R = +1).
struct RigidMotion {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();

  [[nodiscard]] Eigen::Vector3d apply(const Eigen::Vector3d& x) const { return rotation * x + translation; }

  /// The motion that undoes this one.
  [[nodiscard]] RigidMotion inverse() const;
};

/// Composition: (outer * inner)(x) = outer(inner(x)); the parent's motion is the outer one.
[[nodiscard]] RigidMotion operator*(const RigidMotion& outer, const RigidMotion& inner);

/// A pure translation by d.
[[nodiscard]] RigidMotion translation(const Eigen::Vector3d& d);

/// The rotation by angle [rad] about the line through centre along axis (right-hand rule).
/// Throws std::invalid_argument for an axis of zero or non-finite length.
[[nodiscard]] RigidMotion rotation_about(const Eigen::Vector3d& centre, const Eigen::Vector3d& axis, double angle);

}  // namespace evtol::sliding
