// The derivative: Euler's equation with the gyroscopic term against its principal-axis
// component form, and the quaternion kinematics.
#include <catch2/catch.hpp>

#include "rigid/dynamics.hpp"
#include "rigid/so3.hpp"
#include "rigid_test_support.hpp"

TEST_CASE("full-tensor Euler equation matches the principal-axis component form", "[rigid][dynamics]") {
  constexpr double i1 = 1.0, i2 = 2.0, i3 = 2.6;
  const Eigen::Matrix3d q = rigid_test::generic_rotation();
  const evtol::rigid::Model model(3.0, q * Eigen::Vector3d(i1, i2, i3).asDiagonal() * q.transpose());
  const Eigen::Vector3d omega(0.7, -1.1, 0.4), torque(0.3, 0.2, -0.5);

  // In principal axes: I1 ω1' = T1 + (I2 − I3) ω2 ω3, and cyclically.
  const Eigen::Vector3d w = q.transpose() * omega, t = q.transpose() * torque;
  const Eigen::Vector3d principal_rate((t[0] + (i2 - i3) * w[1] * w[2]) / i1, (t[1] + (i3 - i1) * w[2] * w[0]) / i2,
                                       (t[2] + (i1 - i2) * w[0] * w[1]) / i3);
  const Eigen::Vector3d rate = evtol::rigid::angular_acceleration(model, omega, torque);
  CHECK((rate - q * principal_rate).norm() <= 1e-14 * principal_rate.norm());
}

TEST_CASE("derivative converts the wrench to the frame of each equation", "[rigid][dynamics]") {
  const evtol::rigid::Model model(2.0, Eigen::Vector3d(1.0, 2.0, 2.5).asDiagonal());
  evtol::rigid::State s;
  s.orientation = Eigen::Quaterniond(rigid_test::generic_rotation());
  s.velocity = Eigen::Vector3d(1.0, 2.0, 3.0);
  s.angular_velocity = Eigen::Vector3d(0.1, 0.2, 0.3);
  const evtol::rigid::Wrench body = evtol::rigid::Wrench::in_body(Eigen::Vector3d(0.0, 4.0, 0.0), Eigen::Vector3d(1.0, 0.0, 0.0));
  const evtol::rigid::StateDerivative from_body = evtol::rigid::derivative(model, s, body);
  const evtol::rigid::StateDerivative from_world = evtol::rigid::derivative(model, s, evtol::rigid::to_world(body, s.orientation));
  CHECK(from_body.velocity == s.velocity);
  CHECK((from_body.acceleration - s.orientation * Eigen::Vector3d(0.0, 2.0, 0.0)).norm() <= 1e-15);
  CHECK((from_body.acceleration - from_world.acceleration).norm() <= 1e-15);
  CHECK((from_body.angular_acceleration - from_world.angular_acceleration).norm() <= 1e-15);
}

TEST_CASE("quaternion rate is the derivative of q exp(t omega)", "[rigid][dynamics]") {
  const Eigen::Quaterniond q(rigid_test::generic_rotation());
  const Eigen::Vector3d omega(0.4, -0.9, 1.3);
  const double h = 1e-5;
  // Central difference of the exact body-frame motion q(t) = q ⊗ exp(t ω).
  const Eigen::Vector4d difference =
      ((q * evtol::rigid::quaternion_exp(h * omega)).coeffs() - (q * evtol::rigid::quaternion_exp(-h * omega)).coeffs()) / (2.0 * h);
  const Eigen::Vector4d rate = evtol::rigid::quaternion_rate(q, omega).coeffs();
  CHECK((rate - difference).norm() <= 1e-9);
}
