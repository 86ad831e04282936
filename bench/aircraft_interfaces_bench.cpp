// The interfaces' share of a physical step on the reference layout: the aircraft's eleven
// domains of an `evtol mesh` grid (ten interfaces, eight of them annular), the rotors turning
// 10 degrees per step at the hover speed and the aircraft climbing, so every interface slides;
// the flow operator and the inner loop of `evtol fly` ([cfd] defaults: fluxes at θ = 0.6, LU-SGS
// at a pseudo Courant number of 1000), run to the iteration cap. Per step: the interface work
// done once (intersection, closure solve, coupling faces) and the exchange at every inner
// iteration, against the whole step. The exchange has two parts:
// - the coupling faces' fluxes, timed apart inside every residual (EulerOperator::residual_times);
// - their part of the loops that run over the cells' faces (gradients, limiters, the gathering
//   of the fluxes, the LU-SGS updates), where they are not timed apart: estimated as the
//   coupling faces' share of all faces times those loops' time.
// Usage: bench_aircraft_interfaces GRID_DIR [steps, default 2] [inner iterations, default 45]
//        [sliver fraction, default 0]
// (GRID_DIR: the `grid` folder that `evtol mesh` wrote for the default case).
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <numbers>

#include "fsi/aircraft_tree.hpp"
#include "fsi/cfd_settings.hpp"
#include "fsi/domain_motion.hpp"
#include "flight/aircraft_geometry.hpp"
#include "mgfv/dual_time.hpp"
#include "sliding/tree_flow.hpp"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: bench_aircraft_interfaces GRID_DIR [steps] [inner iterations] [sliver fraction]\n");
    return 2;
  }
  namespace grid = evtol::grid;
  const evtol::fsi::CfdSettings flight;  // the flight's operator and inner loop
  const int steps = argc > 2 ? std::max(1, std::atoi(argv[2])) : 2;
  evtol::mgfv::DualTimeSettings inner = flight.inner;
  inner.max_iterations = argc > 3 ? std::max(1, std::atoi(argv[3])) : flight.inner.max_iterations;
  inner.relative_drop = 0.0;  // every step to the cap: the same work in every run
  inner.absolute_floor = 0.0;
  evtol::sliding::InterfaceSettings interface_settings = flight.interfaces;
  if (argc > 4) interface_settings.sliver_fraction = std::atof(argv[4]);
  const evtol::flight::AircraftGeometry geometry;
  const grid::GridLayout layout = grid::make_grid_layout(
      geometry, evtol::flight::mass_model(geometry, 400.0).centre_of_mass_m.y(), 2.8, grid::GridParams{});
  const evtol::mgfv::IdealGas gas{};
  const evtol::mgfv::Primitive still = evtol::mgfv::still_air(gas);
  evtol::sliding::TreeConditions bcs(grid::kDomainCount);
  bcs[grid::kOuter]["ground"] = {evtol::mgfv::BoundaryKind::ground, still};
  bcs[grid::kOuter]["far_field"] = {evtol::mgfv::BoundaryKind::far_field, still};
  evtol::sliding::DomainTree tree = evtol::fsi::aircraft_tree(argv[1], layout);
  for (int k = grid::kBody; k < grid::kDomainCount; ++k) {
    for (const std::string& tag : tree.domain(k).mesh.tag_names()) {
      if (!tag.starts_with("interface")) bcs[static_cast<std::size_t>(k)][tag] = {evtol::mgfv::BoundaryKind::slip_wall, still};
    }
  }
  evtol::sliding::TreeFlow flow(std::move(tree), bcs, flight.flow, interface_settings);
  const std::int32_t cells = flow.grid().topology.cells;
  evtol::mgfv::States q(5, cells);
  q.colwise() = gas.conserved(still);
  evtol::fsi::AircraftPose pose = evtol::fsi::start_pose(layout);
  // The step of 10 degrees at the hover speed (190 rad/s; tip Mach 0.39), in solver time (L/U).
  const double dt = (std::numbers::pi / 18.0) / 190.0 * 340.0 / layout.length_scale_m;
  double motion = 0.0, geometry_s = 0.0, interfaces = 0.0, solve = 0.0;
  double share = 0.0;  // the coupling faces' share of all faces, mean over the steps
  std::int32_t own = 0, coupling = 0;
  flow.op().reset_residual_times();  // only the inner loops call residual() from here on
  for (int s = 0; s < steps; ++s) {
    const auto before = evtol::fsi::domain_motions(layout, pose);
    pose.centre_of_mass_m.y() += 0.01;
    for (int k = 0; k < 8; ++k) pose.rotor_angle_rad[static_cast<std::size_t>(k)] += (k % 2 ? -1.0 : 1.0) * std::numbers::pi / 18.0;
    const auto after = evtol::fsi::domain_motions(layout, pose);
    flow.begin_step(before, after, dt, q);
    motion += flow.last_times().grid_motion;
    geometry_s += flow.last_times().geometry;
    interfaces += flow.last_times().interfaces;
    const auto t0 = std::chrono::steady_clock::now();
    (void)evtol::mgfv::solve_step(flow.op(), q, inner);
    solve += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    own = flow.op().own_faces();
    coupling = flow.op().topology().faces() - own;
    share += static_cast<double>(coupling) / (own + coupling) / steps;
  }
  const evtol::mgfv::EulerOperator::ResidualTimes& parts = flow.op().residual_times();
  const double step = (motion + geometry_s + interfaces + solve) / steps;
  const double updates = solve - parts.total();  // LU-SGS and the residual norms
  const double face_loops = parts.gradients + parts.limiters + parts.gather + updates;
  const double exchange_timed = parts.coupling_fluxes / steps;
  const double exchange_estimated = share * face_loops / steps;
  const auto pct = [&](double x) { return 100.0 * x / step; };
  std::printf("aircraft grid %s: %d cells, %d own faces, %d coupling sub-faces (%.2f %% of the faces); sliver "
              "fraction %g; %d threads\n",
              argv[1], cells, own, coupling, 100.0 * share, interface_settings.sliver_fraction, omp_get_max_threads());
  std::printf("per step (%d LU-SGS iterations, %ld residuals): %.4f s; grid motion %.2f %%, geometry %.2f %%, "
              "interfaces once %.2f %%, inner iterations %.2f %%\n",
              inner.max_iterations, parts.residuals / steps, step, pct(motion / steps), pct(geometry_s / steps),
              pct(interfaces / steps), pct(solve / steps));
  std::printf("inner iterations: primitives %.2f %%, gradients %.2f %%, limiters %.2f %%, own faces' fluxes %.2f %%, "
              "coupling faces' fluxes %.2f %%, gathering %.2f %%, updates and norms %.2f %%\n",
              pct(parts.primitives / steps), pct(parts.gradients / steps), pct(parts.limiters / steps),
              pct(parts.own_fluxes / steps), pct(exchange_timed), pct(parts.gather / steps), pct(updates / steps));
  std::printf("exchange: %.2f %% timed (the coupling faces' fluxes) + %.2f %% estimated (their share of the face "
              "loops); interface work in all: %.2f %% of the step\n",
              pct(exchange_timed), pct(exchange_estimated), pct(interfaces / steps + exchange_timed + exchange_estimated));
  return 0;
}
