// libsliding benchmark: what the sliding interfaces cost in a physical step. The nested layout
// of the tests (a box holding a sphere domain turning about a tilted axis, holding a cylinder
// spinning 2 degrees per step, every side meshed at its own resolution) scaled by n, in a
// Mach 0.3 uniform flow disturbed by a pressure pulse. Per step: the interface work done once
// (intersection of both sides, closure solve, coupling faces) and the exchange at every inner
// iteration (the coupling faces' share of each residual, estimated by their share of the
// faces), against the whole step (grid motion, geometry, interfaces and the inner iterations).
// Usage: bench_sliding [n, default 3] [steps, default 5] [inner iterations, default 20]
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>

#include "../tests/sliding/nested_domains.hpp"
#include "mgfv/dual_time.hpp"
#include "sliding/tree_flow.hpp"

namespace {

double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

}  // namespace

int main(int argc, char** argv) {
  const int n = argc > 1 ? std::max(1, std::atoi(argv[1])) : 3;
  const int steps = argc > 2 ? std::max(1, std::atoi(argv[2])) : 5;
  const int inner_iterations = argc > 3 ? std::max(1, std::atoi(argv[3])) : 20;
  const evtol::mgfv::IdealGas gas{};
  const evtol::mgfv::Primitive far{1.0, 0.3 * Eigen::Vector3d(1.0, 0.5, -0.7).normalized(), 1.0 / gas.gamma};
  evtol::sliding::TreeConditions bcs(3);
  bcs[0]["wall"] = {evtol::mgfv::BoundaryKind::far_field, far};
  double t0 = now();
  evtol::sliding::TreeFlow flow(nested::three_levels(n), bcs, {});
  const double t_setup = now() - t0;
  const double dt = 0.05 / n, sphere_rate = 0.4, cylinder_rate = 2.0 * std::numbers::pi / 180.0 / dt;
  const Eigen::Vector3d grid_velocity(0.05, 0.02, -0.03);
  const auto at = [&](int step) { return nested::motions(step * dt, grid_velocity, sphere_rate, cylinder_rate); };
  const std::int32_t cells = flow.grid().topology.cells;
  flow.begin_step(at(0), at(0), dt, evtol::mgfv::States::Ones(5, cells));
  evtol::mgfv::States q(5, cells);
  for (Eigen::Index c = 0; c < q.cols(); ++c) {
    const Eigen::Vector3d x = flow.op().geometry().cell_centre.col(c);
    const double bump = std::exp(-(x - Eigen::Vector3d(0.35, 0.2, -0.1)).squaredNorm() / 0.05);
    q.col(c) = gas.conserved({far.rho * (1.0 + 0.2 * bump), far.u, far.p * (1.0 + 0.3 * bump)});
  }
  evtol::mgfv::DualTimeSettings inner;
  inner.max_iterations = inner_iterations;  // a fixed count, so that steps compare
  inner.relative_drop = 0.0;
  inner.absolute_floor = 0.0;
  std::printf("layout: box > sphere (turning) > cylinder (2 deg/step); %d cells (", cells);
  for (int k = 0; k < flow.tree().size(); ++k) {
    std::printf("%s%s %d", k ? ", " : "", flow.tree().domain(k).name.c_str(),
                flow.grid().cell_begin[k + 1] - flow.grid().cell_begin[k]);
  }
  std::printf("); setup %.2f s; %d threads\n", t_setup, omp_get_max_threads());
  double motion = 0.0, geometry = 0.0, interfaces = 0.0, solve = 0.0, residual = 0.0;
  std::int32_t coupling = 0, own = 0, interface_faces = 0;
  for (int s = 0; s < steps; ++s) {
    flow.begin_step(at(s), at(s + 1), dt, q);
    motion += flow.last_times().grid_motion;
    geometry += flow.last_times().geometry;
    interfaces += flow.last_times().interfaces;
    t0 = now();
    (void)evtol::mgfv::solve_step(flow.op(), q, inner);
    solve += now() - t0;
    evtol::mgfv::States r;
    t0 = now();
    flow.op().residual(q, r);
    residual += now() - t0;
    own = flow.op().own_faces();
    coupling = flow.op().topology().faces() - own;
  }
  for (const auto& i : flow.interfaces()) interface_faces += static_cast<std::int32_t>(i.faces_a().size() + i.faces_b().size());
  const double step = (motion + geometry + interfaces + solve) / steps;
  const double per_residual = residual / steps;
  const int residuals_per_step = 2 * inner_iterations + 1;
  const double exchange = per_residual * coupling / (own + coupling) * residuals_per_step;
  std::printf("faces: %d own (%d on interfaces), %d coupling sub-faces\n", own, interface_faces, coupling);
  std::printf("per step (%d inner iterations, %d residuals): %.4f s in all\n", inner_iterations, residuals_per_step, step);
  std::printf("  grid motion      %.5f s (%5.2f %%)\n", motion / steps, 100.0 * motion / steps / step);
  std::printf("  step geometry    %.5f s (%5.2f %%)\n", geometry / steps, 100.0 * geometry / steps / step);
  std::printf("  interfaces once  %.5f s (%5.2f %%): intersection, closure solve, coupling faces\n", interfaces / steps,
              100.0 * interfaces / steps / step);
  std::printf("  inner iterations %.5f s (%5.2f %%); one residual %.3f us/cell\n", solve / steps,
              100.0 * solve / steps / step, 1e6 * per_residual / cells);
  std::printf("  exchange (coupling faces' share of the residuals, estimated) %.5f s (%5.2f %%)\n", exchange,
              100.0 * exchange / step);
  std::printf("interface work in all: %.2f %% of the step\n", 100.0 * (interfaces / steps + exchange) / step);
  return 0;
}
