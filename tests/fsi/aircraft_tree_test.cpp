// The aircraft's eleven domains as a sliding tree, on the tiny grid of `evtol mesh` (disk form,
// built here), the rotors spinning 15 degrees per step: all ten interfaces close exactly, the
// eight annular ones (a cap less the hub's section) included. There the turning side's nodes
// move on chords, so its hole shrinks during the step and the two sides' totals differ: the
// strip one side covers and the other does not must become one-sided wall sub-faces. (Still
// air does not stay still here: the hubs are faceted prisms, and a turning prism stirs the air.)
#include <catch2/catch.hpp>

#include <filesystem>
#include <numbers>

#include "fsi/aircraft_tree.hpp"
#include "fsi/domain_motion.hpp"
#include "flight/aircraft_geometry.hpp"
#include "grid/aircraft_grid.hpp"
#include "grid/grid_presets.hpp"
#include "io/gmsh_mesh_reader.hpp"
#include "mgfv/renumbering.hpp"
#include "mgfv/dual_time.hpp"
#include "sliding/tree_flow.hpp"

namespace {

namespace grid = evtol::grid;
namespace fsi = evtol::fsi;

grid::GridLayout default_layout() {
  const evtol::flight::AircraftGeometry geometry;
  return grid::make_grid_layout(geometry, evtol::flight::mass_model(geometry, 400.0).centre_of_mass_m.y(), 2.8,
                                grid::GridParams{});
}

evtol::sliding::TreeConditions still_air_conditions(const evtol::mgfv::Primitive& still) {
  evtol::sliding::TreeConditions c(grid::kDomainCount);
  c[grid::kOuter]["ground"] = {evtol::mgfv::BoundaryKind::ground, still};
  c[grid::kOuter]["far_field"] = {evtol::mgfv::BoundaryKind::far_field, still};
  for (const char* wall : {"fuselage", "arms", "hubs"}) c[grid::kBody][wall] = {evtol::mgfv::BoundaryKind::slip_wall, still};
  for (int k = 0; k < 8; ++k) c[grid::kFirstProp + k]["hub"] = {evtol::mgfv::BoundaryKind::slip_wall, still};
  return c;
}

}  // namespace

TEST_CASE("the aircraft's interfaces close while the rotors spin", "[cfd][tree]") {
  const grid::GridLayout layout = default_layout();
  const std::filesystem::path dir = std::filesystem::path(EVTOL_CFD_TEST_DIR) / "tiny_disk";
  (void)grid::build_grid(layout, grid::preset_sizes(grid::Preset::tiny), grid::AeroMode::disk, dir);
  const evtol::mgfv::IdealGas gas{};
  const evtol::mgfv::Primitive still = evtol::mgfv::still_air(gas);
  evtol::sliding::TreeFlow flow(fsi::aircraft_tree(dir, layout), still_air_conditions(still), {});
  REQUIRE(flow.interfaces().size() == 10);

  // 15 degrees per step, each rotor in its own sense (kPropellerTable's alternate senses).
  fsi::AircraftPose pose = fsi::start_pose(layout);
  const double turn = 15.0 * std::numbers::pi / 180.0;
  evtol::mgfv::States q(5, flow.grid().topology.cells);
  q.colwise() = gas.conserved(still);
  evtol::mgfv::DualTimeSettings inner;
  inner.max_iterations = 2;
  inner.relative_drop = 0.0;
  inner.absolute_floor = 0.0;
  double worst_closure = 0.0;
  int props_with_walls = 0;
  for (int step = 0; step < 4; ++step) {
    const evtol::sliding::RelativeMotions before = fsi::domain_motions(layout, pose);
    for (int k = 0; k < 8; ++k) pose.rotor_angle_rad[static_cast<std::size_t>(k)] += (k % 2 == 0 ? 1.0 : -1.0) * turn;
    flow.begin_step(before, fsi::domain_motions(layout, pose), 0.01, q);
    (void)evtol::mgfv::solve_step(flow.op(), q, inner);
    REQUIRE(q.allFinite());
    props_with_walls = 0;
    for (const auto& r : flow.reports()) {
      props_with_walls += r.one_sided > 0 ? 1 : 0;
      worst_closure = std::max({worst_closure, r.after_a.area, r.after_b.area, r.after_a.swept, r.after_b.swept});
    }
  }
  INFO("worst closure " << worst_closure << "; interfaces with one-sided walls: " << props_with_walls);
  CHECK(worst_closure <= 1e-12);
  CHECK(props_with_walls == 8);  // the eight annular interfaces, not the middle's or the body's
}

// The flight sweeps its cells in index order (LU-SGS, in contiguous blocks), and gmsh numbers a
// domain's cells in no order a sweep can use: read for a flight, each domain comes in reverse
// Cuthill–McKee order, its bandwidth (the largest index gap across a face) no larger than
// gmsh's and, in the body domain, which holds nearly half the cells, several times smaller.
TEST_CASE("the flight reads each domain with its cells in reverse Cuthill-McKee order", "[cfd][tree]") {
  const grid::GridLayout layout = default_layout();
  const std::filesystem::path dir = std::filesystem::path(EVTOL_CFD_TEST_DIR) / "tiny_disk_order";
  (void)grid::build_grid(layout, grid::preset_sizes(grid::Preset::tiny), grid::AeroMode::disk, dir);
  for (int k = 0; k < grid::kDomainCount; ++k) {
    const std::filesystem::path file = dir / (grid::domain_name(k) + ".msh");
    evtol::mgfv::Mesh as_written = evtol::io::read_gmsh_mesh(file);
    as_written.build_faces();
    evtol::mgfv::Mesh as_read = fsi::read_scaled(file, layout.length_scale_m);
    INFO(grid::domain_name(k));
    REQUIRE(as_read.num_cells() == as_written.num_cells());
    CHECK(evtol::mgfv::cell_bandwidth(as_read) <= evtol::mgfv::cell_bandwidth(as_written));
    if (k == grid::kBody) CHECK(4 * evtol::mgfv::cell_bandwidth(as_read) < evtol::mgfv::cell_bandwidth(as_written));
  }
}
