// The interfaces' share of a physical step on the reference layout: the aircraft's eleven
// domains of an `evtol mesh` grid (ten interfaces, eight of them annular), the rotors turning
// 10 degrees per step at the hover speed and the aircraft climbing, so every interface slides. Per step: the
// interface work done once (intersection, closure solve, coupling faces) and the exchange at
// every inner iteration, against the whole step. The exchange is measured: the residual with
// the step's coupling faces less the residual without them (the interface faces then carry
// nothing), timed in turn five times, the median of the differences times the residuals of a
// step; the estimate from the coupling faces' share of all faces is printed beside it.
// Usage: bench_aircraft_interfaces GRID_DIR [steps, default 3] [inner iterations, default 20]
// (GRID_DIR: the `grid` folder that `evtol mesh` wrote for the default case).
#include <omp.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <algorithm>
#include <vector>
#include <numbers>

#include "cfd/aircraft_tree.hpp"
#include "cfd/domain_motion.hpp"
#include "flight/aircraft_geometry.hpp"
#include "mgfv/dual_time.hpp"
#include "sliding/tree_flow.hpp"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: bench_aircraft_interfaces GRID_DIR [steps] [inner iterations]\n");
    return 2;
  }
  namespace grid = evtol::grid;
  const int steps = argc > 2 ? std::max(1, std::atoi(argv[2])) : 3;
  const int inner_iterations = argc > 3 ? std::max(1, std::atoi(argv[3])) : 20;
  sliding::InterfaceSettings interface_settings;
  if (argc > 4) interface_settings.sliver_fraction = std::atof(argv[4]);
  const evtol::flight::AircraftGeometry geometry;
  const grid::GridLayout layout = grid::make_grid_layout(
      geometry, evtol::flight::mass_model(geometry, 400.0).centre_of_mass_m.y(), 2.8, grid::GridParams{});
  const mgfv::IdealGas gas{};
  const mgfv::Primitive still = mgfv::still_air(gas);
  sliding::TreeConditions bcs(grid::kDomainCount);
  bcs[grid::kOuter]["ground"] = {mgfv::BoundaryKind::ground, still};
  bcs[grid::kOuter]["far_field"] = {mgfv::BoundaryKind::far_field, still};
  sliding::DomainTree tree = evtol::cfd::aircraft_tree(argv[1], layout);
  for (int k = grid::kBody; k < grid::kDomainCount; ++k) {
    for (const std::string& tag : tree.domain(k).mesh.tag_names()) {
      if (!tag.starts_with("interface")) bcs[static_cast<std::size_t>(k)][tag] = {mgfv::BoundaryKind::slip_wall, still};
    }
  }
  sliding::TreeFlow flow(std::move(tree), bcs, {}, interface_settings);
  const std::int32_t cells = flow.grid().topology.cells;
  mgfv::States q(5, cells);
  q.colwise() = gas.conserved(still);
  mgfv::DualTimeSettings inner;
  inner.max_iterations = inner_iterations;
  inner.relative_drop = 0.0;
  inner.absolute_floor = 0.0;
  evtol::cfd::AircraftPose pose = evtol::cfd::start_pose(layout);
  // The step of 10 degrees at the hover speed (190 rad/s; tip Mach 0.39), in solver time (L/U).
  const double dt = (std::numbers::pi / 18.0) / 190.0 * 340.0 / layout.length_scale_m;
  double motion = 0.0, geometry_s = 0.0, interfaces = 0.0, solve = 0.0, residual = 0.0, residual_own = 0.0;
  const auto time_residual = [&](const mgfv::States& state) {
    mgfv::States r;
    const auto t0 = std::chrono::steady_clock::now();
    flow.op().residual(state, r);
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  const auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
  };
  double exchange_per_residual = 0.0;
  std::int32_t own = 0, coupling = 0;
  for (int s = 0; s < steps; ++s) {
    const auto before = evtol::cfd::domain_motions(layout, pose);
    pose.centre_of_mass_m.y() += 0.01;
    for (int k = 0; k < 8; ++k) pose.rotor_angle_rad[static_cast<std::size_t>(k)] += (k % 2 ? -1.0 : 1.0) * std::numbers::pi / 18.0;
    const auto after = evtol::cfd::domain_motions(layout, pose);
    flow.begin_step(before, after, dt, q);
    motion += flow.last_times().grid_motion;
    geometry_s += flow.last_times().geometry;
    interfaces += flow.last_times().interfaces;
    auto t0 = std::chrono::steady_clock::now();
    (void)mgfv::solve_step(flow.op(), q, inner);
    solve += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    own = flow.op().own_faces();
    coupling = flow.op().topology().faces() - own;
    // With and without the coupling faces in turn (begin_step sets them again), five times:
    // the machine's drift falls on both, and the median of the differences is the exchange.
    std::vector<double> with, without, difference;
    for (int k = 0; k < 5; ++k) {
      if (k > 0) flow.begin_step(before, after, dt, q);
      with.push_back(time_residual(q));
      flow.op().set_coupling_faces({});  // the interface faces then carry nothing
      without.push_back(time_residual(q));
      difference.push_back(with.back() - without.back());
    }
    residual += median(with);
    residual_own += median(without);
    exchange_per_residual += std::max(0.0, median(difference));
  }
  const double step = (motion + geometry_s + interfaces + solve) / steps;
  const int residuals = 2 * inner_iterations + 1;
  const double estimate = residual / steps * coupling / (own + coupling) * residuals;
  const double exchange = exchange_per_residual / steps * residuals;
  std::printf("aircraft grid %s: %d cells, %d own faces, %d coupling sub-faces; %d threads\n", argv[1], cells, own,
              coupling, omp_get_max_threads());
  std::printf("per step (%d inner iterations): %.4f s; grid motion %.2f %%, geometry %.2f %%, interfaces once %.2f %%, "
              "inner iterations %.2f %%\n",
              inner_iterations, step, 100.0 * motion / steps / step, 100.0 * geometry_s / steps / step,
              100.0 * interfaces / steps / step, 100.0 * solve / steps / step);
  std::printf("residual %.4f s with the coupling faces, %.4f s without (medians of 5 in turn)\n", residual / steps,
              residual_own / steps);
  std::printf("exchange (measured) %.2f %% (estimated from the faces' share %.2f %%); interface work in all: %.2f %% "
              "of the step\n",
              100.0 * exchange / step, 100.0 * estimate / step, 100.0 * (interfaces / steps + exchange) / step);
  return 0;
}
