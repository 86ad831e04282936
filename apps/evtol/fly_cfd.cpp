// evtol fly --aero disk|blades: the paper's virtual flight test with the flow solved around the
// aircraft (libfsi/include/fsi/coupled_flight.hpp). Writes what model mode writes (history.csv with
// the CFD columns added, summary.json, figures/) and flow_steps.csv (one row per flow step),
// flow/ (the flow field as a ParaView series), grid/ (when the grid is made for the run);
// checkpoints go to their own folder, which outlives a failed run.
#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cmath>
#include <fstream>
#include <optional>
#include <utility>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "case_file.hpp"
#include "case_layout.hpp"
#include "fsi/aircraft_tree.hpp"
#include "fsi/checkpoint.hpp"
#include "fsi/coupled_flight.hpp"
#include "flight_flow_series.hpp"
#include "restart_inputs.hpp"
#include "commands.hpp"
#include "display_check.hpp"
#include "embedded_cases.hpp"
#include "flight_case_reader.hpp"
#include "flow_output.hpp"
#include "flow_picture.hpp"
#include "fly_outputs.hpp"
#include "grid/aircraft_grid.hpp"
#include "grid/grid_presets.hpp"
#include "mgfv/flow_error.hpp"
#include "common/clock.hpp"

namespace evtol::app {
namespace {


std::filesystem::path grid_folder(const std::filesystem::path& given) {
  return std::filesystem::exists(given / "grid" / "outer.msh") ? given / "grid" : given;
}

std::vector<flight::FlightSample> samples(const std::vector<fsi::CoupledRow>& rows, bool released_only) {
  std::vector<flight::FlightSample> s;
  for (const fsi::CoupledRow& r : rows) {
    if (!released_only || r.released) s.push_back(r.sample);
  }
  return s;
}

void write_flow_steps(const fsi::CoupledFlight& f, const std::vector<double>& wall, const std::filesystem::path& path) {
  fmt::memory_buffer b;
  fmt::format_to(std::back_inserter(b),
                 "step,t_end_s,released,inner_iterations,residual_evaluations,first_residual,final_residual,inner_stop,sub_iterations,"
                 "load_change,wall_force_x_N,wall_force_y_N,wall_force_z_N,wall_torque_x_Nm,wall_torque_y_Nm,"
                 "wall_torque_z_Nm,ground_footprint_m,max_ground_wind_mps,wall_time_s\n");
  const auto& recs = f.records();
  for (std::size_t n = 0; n < recs.size(); ++n) {
    const fsi::FlowStepRecord& r = recs[n];
    const double t = (static_cast<double>(n + 1) - static_cast<double>(f.spinup_steps())) * f.flow_dt_s();
    fmt::format_to(std::back_inserter(b), "{},{:.6f},{},{},{},{:.6e},{:.6e},{},{},{:.4e},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.6g},{:.6g},{:.4f}\n",
                   n + 1, t, static_cast<long>(n) >= f.spinup_steps() ? 1 : 0, r.inner_iterations,
                   r.residual_evaluations, r.first_residual, r.final_residual, evtol::mgfv::to_string(static_cast<evtol::mgfv::InnerStop>(r.inner_stop)), r.sub_iterations,
                   r.load_change, r.loads.force_world_N.x(), r.loads.force_world_N.y(), r.loads.force_world_N.z(),
                   r.loads.torque_body_Nm.x(), r.loads.torque_body_Nm.y(), r.loads.torque_body_Nm.z(), r.footprint_m,
                   r.max_ground_wind_mps, n < wall.size() ? wall[n] : 0.0);
  }
  std::ofstream out(path, std::ios::binary);
  out.write(b.data(), static_cast<std::streamsize>(b.size()));
  out.flush();  // a write that fails may only show when the buffer goes to disk
  if (!out) throw std::runtime_error("could not write " + path.string());
}

// The steady footprint: the median once the aircraft has reached its target (the paper's
// "steady at 12 m"), none before.
std::optional<double> steady_footprint(const std::vector<fsi::CoupledRow>& rows, const flight::FlightSummary& s) {
  if (!s.time_to_target_s) return std::nullopt;
  std::vector<double> v;
  for (const fsi::CoupledRow& r : rows) {
    if (r.released && r.sample.t_s >= *s.time_to_target_s) v.push_back(r.footprint_m);
  }
  if (v.empty()) return std::nullopt;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

double max_footprint(const std::vector<fsi::FlowStepRecord>& records) {
  double x = 0.0;
  for (const fsi::FlowStepRecord& r : records) x = std::max(x, r.footprint_m);
  return x;
}

struct RunRecord {
  std::string status = "completed", message;
  double wall_time_s = 0.0;
  long restarted_from = 0;
  std::optional<std::filesystem::path> last_checkpoint;
  int flow_files = 0;
  std::filesystem::path grid_dir;
};

// The simulated time this run solved the flow for, from its restart on.
double flown_s(const fsi::CoupledFlight& f, const RunRecord& run) {
  return static_cast<double>(f.steps_done() - run.restarted_from) * f.flow_dt_s();
}

// Wall seconds per simulated second of what this run solved; none for a restart to the
// checkpoint's own end, which solves no step.
std::optional<double> wall_per_simulated_s(const fsi::CoupledFlight& f, const RunRecord& run) {
  const double flown = flown_s(f, run);
  if (!(flown > 0.0)) return std::nullopt;
  return run.wall_time_s / flown;
}

// The inner loop over the flow steps: how many iterations and residual evaluations it took and
// how the steps ended.
ordered_json inner_json(const fsi::CoupledFlight& f) {
  long long iterations = 0, evaluations = 0;
  int max_iterations = 0, capped = 0, floored = 0;
  double worst_drop = 0.0, worst_final = 0.0;
  // A step that the floor ends may have dropped little (or, starting below it, not at all): the
  // steps that tell how far the loop fell short are those that hit the cap.
  std::optional<double> worst_capped_drop;
  for (const fsi::FlowStepRecord& r : f.records()) {
    iterations += r.inner_iterations;
    evaluations += r.residual_evaluations;
    max_iterations = std::max(max_iterations, r.inner_iterations);
    worst_final = std::max(worst_final, r.final_residual);
    floored += r.inner_stop == static_cast<int>(evtol::mgfv::InnerStop::absolute_floor) ? 1 : 0;
    const double drop = r.first_residual > 0.0 ? r.final_residual / r.first_residual : 0.0;
    worst_drop = std::max(worst_drop, drop);
    if (r.inner_stop == static_cast<int>(evtol::mgfv::InnerStop::iteration_cap)) {
      ++capped;
      worst_capped_drop = std::max(worst_capped_drop.value_or(0.0), drop);
    }
  }
  const auto steps = static_cast<double>(std::max<std::size_t>(1, f.records().size()));
  ordered_json j;
  j["mean_iterations"] = static_cast<double>(iterations) / steps;
  j["max_iterations"] = max_iterations;
  j["scheme"] = evtol::mgfv::to_string(f.settings().inner.scheme);
  j["mean_residual_evaluations"] = static_cast<double>(evaluations) / steps;
  j["steps_at_iteration_cap"] = capped;
  j["steps_at_absolute_floor"] = floored;
  j["worst_residual_drop"] = worst_drop;
  j["worst_residual_drop_at_iteration_cap"] = or_null(worst_capped_drop);
  j["worst_final_residual"] = worst_final;
  return j;
}

void write_cfd_summary(const std::string& name, const std::string& aero, const fsi::CoupledFlight& f,
                       const flight::FlightSummary& s, const flight::PreparedFlight& p, const RunRecord& run,
                       const std::filesystem::path& path) {
  ordered_json j = flight_summary_json(name, aero, s, p, run.wall_time_s);
  j["status"] = run.status;
  if (!run.message.empty()) j["message"] = run.message;
  j["cells"] = f.cells();
  j["flow_dt_s"] = f.flow_dt_s();
  j["control_intervals_per_flow_step"] = f.intervals_per_block();
  j["flow_steps_per_control_interval"] = f.steps_per_block();
  j["spinup_steps"] = f.spinup_steps();
  j["spinup_s"] = static_cast<double>(f.spinup_steps()) * f.flow_dt_s();
  j["flow_steps"] = f.steps_done();
  j["flow_steps_planned"] = f.total_steps();
  j["restarted_from_step"] = run.restarted_from;
  j["simulated_s"] = static_cast<double>(f.steps_done()) * f.flow_dt_s();
  // The cost of what this run flew: a restarted run replays its first steps from the checkpoint's
  // records without solving the flow, so they do not count.
  j["simulated_s_this_run"] = flown_s(f, run);
  j["wall_time_s_per_simulated_s"] = or_null(wall_per_simulated_s(f, run));
  j["inner"] = inner_json(f);
  j["ground_footprint_speed_mps"] = f.settings().footprint_speed_mps;
  j["ground_footprint_max_m"] = max_footprint(f.records());
  j["ground_footprint_steady_m"] = or_null(steady_footprint(f.history(), s));
  j["flow_files"] = run.flow_files;
  j["grid"] = run.grid_dir.string();
  j["last_checkpoint"] = run.last_checkpoint ? ordered_json(run.last_checkpoint->string()) : ordered_json(nullptr);
  write_json(path, j);
}

// The flow field of the current pose in SI (one multiblock file per saved step, a block per
// domain) and the pictures of it.
class FlowSeries {
 public:
  FlowSeries(const fsi::CoupledFlight& f, bool drawing) : series_(f), drawing_(drawing) {}
  void write(const OutputDir& out, const fsi::CoupledFlight& f) { series_.write(out, f); }
  void finish(const OutputDir& out) const { series_.finish(out); }
  // The paper's Figs. 10-12 for the current state: figures/flow_<label>_iso.png (|u| = 10 m/s)
  // and figures/flow_<label>_slice.png (the speed through the front port pair's axis).
  void pictures(const OutputDir& out, const fsi::CoupledFlight& f, const std::string& label) {
    if (!drawing_) return;
    const Eigen::Matrix3Xd x = series_.update(f);
    const double t = f.time_s();
    // The aircraft's walls at the pose, one list per wall tag, in one pass over the faces.
    const evtol::mgfv::SolverTopology& topo = f.flow().grid().topology;
    std::vector<grid::TaggedTriangles> walls;
    std::vector<int> wall_of(f.flow().grid().tag_names.size(), -1);
    for (const std::int32_t tag : f.wall_tags()) {
      wall_of[static_cast<std::size_t>(tag)] = static_cast<int>(walls.size());
      walls.push_back({f.flow().grid().tag_names[static_cast<std::size_t>(tag)], {}});
    }
    for (std::int32_t face = 0; face < topo.faces(); ++face) {
      const std::int32_t tag = topo.boundary_tag[static_cast<std::size_t>(face)];
      if (tag < 0 || wall_of[static_cast<std::size_t>(tag)] < 0) continue;
      auto& tris = walls[static_cast<std::size_t>(wall_of[static_cast<std::size_t>(tag)])].triangles;
      for (std::int32_t k = topo.tri_offset[static_cast<std::size_t>(face)];
           k < topo.tri_offset[static_cast<std::size_t>(face) + 1]; ++k) {
        const auto& tri = topo.tris[static_cast<std::size_t>(k)];
        tris.push_back({x.col(tri[0]), x.col(tri[1]), x.col(tri[2])});
      }
    }
    const fsi::AircraftPose pose = f.pose();
    FlowPictureView view;
    view.aircraft_centre = pose.centre_of_mass_m;
    view.aircraft_size_m = f.layout().geometry.envelope_m.maxCoeff();
    view.pair_axis_point = pose.centre_of_mass_m + pose.attitude * (f.layout().props[4].centre - f.layout().centre_of_mass);
    view.speed_mps = f.settings().footprint_speed_mps;
    view.title = fmt::format("t = {:.3f} s: |u| = {:g} m/s", t, view.speed_mps);
    write_isosurface_png(series_.grid(), walls, view, out.file("figures/flow_" + label + "_iso.png"));
    view.title = fmt::format("t = {:.3f} s: speed through the coaxial pair 5-6, 0 to {:g} m/s", t,
                             view.slice_max_speed_mps);
    write_pair_slice_png(series_.grid(), walls, view, out.file("figures/flow_" + label + "_slice.png"));
    ++pictures_;
  }
  [[nodiscard]] int pictures_written() const { return pictures_; }
  [[nodiscard]] int files() const { return series_.files(); }
  [[nodiscard]] int last_step() const { return series_.last_step(); }

 private:
  app::FlightFlowSeries series_;
  bool drawing_;
  int pictures_ = 0;
};

// A fault for the tests of what a killed run leaves (docs/checkpoints.md): with
// EVTOL_KILL_DURING_CHECKPOINT=K in the environment, the run kills itself with SIGKILL in the
// middle of writing its K-th checkpoint, as a power cut or the scheduler would.
class KillDuringCheckpoint {
 public:
  KillDuringCheckpoint() {
    if (const char* v = std::getenv("EVTOL_KILL_DURING_CHECKPOINT")) at_ = std::atol(v);
  }
  fsi::WriteProgress hook() {
    if (at_ <= 0 || ++written_ != at_) return {};
    return [](std::size_t, std::size_t) { std::raise(SIGKILL); };
  }

 private:
  long at_ = 0, written_ = 0;
};

// When the paper shows the flow (Figs. 10-12): t = 0.72 s and 1.76 s of the climb, and one
// second into the yaw.
struct PictureTimes {
  std::vector<std::pair<double, std::string>> at{{0.72, "t0.72"}, {1.76, "t1.76"}};
  bool yaw_done = false;
};

}  // namespace

int run_fly_cfd(const FlyOptions& options) {
  const auto start = Clock::now();
  if (options.case_paths.size() > 1) {
    throw CaseError(fmt::format("--aero {} flies one case at a time ({} given)", options.aero, options.case_paths.size()));
  }
  const auto mode = grid::parse_aero_mode(options.aero);
  const auto preset = grid::parse_preset(options.preset);
  if (!mode) throw CaseError(fmt::format("--aero {}: expected model, disk or blades", options.aero));
  if (!preset) throw CaseError(fmt::format("--preset {}: expected tiny, coarse or paper", options.preset));
  CaseFile c = options.case_paths.empty()
                   ? CaseFile::from_string(default_flight_case, "embedded default case alt12.toml")
                   : CaseFile::from_file(options.case_paths.front());
  c.apply_overrides(options.overrides);
  const MeshCase m = read_mesh_case(c);
  const std::string name = options.case_paths.empty() ? "alt12" : options.case_paths.front().stem().string();
  flight::PreparedFlight prepared = [&] {
    try {
      return flight::prepare(m.flight);
    } catch (const evtol::control::TuningError& e) {
      throw CaseError(fmt::format("{}: the PD tuning cannot meet the [tune] requests: {}", c.source(), e.what()));
    }
  }();
  const grid::GridLayout layout = case_layout(m, c.source());
  const FigureDisplay display = open_figure_display("fly", options.figures);

  OutputDir out(options.out_dir);
  RunRecord run;
  std::filesystem::path grid_dir;
  if (options.grid_dir) {
    grid_dir = grid_folder(*options.grid_dir);
    run.grid_dir = grid_dir;
    spdlog::info("grid: {}", grid_dir.string());
  } else {
    grid_dir = out.file("grid/outer.msh").parent_path();
    run.grid_dir = out.final_path() / "grid";
    spdlog::info("making the {} grid ({} preset) ...", options.aero, options.preset);
    grid::GridBuildOptions build;
    build.progress = [](const std::string& line) { spdlog::debug("{}", line); };
    (void)grid::build_grid(layout, grid::preset_sizes(*preset), *mode, grid_dir, build);
  }
  fsi::CoupledFlight f = [&] {
    try {
      return fsi::CoupledFlight(m.flight, prepared, layout, fsi::aircraft_tree(grid_dir, layout), *mode,
                                m.cfd.settings);
    } catch (const std::invalid_argument& e) {
      throw CaseError(fmt::format("{}: {}", c.source(), e.what()));
    }
  }();
  spdlog::info("{}: {} cells; flow step {:.4g} s ({} control interval(s) per step, {} step(s) per interval); "
               "spin-up {} steps ({:.3f} s), {} flow steps in all",
               name, f.cells(), f.flow_dt_s(), f.intervals_per_block(), f.steps_per_block(), f.spinup_steps(),
               static_cast<double>(f.spinup_steps()) * f.flow_dt_s(), f.total_steps());

  const fsi::RunInputs inputs = app::run_inputs(c.resolved(), f, prepared);
  const std::filesystem::path checkpoints =
      options.checkpoint_dir ? *options.checkpoint_dir
                             : std::filesystem::path(out.final_path().string() + ".checkpoints");
  if (options.restart) {
    std::filesystem::path file = *options.restart;
    if (std::filesystem::is_directory(file)) {
      const auto latest = fsi::latest_checkpoint(file);
      if (!latest) throw CaseError(fmt::format("--restart {}: the folder holds no checkpoint", file.string()));
      file = *latest;
    }
    fsi::Checkpoint cp;
    try {
      cp = fsi::read_checkpoint(file);
    } catch (const fsi::CheckpointError& e) {
      throw CaseError(fmt::format("--restart: {}", e.what()));
    }
    app::check_restart_inputs(file, cp.inputs, inputs);
    if (static_cast<long>(cp.records.size()) > f.total_steps()) {
      throw CaseError(fmt::format("--restart {}: {} steps, more than the run's {}", file.string(), cp.records.size(),
                                  f.total_steps()));
    }
    for (const fsi::FlowStepRecord& r : cp.records) f.replay(r);
    f.set_flow_state(cp.q);
    run.restarted_from = f.steps_done();
    run.last_checkpoint = file;
    spdlog::info("restarted from {} after {} flow steps (t = {:.4f} s)", file.string(), f.steps_done(), f.time_s());
  }

  FlowSeries series(f, display.drawing());
  KillDuringCheckpoint kill_point;
  PictureTimes pictures;
  std::optional<double> yaw_start;
  std::vector<double> wall(static_cast<std::size_t>(f.steps_done()), 0.0);
  const int every = m.cfd.output_every;
  auto last_print = Clock::now();
  bool printed = false;
  try {
    while (f.steps_done() < f.total_steps()) {
      const auto t0 = Clock::now();
      const fsi::FlowStepRecord& r = f.step();
      wall.push_back(seconds_since(t0));
      const long n = f.steps_done();
      if (every > 0 && n % every == 0) series.write(out, f);
      if (!f.history().empty() && f.history().back().sample.yawing && !yaw_start) yaw_start = f.history().back().sample.t_s;
      while (!pictures.at.empty() && f.time_s() >= pictures.at.front().first) {
        series.pictures(out, f, pictures.at.front().second);
        pictures.at.erase(pictures.at.begin());
      }
      if (yaw_start && !pictures.yaw_done && f.time_s() >= *yaw_start + 1.0) {
        series.pictures(out, f, "yaw");
        pictures.yaw_done = true;
      }
      if (m.cfd.checkpoint_every > 0 && n % m.cfd.checkpoint_every == 0) {
        const std::filesystem::path file = checkpoints / fsi::checkpoint_name(n);
        fsi::write_checkpoint(file, fsi::Checkpoint{inputs, f.records(), f.flow_state()}, kill_point.hook());
        run.last_checkpoint = file;
      }
      if (seconds_since(last_print) > 2.0 || n == f.total_steps()) {
        const double elapsed = seconds_since(start);
        const double per_step = elapsed / static_cast<double>(n - run.restarted_from);
        fmt::print(stderr, "\r  {}: step {}/{} t = {:7.3f} s, {} inner its (res {:.1e} -> {:.1e}), footprint {:5.2f} m, "
                           "{:.0f} s elapsed, {:.0f} s to go   ",
                   name, n, f.total_steps(), f.time_s(), r.inner_iterations, r.first_residual, r.final_residual,
                   r.footprint_m, elapsed, per_step * static_cast<double>(f.total_steps() - n));
        last_print = Clock::now();
        printed = true;
      }
    }
  } catch (const evtol::mgfv::FlowError& e) {
    run.status = "diverged";
    // libmgfv speaks in solver units; say where that is in the grid and in metres too.
    const int domain = f.flow().grid().domain_of_cell(e.cell());
    const Eigen::Vector3d x = f.flow().op().geometry().cell_centre.col(e.cell()) * f.settings().units.length_m;
    run.message = fmt::format("flow step {} (t = {:.4f} s): {} (domain '{}', at ({:.3f}, {:.3f}, {:.3f}) m); last good "
                              "checkpoint: {}",
                              f.steps_done() + 1, f.time_s(), e.what(), f.flow().tree().domain(domain).name, x.x(),
                              x.y(), x.z(), run.last_checkpoint ? run.last_checkpoint->string() : std::string("none"));
  } catch (const std::exception& e) {
    // A checkpoint that cannot be written stops the run as it is; anything else that stops the
    // flight (a non-finite rigid state, a pose out of the middle domain's reach) is reported
    // with what was flown up to there.
    if (dynamic_cast<const fsi::CheckpointError*>(&e) != nullptr) throw;
    run.status = "failed";
    run.message = fmt::format("flow step {} (t = {:.4f} s): {}; last good checkpoint: {}", f.steps_done() + 1,
                              f.time_s(), e.what(),
                              run.last_checkpoint ? run.last_checkpoint->string() : std::string("none"));
  }
  if (printed) fmt::print(stderr, "\n");
  if (run.status == "completed" && series.last_step() != static_cast<int>(f.steps_done())) series.write(out, f);
  if (run.status == "completed") series.pictures(out, f, "end");
  series.finish(out);
  run.flow_files = series.files();
  run.wall_time_s = seconds_since(start);

  const std::vector<flight::FlightSample> all = samples(f.history(), false), flown = samples(f.history(), true);
  const flight::FlightSummary summary =
      flown.empty() ? flight::FlightSummary{}
                    : flight::summarize(flown, {m.flight.targets.max_climb_speed_mps, m.flight.targets.yaw_rate_radps,
                                                m.flight.targets.yaw_start_distance_m, prepared.hover_omega_radps});
  const auto& rows = f.history();
  write_history(all, m.flight.start_clearance_m, out.file("history.csv"),
                HistoryColumns{",released,ground_footprint_m,max_ground_wind_mps",
                               [&](fmt::memory_buffer& b, std::size_t i) {
                                 fmt::format_to(std::back_inserter(b), ",{},{:.6g},{:.6g}", rows[i].released ? 1 : 0,
                                                rows[i].footprint_m, rows[i].max_ground_wind_mps);
                               }});
  write_flow_steps(f, wall, out.file("flow_steps.csv"));
  write_cfd_summary(name, options.aero, f, summary, prepared, run, out.file("summary.json"));
  if (display.drawing()) write_figures({NamedHistory{name, &all}}, out);
  out.commit();
  const std::optional<double> rate = wall_per_simulated_s(f, run);
  fmt::print("\n{} ({}): {} of {} flow steps, {} cells, {:.1f} s of wall time for {:.3f} simulated s ({})\n", name,
             options.aero, f.steps_done(), f.total_steps(), f.cells(), run.wall_time_s, flown_s(f, run),
             rate ? fmt::format("{:.0f} s per simulated second", *rate) : std::string("no flow step solved in this run"));
  fmt::print("  reached altitude {:.3f} m, max ground footprint {:.2f} m\n", summary.max_altitude_m,
             max_footprint(f.records()));
  fmt::print("wrote {} (history.csv, flow_steps.csv, summary.json{}, flow/{})\n", out.final_path().string(),
             display.drawing() ? ", figures/" : "", options.grid_dir ? "" : ", grid/");
  if (run.status != "completed") {
    fmt::print(stderr, "error: the flow {}: {}\n", run.status, run.message);
    return failure;
  }
  return ok;
}

}  // namespace evtol::app
