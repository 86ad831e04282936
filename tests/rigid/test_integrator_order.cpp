// Convergence order of the time step and the unit norm of the orientation.
#include <cmath>
#include <vector>

#include <catch2/catch.hpp>

#include "rigid/integrator.hpp"
#include "rigid/model.hpp"
#include "rigid/so3.hpp"
#include "rigid_test_support.hpp"

namespace {

evtol::rigid::Model asymmetric_model() {
  const Eigen::Matrix3d q = rigid_test::generic_rotation();
  return evtol::rigid::Model(1.8, q * Eigen::Vector3d(0.7, 1.3, 1.9).asDiagonal() * q.transpose());
}

evtol::rigid::State initial_state() {
  evtol::rigid::State s;
  s.position = Eigen::Vector3d(0.1, 0.2, 0.3);
  s.velocity = Eigen::Vector3d(1.0, -0.5, 0.25);
  s.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.9, Eigen::Vector3d(1.0, 0.0, 1.0).normalized()));
  s.angular_velocity = Eigen::Vector3d(1.5, -2.0, 1.0);
  return s;
}

// Time-dependent and state-dependent: a body torque, a world force and a damping torque.
evtol::rigid::Wrench forcing(double t, const evtol::rigid::State& s) {
  const Eigen::Vector3d torque_body =
      Eigen::Vector3d(0.8 * std::sin(2.0 * t), 0.5 * std::cos(3.0 * t), 0.3) - 0.1 * s.angular_velocity;
  const Eigen::Vector3d force_world(std::sin(t), 0.5 - s.velocity.y(), std::cos(2.0 * t));
  // The force is given in the world frame, the torque in the body frame.
  return evtol::rigid::add(evtol::rigid::Wrench::in_body(Eigen::Vector3d::Zero(), torque_body), evtol::rigid::Wrench::in_world(force_world),
                    s.orientation);
}

evtol::rigid::State integrate(double dt, int steps) {
  const evtol::rigid::Model model = asymmetric_model();
  evtol::rigid::State s = initial_state();
  for (int i = 0; i < steps; ++i) s = evtol::rigid::step(model, s, i * dt, dt, forcing);
  return s;
}

double distance(const evtol::rigid::State& a, const evtol::rigid::State& b) {
  const double rotation = evtol::rigid::quaternion_log(b.orientation.conjugate() * a.orientation).norm();
  return std::max({(a.position - b.position).norm(), (a.velocity - b.velocity).norm(),
                   (a.angular_velocity - b.angular_velocity).norm(), rotation});
}

}  // namespace

TEST_CASE("the step is fourth order on a forced tumbling body", "[rigid][integrator]") {
  constexpr double end_time = 2.0;
  constexpr int coarse_steps = 25;  // dt = 0.08, |ω| dt about 0.2
  const evtol::rigid::State reference = integrate(end_time / (coarse_steps * 128), coarse_steps * 128);
  std::vector<double> error;
  for (int level = 0; level < 4; ++level) {
    const int steps = coarse_steps << level;
    error.push_back(distance(integrate(end_time / steps, steps), reference));
  }
  // Least-squares slope of log(error) against log(dt) over the four step sizes.
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (int level = 0; level < 4; ++level) {
    const double x = -level * std::log(2.0), y = std::log(error[static_cast<std::size_t>(level)]);
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
  }
  const double order = (4 * sxy - sx * sy) / (4 * sxx - sx * sx);
  INFO("errors " << error[0] << " " << error[1] << " " << error[2] << " " << error[3] << ", fitted order " << order);
  for (std::size_t i = 0; i + 1 < error.size(); ++i) CHECK(error[i + 1] < error[i]);
  CHECK(order >= 2.0);                      // what librigid promises
  CHECK(order == Approx(4.0).margin(0.3));  // what the RKMK4 scheme delivers
  // The reference itself is converged far beyond the finest error measured.
  CHECK(error[3] > 1e3 * distance(integrate(end_time / (coarse_steps * 64), coarse_steps * 64), reference));
}

TEST_CASE("the wrench is evaluated at the RK stage times", "[rigid][integrator]") {
  const evtol::rigid::Model model = asymmetric_model();
  std::vector<double> times;
  const evtol::rigid::WrenchFunction record = [&times](double t, const evtol::rigid::State&) {
    times.push_back(t);
    return evtol::rigid::Wrench::zero();
  };
  evtol::rigid::step(model, initial_state(), 1.0, 0.2, record);
  REQUIRE(times.size() == 4);
  CHECK(times[0] == 1.0);
  CHECK(times[1] == Approx(1.1).epsilon(1e-15));
  CHECK(times[2] == Approx(1.1).epsilon(1e-15));
  CHECK(times[3] == Approx(1.2).epsilon(1e-15));
}

TEST_CASE("the orientation stays a unit quaternion", "[rigid][integrator]") {
  const evtol::rigid::Model model = asymmetric_model();
  evtol::rigid::State s = initial_state();
  s.angular_velocity *= 10.0;  // fast tumbling, large steps: |ω| dt about 0.3
  double worst = 0.0;
  for (int i = 0; i < 100000; ++i) {
    s = evtol::rigid::step(model, s, i * 0.01, 0.01, forcing);
    worst = std::max(worst, std::abs(s.orientation.norm() - 1.0));
  }
  INFO("largest | |q| - 1 | " << worst);
  CHECK(worst <= 1e-14);
}

TEST_CASE("the step refuses a non-finite time step", "[rigid][integrator]") {
  const evtol::rigid::Model model = asymmetric_model();
  CHECK_THROWS_AS(evtol::rigid::step(model, initial_state(), std::nan(""), evtol::rigid::Wrench::zero()), std::invalid_argument);
}
