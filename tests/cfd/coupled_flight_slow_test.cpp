// A longer disk-mode flight on the tiny grid with the case's [cfd] settings: the default half-second
// spin-up is cut to 0.3 s and the flight to its first 0.2 s (1 000 flow steps, about 17 minutes on
// two cores; label `slow`, outside CI). The flow must stay smooth all the way: every released
// step's inner loop converging (the residual dropping at least tenfold; measured: 17-fold at
// worst), the aircraft climbing at the controller's demand, the downwash pushing down on the
// aircraft's walls (about 590 N at the end) and reaching the ground (the footprint is 2.7 m at
// t = 0.2 s; the first ground cell reaches 10 m/s at 0.18 s).
#include <catch2/catch.hpp>

#include <filesystem>

#include "cfd/aircraft_tree.hpp"
#include "cfd/coupled_flight.hpp"
#include "flight_case_reader.hpp"
#include "grid/aircraft_grid.hpp"
#include "grid/grid_presets.hpp"

TEST_CASE("a disk-mode flight stays smooth through a 0.3 s spin-up and 0.2 s of climb", "[cfd][coupled][slow]") {
  namespace grid = evtol::grid;
  namespace cfd = evtol::cfd;
  evtol::app::CaseFile file = evtol::app::CaseFile::from_file(EVTOL_FLIGHT_CASE);
  file.apply_overrides({"flight.end_time_s=0.2", "cfd.spinup_s=0.3"});
  const evtol::app::MeshCase m = evtol::app::read_mesh_case(file);
  const evtol::flight::PreparedFlight prepared = evtol::flight::prepare(m.flight);
  const grid::GridLayout layout = grid::make_grid_layout(m.flight.geometry, prepared.mass.centre_of_mass_m.y(),
                                                         m.flight.start_clearance_m, m.grid);
  const std::filesystem::path dir = std::filesystem::path(EVTOL_CFD_TEST_DIR) / "coupled_slow";
  (void)grid::build_grid(layout, grid::preset_sizes(grid::Preset::tiny), grid::AeroMode::disk, dir);
  cfd::CoupledFlight f(m.flight, prepared, layout, cfd::aircraft_tree(dir, layout), grid::AeroMode::disk,
                       m.cfd.settings);
  REQUIRE(f.total_steps() == 1000);
  double worst_drop = 0.0;
  while (f.steps_done() < f.total_steps()) {
    const bool released = f.released();
    const cfd::FlowStepRecord& r = f.step();
    REQUIRE(r.loads.force_world_N.allFinite());
    if (released) worst_drop = std::max(worst_drop, r.final_residual / r.first_residual);
  }
  INFO("worst residual drop " << worst_drop << ", altitude " << f.history().back().sample.state.position.y()
                              << " m, climb rate " << f.history().back().sample.state.velocity.y() << " m/s");
  CHECK(worst_drop < 0.1);
  CHECK(f.history().back().sample.state.position.y() > 0.0);
  CHECK(f.history().back().sample.state.velocity.y() > 0.5);
  CHECK(f.records().back().loads.force_world_N.y() < 0.0);
  CHECK(f.records().back().footprint_m > 0.0);
}
