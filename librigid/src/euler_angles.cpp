#include "rigid/euler_angles.hpp"

#include <cmath>
#include <numbers>

namespace evtol::rigid {

// With R = R_y(ψ) R_z(θ) R_x(φ):
//   R10 = sin θ,  R11 = cos θ cos φ,  R12 = −cos θ sin φ,
//   R00 = cos ψ cos θ,  R20 = −sin ψ cos θ,
// and at cos θ = 0 (φ taken as 0): R02 = sin ψ, R22 = cos ψ.
EulerAngles euler_angles(const Eigen::Quaterniond& body_to_world) {
  const Eigen::Matrix3d r = body_to_world.normalized().toRotationMatrix();
  const double cos_pitch = std::hypot(r(0, 0), r(2, 0));
  EulerAngles a;
  // atan2 instead of asin: accurate near ±π/2 as well.
  a.pitch = std::atan2(r(1, 0), cos_pitch);
  // Below this cos θ the roll and yaw terms are round-off; treat as gimbal lock.
  constexpr double lock = 1e-12;
  if (cos_pitch > lock) {
    a.roll = std::atan2(-r(1, 2), r(1, 1));
    a.yaw = std::atan2(-r(2, 0), r(0, 0));
  } else {
    a.roll = 0.0;
    a.yaw = std::atan2(r(0, 2), r(2, 2));
  }
  // atan2 returns [−π, π]; map −π to π for the documented half-open ranges.
  if (a.roll == -std::numbers::pi) a.roll = std::numbers::pi;
  if (a.yaw == -std::numbers::pi) a.yaw = std::numbers::pi;
  return a;
}

Eigen::Quaterniond from_euler_angles(const EulerAngles& angles) {
  using Eigen::AngleAxisd;
  using Eigen::Vector3d;
  return Eigen::Quaterniond(AngleAxisd(angles.yaw, Vector3d::UnitY()) * AngleAxisd(angles.pitch, Vector3d::UnitZ()) *
                            AngleAxisd(angles.roll, Vector3d::UnitX()));
}

}  // namespace evtol::rigid
