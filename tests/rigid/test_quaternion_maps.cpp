// The exponential and logarithm maps used by the Lie-group step.
#include <cmath>
#include <numbers>

#include <catch2/catch.hpp>

#include "rigid/so3.hpp"

TEST_CASE("quaternion exp is the rotation about the vector by its length", "[rigid][so3]") {
  for (double angle : {0.0, 1e-9, 1e-4, 0.9e-3, 1.1e-3, 0.5, 2.0, 3.1}) {
    const Eigen::Vector3d axis = Eigen::Vector3d(0.3, -1.0, 0.7).normalized();
    const Eigen::Quaterniond q = evtol::rigid::quaternion_exp(angle * axis);
    const Eigen::Quaterniond expected(Eigen::AngleAxisd(angle, axis));
    CAPTURE(angle);
    CHECK(std::abs(q.norm() - 1.0) <= 2e-16);
    CHECK((q.coeffs() - expected.coeffs()).norm() <= 1e-15);
    CHECK((evtol::rigid::quaternion_log(q) - angle * axis).norm() <= 1e-15 * std::max(1.0, angle));
  }
}

TEST_CASE("quaternion log picks the short rotation", "[rigid][so3]") {
  const Eigen::Vector3d theta(0.2, 0.4, -0.1);
  const Eigen::Quaterniond q = evtol::rigid::quaternion_exp(theta);
  const Eigen::Quaterniond minus_q(-q.coeffs());  // the same rotation
  CHECK((evtol::rigid::quaternion_log(minus_q) - theta).norm() <= 1e-15);
}
