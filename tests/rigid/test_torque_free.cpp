// Torque-free rigid bodies: conserved quantities, the symmetric top's precession and the
// intermediate-axis theorem.
#include <algorithm>
#include <cmath>

#include <catch2/catch.hpp>

#include "rigid/integrator.hpp"
#include "rigid/invariants.hpp"
#include "rigid/model.hpp"
#include "rigid_test_support.hpp"

namespace {

// Body tensor Q diag(moments) Q^T: full, with principal axes the columns of Q.
evtol::rigid::Model rotated_model(const Eigen::Vector3d& moments, const Eigen::Matrix3d& q) {
  return evtol::rigid::Model(2.0, q * moments.asDiagonal() * q.transpose());
}

const evtol::rigid::Wrench no_wrench = evtol::rigid::Wrench::zero();

}  // namespace

TEST_CASE("torque-free asymmetric body conserves energy and angular momentum", "[rigid][dynamics]") {
  const Eigen::Matrix3d q = rigid_test::generic_rotation();
  const evtol::rigid::Model model = rotated_model(Eigen::Vector3d(1.0, 2.0, 3.0), q);
  evtol::rigid::State s;
  s.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d(0.2, -1.0, 0.4).normalized()));
  s.angular_velocity = Eigen::Vector3d(0.9, -0.5, 1.3);
  s.velocity = Eigen::Vector3d(1.0, 0.5, -0.2);

  const double energy0 = evtol::rigid::kinetic_energy(model, s);
  const Eigen::Vector3d momentum0 = evtol::rigid::angular_momentum_world(model, s);
  // |ω| varies along the motion; ω·Iω = 2E_rot >= I_min |ω|² bounds it, so that this dt keeps
  // |ω| dt <= 0.01 throughout (checked below).
  const double omega_bound = std::sqrt(2.0 * evtol::rigid::rotational_kinetic_energy(model, s) / 1.0);
  const double dt = 0.01 / omega_bound;
  double energy_error = 0.0, magnitude_error = 0.0, vector_error = 0.0, omega_max = 0.0;
  for (int i = 0; i < 10000; ++i) {
    s = evtol::rigid::step(model, s, dt, no_wrench);
    const Eigen::Vector3d momentum = evtol::rigid::angular_momentum_world(model, s);
    energy_error = std::max(energy_error, std::abs(evtol::rigid::kinetic_energy(model, s) / energy0 - 1.0));
    magnitude_error = std::max(magnitude_error, std::abs(momentum.norm() / momentum0.norm() - 1.0));
    vector_error = std::max(vector_error, (momentum - momentum0).norm() / momentum0.norm());
    omega_max = std::max(omega_max, s.angular_velocity.norm());
  }
  INFO("dt " << dt << ", max |omega| dt " << omega_max * dt << "; relative drift: energy " << energy_error << ", |L| "
             << magnitude_error << ", L vector " << vector_error);
  REQUIRE(omega_max * dt <= 0.01);
  CHECK(energy_error <= 1e-9);
  CHECK(magnitude_error <= 1e-9);
  CHECK(vector_error <= 1e-9);
}

TEST_CASE("torque-free symmetric top precesses at the analytic rates", "[rigid][dynamics]") {
  // I1 = I2 = 1, I3 = 1.6 about the symmetry axis n = Q e3 (tensor full in body axes).
  constexpr double i1 = 1.0, i3 = 1.6;
  const Eigen::Matrix3d q = rigid_test::generic_rotation();
  const evtol::rigid::Model model = rotated_model(Eigen::Vector3d(i1, i1, i3), q);
  const Eigen::Vector3d e1 = q.col(0), e2 = q.col(1), n = q.col(2);
  constexpr double omega3 = 2.0, omega_perp = 0.6;
  evtol::rigid::State s;
  s.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d(1.0, 1.0, 0.0).normalized()));
  s.angular_velocity = omega3 * n + omega_perp * e1;

  // Body frame: ω⊥ turns about n at Ω = (I3 − I1)/I1 ω3. World frame: n turns about the fixed
  // L at |L| / I1.
  const double body_rate = (i3 - i1) / i1 * omega3;
  const Eigen::Vector3d momentum = evtol::rigid::angular_momentum_world(model, s);
  const double world_rate = momentum.norm() / i1;
  const Eigen::Vector3d l_hat = momentum.normalized();
  const Eigen::Vector3d u = (Eigen::Vector3d::UnitX() - l_hat.x() * l_hat).normalized();
  const Eigen::Vector3d w = l_hat.cross(u);  // (u, w) spans the plane normal to L

  const double dt = 0.01 / s.angular_velocity.norm();
  const int steps = 4000;
  double body_phase = 0.0, world_phase = 0.0;
  Eigen::Vector2d body_prev(s.angular_velocity.dot(e1), s.angular_velocity.dot(e2));
  const Eigen::Vector3d axis0 = s.orientation * n;
  Eigen::Vector2d world_prev(axis0.dot(u), axis0.dot(w));
  for (int i = 0; i < steps; ++i) {
    s = evtol::rigid::step(model, s, dt, no_wrench);
    // Unwrapped phases: add the small angle turned in each step.
    const Eigen::Vector2d b(s.angular_velocity.dot(e1), s.angular_velocity.dot(e2));
    body_phase += std::atan2(body_prev.x() * b.y() - body_prev.y() * b.x(), body_prev.dot(b));
    body_prev = b;
    const Eigen::Vector3d axis = s.orientation * n;
    const Eigen::Vector2d a(axis.dot(u), axis.dot(w));
    world_phase += std::atan2(world_prev.x() * a.y() - world_prev.y() * a.x(), world_prev.dot(a));
    world_prev = a;
  }
  const double time = steps * dt;
  const double body_error = std::abs(body_phase / (body_rate * time) - 1.0);
  const double world_error = std::abs(world_phase / (world_rate * time) - 1.0);
  INFO("after " << time << " s: body phase " << body_phase << " (analytic " << body_rate * time << ", relative error "
                << body_error << "); world phase " << world_phase << " (analytic " << world_rate * time
                << ", relative error " << world_error << ")");
  REQUIRE(body_rate * time > 10.0);  // several turns, so that the phase is a real measurement
  CHECK(body_error <= 1e-6);
  CHECK(world_error <= 1e-6);
  // ω3 is constant for a symmetric top.
  CHECK(std::abs(s.angular_velocity.dot(n) - omega3) <= 1e-9 * omega3);
}

TEST_CASE("intermediate-axis theorem: only the middle axis is unstable", "[rigid][dynamics]") {
  const Eigen::Matrix3d q = rigid_test::generic_rotation();
  const evtol::rigid::Model model = rotated_model(Eigen::Vector3d(1.0, 2.0, 3.0), q);
  constexpr double eps = 1e-3;
  // Spin about principal axis k (component 1 rad/s) with a small perturbation on the others;
  // return the smallest value the component along k reaches over 60 s (several flip periods
  // for the middle axis: growth rate sqrt((I2−I1)(I3−I2)/(I1 I3)) ω ≈ 0.58 1/s).
  auto min_spin_component = [&](int k) {
    evtol::rigid::State s;
    Eigen::Vector3d principal_omega = Eigen::Vector3d::Constant(eps);
    principal_omega[k] = 1.0;
    s.angular_velocity = q * principal_omega;
    const double dt = 0.005;
    double lowest = 1.0;
    for (int i = 0; i < 12000; ++i) {
      s = evtol::rigid::step(model, s, dt, no_wrench);
      lowest = std::min(lowest, s.angular_velocity.dot(q.col(k)));
    }
    return lowest;
  };
  const double smallest_axis = min_spin_component(0);
  const double middle_axis = min_spin_component(1);
  const double largest_axis = min_spin_component(2);
  INFO("lowest spin component: smallest axis " << smallest_axis << ", middle axis " << middle_axis << ", largest axis "
                                               << largest_axis);
  CHECK(middle_axis < -0.9);  // flipped: the component along the middle axis reversed
  CHECK(smallest_axis > 0.99);
  CHECK(largest_axis > 0.99);
}
