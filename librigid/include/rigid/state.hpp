#pragma once
// The changing part of a rigid body (the fixed part is evtol::rigid::Model).

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace evtol::rigid {

// World frame (docs/design.md): right-handed, x forward, y up, z to starboard. Body frame: the axes in
// which Model::inertia is given, origin at the centre of mass.
struct State {
  Eigen::Vector3d position{Eigen::Vector3d::Zero()};  // centre of mass, world [m]
  Eigen::Vector3d velocity{Eigen::Vector3d::Zero()};  // of the centre of mass, world [m/s]
  // Unit quaternion body -> world: x_world = orientation * x_body + position.
  Eigen::Quaterniond orientation{Eigen::Quaterniond::Identity()};
  Eigen::Vector3d angular_velocity{Eigen::Vector3d::Zero()};  // body frame [rad/s]
};

}  // namespace evtol::rigid
