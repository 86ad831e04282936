// A piston moving at U = 0.5 c0 into gas at rest in a 3-D tube, on a mesh that compresses with
// it: the shock Mach number and the pressure behind the shock against the exact values of the
// shock-tube relations (docs/method-notes.md §7), and the mass in the tube against the inner-residual
// identity (slip walls let nothing through, moving or not).
//
// The tube is [0, L] along x; the xmin wall moves at U, and every node moves linearly in time,
//   x(t) = x_p(t) + x0 (L - x_p(t)) / L,  x_p = U t,
// so the whole xmin boundary moves at U and the xmax wall stays. The exact solution is a shock
// leaving the piston face at t = 0 with the speed M_s c0,
//   M_s = k + sqrt(1 + k^2), k = (gamma + 1) U / (4 c0),
// behind it the gas moves with the piston at p1/p0 = 1 + 2 gamma (M_s^2 - 1)/(gamma + 1) and
// rho1/rho0 = (gamma + 1) M_s^2 / ((gamma - 1) M_s^2 + 2). The shock position is where the
// cross-section mean of the density crosses (rho0 + rho1)/2; its speed is taken between two
// times, so that the start-up transient and the width of the smeared shock cancel.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include "mgfv/dual_time.hpp"
#include "mgfv/euler_operator.hpp"
#include "mgfv/mesh_generators.hpp"

namespace {

constexpr double tube_length = 1.0;
constexpr double piston_speed = 0.5;

// Node positions at time t: the tube compressed between the piston x_p = U t and x = L.
Eigen::Matrix3Xd piston_nodes(const Eigen::Matrix3Xd& x0, double t) {
  const double xp = piston_speed * t;
  Eigen::Matrix3Xd x = x0;
  x.row(0) = (xp + x0.row(0).array() * ((tube_length - xp) / tube_length)).matrix();
  return x;
}

// The cross-section means along the tube: cells are grouped by the column i of the structured
// box they came from (hexahedra: one per cube; tetrahedra: six per cube, cube by cube).
struct Profile {
  std::vector<double> x, rho, u, p, volume;
};

Profile cross_section_means(const evtol::mgfv::IdealGas& gas, const evtol::mgfv::States& q, const evtol::mgfv::StepGeometry& g, int nx,
                            int cells_per_cube) {
  Profile pr;
  for (auto* v : {&pr.x, &pr.rho, &pr.u, &pr.p, &pr.volume}) v->assign(static_cast<std::size_t>(nx), 0.0);
  for (Eigen::Index c = 0; c < q.cols(); ++c) {
    const auto i = static_cast<std::size_t>((c / cells_per_cube) % nx);
    const double v = g.volume_new[static_cast<std::size_t>(c)];
    const evtol::mgfv::Primitive w = gas.primitive(q.col(c));
    pr.x[i] += v * g.cell_centre(0, c);
    pr.rho[i] += v * w.rho;
    pr.u[i] += v * w.u.x();
    pr.p[i] += v * w.p;
    pr.volume[i] += v;
  }
  for (std::size_t i = 0; i < pr.x.size(); ++i) {
    pr.x[i] /= pr.volume[i];
    pr.rho[i] /= pr.volume[i];
    pr.u[i] /= pr.volume[i];
    pr.p[i] /= pr.volume[i];
  }
  return pr;
}

// Where the profile, scanned from the undisturbed end (xmax) towards the piston, first rises to
// `level`: linear interpolation between the two columns that bracket it.
double crossing(const Profile& pr, double level) {
  for (std::size_t i = pr.x.size() - 1; i > 0; --i) {
    if (pr.rho[i - 1] >= level && pr.rho[i] < level) {
      const double s = (level - pr.rho[i]) / (pr.rho[i - 1] - pr.rho[i]);
      return pr.x[i] + s * (pr.x[i - 1] - pr.x[i]);
    }
  }
  return std::nan("");
}

struct PistonResult {
  double shock_mach = 0.0, pressure_ratio = 0.0, density_ratio = 0.0, gas_speed = 0.0;
  double worst_mass_identity = 0.0, mass_drift = 0.0;
  int capped_steps = 0;
  double mean_iterations = 0.0;
};

PistonResult run_piston(bool tetrahedra, int nx) {
  const double width = 2.0 * tube_length / nx;  // 2 x 2 cells across, about cubic
  const Eigen::Vector3d lengths(tube_length, width, width);
  evtol::mgfv::Mesh mesh = tetrahedra ? evtol::mgfv::box_tetrahedra(nx, 2, 2, lengths) : evtol::mgfv::box_hexahedra(nx, 2, 2, lengths);
  const int per_cube = tetrahedra ? 6 : 1;
  const evtol::mgfv::IdealGas gas{};
  const evtol::mgfv::Primitive rest = evtol::mgfv::still_air(gas);  // rho 1, p 1/gamma, c 1
  std::vector<evtol::mgfv::BoundaryCondition> bcs(6, evtol::mgfv::BoundaryCondition{evtol::mgfv::BoundaryKind::slip_wall, {}});
  evtol::mgfv::EulerOperator op(evtol::mgfv::solver_topology(mesh), bcs, evtol::mgfv::OperatorSettings{});
  const Eigen::Matrix3Xd x0 = evtol::mgfv::node_positions(mesh.nodes());

  evtol::mgfv::States q(5, mesh.num_cells());
  for (Eigen::Index c = 0; c < q.cols(); ++c) q.col(c) = gas.conserved(rest);

  // Exact values (c0 = 1).
  const double gm = gas.gamma;
  const double k = (gm + 1.0) * piston_speed / 4.0;
  const double ms = k + std::sqrt(1.0 + k * k);
  const double rho1 = (gm + 1.0) * ms * ms / ((gm - 1.0) * ms * ms + 2.0);
  const double level = 0.5 * (1.0 + rho1);

  const double dt = 0.4 * tube_length / nx;  // Courant number about 0.9 on u + c behind the shock
  const double t1 = 0.2, t2 = 0.55;          // shock at 0.27 and 0.74; piston at 0.10 and 0.275
  const int n1 = static_cast<int>(std::lround(t1 / dt)), n2 = static_cast<int>(std::lround(t2 / dt));
  evtol::mgfv::DualTimeSettings inner;
  inner.cfl = 3.0;
  inner.max_iterations = 40;
  inner.relative_drop = 1e-4;

  PistonResult res;
  double mass0 = 0.0;
  {
    const auto g0 = evtol::mgfv::step_geometry(op.topology(), x0, x0);
    for (Eigen::Index c = 0; c < q.cols(); ++c) mass0 += g0.volume_new[static_cast<std::size_t>(c)] * q(0, c);
  }
  double shock1 = 0.0, shock2 = 0.0;
  evtol::mgfv::States r;
  double mass = mass0;
  for (int s = 0; s < n2; ++s) {
    op.begin_step(piston_nodes(x0, s * dt), piston_nodes(x0, (s + 1) * dt), dt, q);
    const evtol::mgfv::States q_old = q;
    const evtol::mgfv::InnerReport rep = evtol::mgfv::solve_step(op, q, inner);
    if (rep.stop == evtol::mgfv::InnerStop::iteration_cap) ++res.capped_steps;
    res.mean_iterations += static_cast<double>(rep.iterations) / n2;
    // Mass: V^{n+1} rho^{n+1} - V^n rho^n summed = sum V R (interior fluxes cancel; the wall
    // mass fluxes are zero up to round-off).
    op.residual(q, r);
    const auto& g = op.geometry();
    double dm = 0.0, rm = 0.0, m = 0.0;
    for (Eigen::Index c = 0; c < q.cols(); ++c) {
      const auto i = static_cast<std::size_t>(c);
      dm += g.volume_new[i] * q(0, c) - g.volume_old[i] * q_old(0, c);
      rm += g.volume_new[i] * r(0, c);
      m += g.volume_new[i] * q(0, c);
    }
    res.worst_mass_identity = std::max(res.worst_mass_identity, std::abs(dm - rm) / m);
    mass = m;
    if (s + 1 == n1 || s + 1 == n2) {
      // Cell centres and volumes at t^{n+1} (the operator's centres are those of the half level).
      const Eigen::Matrix3Xd xn = piston_nodes(x0, (s + 1) * dt);
      const Profile pr = cross_section_means(gas, q, evtol::mgfv::step_geometry(op.topology(), xn, xn), nx, per_cube);
      (s + 1 == n1 ? shock1 : shock2) = crossing(pr, level);
      if (s + 1 == n2) {
        // The plateau: the middle half between the piston and the shock.
        const double xp = piston_speed * t2;
        const double a = xp + 0.25 * (shock2 - xp), b = xp + 0.75 * (shock2 - xp);
        double v = 0.0, p = 0.0, rho = 0.0, u = 0.0;
        for (std::size_t i = 0; i < pr.x.size(); ++i) {
          if (pr.x[i] < a || pr.x[i] > b) continue;
          v += pr.volume[i];
          p += pr.volume[i] * pr.p[i];
          rho += pr.volume[i] * pr.rho[i];
          u += pr.volume[i] * pr.u[i];
        }
        res.pressure_ratio = p / v / rest.p;
        res.density_ratio = rho / v / rest.rho;
        res.gas_speed = u / v;
      }
    }
  }
  res.shock_mach = (shock2 - shock1) / ((n2 - n1) * dt);  // c0 = 1
  res.mass_drift = std::abs(mass - mass0) / mass0;
  return res;
}

}  // namespace

TEST_CASE("a piston at 0.5 c0 drives the shock of the exact shock relations", "[mgfv][validation][piston]") {
  const bool tets = GENERATE(false, true);
  const int nx = tets ? 100 : 200;
  CAPTURE(tets, nx);
  const PistonResult res = run_piston(tets, nx);
  const double gm = evtol::mgfv::IdealGas{}.gamma;
  const double k = (gm + 1.0) * piston_speed / 4.0;
  const double ms = k + std::sqrt(1.0 + k * k);
  const double p_ratio = 1.0 + 2.0 * gm * (ms * ms - 1.0) / (gm + 1.0);
  const double rho_ratio = (gm + 1.0) * ms * ms / ((gm - 1.0) * ms * ms + 2.0);
  CAPTURE(ms, p_ratio, rho_ratio);
  REQUIRE(std::abs(ms - 1.3440) < 5e-5);  // the reference numbers of docs/method-notes.md §7
  REQUIRE(std::abs(p_ratio - 1.9408) < 5e-5);
  CAPTURE(res.shock_mach, res.pressure_ratio, res.density_ratio, res.gas_speed, res.capped_steps, res.mean_iterations);
  INFO("mass: worst per-step identity residue " << res.worst_mass_identity << " of the mass, drift " << res.mass_drift);
  CHECK(std::abs(res.shock_mach / ms - 1.0) <= 0.02);
  CHECK(std::abs(res.pressure_ratio / p_ratio - 1.0) <= 0.02);
  CHECK(std::abs(res.density_ratio / rho_ratio - 1.0) <= 0.02);
  CHECK(std::abs(res.gas_speed / piston_speed - 1.0) <= 0.02);
  CHECK(res.worst_mass_identity <= 1e-12);
}
