// The implicit inner schemes (lu_sgs.hpp, newton_krylov.hpp) against the paper's two-stage
// Runge–Kutta march: all solve the same equation R(q^{n+1}) = 0, so driven to a relative residual
// of 1e-11 they give the same step, the implicit ones at pseudo Courant numbers the march cannot
// take (up to a pure Newton step); the sweep blocks make them the same bit for bit on any thread
// count.
#include <catch2/catch.hpp>

#include <cmath>
#include <stdexcept>

#include <omp.h>

#include <Eigen/Geometry>

#include "mgfv/dual_time.hpp"
#include "mgfv/euler_operator.hpp"
#include "mgfv/lu_sgs.hpp"
#include "mgfv/mesh_generators.hpp"

namespace {

using evtol::mgfv::States;

// A jittered mixed-element box: a far field at xmin, slip walls elsewhere, in a flow at Mach 0.3
// along x with a pressure pulse, on a grid that turns about a tilted axis through its centre.
struct PulseCase {
  evtol::mgfv::IdealGas gas{};
  evtol::mgfv::Primitive inf{1.0, Eigen::Vector3d(0.3, 0.0, 0.0), 1.0 / 1.4};
  evtol::mgfv::Mesh mesh = evtol::mgfv::box_mixed(6, 5, 4);
  Eigen::Matrix3Xd x0;

  PulseCase() {
    evtol::mgfv::jitter(mesh, 0.2, 17);
    x0 = evtol::mgfv::node_positions(mesh.nodes());
  }

  [[nodiscard]] evtol::mgfv::EulerOperator op() const {
    std::vector<evtol::mgfv::BoundaryCondition> bcs(6, evtol::mgfv::BoundaryCondition{evtol::mgfv::BoundaryKind::slip_wall, {}});
    bcs[0] = evtol::mgfv::BoundaryCondition{evtol::mgfv::BoundaryKind::far_field, inf};
    return evtol::mgfv::EulerOperator(evtol::mgfv::solver_topology(mesh), bcs, {});
  }

  [[nodiscard]] Eigen::Matrix3Xd nodes(double t) const {
    const Eigen::Vector3d centre(0.5, 0.5, 0.5);
    const Eigen::Matrix3d rot = Eigen::AngleAxisd(0.3 * t, Eigen::Vector3d(1.0, 2.0, -0.5).normalized()).toRotationMatrix();
    return (rot * (x0.colwise() - centre)).colwise() + centre;
  }

  // q^n: the free stream with a Gaussian pressure pulse (isentropic) near the box's centre.
  [[nodiscard]] States initial(const evtol::mgfv::EulerOperator& op) const {
    States q(5, mesh.num_cells());
    for (Eigen::Index c = 0; c < q.cols(); ++c) {
      const Eigen::Vector3d p = op.geometry().cell_centre.col(c) - Eigen::Vector3d(0.45, 0.5, 0.55);
      const double bump = 0.3 * std::exp(-p.squaredNorm() / 0.02);
      const double pressure = inf.p * (1.0 + bump);
      q.col(c) = gas.conserved({inf.rho * std::pow(1.0 + bump, 1.0 / gas.gamma), inf.u, pressure});
    }
    return q;
  }
};

// One physical step of dt (acoustic Courant number about 3 on the cells) from the pulse.
struct StepResult {
  States q0, q;
  evtol::mgfv::InnerReport report;
};

StepResult solve(const PulseCase& pc, const evtol::mgfv::DualTimeSettings& inner, double dt = 0.5) {
  evtol::mgfv::EulerOperator op = pc.op();
  op.begin_step(pc.x0, pc.x0, dt, States::Zero(5, pc.mesh.num_cells()));
  const States q0 = pc.initial(op);
  op.begin_step(pc.nodes(0.0), pc.nodes(dt), dt, q0);
  StepResult res{q0, q0, {}};
  res.report = evtol::mgfv::solve_step(op, res.q, inner);
  return res;
}

}  // namespace

TEST_CASE("the implicit inner schemes and the Runge-Kutta march converge to the same step", "[mgfv][implicit]") {
  const PulseCase pc;
  evtol::mgfv::DualTimeSettings rk;
  rk.cfl = 2.0;
  rk.max_iterations = 4000;
  rk.relative_drop = 1e-11;
  rk.absolute_floor = 0.0;
  static const StepResult a = solve(pc, rk);  // once for every generated section
  REQUIRE(a.report.stop == evtol::mgfv::InnerStop::relative_drop);

  const auto scheme = GENERATE(evtol::mgfv::InnerScheme::lu_sgs, evtol::mgfv::InnerScheme::newton_krylov);
  const int blocks = GENERATE(1, 5);
  const double cfl = GENERATE(20.0, 1e6);
  CAPTURE(evtol::mgfv::to_string(scheme), blocks, cfl);
  evtol::mgfv::DualTimeSettings lu = rk;
  lu.scheme = scheme;
  lu.cfl = cfl;
  lu.sweep_blocks = blocks;
  const StepResult b = solve(pc, lu);
  REQUIRE(b.report.stop == evtol::mgfv::InnerStop::relative_drop);
  const double difference = (a.q - b.q).cwiseAbs().maxCoeff();
  const double change = (a.q - a.q0).cwiseAbs().maxCoeff();
  CAPTURE(a.report.residual_evaluations, b.report.residual_evaluations, difference, change);
  CHECK(difference <= 1e-9 * change);
}

TEST_CASE("the implicit inner schemes give the same step bit for bit on one and on two threads",
          "[mgfv][implicit][threads]") {
  const PulseCase pc;
  evtol::mgfv::DualTimeSettings lu;
  lu.scheme = GENERATE(evtol::mgfv::InnerScheme::lu_sgs, evtol::mgfv::InnerScheme::newton_krylov);
  CAPTURE(evtol::mgfv::to_string(lu.scheme));
  lu.cfl = 50.0;
  lu.max_iterations = 6;
  lu.sweep_blocks = 7;
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const StepResult one = solve(pc, lu);
  omp_set_num_threads(2);
  const StepResult two = solve(pc, lu);
  omp_set_num_threads(threads);
  CHECK((one.q.array() == two.q.array()).all());
  CHECK(one.report.final_residual < one.report.first_residual);
}

TEST_CASE("the inner schemes refuse a pseudo Courant number or sweep blocks that cannot work", "[mgfv][implicit]") {
  const PulseCase pc;
  evtol::mgfv::DualTimeSettings bad;
  bad.scheme = evtol::mgfv::InnerScheme::lu_sgs;
  bad.cfl = 0.0;
  CHECK_THROWS_AS(solve(pc, bad), std::invalid_argument);
  bad.cfl = 5.0;
  bad.sweep_blocks = 0;
  CHECK_THROWS_AS(solve(pc, bad), std::invalid_argument);
  CHECK_THROWS_AS(evtol::mgfv::LuSgs(0), std::invalid_argument);
  bad.sweep_blocks = 4;
  bad.scheme = evtol::mgfv::InnerScheme::newton_krylov;
  bad.krylov_dimension = 0;
  CHECK_THROWS_AS(solve(pc, bad), std::invalid_argument);
  bad.krylov_dimension = 20;
  bad.min_iterations = -1;
  CHECK_THROWS_AS(solve(pc, bad), std::invalid_argument);
}

TEST_CASE("a step that starts below the floor keeps q^n unless it must iterate first", "[mgfv][implicit]") {
  const PulseCase pc;
  const evtol::mgfv::DualTimeSettings converged{.cfl = 1000.0, .max_iterations = 4000, .relative_drop = 1e-10,
                                         .absolute_floor = 0.0, .scheme = evtol::mgfv::InnerScheme::lu_sgs};
  static const StepResult exact = solve(pc, converged);
  REQUIRE(exact.report.stop == evtol::mgfv::InnerStop::relative_drop);

  evtol::mgfv::DualTimeSettings floor = converged;
  floor.absolute_floor = 2.0 * exact.report.first_residual;  // the whole step lies below it
  const StepResult kept = solve(pc, floor);
  CHECK(kept.report.iterations == 0);
  CHECK(kept.report.stop == evtol::mgfv::InnerStop::absolute_floor);
  CHECK((kept.q.array() == kept.q0.array()).all());  // the step's change is lost

  floor.min_iterations = 1;
  const StepResult moved = solve(pc, floor);
  CHECK(moved.report.iterations == 1);
  CHECK(moved.report.stop == evtol::mgfv::InnerStop::absolute_floor);
  // The one iteration moves q^n towards the step's solution (a quarter of the way on this
  // stiff pulse, at an acoustic Courant number of about 3) and drops the residual.
  const double missed = (moved.q - exact.q).norm();
  const double change = (exact.q - exact.q0).norm();
  CAPTURE(missed, change, moved.report.final_residual, moved.report.first_residual);
  CHECK(missed < 0.8 * change);
  CHECK(moved.report.final_residual < 0.5 * moved.report.first_residual);
}
