#include "sliding/rigid_motion.hpp"

#include <cmath>
#include <stdexcept>

#include <Eigen/Geometry>

namespace evtol::sliding {

RigidMotion RigidMotion::inverse() const {
  const Eigen::Matrix3d rt = rotation.transpose();
  return RigidMotion{rt, -(rt * translation)};
}

RigidMotion operator*(const RigidMotion& outer, const RigidMotion& inner) {
  return RigidMotion{outer.rotation * inner.rotation, outer.rotation * inner.translation + outer.translation};
}

RigidMotion translation(const Eigen::Vector3d& d) { return RigidMotion{Eigen::Matrix3d::Identity(), d}; }

RigidMotion rotation_about(const Eigen::Vector3d& centre, const Eigen::Vector3d& axis, double angle) {
  const double length = axis.norm();
  if (!(length > 0.0) || !std::isfinite(length)) {
    throw std::invalid_argument("evtol::sliding::rotation_about: the rotation axis has zero or non-finite length");
  }
  const Eigen::Matrix3d r = Eigen::AngleAxisd(angle, axis / length).toRotationMatrix();
  // T(c) Rot T(-c): x -> R (x - c) + c.
  return RigidMotion{r, centre - r * centre};
}

}  // namespace evtol::sliding
