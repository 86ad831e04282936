#pragma once
// Euler angles of the body orientation in the project's axes (docs/design.md "Units and frames").
//
// World frame x forward, y up, z starboard. Roll φ is about x, yaw ψ about y, pitch θ about z;
// positive angles by the right-hand rule (positive roll lowers the starboard side, positive yaw
// turns the nose to port, positive pitch raises the nose).
//
// Sequence: yaw(y) – pitch(z) – roll(x), intrinsic, i.e. body -> world rotation
//   R = R_y(ψ) · R_z(θ) · R_x(φ)
// (first yaw about the vertical, then pitch about the yawed z axis, then roll about the body's x
// axis). Ranges: yaw in (−π, π], pitch in [−π/2, π/2], roll in (−π, π]. At pitch = ±π/2
// (nose straight up or down) yaw and roll are not separable: roll is reported as 0 and the whole
// rotation about the vertical goes to yaw.

#include <Eigen/Geometry>

namespace evtol::rigid {

struct EulerAngles {
  double roll = 0.0;   // about x [rad]
  double yaw = 0.0;    // about y [rad]
  double pitch = 0.0;  // about z [rad]
};

EulerAngles euler_angles(const Eigen::Quaterniond& body_to_world);
Eigen::Quaterniond from_euler_angles(const EulerAngles& angles);

}  // namespace evtol::rigid
