// Constant forces: the centre of mass follows the exact parabola (the scheme integrates a
// constant acceleration exactly), in whichever frame the force is given.
#include <cmath>

#include <catch2/catch.hpp>

#include "rigid/integrator.hpp"
#include "rigid/model.hpp"
#include "rigid_test_support.hpp"

namespace {

const Eigen::Matrix3d tensor = rigid_test::generic_rotation() * Eigen::Vector3d(1.0, 2.0, 2.5).asDiagonal() *
                               rigid_test::generic_rotation().transpose();

// x0 + v0 t + a t²/2 and v0 + a t, against the stepped state (round-off only).
void check_parabola(const evtol::rigid::State& start, const evtol::rigid::State& end, const Eigen::Vector3d& a, double t) {
  const Eigen::Vector3d x = start.position + start.velocity * t + 0.5 * a * t * t;
  const Eigen::Vector3d v = start.velocity + a * t;
  const double x_error = (end.position - x).norm() / x.norm();
  const double v_error = (end.velocity - v).norm() / v.norm();
  INFO("relative error: position " << x_error << ", velocity " << v_error);
  CHECK(x_error <= 1e-13);
  CHECK(v_error <= 1e-13);
}

}  // namespace

TEST_CASE("constant world force on a tumbling body: exact parabola", "[rigid][dynamics]") {
  const evtol::rigid::Model model(3.0, tensor);
  evtol::rigid::State s;
  s.position = Eigen::Vector3d(1.0, 2.0, -0.5);
  s.velocity = Eigen::Vector3d(4.0, 3.0, 1.0);
  s.angular_velocity = Eigen::Vector3d(1.0, -2.0, 0.5);  // rotation does not affect translation
  const Eigen::Vector3d force(0.6, -9.0, 1.5);
  const evtol::rigid::State start = s;
  const double dt = 0.013;
  const int steps = 300;
  for (int i = 0; i < steps; ++i) s = evtol::rigid::step(model, s, dt, evtol::rigid::Wrench::in_world(force));
  check_parabola(start, s, force / model.mass(), steps * dt);
}

TEST_CASE("constant body force on a non-rotating body: exact parabola", "[rigid][dynamics]") {
  const evtol::rigid::Model model(2.5, tensor);
  evtol::rigid::State s;
  s.orientation = Eigen::Quaterniond(rigid_test::generic_rotation());
  s.velocity = Eigen::Vector3d(-1.0, 0.5, 2.0);
  const Eigen::Vector3d body_force(2.0, 1.0, -3.0);
  const evtol::rigid::State start = s;
  const double dt = 0.02;
  const int steps = 250;
  for (int i = 0; i < steps; ++i) s = evtol::rigid::step(model, s, dt, evtol::rigid::Wrench::in_body(body_force));
  check_parabola(start, s, (start.orientation * body_force) / model.mass(), steps * dt);
  // No torque and no spin: the orientation is left as it was, to round-off.
  CHECK(s.orientation.angularDistance(start.orientation) <= 1e-14);
  CHECK(s.angular_velocity.norm() == 0.0);
}

TEST_CASE("body force along the spin axis of a spinning body: exact parabola", "[rigid][dynamics]") {
  // ω parallel to a principal axis stays constant; a body force along that axis is then a
  // constant world force although the body turns.
  const Eigen::Matrix3d q = rigid_test::generic_rotation();
  const evtol::rigid::Model model(1.5, q * Eigen::Vector3d(1.0, 2.0, 2.5).asDiagonal() * q.transpose());
  evtol::rigid::State s;
  s.angular_velocity = 3.0 * q.col(1);
  s.velocity = Eigen::Vector3d(0.0, 1.0, 0.0);
  s.position = Eigen::Vector3d(0.5, 0.5, 0.5);
  const Eigen::Vector3d body_force = 4.0 * q.col(1);
  const evtol::rigid::State start = s;
  const double dt = 0.003;
  const int steps = 400;
  for (int i = 0; i < steps; ++i) s = evtol::rigid::step(model, s, dt, evtol::rigid::Wrench::in_body(body_force));
  check_parabola(start, s, body_force / model.mass(), steps * dt);
}

TEST_CASE("free fall and projectile under gravity", "[rigid][dynamics]") {
  const evtol::rigid::Model model(400.0, tensor * 100.0);
  evtol::rigid::State s;
  s.position = Eigen::Vector3d(0.0, 30.0, 0.0);
  s.velocity = Eigen::Vector3d(5.0, 12.0, -2.0);
  const evtol::rigid::Wrench weight = evtol::rigid::gravity(model.mass());
  CHECK(weight.force == Eigen::Vector3d(0.0, -400.0 * evtol::rigid::standard_gravity, 0.0));
  const evtol::rigid::State start = s;
  const double dt = 0.01;
  const int steps = 300;
  for (int i = 0; i < steps; ++i) s = evtol::rigid::step(model, s, dt, weight);
  check_parabola(start, s, Eigen::Vector3d(0.0, -evtol::rigid::standard_gravity, 0.0), steps * dt);
}
