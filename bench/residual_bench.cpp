// libmgfv residual benchmark: one residual evaluation of the MGFV operator (second order, van
// Leer recast, Roe) on a jittered tetrahedral box of about a million cells, on 1 and 2 threads;
// also one dual-time inner iteration of each scheme (Runge-Kutta: two residuals and the pseudo
// time steps; LU-SGS: one residual and its update, 16 sweep blocks), and the bytes per cell that
// the operator and the two state arrays hold (LU-SGS adds its own, printed apart), and the
// residual's parts (EulerOperator::residual_times).
// Usage: bench_residual [cells per edge of the cube box, default 55 -> 998 250 tetrahedra] [repetitions]
//                       [roe | lmroe: the flux, plain Roe by default or with Rieper's low-Mach fix]
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "mgfv/dual_time.hpp"
#include "mgfv/euler_operator.hpp"
#include "mgfv/lu_sgs.hpp"
#include "mgfv/mesh_generators.hpp"
#include "mgfv/renumbering.hpp"

namespace {

double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

}  // namespace

int main(int argc, char** argv) {
  const int n = argc > 1 ? std::max(2, std::atoi(argv[1])) : 55;
  const int reps = argc > 2 ? std::max(1, std::atoi(argv[2])) : 5;
  const bool lmroe = argc > 3 && std::string(argv[3]) == "lmroe";
  if (argc > 3 && !lmroe && std::string(argv[3]) != "roe") {
    std::fprintf(stderr, "bench_residual: the flux is roe or lmroe, not %s\n", argv[3]);
    return 2;
  }
  double t0 = now();
  evtol::mgfv::Mesh mesh = evtol::mgfv::box_tetrahedra(n, n, n);
  evtol::mgfv::jitter(mesh, 0.2, 1);
  const evtol::mgfv::CellRenumbering renumbering = evtol::mgfv::renumber_cells(mesh);
  const double t_mesh = now() - t0;
  const evtol::mgfv::IdealGas gas{};
  const evtol::mgfv::Primitive inf{1.0, Eigen::Vector3d(0.3, 0.1, -0.05), 1.0 / gas.gamma};
  std::vector<evtol::mgfv::BoundaryCondition> bcs(6, evtol::mgfv::BoundaryCondition{evtol::mgfv::BoundaryKind::far_field, inf});
  evtol::mgfv::OperatorSettings settings;
  if (lmroe) settings.roe.low_mach = evtol::mgfv::LowMach::lmroe;
  evtol::mgfv::EulerOperator op(evtol::mgfv::solver_topology(mesh), bcs, settings);
  const Eigen::Matrix3Xd x = evtol::mgfv::node_positions(mesh.nodes());
  const auto cells = static_cast<double>(mesh.num_cells());
  evtol::mgfv::States q(5, mesh.num_cells());
  op.begin_step(x, x, 0.01, q.setZero());
  for (Eigen::Index c = 0; c < q.cols(); ++c) {  // a smooth non-uniform state: limiters at work
    const Eigen::Vector3d p = op.geometry().cell_centre.col(c);
    q.col(c) = gas.conserved({1.0 + 0.1 * std::sin(6.0 * p.x()), inf.u, inf.p * (1.0 + 0.1 * std::cos(5.0 * p.y()))});
  }
  op.begin_step(x, x, 0.01, q);
  evtol::mgfv::States r;
  std::vector<double> dtau;
  std::printf("mesh: %d x %d x %d box of tetrahedra, %.0f cells, %d faces; generation, jitter, renumbering %.1f s "
              "(bandwidth %d -> %d); flux %s\n",
              n, n, n, cells, mesh.num_faces(), t_mesh, renumbering.bandwidth_before, renumbering.bandwidth_after,
              lmroe ? "Roe with Rieper's low-Mach fix" : "Roe");
  evtol::mgfv::LuSgs lu_sgs(16);
  evtol::mgfv::States dq;
  for (const int threads : {1, 2}) {
    omp_set_num_threads(threads);
    op.residual(q, r);  // warm up
    op.reset_residual_times();
    double best = 1e30, best_inner = 1e30, best_lu = 1e30;
    for (int k = 0; k < reps; ++k) {
      t0 = now();
      op.residual(q, r);
      best = std::min(best, now() - t0);
      t0 = now();
      op.pseudo_time_steps(q, 2.0, dtau);
      op.residual(q, r);
      op.residual(q, r);
      best_inner = std::min(best_inner, now() - t0);
      t0 = now();
      op.residual(q, r);
      lu_sgs.update(op, q, r, 1000.0, dq);
      best_lu = std::min(best_lu, now() - t0);
    }
    std::printf("%d thread(s): residual %.3f us/cell (%.3f s); inner iteration %.3f us/cell (Runge-Kutta), "
                "%.3f us/cell (LU-SGS)\n",
                threads, 1e6 * best / cells, best, 1e6 * best_inner / cells, 1e6 * best_lu / cells);
    const evtol::mgfv::EulerOperator::ResidualTimes& parts = op.residual_times();
    const auto pct = [&](double x) { return 100.0 * x / parts.total(); };
    std::printf("  the residual's parts (all %ld residuals): primitives %.1f %%, gradients %.1f %%, limiters %.1f %%, "
                "fluxes %.1f %%, gathering %.1f %%\n",
                parts.residuals, pct(parts.primitives), pct(parts.gradients), pct(parts.limiters),
                pct(parts.own_fluxes + parts.coupling_fluxes), pct(parts.gather));
  }
  const double bytes = static_cast<double>(op.bytes() + 2 * q.size() * sizeof(double));
  std::printf("solver state: %.0f bytes/cell (operator: mesh topology, step geometry, work arrays; plus q and R)\n",
              bytes / cells);
  const double lu_bytes = static_cast<double>(lu_sgs.bytes() + dq.size() * sizeof(double));
  std::printf("LU-SGS adds %.0f bytes/cell (its factorisation and the update)\n", lu_bytes / cells);
  return 0;
}
