// A smooth isentropic vortex advected by a uniform flow, limiter off: the observed order of the
// density error against the exact translated vortex between two meshes, on hexahedra and on
// tetrahedra split from the same structured grid (both at least 1.8), and on jittered
// tetrahedra (reported; a reconstruction gradient that is not exact for linear fields on
// irregular cells lowers it towards one, so it is only required to be finite and above one).
//
// The vortex (Shu's, in the units of the solver: rho_inf = 1, p_inf = 1/gamma, c_inf = 1).
// With T = p / rho and the isentropic relation p = K rho^gamma, K = p_inf / rho_inf^gamma =
// 1/gamma, a steady circular flow u_theta(r) is in radial equilibrium, dp/dr = rho u_theta^2 / r,
// exactly when gamma/(gamma - 1) dT/dr = u_theta^2 / r. For
//   u_theta = beta/(2 pi) r exp((1 - r^2)/2)
// (that is du = -beta/(2 pi) (y - yc) exp((1 - r^2)/2), dv = beta/(2 pi) (x - xc) exp(...)),
// integrating from infinity gives
//   T = T_inf - (gamma - 1) beta^2 / (8 gamma pi^2) exp(1 - r^2),  T_inf = 1/gamma,
//   rho = (T / K)^(1/(gamma - 1)) = (gamma T)^(1/(gamma - 1)),  p = rho T,
// the same temperature deficit as Shu's (whose T_inf = 1): it does not depend on T_inf. The
// exact solution at time t is this vortex, plus the uniform velocity u_inf, centred at
// (xc + u_inf t, yc).
//
// The box is [-5, 5]^2; the vortex moves one core radius, from x = -0.5 to 0.5, so that the
// far-field boundary stays 4.5 radii away (velocity perturbation there below 3e-4); the slab is
// two cells thick in z between symmetry planes (two layers, so that jitter moves the middle
// nodes). Far field on x and y, against the free stream. The time step is a fixed fraction of h
// (the same Courant number on every mesh) and the inner loop is converged to 1e-6, so that the
// time error is second order too. The error is the volume-mean |rho - rho_exact| over the cells
// whose centre lies within 3 core radii of the exact centre: away from the far field.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "mgfv/dual_time.hpp"
#include "mgfv/euler_operator.hpp"
#include "mgfv/mesh_generators.hpp"
#include "vortex_box.hpp"

namespace {

constexpr double half_width = 5.0;
constexpr double beta = 5.0;
constexpr double u_inf = 0.5;
constexpr double x_start = -0.5;  // the vortex centre at t = 0 (y = 0)
constexpr double end_time = 2.0;
constexpr double error_radius = 3.0;

evtol::mgfv::Primitive exact_vortex(const evtol::mgfv::IdealGas& gas, const Eigen::Vector3d& x, double t) {
  const double gm = gas.gamma;
  const double dx = x.x() - x_start - u_inf * t, dy = x.y();
  const double r2 = dx * dx + dy * dy;
  const double a = beta / (2.0 * M_PI) * std::exp(0.5 * (1.0 - r2));
  const double temperature = 1.0 / gm - (gm - 1.0) * beta * beta / (8.0 * gm * M_PI * M_PI) * std::exp(1.0 - r2);
  const double rho = std::pow(gm * temperature, 1.0 / (gm - 1.0));
  return evtol::mgfv::Primitive{rho, Eigen::Vector3d(u_inf - a * dy, a * dx, 0.0), rho * temperature};
}

using Cells = evtol::mgfv::testing::VortexCells;

struct VortexError {
  double l1_rho = 0.0;
  int capped_steps = 0;
  double mean_iterations = 0.0;
};

VortexError run_vortex(Cells cells, int n, evtol::mgfv::Gradient gradient) {
  evtol::mgfv::Mesh mesh = evtol::mgfv::testing::vortex_box(cells, n, half_width);
  const evtol::mgfv::IdealGas gas{};
  const evtol::mgfv::Primitive free_stream{1.0, Eigen::Vector3d(u_inf, 0.0, 0.0), 1.0 / gas.gamma};
  const evtol::mgfv::BoundaryCondition far{evtol::mgfv::BoundaryKind::far_field, free_stream};
  const evtol::mgfv::BoundaryCondition mirror{evtol::mgfv::BoundaryKind::symmetry, {}};
  const std::vector<evtol::mgfv::BoundaryCondition> bcs = {far, far, far, far, mirror, mirror};  // xmin .. zmax
  evtol::mgfv::OperatorSettings settings;
  settings.second_order = true;
  settings.limiter = evtol::mgfv::Limiter::none;
  settings.gradient = gradient;
  evtol::mgfv::EulerOperator op(evtol::mgfv::solver_topology(mesh), bcs, settings);
  const Eigen::Matrix3Xd x = evtol::mgfv::node_positions(mesh.nodes());
  const evtol::mgfv::StepGeometry g = evtol::mgfv::step_geometry(op.topology(), x, x);

  evtol::mgfv::States q(5, mesh.num_cells());
  for (Eigen::Index c = 0; c < q.cols(); ++c) q.col(c) = gas.conserved(exact_vortex(gas, g.cell_centre.col(c), 0.0));

  const int steps = n / 4;  // dt = 0.8 h: Courant number 1.2 on |u| + c = 1.5
  const double dt = end_time / steps;
  evtol::mgfv::DualTimeSettings inner;
  inner.cfl = 4.0;
  inner.max_iterations = 300;
  inner.relative_drop = 1e-6;
  inner.absolute_floor = 1e-14;
  VortexError err;
  for (int s = 0; s < steps; ++s) {
    op.begin_step(x, x, dt, q);
    const evtol::mgfv::InnerReport rep = evtol::mgfv::solve_step(op, q, inner);
    if (rep.stop == evtol::mgfv::InnerStop::iteration_cap) ++err.capped_steps;
    err.mean_iterations += static_cast<double>(rep.iterations) / steps;
  }
  const double t = steps * dt;
  double error = 0.0, volume = 0.0;
  for (Eigen::Index c = 0; c < q.cols(); ++c) {
    const Eigen::Vector3d p = g.cell_centre.col(c);
    if (std::hypot(p.x() - x_start - u_inf * t, p.y()) > error_radius) continue;
    const double v = g.volume_new[static_cast<std::size_t>(c)];
    error += v * std::abs(q(0, c) - exact_vortex(gas, p, t).rho);
    volume += v;
  }
  err.l1_rho = error / volume;
  return err;
}

}  // namespace

TEST_CASE("an isentropic vortex converges at second order on hexahedra and split tetrahedra",
          "[mgfv][validation][vortex]") {
  const Cells cells = GENERATE(Cells::hexahedra, Cells::tetrahedra, Cells::jittered_tetrahedra);
  const int n = 16;
  const char* name = cells == Cells::hexahedra    ? "hexahedra"
                     : cells == Cells::tetrahedra ? "tetrahedra split from the grid"
                                                  : "jittered tetrahedra (0.2)";
  // Green–Gauss (the paper's) on hexahedra; on tetrahedra its (w_i + w_j)/2 face values miss a
  // linear field's gradient (the scheme falls to order 1.4 there), so they use least squares.
  const evtol::mgfv::Gradient gradient = cells == Cells::hexahedra ? evtol::mgfv::Gradient::green_gauss : evtol::mgfv::Gradient::least_squares;
  CAPTURE(name, n, gradient == evtol::mgfv::Gradient::green_gauss);
  const VortexError coarse = run_vortex(cells, n, gradient);
  const VortexError fine = run_vortex(cells, 2 * n, gradient);
  const double order = std::log(coarse.l1_rho / fine.l1_rho) / std::log(2.0);
  CAPTURE(coarse.l1_rho, fine.l1_rho, order);
  CAPTURE(coarse.capped_steps, fine.capped_steps, coarse.mean_iterations, fine.mean_iterations);
  CHECK(coarse.capped_steps == 0);
  CHECK(fine.capped_steps == 0);
  if (cells == Cells::jittered_tetrahedra) {
    CHECK(std::isfinite(order));
    CHECK(order > 1.0);
  } else {
    CHECK(order >= 1.8);
  }
}
