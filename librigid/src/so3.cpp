#include "rigid/so3.hpp"

#include <cmath>

namespace evtol::rigid {

Eigen::Quaterniond quaternion_exp(const Eigen::Vector3d& theta) {
  const double angle = theta.norm();
  const double half = 0.5 * angle;
  // sin(|θ|/2)/|θ| by its Taylor series where the quotient would lose digits; the series to
  // the |θ|^4 term has a truncation error far below round-off for |θ| < 1e-3.
  double s;
  if (angle < 1e-3) {
    const double a2 = angle * angle;
    s = 0.5 - a2 / 48.0 + a2 * a2 / 3840.0;
  } else {
    s = std::sin(half) / angle;
  }
  return Eigen::Quaterniond(std::cos(half), s * theta.x(), s * theta.y(), s * theta.z());
}

Eigen::Vector3d quaternion_log(const Eigen::Quaterniond& q) {
  // q and −q are the same rotation: choose w >= 0 so that the angle lies in [0, π].
  const Eigen::Quaterniond p = q.w() < 0.0 ? Eigen::Quaterniond(-q.coeffs()) : q;
  const Eigen::Vector3d v = p.vec();
  const double sin_half = v.norm();
  // atan2 is accurate at every angle, unlike acos(w) near 0.
  const double angle = 2.0 * std::atan2(sin_half, p.w());
  if (sin_half < 1e-300) return 2.0 * v;  // |θ| = 0 (within the smallest doubles)
  return (angle / sin_half) * v;
}

}  // namespace evtol::rigid
