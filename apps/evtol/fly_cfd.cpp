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
                 "step,t_end_s,released,inner_iterations,residual_evaluations,first_residual,final_residual,inner_stop,hlle_faces,sub_iterations,"
                 "load_change,wall_force_x_N,wall_force_y_N,wall_force_z_N,wall_torque_x_Nm,wall_torque_y_Nm,"
                 "wall_torque_z_Nm,ground_footprint_m,max_ground_wind_mps,wall_time_s\n");
  const auto& recs = f.records();
  for (std::size_t n = 0; n < recs.size(); ++n) {
    const fsi::FlowStepRecord& r = recs[n];
    const double t = (static_cast<double>(n + 1) - static_cast<double>(f.spinup_steps())) * f.flow_dt_s();
    fmt::format_to(std::back_inserter(b), "{},{:.6f},{},{},{},{:.6e},{:.6e},{},{},{},{:.4e},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.6g},{:.6g},{:.4f}\n",
                   n + 1, t, static_cast<long>(n) >= f.spinup_steps() ? 1 : 0, r.inner_iterations,
                   r.residual_evaluations, r.first_residual, r.final_residual, evtol::mgfv::to_string(static_cast<evtol::mgfv::InnerStop>(r.inner_stop)),
                   r.hlle_faces, r.sub_iterations,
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

// The flow steps that ended at the inner iteration cap over all flow steps (0 without a step).
double capped_fraction(const std::vector<fsi::FlowStepRecord>& records) {
  if (records.empty()) return 0.0;
  const auto capped = std::count_if(records.begin(), records.end(), [](const fsi::FlowStepRecord& r) {
    return r.inner_stop == static_cast<int>(evtol::mgfv::InnerStop::iteration_cap);
  });
  return static_cast<double>(capped) / static_cast<double>(records.size());
}

// The faces whose flux came from HLLE (the positivity fallback): over all flow steps and in one
// step at most.
ordered_json hlle_json(const std::vector<fsi::FlowStepRecord>& records) {
  long long total = 0;
  int most = 0;
  for (const fsi::FlowStepRecord& r : records) {
    total += r.hlle_faces;
    most = std::max(most, r.hlle_faces);
  }
  return {{"total", total}, {"max_per_step", most}};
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
  // A run that did not converge says so: a step at the cap left its residual above what was asked.
  j["inner_converged"] = capped_fraction(f.records()) == 0.0;
  j["inner_capped_fraction"] = capped_fraction(f.records());
  j["hlle_faces"] = hlle_json(f.records());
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

// The case of a CFD flight and what follows from it before any file is written.
struct CfdCase {
  CaseFile c;
  MeshCase m;
  std::string name;
  grid::AeroMode mode;
  grid::Preset preset;
};

CfdCase read_cfd_case(const FlyOptions& options) {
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
  MeshCase m = read_mesh_case(c);
  std::string name = options.case_paths.empty() ? "alt12" : options.case_paths.front().stem().string();
  return CfdCase{std::move(c), std::move(m), std::move(name), *mode, *preset};
}

flight::PreparedFlight prepare_flight(const CfdCase& k) {
  try {
    return flight::prepare(k.m.flight);
  } catch (const evtol::control::TuningError& e) {
    throw CaseError(fmt::format("{}: the PD tuning cannot meet the [tune] requests: {}", k.c.source(), e.what()));
  }
}

// The grid given by --grid, or made into the output folder's grid/.
std::filesystem::path grid_of(const FlyOptions& options, const CfdCase& k, const grid::GridLayout& layout,
                              const OutputDir& out, RunRecord& run) {
  if (options.grid_dir) {
    const std::filesystem::path dir = grid_folder(*options.grid_dir);
    run.grid_dir = dir;
    spdlog::info("grid: {}", dir.string());
    return dir;
  }
  const std::filesystem::path dir = out.file("grid/outer.msh").parent_path();
  run.grid_dir = out.final_path() / "grid";
  spdlog::info("making the {} grid ({} preset) ...", options.aero, options.preset);
  grid::GridBuildOptions build;
  build.progress = [](const std::string& line) { spdlog::debug("{}", line); };
  (void)grid::build_grid(layout, grid::preset_sizes(k.preset), k.mode, dir, build);
  return dir;
}

fsi::CoupledFlight coupled_flight(const CfdCase& k, const flight::PreparedFlight& prepared, const grid::GridLayout& layout,
                                  const std::filesystem::path& grid_dir) {
  try {
    return fsi::CoupledFlight(k.m.flight, prepared, layout, fsi::aircraft_tree(grid_dir, layout), k.mode,
                              k.m.cfd.settings);
  } catch (const std::invalid_argument& e) {
    throw CaseError(fmt::format("{}: {}", k.c.source(), e.what()));
  }
}

// --restart FILE|FOLDER: the checkpoint's inputs checked against the run's, its steps replayed.
void restart(const std::filesystem::path& given, const fsi::RunInputs& inputs, fsi::CoupledFlight& f, RunRecord& run) {
  std::filesystem::path file = given;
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

// The flow steps to the end, with what each leaves behind: the saved flow fields, the pictures
// at the paper's times, the checkpoints and a progress line. A flow that turns unphysical or a
// flight that fails ends the loop with the run's status and message set, what was flown kept.
class StepLoop {
 public:
  StepLoop(fsi::CoupledFlight& f, const CfdCase& k, const fsi::RunInputs& inputs, std::filesystem::path checkpoints,
           FlowSeries& series, RunRecord& run)
      : f_(f), k_(k), inputs_(inputs), checkpoints_(std::move(checkpoints)), series_(series), run_(run),
        wall_(static_cast<std::size_t>(f.steps_done()), 0.0) {}

  void run(const OutputDir& out, Clock::time_point start) {
    try {
      while (f_.steps_done() < f_.total_steps()) {
        const auto t0 = Clock::now();
        const fsi::FlowStepRecord& r = f_.step();
        wall_.push_back(seconds_since(t0));
        after_step(out, r, start);
      }
    } catch (const evtol::mgfv::FlowError& e) {
      run_.status = "diverged";
      // libmgfv speaks in solver units; say where that is in the grid and in metres too.
      const int domain = f_.flow().grid().domain_of_cell(e.cell());
      const Eigen::Vector3d x = f_.flow().op().geometry().cell_centre.col(e.cell()) * f_.settings().units.length_m;
      run_.message = fmt::format("flow step {} (t = {:.4f} s): {} (domain '{}', at ({:.3f}, {:.3f}, {:.3f}) m); last "
                                 "good checkpoint: {}",
                                 f_.steps_done() + 1, f_.time_s(), e.what(), f_.flow().tree().domain(domain).name,
                                 x.x(), x.y(), x.z(), last_checkpoint());
    } catch (const std::exception& e) {
      // A checkpoint that cannot be written stops the run as it is; anything else that stops the
      // flight (a non-finite rigid state, a pose out of the middle domain's reach) is reported
      // with what was flown up to there.
      if (dynamic_cast<const fsi::CheckpointError*>(&e) != nullptr) throw;
      run_.status = "failed";
      run_.message = fmt::format("flow step {} (t = {:.4f} s): {}; last good checkpoint: {}", f_.steps_done() + 1,
                                 f_.time_s(), e.what(), last_checkpoint());
    }
    if (printed_) fmt::print(stderr, "\n");
  }
  /// The wall time of each flow step (0 for those replayed from a checkpoint).
  [[nodiscard]] const std::vector<double>& wall() const { return wall_; }

 private:
  void after_step(const OutputDir& out, const fsi::FlowStepRecord& r, Clock::time_point start) {
    const long n = f_.steps_done();
    const int every = k_.m.cfd.output_every;
    if (every > 0 && n % every == 0) series_.write(out, f_);
    if (!f_.history().empty() && f_.history().back().sample.yawing && !yaw_start_) yaw_start_ = f_.history().back().sample.t_s;
    while (!pictures_.at.empty() && f_.time_s() >= pictures_.at.front().first) {
      series_.pictures(out, f_, pictures_.at.front().second);
      pictures_.at.erase(pictures_.at.begin());
    }
    if (yaw_start_ && !pictures_.yaw_done && f_.time_s() >= *yaw_start_ + 1.0) {
      series_.pictures(out, f_, "yaw");
      pictures_.yaw_done = true;
    }
    if (k_.m.cfd.checkpoint_every > 0 && n % k_.m.cfd.checkpoint_every == 0) {
      const std::filesystem::path file = checkpoints_ / fsi::checkpoint_name(n);
      fsi::write_checkpoint(file, fsi::Checkpoint{inputs_, f_.records(), f_.flow_state()}, kill_point_.hook());
      run_.last_checkpoint = file;
    }
    if (seconds_since(last_print_) > 2.0 || n == f_.total_steps()) print_progress(r, start);
  }

  void print_progress(const fsi::FlowStepRecord& r, Clock::time_point start) {
    const long n = f_.steps_done();
    const double elapsed = seconds_since(start);
    const double per_step = elapsed / static_cast<double>(n - run_.restarted_from);
    fmt::print(stderr, "\r  {}: step {}/{} t = {:7.3f} s, {} inner its (res {:.1e} -> {:.1e}), footprint {:5.2f} m, "
                       "{:.0f} s elapsed, {:.0f} s to go   ",
               k_.name, n, f_.total_steps(), f_.time_s(), r.inner_iterations, r.first_residual, r.final_residual,
               r.footprint_m, elapsed, per_step * static_cast<double>(f_.total_steps() - n));
    last_print_ = Clock::now();
    printed_ = true;
  }

  [[nodiscard]] std::string last_checkpoint() const {
    return run_.last_checkpoint ? run_.last_checkpoint->string() : std::string("none");
  }

  fsi::CoupledFlight& f_;
  const CfdCase& k_;
  const fsi::RunInputs& inputs_;
  std::filesystem::path checkpoints_;
  FlowSeries& series_;
  RunRecord& run_;
  std::vector<double> wall_;
  KillDuringCheckpoint kill_point_;
  PictureTimes pictures_;
  std::optional<double> yaw_start_;
  Clock::time_point last_print_ = Clock::now();
  bool printed_ = false;
};

// history.csv, flow_steps.csv, summary.json and the figures, from the flight as it ended.
flight::FlightSummary write_outputs(const fsi::CoupledFlight& f, const CfdCase& k, const flight::PreparedFlight& prepared,
                                    const std::vector<double>& wall, const RunRecord& run, const std::string& aero,
                                    bool drawing, const OutputDir& out) {
  const std::vector<flight::FlightSample> all = samples(f.history(), false), flown = samples(f.history(), true);
  const evtol::control::FlightTargetSettings& t = k.m.flight.targets;
  const flight::FlightSummary summary =
      flown.empty() ? flight::FlightSummary{}
                    : flight::summarize(flown, {t.max_climb_speed_mps, t.yaw_rate_radps, t.yaw_start_distance_m,
                                                prepared.hover_omega_radps});
  const auto& rows = f.history();
  write_history(all, k.m.flight.start_clearance_m, out.file("history.csv"),
                HistoryColumns{",released,ground_footprint_m,max_ground_wind_mps",
                               [&](fmt::memory_buffer& b, std::size_t i) {
                                 fmt::format_to(std::back_inserter(b), ",{},{:.6g},{:.6g}", rows[i].released ? 1 : 0,
                                                rows[i].footprint_m, rows[i].max_ground_wind_mps);
                               }});
  write_flow_steps(f, wall, out.file("flow_steps.csv"));
  write_cfd_summary(k.name, aero, f, summary, prepared, run, out.file("summary.json"));
  if (drawing) write_figures({NamedHistory{k.name, &all}}, out);
  return summary;
}

}  // namespace

int run_fly_cfd(const FlyOptions& options) {
  const auto start = Clock::now();
  const CfdCase k = read_cfd_case(options);
  const flight::PreparedFlight prepared = prepare_flight(k);
  const grid::GridLayout layout = case_layout(k.m, k.c.source());
  const FigureDisplay display = open_figure_display("fly", options.figures);

  OutputDir out(options.out_dir);
  RunRecord run;
  fsi::CoupledFlight f = coupled_flight(k, prepared, layout, grid_of(options, k, layout, out, run));
  spdlog::info("{}: {} cells; flow step {:.4g} s ({} control interval(s) per step, {} step(s) per interval); "
               "spin-up {} steps ({:.3f} s), {} flow steps in all",
               k.name, f.cells(), f.flow_dt_s(), f.intervals_per_block(), f.steps_per_block(), f.spinup_steps(),
               static_cast<double>(f.spinup_steps()) * f.flow_dt_s(), f.total_steps());
  const fsi::RunInputs inputs = app::run_inputs(k.c.resolved(), f, prepared);
  if (options.restart) restart(*options.restart, inputs, f, run);

  FlowSeries series(f, display.drawing());
  StepLoop loop(f, k, inputs,
                options.checkpoint_dir ? *options.checkpoint_dir : std::filesystem::path(out.final_path().string() + ".checkpoints"),
                series, run);
  loop.run(out, start);
  if (run.status == "completed" && series.last_step() != static_cast<int>(f.steps_done())) series.write(out, f);
  if (run.status == "completed") series.pictures(out, f, "end");
  series.finish(out);
  run.flow_files = series.files();
  run.wall_time_s = seconds_since(start);
  const flight::FlightSummary summary =
      write_outputs(f, k, prepared, loop.wall(), run, options.aero, display.drawing(), out);
  out.commit();

  const std::optional<double> rate = wall_per_simulated_s(f, run);
  fmt::print("\n{} ({}): {} of {} flow steps, {} cells, {:.1f} s of wall time for {:.3f} simulated s ({})\n", k.name,
             options.aero, f.steps_done(), f.total_steps(), f.cells(), run.wall_time_s, flown_s(f, run),
             rate ? fmt::format("{:.0f} s per simulated second", *rate) : std::string("no flow step solved in this run"));
  fmt::print("  reached altitude {:.3f} m, max ground footprint {:.2f} m\n", summary.max_altitude_m,
             max_footprint(f.records()));
  fmt::print("wrote {} (history.csv, flow_steps.csv, summary.json{}, flow/{})\n", out.final_path().string(),
             display.drawing() ? ", figures/" : "", options.grid_dir ? "" : ", grid/");
  if (const double capped = capped_fraction(f.records()); capped > k.m.cfd.inner_max_capped_fraction) {
    spdlog::warn("{}: {:.1f} % of the {} flow steps ended at the iteration cap (cfd.inner_max_iterations = {}) before "
                 "their residual dropped as asked: more than cfd.inner_max_capped_fraction = {:g}; the flow did not "
                 "converge",
                 k.name, 100.0 * capped, f.records().size(), f.settings().inner.max_iterations,
                 k.m.cfd.inner_max_capped_fraction);
  }
  if (run.status != "completed") {
    fmt::print(stderr, "error: the flow {}: {}\n", run.status, run.message);
    return failure;
  }
  return ok;
}

}  // namespace evtol::app
