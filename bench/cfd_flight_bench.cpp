// The coupled CFD flight's cost: wall time per simulated second of `evtol fly --aero disk|blades`
// on a grid of `evtol mesh`, and where a flow step's time goes: the flight loop, grid motion,
// step geometry, interfaces once per step, disk sources, the inner iterations (split into the
// residual's parts, EulerOperator::residual_times: primitives, gradients, limiters, the own
// faces' fluxes, the coupling faces' fluxes, which are the interfaces' exchange, the gathering;
// and the rest, the implicit updates), the wall loads and footprint; and the output: a
// checkpoint and a flow field written as `evtol fly` writes it.
// The default case (examples/takeoff_yaw/alt12.toml) with its [cfd] settings; the spin-up is
// cut to two flow steps so that the steps timed are flight steps.
// Usage: bench_cfd_flight GRID_DIR disk|blades [flight steps, default 8] [KEY=VALUE ...]
// (the KEY=VALUE overrides as `evtol fly --set`, e.g. cfd.inner_scheme=runge-kutta)
// (GRID_DIR: the `grid` folder that `evtol mesh --aero MODE` wrote for the default case).
#include <omp.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "case_file.hpp"
#include "fsi/aircraft_tree.hpp"
#include "fsi/checkpoint.hpp"
#include "fsi/coupled_flight.hpp"
#include "flight_flow_series.hpp"
#include "flight_case_reader.hpp"
#include "grid/grid_presets.hpp"
#include "output_dir.hpp"

namespace {

double since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: bench_cfd_flight GRID_DIR disk|blades [flight steps] [KEY=VALUE ...]\n");
    return 2;
  }
  namespace grid = evtol::grid;
  namespace fsi = evtol::fsi;
  const auto mode = grid::parse_aero_mode(argv[2]);
  if (!mode) {
    std::fprintf(stderr, "mode '%s': expected disk or blades\n", argv[2]);
    return 2;
  }
  const int steps = argc > 3 ? std::max(1, std::atoi(argv[3])) : 8;
  evtol::app::CaseFile file = evtol::app::CaseFile::from_file(EVTOL_EXAMPLES_DIR "/takeoff_yaw/alt12.toml");
  std::vector<std::string> overrides;
  for (int i = 4; i < argc; ++i) overrides.emplace_back(argv[i]);
  file.apply_overrides(overrides);
  const evtol::app::MeshCase m = evtol::app::read_mesh_case(file);
  const evtol::flight::PreparedFlight prepared = evtol::flight::prepare(m.flight);
  const evtol::flight::AircraftMassModel mass = evtol::flight::mass_model(m.flight.geometry, m.flight.mass_kg);
  const grid::GridLayout layout =
      grid::make_grid_layout(m.flight.geometry, mass.centre_of_mass_m.y(), m.flight.start_clearance_m, m.grid);
  fsi::CfdSettings settings = m.cfd.settings;
  fsi::CoupledFlight probe(m.flight, prepared, layout, fsi::aircraft_tree(argv[1], layout), *mode, settings);
  settings.spinup_s = 2.0 * probe.flow_dt_s();
  fsi::CoupledFlight f(m.flight, prepared, layout, fsi::aircraft_tree(argv[1], layout), *mode, settings);
  while (!f.released()) (void)f.step();

  fsi::CoupledFlight::StepTimes sum;
  const evtol::mgfv::EulerOperator::ResidualTimes before = f.flow().op().residual_times();
  double wall = 0.0;
  long iterations = 0;
  for (int n = 0; n < steps; ++n) {
    const auto t0 = std::chrono::steady_clock::now();
    iterations += f.step().inner_iterations;
    wall += since(t0);
    const auto& t = f.last_times();
    sum.flight += t.flight;
    sum.grid_motion += t.grid_motion;
    sum.geometry += t.geometry;
    sum.interfaces += t.interfaces;
    sum.sources += t.sources;
    sum.inner += t.inner;
    sum.loads += t.loads;
  }
  const evtol::mgfv::EulerOperator::ResidualTimes parts = f.flow().op().residual_times() - before;

  const std::filesystem::path temp = std::filesystem::temp_directory_path();
  const std::filesystem::path ckpt = temp / "bench_cfd_flight.ckpt";
  auto t0 = std::chrono::steady_clock::now();
  fsi::write_checkpoint(ckpt, fsi::Checkpoint{{}, f.records(), f.flow_state()});
  const double checkpoint = since(t0);
  std::filesystem::remove(ckpt);
  double flow_file = 0.0;
  {
    const evtol::app::OutputDir out(temp / "bench_cfd_flight_out");  // never committed: removed
    evtol::app::FlightFlowSeries series(f);
    t0 = std::chrono::steady_clock::now();
    series.write(out, f);
    flow_file = since(t0);
  }

  const double per_step = wall / steps;
  const auto pct = [&](double x) { return 100.0 * x / wall; };
  std::printf("%s, %s: %d cells, flow step %.4g s, %d threads\n", argv[1], argv[2], f.cells(), f.flow_dt_s(),
              omp_get_max_threads());
  std::printf("per flow step %.3f s (%.1f inner iterations), %.0f s of wall time per simulated second\n", per_step,
              static_cast<double>(iterations) / steps, per_step / f.flow_dt_s());
  std::printf("shares: flight loop %.2f %%, grid motion %.2f %%, step geometry %.2f %%, interfaces once %.2f %%, "
              "disk sources %.2f %%, inner iterations %.2f %%, loads and footprint "
              "%.2f %%\n",
              pct(sum.flight), pct(sum.grid_motion), pct(sum.geometry), pct(sum.interfaces), pct(sum.sources),
              pct(sum.inner), pct(sum.loads));
  std::printf("the inner iterations: %ld residuals; primitives %.2f %%, gradients %.2f %%, limiters %.2f %%, own "
              "faces' fluxes %.2f %%, coupling faces' fluxes (the exchange) %.2f %%, gathering %.2f %%; the updates "
              "and norms %.2f %%\n",
              parts.residuals, pct(parts.primitives), pct(parts.gradients), pct(parts.limiters), pct(parts.own_fluxes),
              pct(parts.coupling_fluxes), pct(parts.gather), pct(sum.inner - parts.total()));
  std::printf("output: a checkpoint %.3f s (%.1f %% of a step), a flow field (flow/step_N.vtm) %.3f s (%.1f %%)\n",
              checkpoint, 100.0 * checkpoint / per_step, flow_file, 100.0 * flow_file / per_step);
  return 0;
}
