// The paper's takeoff, climb to 12 m and yaw at pi rad/s from the libraries: the SD-03-like
// aircraft and its mass model (evtol::flight on evtol::rigid), the PD controller tuned by the
// paper's procedure and the mixing (evtol::control), and the loads of the propeller law (default)
// or, with --disk, of the air: eight actuator disks in the compressible flow on the tiny
// sliding-mesh grid (evtol::grid meshes it with gmsh, evtol::fsi couples flow and flight).
//
//   example_takeoff_yaw [--disk] [end_time_s]     (default 14 s; with --disk 0.1 s after the spin-up)
//
// It checks what it shows and exits 1 otherwise: the model flight reaches the target with less
// than 0.3 m of overshoot and yaws at pi rad/s within 2 %; the disk flight carries the aircraft
// after its release (it climbs) with rotor speeds within the limits.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <string>

#include "flight/flight_case.hpp"
#include "flight/flight_sim.hpp"
#include "flight/flight_summary.hpp"
#include "fsi/aircraft_tree.hpp"
#include "fsi/coupled_flight.hpp"
#include "grid/aircraft_grid.hpp"
#include "grid/grid_presets.hpp"

namespace {

// The paper's case with the library's defaults (400 kg, A and B of the propeller law, a 2 ms
// control interval, the targets of Eq. 6, the yaw from 1 m below 12 m) and PD gains tuned on
// the linear plants for a 2 % settling time per channel (seconds) of a step (m/s, rad/s).
evtol::flight::FlightCase paper_case(double end_time_s) {
  evtol::flight::FlightCase c;
  c.gains = evtol::flight::GainSource::tuned;
  c.tune = {{{0.4, 1.0}, {0.5, 0.1745}, {6.0, std::numbers::pi}, {0.5, 0.1745}}};  // throttle, aileron, rudder, elevator
  c.target_altitude_m = 12.0;
  c.end_time_s = end_time_s;
  return c;
}

int fly_model(const evtol::flight::FlightCase& c) {
  const evtol::flight::PreparedFlight p = evtol::flight::prepare(c);
  const evtol::flight::PropellerLawModel aero(p.mass.layout, c.law, c.drag);
  auto schedule = evtol::flight::scenario_schedule(c);
  const auto history = evtol::flight::simulate(p.airframe, p.settings, aero, schedule);
  const evtol::flight::FlightSummary s = evtol::flight::summarize(
      history, {c.targets.max_climb_speed_mps, c.targets.yaw_rate_radps, c.targets.yaw_start_distance_m, p.hover_omega_radps});
  std::printf("model: %.0f kg on %d rotors, hover at %.2f rad/s\n", c.mass_kg, p.mass.layout.count(), p.hover_omega_radps);
  std::printf("  %.2f m reached at %.2f s (overshoot %.3f m), yaw from %.2f s, %.4f rad/s at %.1f s\n",
              s.max_altitude_m, s.time_to_target_s.value_or(-1.0), s.altitude_overshoot_m, s.yaw_start_s.value_or(-1.0),
              s.final_yaw_rate_radps, history.back().t_s);
  const bool ok = s.time_to_target_s && s.altitude_overshoot_m < 0.3 &&
                  std::abs(s.final_yaw_rate_radps - std::numbers::pi) < 0.02 * std::numbers::pi;
  if (!ok) std::fprintf(stderr, "model: the target altitude or the yaw rate was not reached\n");
  return ok ? 0 : 1;
}

int fly_disk(const evtol::flight::FlightCase& c) {
  const evtol::flight::PreparedFlight p = evtol::flight::prepare(c);
  // The eleven domains placed around the aircraft (paper Table 2), meshed at the tiny preset.
  const double a_max = c.g * (c.max_speed_ratio * c.max_speed_ratio - 1.0);
  const evtol::grid::GridLayout layout = evtol::grid::make_grid_layout(
      c.geometry, p.mass.centre_of_mass_m.y(), c.start_clearance_m, evtol::grid::GridParams{},
      evtol::grid::ClimbLimits{c.targets.max_climb_speed_mps, a_max});
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "evtol-example-takeoff-yaw-grid";
  std::filesystem::remove_all(dir);
  const evtol::grid::GridBuild grid = evtol::grid::build_grid(
      layout, evtol::grid::preset_sizes(evtol::grid::Preset::tiny), evtol::grid::AeroMode::disk, dir, {});
  std::printf("disk: the tiny grid, %zu domains in %s\n", grid.domains.size(), dir.string().c_str());

  // Still air; the aircraft is held while the rotors spin up, then released to the controller.
  evtol::fsi::CfdSettings settings;
  evtol::fsi::CoupledFlight f(c, p, layout, evtol::fsi::aircraft_tree(dir, layout), evtol::grid::AeroMode::disk, settings);
  std::printf("  %d cells, flow step %.4f s, %ld spin-up steps, %ld flow steps in all\n", f.cells(), f.flow_dt_s(),
              f.spinup_steps(), f.total_steps());
  while (f.steps_done() < f.total_steps()) {
    const evtol::fsi::FlowStepRecord& r = f.step();
    if (f.steps_done() % 25 == 0 || f.steps_done() == f.total_steps())
      std::printf("  step %5ld  t = %7.3f s  altitude %.4f m  %2d inner iterations\n", f.steps_done(), f.time_s(),
                  f.history().back().sample.state.position.y(), r.inner_iterations);
  }
  const evtol::flight::FlightSample& last = f.history().back().sample;
  bool speeds_ok = true;
  for (double w : last.omega_radps) speeds_ok = speeds_ok && w >= p.limits.min_radps && w <= p.limits.max_radps;
  const bool ok = f.released() && last.state.velocity.y() > 0.0 && speeds_ok;
  std::printf("  climbing at %.4f m/s at t = %.3f s\n", last.state.velocity.y(), last.t_s);
  std::filesystem::remove_all(dir);
  if (!ok) std::fprintf(stderr, "disk: the aircraft does not climb after its release, or a rotor left its limits\n");
  return ok ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // the disk flight's progress as it goes, also into a file
  bool disk = false;
  double end_time_s = -1.0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--disk") {
      disk = true;
    } else {
      try {
        end_time_s = std::stod(a);
      } catch (const std::exception&) {
        std::fprintf(stderr, "usage: %s [--disk] [end_time_s]\n", argv[0]);
        return 2;
      }
    }
  }
  if (end_time_s <= 0.0) end_time_s = disk ? 0.1 : 14.0;
  try {
    return disk ? fly_disk(paper_case(end_time_s)) : fly_model(paper_case(end_time_s));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}
