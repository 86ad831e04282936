// The level the fluxes are evaluated at, q^n + θ (q^{n+1} - q^n) (OperatorSettings::flux_level),
// against the θ-method's amplification factor. A standing acoustic wave of angular frequency ω
// obeys dy/dt = iωy per mode; one step of Δt multiplies it by
//   g = (1 + i (1 - θ) ω Δt) / (1 - i θ ω Δt),  |g|^2 = (1 + (1 - θ)^2 x^2) / (1 + θ^2 x^2), x = ω Δt.
// θ = 1/2 (the paper's half level) keeps the wave's amplitude at any step; θ > 1/2 damps it,
// towards (1 - θ)/θ per step when the step is far too long to resolve it. The grid is a row of
// 64 hexahedra, second order without a limiter (its spatial damping of the half wave is a
// fraction of a per cent), each step driven to a relative residual of 1e-9 by the Newton–Krylov
// inner scheme at an acoustic Courant number of 60.
#include <catch2/catch.hpp>

#include <cmath>

#include "mgfv/dual_time.hpp"
#include "mgfv/euler_operator.hpp"
#include "mgfv/mesh_generators.hpp"

namespace {

// The amplitude of the half wave p' = P cos(pi x), u = P / (rho c) sin(pi x): the two
// projections in units of velocity, whose squares add up to a constant in the exact solution.
double amplitude(const evtol::mgfv::IdealGas& gas, const evtol::mgfv::States& q, const evtol::mgfv::StepGeometry& g, double p0) {
  double ap = 0.0, au = 0.0, cc = 0.0, ss = 0.0;
  for (Eigen::Index c = 0; c < q.cols(); ++c) {
    const double x = g.cell_centre(0, c), v = g.volume_new[static_cast<std::size_t>(c)];
    const evtol::mgfv::Primitive w = gas.primitive(q.col(c));
    ap += v * (w.p - p0) * std::cos(M_PI * x);  // rho0 c0 = 1
    au += v * w.u.x() * std::sin(M_PI * x);
    cc += v * std::cos(M_PI * x) * std::cos(M_PI * x);
    ss += v * std::sin(M_PI * x) * std::sin(M_PI * x);
  }
  return std::hypot(ap / cc, au / ss);
}

}  // namespace

TEST_CASE("the flux level damps an unresolved acoustic wave by the theta-method's factor", "[mgfv][operator][time]") {
  const double theta = GENERATE(0.5, 0.6, 1.0);
  CAPTURE(theta);
  const int nx = 64;
  evtol::mgfv::Mesh mesh = evtol::mgfv::box_hexahedra(nx, 1, 1, Eigen::Vector3d(1.0, 1.0 / nx, 1.0 / nx));
  const evtol::mgfv::IdealGas gas{};
  std::vector<evtol::mgfv::BoundaryCondition> bcs(6, evtol::mgfv::BoundaryCondition{evtol::mgfv::BoundaryKind::slip_wall, {}});
  evtol::mgfv::OperatorSettings settings;
  settings.limiter = evtol::mgfv::Limiter::none;
  settings.flux_level = theta;
  evtol::mgfv::EulerOperator op(evtol::mgfv::solver_topology(mesh), bcs, settings);
  const Eigen::Matrix3Xd x = evtol::mgfv::node_positions(mesh.nodes());

  const double p0 = 1.0 / gas.gamma, eps = 1e-3;  // linear: rho0 = c0 = 1
  const double omega = M_PI, dt = 3.0 / omega;   // ω Δt = 3, acoustic Courant number 61
  evtol::mgfv::States q(5, mesh.num_cells());
  op.begin_step(x, x, dt, q.setZero());
  for (Eigen::Index c = 0; c < q.cols(); ++c) {
    const double pressure = p0 * (1.0 + eps * std::cos(M_PI * op.geometry().cell_centre(0, c)));
    q.col(c) = gas.conserved({std::pow(pressure / p0, 1.0 / gas.gamma), Eigen::Vector3d::Zero(), pressure});
  }
  const double a0 = amplitude(gas, q, op.geometry(), p0);

  evtol::mgfv::DualTimeSettings inner;
  inner.scheme = evtol::mgfv::InnerScheme::newton_krylov;
  inner.cfl = 1e6;
  inner.max_iterations = 2000;
  inner.relative_drop = 1e-9;
  inner.absolute_floor = 0.0;
  inner.sweep_blocks = 1;
  const int steps = 5;
  for (int s = 0; s < steps; ++s) {
    op.begin_step(x, x, dt, q);
    const evtol::mgfv::InnerReport report = evtol::mgfv::solve_step(op, q, inner);
    REQUIRE(report.stop == evtol::mgfv::InnerStop::relative_drop);
  }
  const double ratio = amplitude(gas, q, op.geometry(), p0) / a0;
  const double xw = omega * dt;
  const double g2 = (1.0 + (1.0 - theta) * (1.0 - theta) * xw * xw) / (1.0 + theta * theta * xw * xw);
  const double expected = std::pow(g2, 0.5 * steps);
  CAPTURE(ratio, expected);
  CHECK(ratio == Approx(expected).epsilon(0.02));
}

TEST_CASE("the operator refuses a flux level outside [1/2, 1]", "[mgfv][operator][time]") {
  evtol::mgfv::Mesh mesh = evtol::mgfv::box_hexahedra(2, 1, 1);
  std::vector<evtol::mgfv::BoundaryCondition> bcs(6, evtol::mgfv::BoundaryCondition{evtol::mgfv::BoundaryKind::slip_wall, {}});
  evtol::mgfv::OperatorSettings settings;
  settings.flux_level = GENERATE(0.4, 1.2);
  CHECK_THROWS_AS(evtol::mgfv::EulerOperator(evtol::mgfv::solver_topology(mesh), bcs, settings), std::invalid_argument);
}
