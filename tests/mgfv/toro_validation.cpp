// The five Riemann problems of Toro's Table 4.1 (Riemann Solvers and Numerical Methods for Fluid
// Dynamics, 3rd ed., 2009; gamma = 1.4, the discontinuity at x = 0.5 of [0, 1]) on 200
// hexahedra, to the book's end times, at first and at second order, against the exact
// solutions: every run ends (no negative density or pressure on the way: test 2, the "123"
// problem, is a strong double rarefaction whose middle is near vacuum, where Roe's
// linearisation alone has a negative pressure at its second step), the density's L1 error
// falls from first to second order, and the switched faces (the positivity fallback) are
// counted. The physical time step is 0.9 h over the fastest signal of the exact solution
// (max |u| + c over the fan, the initial states included), the last step shortened to end at
// the book's time; every step's inner loop (LU-SGS) converges.
//
// The ends of the tube are far fields holding the initial states (the waves do not reach them
// by the end times); the sides are symmetry planes, so the flow is one-dimensional.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include "mgfv/dual_time.hpp"
#include "mgfv/euler_operator.hpp"
#include "mgfv/exact_riemann.hpp"
#include "mgfv/flow_error.hpp"
#include "mgfv/mesh_generators.hpp"

namespace {

struct ToroTest {
  const char* name;
  evtol::mgfv::State1d left, right;
  double end_time;
};

const ToroTest toro_tests[] = {
    {"1 (Sod's, modified)", {1.0, 0.0, 1.0}, {0.125, 0.0, 0.1}, 0.25},
    {"2 (the 123 problem)", {1.0, -2.0, 0.4}, {1.0, 2.0, 0.4}, 0.15},
    {"3 (left half of the blast wave)", {1.0, 0.0, 1000.0}, {1.0, 0.0, 0.01}, 0.012},
    {"4 (right half of the blast wave)", {1.0, 0.0, 0.01}, {1.0, 0.0, 100.0}, 0.035},
    {"5 (two colliding shocks)", {5.99924, 19.5975, 460.894}, {5.99242, -6.19633, 46.0950}, 0.035},
};

constexpr int cells = 200;
constexpr double courant = 0.9;

// The fastest signal of the exact solution: max |u| + c over a fine sampling of x/t.
double fastest_signal(const evtol::mgfv::ExactRiemann& exact, const ToroTest& t, double gamma) {
  const auto speed = [gamma](const evtol::mgfv::State1d& s) { return std::abs(s.u) + std::sqrt(gamma * s.p / s.rho); };
  double fastest = std::max(speed(t.left), speed(t.right));
  const double span = 2.0 * fastest;
  for (int k = 0; k <= 4000; ++k) fastest = std::max(fastest, speed(exact.sample(-span + 2.0 * span * k / 4000.0)));
  return fastest;
}

struct ToroRun {
  bool completed = false;
  double l1_rho = 0.0;
  int steps = 0, capped_steps = 0;
  long hlle_face_steps = 0;  // sum over the steps of the faces on HLLE at the step's end
};

ToroRun run_toro(const ToroTest& test, bool second_order, bool fallback = true) {
  const double h = 1.0 / cells;
  evtol::mgfv::Mesh mesh = evtol::mgfv::box_hexahedra(cells, 1, 1, Eigen::Vector3d(1.0, h, h));
  const evtol::mgfv::IdealGas gas{};
  const auto primitive = [](const evtol::mgfv::State1d& s) {
    return evtol::mgfv::Primitive{s.rho, Eigen::Vector3d(s.u, 0.0, 0.0), s.p};
  };
  const evtol::mgfv::BoundaryCondition mirror{evtol::mgfv::BoundaryKind::symmetry, {}};
  const std::vector<evtol::mgfv::BoundaryCondition> bcs = {
      {evtol::mgfv::BoundaryKind::far_field, primitive(test.left)},
      {evtol::mgfv::BoundaryKind::far_field, primitive(test.right)}, mirror, mirror, mirror, mirror};
  evtol::mgfv::OperatorSettings settings;
  settings.second_order = second_order;
  settings.roe.positivity_fallback = fallback;
  evtol::mgfv::EulerOperator op(evtol::mgfv::solver_topology(mesh), bcs, settings);
  const Eigen::Matrix3Xd x = evtol::mgfv::node_positions(mesh.nodes());
  const Eigen::Matrix3Xd centres = evtol::mgfv::step_geometry(op.topology(), x, x).cell_centre;
  evtol::mgfv::States q(5, mesh.num_cells());
  for (Eigen::Index c = 0; c < q.cols(); ++c) {
    q.col(c) = gas.conserved(primitive(centres(0, c) < 0.5 ? test.left : test.right));
  }
  const evtol::mgfv::ExactRiemann exact(test.left, test.right, gas.gamma);
  const double dt_max = courant * h / fastest_signal(exact, test, gas.gamma);
  evtol::mgfv::DualTimeSettings inner;
  inner.scheme = evtol::mgfv::InnerScheme::lu_sgs;
  inner.cfl = 100.0;
  inner.max_iterations = 200;
  inner.relative_drop = 1e-5;
  inner.absolute_floor = 1e-12;
  inner.sweep_blocks = 1;
  inner.freeze_limiter_after = 30;  // the limiters and the flux choice held then, as in the flight
  inner.freeze_limiter_span = 6;
  ToroRun run;
  double t = 0.0;
  try {
    while (t < test.end_time * (1.0 - 1e-12)) {
      const double dt = std::min(dt_max, test.end_time - t);
      op.begin_step(x, x, dt, q);
      const evtol::mgfv::InnerReport rep = evtol::mgfv::solve_step(op, q, inner);
      if (rep.stop == evtol::mgfv::InnerStop::iteration_cap) ++run.capped_steps;
      run.hlle_face_steps += op.hlle_faces();
      t += dt;
      ++run.steps;
    }
  } catch (const evtol::mgfv::FlowError&) {
    return run;
  }
  run.completed = true;
  double error = 0.0;
  for (Eigen::Index c = 0; c < q.cols(); ++c) error += std::abs(q(0, c) - exact.sample((centres(0, c) - 0.5) / t).rho);
  run.l1_rho = error / static_cast<double>(q.cols());
  return run;
}

}  // namespace

TEST_CASE("Toro's five Riemann problems run to their end times, second order below first",
          "[mgfv][validation][toro]") {
  const auto& test = GENERATE(from_range(std::begin(toro_tests), std::end(toro_tests)));
  CAPTURE(test.name);
  const ToroRun first = run_toro(test, false);
  const ToroRun second = run_toro(test, true);
  CAPTURE(first.steps, first.capped_steps, first.hlle_face_steps, first.l1_rho);
  CAPTURE(second.steps, second.capped_steps, second.hlle_face_steps, second.l1_rho);
  REQUIRE(first.completed);
  REQUIRE(second.completed);
  CHECK(first.capped_steps == 0);
  CHECK(second.capped_steps == 0);
  CHECK(second.l1_rho < first.l1_rho);
  WARN(test.name << ": L1(rho) first order " << first.l1_rho << ", second " << second.l1_rho << "; steps " << second.steps
                 << ", HLLE face-steps " << first.hlle_face_steps << " / " << second.hlle_face_steps);
}

TEST_CASE("without the positivity fallback, the 123 problem stops with a negative pressure",
          "[mgfv][validation][toro]") {
  const bool second_order = GENERATE(false, true);
  CAPTURE(second_order);
  const ToroRun run = run_toro(toro_tests[1], second_order, false);
  CAPTURE(run.steps);
  CHECK_FALSE(run.completed);
}
