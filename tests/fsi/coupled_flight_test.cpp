// The coupled CFD flight on the tiny grids of `evtol mesh` (built here): a few dozen flow steps
// in each mode, from the held spin-up to the released flight, and a restart from a checkpoint
// that reproduces the uninterrupted run bit for bit.
#include <catch2/catch.hpp>

#include <cstring>
#include <filesystem>
#include <fstream>

#include "fsi/aircraft_tree.hpp"
#include "fsi/checkpoint.hpp"
#include "fsi/coupled_flight.hpp"
#include "flight_case_reader.hpp"
#include "grid/aircraft_grid.hpp"
#include "grid/grid_presets.hpp"

namespace {

namespace grid = evtol::grid;
namespace fsi = evtol::fsi;
namespace flight = evtol::flight;

// The default case (the paper's 12 m flight), flown for a moment.
flight::FlightCase short_case() {
  evtol::app::CaseFile file = evtol::app::CaseFile::from_file(EVTOL_FLIGHT_CASE);
  file.apply_overrides({"flight.end_time_s=0.2"});
  return evtol::app::read_flight_case(file);
}

struct Setup {
  flight::FlightCase c = short_case();
  flight::PreparedFlight prepared = flight::prepare(c);
  grid::GridLayout layout = grid::make_grid_layout(c.geometry, prepared.mass.centre_of_mass_m.y(), c.start_clearance_m,
                                                   grid::GridParams{});
  std::filesystem::path dir;
  grid::AeroMode mode;
  Setup(grid::AeroMode m, const char* name) : dir(std::filesystem::path(EVTOL_CFD_TEST_DIR) / name), mode(m) {
    (void)grid::build_grid(layout, grid::preset_sizes(grid::Preset::tiny), mode, dir);
  }
  [[nodiscard]] fsi::CoupledFlight flight(const fsi::CfdSettings& s) const {
    return fsi::CoupledFlight(c, prepared, layout, fsi::aircraft_tree(dir, layout), mode, s);
  }
};

// Disk mode with four flow steps of 0.5 ms per control interval (so that checkpoints fall inside
// an interval; the case's default is one 2 ms step per interval) and a short spin-up.
fsi::CfdSettings disk_settings() {
  fsi::CfdSettings s;
  s.courant = 0.125;
  s.spinup_s = 0.005;
  return s;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

bool same_rows(const fsi::CoupledRow& a, const fsi::CoupledRow& b) {
  const flight::FlightSample &x = a.sample, &y = b.sample;
  bool same = same_bits(x.t_s, y.t_s) && a.released == b.released && same_bits(a.footprint_m, b.footprint_m);
  for (int i = 0; i < 3; ++i) {
    same = same && same_bits(x.state.position[i], y.state.position[i]) &&
           same_bits(x.state.velocity[i], y.state.velocity[i]) &&
           same_bits(x.state.angular_velocity[i], y.state.angular_velocity[i]) &&
           same_bits(x.aero_force_world_N[i], y.aero_force_world_N[i]);
  }
  for (int i = 0; i < 4; ++i) same = same && same_bits(x.state.orientation.coeffs()[i], y.state.orientation.coeffs()[i]);
  for (std::size_t k = 0; k < 8; ++k) same = same && same_bits(x.omega_radps[k], y.omega_radps[k]);
  return same;
}

}  // namespace

TEST_CASE("a disk-mode flight spins up held, is released and climbs", "[cfd][coupled]") {
  const Setup s(grid::AeroMode::disk, "coupled_disk");
  fsi::CoupledFlight f = s.flight(disk_settings());
  INFO("flow step " << f.flow_dt_s() << " s, spin-up " << f.spinup_steps() << " steps, " << f.cells() << " cells");
  REQUIRE(f.steps_per_block() == 4);
  REQUIRE(f.spinup_steps() == 10);
  const long steps = f.spinup_steps() + 24;
  while (f.steps_done() < steps) {
    const fsi::FlowStepRecord& r = f.step();
    REQUIRE(std::isfinite(r.final_residual));
    REQUIRE(r.loads.force_world_N.allFinite());
  }
  REQUIRE(f.flow_state().allFinite());
  const auto& rows = f.history();
  REQUIRE(rows.size() == static_cast<std::size_t>(f.spinup_steps() + 24 / f.steps_per_block()));
  // Held through the spin-up: not a bit of motion, the rotors ramping up to the hover speed.
  for (long n = 0; n < f.spinup_steps(); ++n) {
    const auto& r = rows[static_cast<std::size_t>(n)];
    CHECK_FALSE(r.released);
    CHECK(r.sample.state.position.norm() == 0.0);
    CHECK(r.sample.t_s < 0.0);
    if (n > 0) CHECK(r.sample.omega_radps[0] > rows[static_cast<std::size_t>(n - 1)].sample.omega_radps[0]);
  }
  CHECK(rows[static_cast<std::size_t>(f.spinup_steps()) - 1].sample.omega_radps[0] < s.prepared.hover_omega_radps);
  // Released at t = 0 and climbing: the controller asks for 4.17 m/s.
  const auto& first = rows[static_cast<std::size_t>(f.spinup_steps())];
  CHECK(first.released);
  CHECK(first.sample.t_s == 0.0);
  CHECK(rows.back().sample.state.velocity.y() > 0.0);
  CHECK(rows.back().sample.state.position.y() > 0.0);
  // Explicit staggered coupling: each control interval holds the mean of the loads of the flow
  // steps of the interval before (the spin-up's last step for the first one).
  const auto& recs = f.records();
  for (long n = f.spinup_steps(); n < steps; ++n) {
    const long block = (n - f.spinup_steps()) / f.steps_per_block();
    Eigen::Vector3d expected = recs[static_cast<std::size_t>(f.spinup_steps() - 1)].loads.force_world_N;
    if (block > 0) {
      expected.setZero();
      const long first = f.spinup_steps() + (block - 1) * f.steps_per_block();
      for (long k = first; k < first + f.steps_per_block(); ++k) {
        expected += recs[static_cast<std::size_t>(k)].loads.force_world_N / f.steps_per_block();
      }
    }
    INFO("flow step " << n);
    CHECK((recs[static_cast<std::size_t>(n)].applied.force_world_N - expected).norm() <= 1e-12 * expected.norm());
  }
  CHECK(recs.back().loads.force_world_N.norm() > 0.0);
}

TEST_CASE("a restart from a checkpoint reproduces the flight bit for bit", "[cfd][coupled][restart]") {
  const Setup s(grid::AeroMode::disk, "coupled_restart");
  const fsi::CfdSettings settings = disk_settings();
  const long at = 20, steps = 26;  // the checkpoint after the release, inside a control interval
  const std::filesystem::path file = s.dir / fsi::checkpoint_name(at);
  const fsi::RunInputs inputs{{{"cfd.courant", "0.5"}}, {{"cells", "1234"}}};

  fsi::CoupledFlight whole = s.flight(settings);
  while (whole.steps_done() < steps) {
    (void)whole.step();
    if (whole.steps_done() == at) fsi::write_checkpoint(file, fsi::Checkpoint{inputs, whole.records(), whole.flow_state()});
  }
  REQUIRE(std::filesystem::exists(file));
  REQUIRE_FALSE(std::filesystem::exists(file.string() + ".tmp"));

  const fsi::Checkpoint cp = fsi::read_checkpoint(file);
  CHECK(cp.inputs.case_keys == inputs.case_keys);
  CHECK(cp.inputs.derived == inputs.derived);
  REQUIRE(cp.records.size() == static_cast<std::size_t>(at));
  fsi::CoupledFlight resumed = s.flight(settings);
  for (const fsi::FlowStepRecord& r : cp.records) resumed.replay(r);
  resumed.set_flow_state(cp.q);
  while (resumed.steps_done() < steps) (void)resumed.step();

  REQUIRE(resumed.history().size() == whole.history().size());
  for (std::size_t i = 0; i < whole.history().size(); ++i) {
    INFO("row " << i);
    CHECK(same_rows(resumed.history()[i], whole.history()[i]));
  }
  CHECK(std::memcmp(resumed.flow_state().data(), whole.flow_state().data(),
                    sizeof(double) * static_cast<std::size_t>(whole.flow_state().size())) == 0);

  // A damaged or truncated checkpoint is refused, naming the file.
  const auto size = std::filesystem::file_size(file);
  std::filesystem::path bad = s.dir / "damaged.ckpt";
  std::filesystem::copy_file(file, bad, std::filesystem::copy_options::overwrite_existing);
  {
    std::fstream io(bad, std::ios::in | std::ios::out | std::ios::binary);
    io.seekp(static_cast<std::streamoff>(size / 2));
    io.put('\x7f');
  }
  CHECK_THROWS_WITH(fsi::read_checkpoint(bad), Catch::Contains("damaged.ckpt") && Catch::Contains("checksum"));
  std::filesystem::resize_file(bad, size / 3);
  CHECK_THROWS_AS(fsi::read_checkpoint(bad), fsi::CheckpointError);
  CHECK(fsi::latest_checkpoint(s.dir) == file);
}

TEST_CASE("a blades-mode flight turns its rotors through the spin-up and flies", "[cfd][coupled][blades]") {
  const Setup s(grid::AeroMode::blades, "coupled_blades");
  fsi::CfdSettings settings;
  settings.spinup_s = 0.004;
  fsi::CoupledFlight f = s.flight(settings);
  INFO("flow step " << f.flow_dt_s() << " s, " << f.steps_per_block() << " per interval, spin-up " << f.spinup_steps()
                    << " steps, " << f.cells() << " cells");
  REQUIRE(f.steps_per_block() >= 2);
  const long steps = f.spinup_steps() + 2 * f.steps_per_block();
  while (f.steps_done() < steps) {
    const fsi::FlowStepRecord& r = f.step();
    REQUIRE(std::isfinite(r.final_residual));
  }
  REQUIRE(f.flow_state().allFinite());
  CHECK(f.released());
  // The rotors turned through the spin-up by its exact integral, w0 T / 2, and on at w0-ish.
  const double ramp_turn = 0.5 * s.prepared.hover_omega_radps * static_cast<double>(f.spinup_steps()) * f.flow_dt_s();
  const auto pose = f.pose();
  CHECK(std::abs(pose.rotor_angle_rad[0]) > ramp_turn);
  // Rotor senses: 1 counter-clockwise seen from above (positive about +y), 2 clockwise.
  CHECK(pose.rotor_angle_rad[0] > 0.0);
  CHECK(pose.rotor_angle_rad[1] < 0.0);
  // The blades carry load: the pressure on the walls lifts the aircraft.
  CHECK(f.records().back().loads.force_world_N.y() > 0.0);
}

TEST_CASE("sub-iterations repeat a step from the committed state with relaxed loads", "[cfd][coupled]") {
  const Setup s(grid::AeroMode::disk, "coupled_sub");
  fsi::CfdSettings settings = disk_settings();
  settings.courant = 0.5;  // one control interval per flow step: sub-iterations need whole intervals
  settings.spinup_s = 0.004;
  settings.sub_iterations = 3;
  settings.relaxation = 0.5;
  fsi::CoupledFlight f = s.flight(settings);
  REQUIRE(f.intervals_per_block() == 1);
  REQUIRE(f.steps_per_block() == 1);
  while (f.steps_done() < f.spinup_steps() + 3) (void)f.step();
  REQUIRE(f.flow_state().allFinite());
  const auto& recs = f.records();
  for (long n = f.spinup_steps(); n < f.steps_done(); ++n) {
    const fsi::FlowStepRecord& r = recs[static_cast<std::size_t>(n)];
    INFO("flow step " << n);
    CHECK(r.sub_iterations == 3);
    CHECK(std::isfinite(r.load_change));
    // The last pass held the loads relaxed twice towards the flow's, not those of the step before.
    CHECK(r.applied.force_world_N != recs[static_cast<std::size_t>(n) - 1].loads.force_world_N);
  }
  // The flight went on from the committed state: one row per control interval, no repeats.
  CHECK(f.history().size() == static_cast<std::size_t>(f.steps_done()));

  // The same steps without sub-iterations differ, and only after the release.
  settings.sub_iterations = 1;
  fsi::CoupledFlight g = s.flight(settings);
  while (g.steps_done() < f.steps_done()) (void)g.step();
  CHECK(g.records()[static_cast<std::size_t>(f.spinup_steps()) - 1].loads.force_world_N ==
        recs[static_cast<std::size_t>(f.spinup_steps()) - 1].loads.force_world_N);
  CHECK(g.records().back().applied.force_world_N != recs.back().applied.force_world_N);
}
