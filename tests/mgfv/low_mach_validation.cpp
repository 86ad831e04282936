// The scheme at low Mach numbers (docs/validation.md, "Low Mach"):
// - the isentropic vortex of vortex_validation.cpp carried at Mach M: the free stream at M, the
//   vortex's velocity scaled by M (its pressure and density deficits then scale by M^2, as an
//   incompressible flow's do) and the time step by 1/M, so that the flow is the same in time
//   units of the convection at every M; each step's inner loop (LU-SGS) converged. The kinetic
//   energy of the vortex that is kept after it has moved one core radius: Roe's dissipation of
//   the normal-velocity jumps grows like 1/M (Guillard & Viozat, Computers & Fluids 28, 1999),
//   Rieper's fix takes it back to the convective scale, so that the energy kept no longer
//   depends on M. On hexahedra with Green–Gauss gradients and on jittered tetrahedra with least
//   squares, whose far-field and symmetry corners once diverged at M <= 0.1.
// - a normal-velocity checkerboard in still air at M = 0.01 decays: the fix leaves the
//   acoustic waves' damping of such a mode at z (>= the cut-off), never none.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "mgfv/dual_time.hpp"
#include "mgfv/euler_operator.hpp"
#include "mgfv/flow_error.hpp"
#include "mgfv/mesh_generators.hpp"
#include "vortex_box.hpp"

namespace {

using evtol::mgfv::Primitive;

constexpr double half_width = 5.0;
constexpr double beta = 5.0;
constexpr double x_start = -0.5;

// The vortex at Mach m: velocity (m + m a (-y), m a x), a = beta/(2 pi) exp((1 - r^2)/2);
// the temperature deficit of the vortex of speed m a r (radial equilibrium, isentropic).
Primitive vortex_at(const evtol::mgfv::IdealGas& gas, double m, const Eigen::Vector3d& x, double t) {
  const double gm = gas.gamma;
  const double dx = x.x() - x_start - m * t, dy = x.y();
  const double r2 = dx * dx + dy * dy;
  const double a = m * beta / (2.0 * M_PI) * std::exp(0.5 * (1.0 - r2));
  const double temperature = 1.0 / gm - (gm - 1.0) * m * m * beta * beta / (8.0 * gm * M_PI * M_PI) * std::exp(1.0 - r2);
  const double rho = std::pow(gm * temperature, 1.0 / (gm - 1.0));
  return Primitive{rho, Eigen::Vector3d(m - a * dy, a * dx, 0.0), rho * temperature};
}

using Cells = evtol::mgfv::testing::VortexCells;

// Newton–Krylov to a relative drop of 1e-6: at M = 0.01 the acoustic Courant number of a step is
// about 20, where LU-SGS's Rusanov Jacobian, whose dissipation the fix has cut from the
// residual's, stalls and then diverges (docs/validation.md, "Low Mach").
evtol::mgfv::DualTimeSettings converged_inner_loop() {
  evtol::mgfv::DualTimeSettings inner;
  inner.scheme = evtol::mgfv::InnerScheme::newton_krylov;
  inner.cfl = 1e3;
  inner.max_iterations = 60;
  inner.krylov_dimension = 30;
  inner.relative_drop = 1e-6;
  inner.absolute_floor = 1e-15;
  return inner;
}

struct LowMachRun {
  bool completed = false;
  double kinetic_energy_kept = 0.0;  // of the velocity relative to the free stream
  int capped_steps = 0;
  double worst_drop = 0.0;  // the largest final / first residual of a step
};

LowMachRun run_vortex(Cells cells, double mach, evtol::mgfv::LowMach fix) {
  evtol::mgfv::Mesh mesh = evtol::mgfv::testing::vortex_box(cells, 24, half_width);
  const evtol::mgfv::IdealGas gas{};
  const Primitive free_stream{1.0, Eigen::Vector3d(mach, 0.0, 0.0), 1.0 / gas.gamma};
  const evtol::mgfv::BoundaryCondition far{evtol::mgfv::BoundaryKind::far_field, free_stream};
  const evtol::mgfv::BoundaryCondition mirror{evtol::mgfv::BoundaryKind::symmetry, {}};
  const std::vector<evtol::mgfv::BoundaryCondition> bcs = {far, far, far, far, mirror, mirror};
  evtol::mgfv::OperatorSettings settings;
  settings.limiter = evtol::mgfv::Limiter::none;
  settings.gradient = cells == Cells::hexahedra ? evtol::mgfv::Gradient::green_gauss : evtol::mgfv::Gradient::least_squares;
  settings.roe.low_mach = fix;
  settings.roe.low_mach_cutoff = 1e-4;  // below every M run here
  evtol::mgfv::EulerOperator op(evtol::mgfv::solver_topology(mesh), bcs, settings);
  const Eigen::Matrix3Xd x = evtol::mgfv::node_positions(mesh.nodes());
  const evtol::mgfv::StepGeometry g = evtol::mgfv::step_geometry(op.topology(), x, x);
  evtol::mgfv::States q(5, mesh.num_cells());
  for (Eigen::Index c = 0; c < q.cols(); ++c) q.col(c) = gas.conserved(vortex_at(gas, mach, g.cell_centre.col(c), 0.0));
  const auto kinetic = [&](const evtol::mgfv::States& s) {
    double e = 0.0;
    for (Eigen::Index c = 0; c < s.cols(); ++c) {
      const Primitive w = gas.primitive(s.col(c));
      e += g.volume_new[static_cast<std::size_t>(c)] * 0.5 * w.rho * (w.u - free_stream.u).squaredNorm();
    }
    return e;
  };
  const double start = kinetic(q);
  // One core radius in convective time units: t = 1 / M, in 12 steps (convective Courant
  // number about 0.3 on the vortex's peak speed).
  const int steps = 12;
  const double dt = 1.0 / mach / steps;
  const evtol::mgfv::DualTimeSettings inner = converged_inner_loop();
  LowMachRun run;
  try {
    for (int s = 0; s < steps; ++s) {
      op.begin_step(x, x, dt, q);
      const evtol::mgfv::InnerReport rep = evtol::mgfv::solve_step(op, q, inner);
      if (rep.stop == evtol::mgfv::InnerStop::iteration_cap) ++run.capped_steps;
      run.worst_drop = std::max(run.worst_drop, rep.final_residual / rep.first_residual);
    }
  } catch (const evtol::mgfv::FlowError&) {
    return run;
  }
  run.completed = true;
  run.kinetic_energy_kept = kinetic(q) / start;
  return run;
}

}  // namespace

TEST_CASE("a vortex carried at low Mach keeps the same kinetic energy at every M with the low-Mach fix",
          "[mgfv][validation][low_mach]") {
  // Hexahedra, Green–Gauss: M = 0.1, 0.01, 0.001; jittered tetrahedra, least squares: M = 0.1
  // and 0.01 (at 0.001 the energy kept is the same, 0.9934, but on tetrahedra the Newton–Krylov
  // loop ends every step at its cap of 60, the residual down 1.4e-5 instead of 1e-6, and the
  // run takes two minutes: docs/validation.md).
  const Cells cells = GENERATE(Cells::hexahedra, Cells::jittered_tetrahedra);
  const bool hexahedra = cells == Cells::hexahedra;
  CAPTURE(hexahedra ? "hexahedra, Green-Gauss" : "jittered tetrahedra, least squares");
  const std::vector<double> machs = hexahedra ? std::vector<double>{0.1, 0.01, 0.001} : std::vector<double>{0.1, 0.01};
  std::vector<double> kept;
  for (const double mach : machs) {
    const LowMachRun fixed = run_vortex(cells, mach, evtol::mgfv::LowMach::lmroe);
    CAPTURE(mach, fixed.completed, fixed.capped_steps, fixed.worst_drop, fixed.kinetic_energy_kept);
    REQUIRE(fixed.completed);
    CHECK(fixed.capped_steps == 0);
    kept.push_back(fixed.kinetic_energy_kept);
  }
  const auto [low, high] = std::minmax_element(kept.begin(), kept.end());
  CAPTURE(kept);
  CHECK(*high - *low <= 0.02 * *high);
  // Plain Roe beside it: on hexahedra its dissipation grows as M falls, and at the smallest M it
  // keeps less than the fix; on tetrahedra it runs at M = 0.1 (it diverged at the far field's
  // corners with the symmetry planes before the least-squares fit took the far state there).
  const LowMachRun plain = run_vortex(cells, hexahedra ? machs.back() : 0.1, evtol::mgfv::LowMach::none);
  CAPTURE(plain.completed, plain.kinetic_energy_kept);
  REQUIRE(plain.completed);
  if (hexahedra) CHECK(plain.kinetic_energy_kept < *low);
  WARN((hexahedra ? "hexahedra" : "tetrahedra") << ": kinetic energy kept with lmroe " << kept[0] << " / " << kept[1]
       << (hexahedra ? " / " + std::to_string(kept[2]) : std::string()) << ", plain Roe at M " << (hexahedra ? machs.back() : 0.1)
       << ": " << plain.kinetic_energy_kept);
}

TEST_CASE("a normal-velocity checkerboard in still air at M = 0.01 decays with the low-Mach fix",
          "[mgfv][validation][low_mach]") {
  // 16 x 16 hexahedra in the unit square between slip walls, the x velocity +-M from column to
  // column (every x face a jump of 2M in the normal velocity, the central flux blind to it).
  // The fix damps the mode at the rate z c / h instead of c / h; the run lasts 20 h / (z c),
  // in 25 steps: the kinetic energy must fall at every step and end below half of its start.
  const double mach = 0.01;
  const int n = 16;
  evtol::mgfv::Mesh mesh = evtol::mgfv::box_hexahedra(n, n, 1, Eigen::Vector3d(1.0, 1.0, 1.0 / n));
  const evtol::mgfv::IdealGas gas{};
  const std::vector<evtol::mgfv::BoundaryCondition> walls(6, {evtol::mgfv::BoundaryKind::slip_wall, {}});
  evtol::mgfv::OperatorSettings settings;
  settings.roe.low_mach = evtol::mgfv::LowMach::lmroe;
  evtol::mgfv::EulerOperator op(evtol::mgfv::solver_topology(mesh), walls, settings);
  const Eigen::Matrix3Xd x = evtol::mgfv::node_positions(mesh.nodes());
  const evtol::mgfv::StepGeometry g = evtol::mgfv::step_geometry(op.topology(), x, x);
  evtol::mgfv::States q(5, mesh.num_cells());
  for (Eigen::Index c = 0; c < q.cols(); ++c) {
    const int column = static_cast<int>(std::floor(g.cell_centre(0, c) * n));
    q.col(c) = gas.conserved(Primitive{1.0, Eigen::Vector3d(column % 2 == 0 ? mach : -mach, 0.0, 0.0), 1.0 / gas.gamma});
  }
  const auto kinetic = [&] {
    double e = 0.0;
    for (Eigen::Index c = 0; c < q.cols(); ++c) e += 0.5 * q.col(c).segment<3>(1).squaredNorm() / q(0, c);
    return e;
  };
  const double start = kinetic();
  const double z = std::max(settings.roe.low_mach_cutoff, mach);
  const int steps = 25;
  const double dt = 20.0 / (n * z) / steps;
  const evtol::mgfv::DualTimeSettings inner = converged_inner_loop();
  double last = start;
  int rises = 0;
  for (int s = 0; s < steps; ++s) {
    op.begin_step(x, x, dt, q);
    (void)evtol::mgfv::solve_step(op, q, inner);
    const double now = kinetic();
    if (now > last) ++rises;
    last = now;
  }
  CAPTURE(start, last, last / start, rises);
  CHECK(rises == 0);
  CHECK(last < 0.5 * start);
}

// The table of docs/validation.md ("Low Mach"), every combination: a measurement, not a test
// (hidden; run it with `mgfv_validation "[.low_mach_table]" -s`, about five minutes).
TEST_CASE("the low-Mach vortex table", "[.low_mach_table]") {
  for (const Cells cells : {Cells::hexahedra, Cells::jittered_tetrahedra}) {
    for (const auto fix : {evtol::mgfv::LowMach::lmroe, evtol::mgfv::LowMach::none}) {
      for (const double mach : {0.1, 0.01, 0.001}) {
        const LowMachRun run = run_vortex(cells, mach, fix);
        WARN((cells == Cells::hexahedra ? "hexahedra" : "tetrahedra") << (fix == evtol::mgfv::LowMach::lmroe ? " lmroe" : " roe")
             << " M " << mach << ": completed " << run.completed << ", kept " << run.kinetic_energy_kept << ", capped "
             << run.capped_steps << ", worst drop " << run.worst_drop);
      }
    }
  }
}
