// The case's flow step against a four times shorter one (label `slow`, outside CI: about 4
// minutes on two cores). The default disk-mode flight on the tiny grid takes 2 ms flow steps
// with the fluxes at θ = 0.6 and LU-SGS iterations to a tenfold drop or the residual floor, and
// merges the interfaces' slivers; the reference takes 0.5 ms steps with the paper's half level
// and 30 Runge-Kutta iterations, which drop each step's residual at least tenfold (its own
// stopping rules: a hundredfold drop, no floor), and keeps every overlap a sub-face. Both spin up for 60 ms and fly 120 ms, through the wake's formation, when the loads
// change fastest: the wall loads go from the air's acceleration (+800 N) to the download (-580 N).
// The default must follow the reference: the climb rate within 1 % at the end, the wall force
// within 2 % of the weight at 20 ms intervals, and the flow smooth throughout.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "fsi/aircraft_tree.hpp"
#include "fsi/coupled_flight.hpp"
#include "flight_case_reader.hpp"
#include "grid/aircraft_grid.hpp"
#include "grid/grid_presets.hpp"

namespace {

namespace grid = evtol::grid;
namespace fsi = evtol::fsi;

struct Flown {
  double climb_rate = 0.0, weight = 0.0, worst_reference_drop = 0.0;
  std::vector<double> t, wall_force;  // per flow step: its end time and the wall force (up)
};

Flown fly(const std::vector<std::string>& overrides) {
  evtol::app::CaseFile file = evtol::app::CaseFile::from_file(EVTOL_FLIGHT_CASE);
  std::vector<std::string> all = {"flight.end_time_s=0.12", "cfd.spinup_s=0.06"};
  all.insert(all.end(), overrides.begin(), overrides.end());
  file.apply_overrides(all);
  const evtol::app::MeshCase m = evtol::app::read_mesh_case(file);
  const evtol::flight::PreparedFlight prepared = evtol::flight::prepare(m.flight);
  const grid::GridLayout layout = grid::make_grid_layout(m.flight.geometry, prepared.mass.centre_of_mass_m.y(),
                                                         m.flight.start_clearance_m, m.grid);
  const std::filesystem::path dir = std::filesystem::path(EVTOL_CFD_TEST_DIR) / "coupled_slow";
  if (!std::filesystem::exists(dir / "outer.msh")) {
    (void)grid::build_grid(layout, grid::preset_sizes(grid::Preset::tiny), grid::AeroMode::disk, dir);
  }
  fsi::CoupledFlight f(m.flight, prepared, layout, fsi::aircraft_tree(dir, layout), grid::AeroMode::disk,
                       m.cfd.settings);
  Flown out;
  out.weight = m.flight.mass_kg * 9.80665;
  while (f.steps_done() < f.total_steps()) {
    const bool released = f.released();
    const fsi::FlowStepRecord& r = f.step();
    REQUIRE(r.loads.force_world_N.allFinite());
    if (released) out.worst_reference_drop = std::max(out.worst_reference_drop, r.final_residual / r.first_residual);
    out.t.push_back(static_cast<double>(f.steps_done() - f.spinup_steps()) * f.flow_dt_s());
    out.wall_force.push_back(r.loads.force_world_N.y());
  }
  out.climb_rate = f.history().back().sample.state.velocity.y();
  return out;
}

// The wall force of the flow step that ends at t (to within half a step).
double force_at(const Flown& f, double t) {
  std::size_t best = 0;
  for (std::size_t i = 0; i < f.t.size(); ++i) {
    if (std::abs(f.t[i] - t) < std::abs(f.t[best] - t)) best = i;
  }
  return f.wall_force[best];
}

}  // namespace

TEST_CASE("the default 2 ms flow step follows a 0.5 ms reference through the wake's formation", "[cfd][coupled][slow]") {
  const Flown reference = fly({"cfd.courant=0.125", "cfd.flux_level=0.5", "cfd.inner_scheme=runge-kutta",
                               "cfd.inner_cfl=3", "cfd.inner_max_iterations=30", "cfd.inner_relative_drop=0.01",
                               "cfd.inner_absolute_floor=1e-13", "cfd.interface_sliver_fraction=0"});
  REQUIRE(reference.worst_reference_drop < 0.1);  // the reference's inner loop converges
  const Flown coarse = fly({});
  REQUIRE(coarse.t.size() * 4 == reference.t.size());
  CAPTURE(reference.climb_rate, coarse.climb_rate);
  CHECK(std::abs(coarse.climb_rate - reference.climb_rate) <= 0.01 * std::abs(reference.climb_rate));
  for (double t = 0.02; t <= 0.12 + 1e-9; t += 0.02) {
    const double a = force_at(reference, t), b = force_at(coarse, t);
    CAPTURE(t, a, b);
    CHECK(std::abs(a - b) <= 0.02 * reference.weight);
  }
}
