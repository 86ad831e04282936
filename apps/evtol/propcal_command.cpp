// evtol propcal: the propeller-law constants of the grid's own blades (the paper's Sec. 2.2,
// Eqs. 15-16). Makes the standalone propeller grid (grid/propeller_grid.hpp) at a preset, runs
// the propeller in still air at the case's [propcal] speeds (cfd/propeller_test.hpp) and fits
// T = A w^2 and Q = B w^2. Writes propcal.json (the runs, the fit next to the paper's A and B and
// the case's, the figure of merit against momentum theory), propcal_steps.csv (every flow step),
// propcal.png (thrust and torque against the revolutions), flow.pvd with flow/step_00000K.vtm (the
// flow at the end of run K) and grid/.
#include <chrono>
#include <cmath>
#include <fstream>
#include <iterator>
#include <numbers>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "case_file.hpp"
#include "case_layout.hpp"
#include "common/clock.hpp"
#include "commands.hpp"
#include "control/propeller_law.hpp"
#include "display_check.hpp"
#include "embedded_cases.hpp"
#include "figure.hpp"
#include "flight_case_reader.hpp"
#include "flow_output.hpp"
#include "flux_choices.hpp"
#include "fsi/coupled_flight.hpp"
#include "fsi/propeller_test.hpp"
#include "grid/blade_geometry.hpp"
#include "grid/grid_presets.hpp"
#include "grid/propeller_grid.hpp"
#include "json_file.hpp"
#include "mgfv/euler_operator.hpp"
#include "mgfv/flow_error.hpp"
#include "output_dir.hpp"
#include "propcal_case_reader.hpp"

namespace evtol::app {
namespace {

// The paper's nondimensional A and B (Sec. 2.2).
constexpr double kPaperA = 4.26e-5, kPaperB = 1.89e-6;

struct RunSummary {
  double ratio = 0.0;
  fsi::SpeedResult result;
  double figure_of_merit = 0.0;  // T^1.5 / (sqrt(2 rho A_disk) Q w): ideal over actual power
  double induced_mps = 0.0;      // momentum theory's sqrt(T / (2 rho A_disk))
};

// One speed's run in propcal.json: the loads, their coefficients and how settled they were.
ordered_json run_json(const RunSummary& run, double rotor_radius_m, double speed_scale_mps) {
  const fsi::SpeedResult& r = run.result;
  const double w2 = r.omega_radps * r.omega_radps;
  ordered_json j;
  j["speed_ratio"] = run.ratio;
  j["omega_radps"] = r.omega_radps;
  j["tip_mach"] = r.omega_radps * rotor_radius_m / speed_scale_mps;
  j["flow_dt_s"] = r.dt_s;
  j["flow_steps"] = r.steps.size();
  j["thrust_N"] = r.thrust_N;
  j["torque_Nm"] = r.torque_Nm;
  j["thrust_coeff_Ns2"] = r.thrust_N / w2;
  j["torque_coeff_Nms2"] = r.torque_Nm / w2;
  j["thrust_change_last_revolution"] = r.thrust_change;
  j["torque_change_last_revolution"] = r.torque_change;
  j["figure_of_merit"] = run.figure_of_merit;
  j["momentum_theory_induced_mps"] = run.induced_mps;
  j["wall_time_s"] = r.wall_s;
  return j;
}

void write_steps_csv(const std::filesystem::path& path, const std::vector<RunSummary>& runs) {
  fmt::memory_buffer b;
  fmt::format_to(std::back_inserter(b),
                 "run,target_omega_radps,step,t_s,omega_radps,revolutions,thrust_N,torque_Nm,inner_iterations,"
                 "first_residual,final_residual\n");
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const fsi::SpeedResult& r = runs[k].result;
    for (std::size_t n = 0; n < r.steps.size(); ++n) {
      const fsi::PropellerStep& s = r.steps[n];
      fmt::format_to(std::back_inserter(b), "{},{:.10g},{},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{},{:.6e},{:.6e}\n", k,
                     r.omega_radps, n + 1, s.t_s, s.omega_radps, s.angle_rad / (2.0 * std::numbers::pi), s.thrust_N,
                     s.torque_Nm, s.inner_iterations, s.first_residual, s.final_residual);
    }
  }
  std::ofstream out(path, std::ios::binary);
  out.write(b.data(), static_cast<std::streamsize>(b.size()));
  out.flush();  // a write that fails may only show when the buffer goes to disk
  if (!out) throw std::runtime_error("could not write " + path.string());
}

void write_figure(const std::filesystem::path& path, const std::vector<RunSummary>& runs) {
  Panel thrust{"Blade thrust: the fit A w^2 uses the mean of the last revolutions", "rotor angle [rev]", "thrust / w^2 [N s^2]", {}};
  Panel torque{"Blade torque (against the rotation)", "rotor angle [rev]", "torque / w^2 [N m s^2]", {}};
  for (const RunSummary& run : runs) {
    const fsi::SpeedResult& r = run.result;
    Series t{fmt::format("{:.0f} rad/s", r.omega_radps), {}, {}, false}, q = t;
    const double w2 = r.omega_radps * r.omega_radps;
    for (const fsi::PropellerStep& s : r.steps) {
      const double rev = s.angle_rad / (2.0 * std::numbers::pi);
      t.x.push_back(rev);
      t.y.push_back(s.thrust_N / w2);
      q.x.push_back(rev);
      q.y.push_back(s.torque_Nm / w2);
    }
    thrust.series.push_back(std::move(t));
    torque.series.push_back(std::move(q));
  }
  Figure f;
  f.panels = {thrust, torque};
  f.columns = 2;
  f.height_px = 600;
  write_png(f, path);
}


// One speed of the test: the run with its progress, the thrust's induced speed and figure of
// merit. A flow that turns unphysical stops the command, naming where.
RunSummary run_at(fsi::PropellerTest& test, double ratio, double hover, int steps, std::size_t k, std::size_t runs,
                  const MeshCase& m, double disk_area_m2) {
  const fsi::CfdSettings& cs = m.cfd.settings;
  RunSummary run;
  run.ratio = ratio;
  const double omega = run.ratio * hover;
  const int every = std::max(1, steps / 8);
  int done = 0;
  try {
    run.result = test.run(omega, [&](const fsi::PropellerStep& s, int n, int total) {
      done = n;
      if (n % every == 0 || n == total) {
        spdlog::info("run {}/{} at {:.1f} rad/s: step {}/{}, {:.2f} revolutions, thrust {:.2f} N, torque {:.3f} N m, "
                     "{} inner iterations",
                     k + 1, runs, omega, n, total, s.angle_rad / (2.0 * std::numbers::pi), s.thrust_N, s.torque_Nm,
                     s.inner_iterations);
      }
    });
  } catch (const evtol::mgfv::FlowError& e) {
    // libmgfv speaks in solver units; say where that is in the grid and in metres too.
    const int domain = test.flow().grid().domain_of_cell(e.cell());
    const Eigen::Vector3d x = test.flow().op().geometry().cell_centre.col(e.cell()) * cs.units.length_m;
    throw std::runtime_error(fmt::format(
        "run {} at {:.1f} rad/s, flow step {} of {}: {} (domain '{}', at ({:.3f}, {:.3f}, {:.3f}) m); nothing written "
        "(shorter steps, propcal.rotor_turn_deg, may help)",
        k + 1, omega, done + 1, steps, e.what(), test.flow().tree().domain(domain).name, x.x(), x.y(), x.z()));
  }
  const fsi::SpeedResult& r = run.result;
  const double rho = cs.units.density_kgpm3;
  if (r.thrust_N > 0.0 && r.torque_Nm > 0.0) {
    run.induced_mps = std::sqrt(r.thrust_N / (2.0 * rho * disk_area_m2));
    run.figure_of_merit = std::pow(r.thrust_N, 1.5) / (std::sqrt(2.0 * rho * disk_area_m2) * r.torque_Nm * r.omega_radps);
  }
  return run;
}

struct PropcalGrid {
  grid::PropellerGridBuild build;
  std::filesystem::path dir;
};

ordered_json propcal_json(const CaseFile& c, const std::string& preset, const MeshCase& m, const grid::GridLayout& layout,
                          const PropcalGrid& g, const fsi::PropellerTest& test, const fsi::PropellerTestSettings& ts,
                          double hover, const std::vector<RunSummary>& runs, const fsi::PropellerLawFit& fit,
                          double wall) {
  const fsi::CfdSettings& cs = m.cfd.settings;
  const PropcalRun& pc = m.propcal;
  const double rho = cs.units.density_kgpm3;
  ordered_json j;
  j["case"] = c.source();
  j["preset"] = preset;
  j["cells"] = {{"farfield", g.build.far_field_file.cells}, {"prop", g.build.prop_file.cells}, {"total", test.cells()}};
  j["rotor_radius_m"] = layout.geometry.rotor.radius_m;
  j["far_field"] = {{"radius_m", g.build.far_field.radius},
                    {"height_m", g.build.far_field.height},
                    {"radius_R", pc.far_field.radius_R},
                    {"above_R", pc.far_field.above_R},
                    {"below_R", pc.far_field.below_R}};
  j["hover_omega_radps"] = hover;
  j["rotor_turn_deg"] = ts.rotor_turn_deg;
  j["revolutions"] = ts.revolutions;
  j["spinup_revolutions"] = ts.spinup_revolutions;
  j["average_revolutions"] = ts.average_revolutions;
  // The flow operator's options, from the [cfd] table as the flight's.
  j["flow"] = {{"flux_level", ts.flow.flux_level},
               {"gradient", name_of(gradient_names, ts.flow.gradient)},
               {"low_mach", name_of(low_mach_names, ts.flow.roe.low_mach)},
               {"low_mach_cutoff", ts.flow.roe.low_mach_cutoff},
               {"positivity_fallback", ts.flow.roe.positivity_fallback}};
  ordered_json runs_json = ordered_json::array();
  for (const RunSummary& run : runs) runs_json.push_back(run_json(run, layout.geometry.rotor.radius_m, cs.units.speed_mps));
  j["runs"] = std::move(runs_json);
  j["fit"] = {{"thrust_coeff_Ns2", fit.thrust_coeff_Ns2},
              {"torque_coeff_Nms2", fit.torque_coeff_Nms2},
              {"thrust_coeff", fit.thrust_coeff},
              {"torque_coeff", fit.torque_coeff},
              {"thrust_worst_deviation", fit.thrust_worst_deviation},
              {"torque_worst_deviation", fit.torque_worst_deviation}};
  j["paper"] = {{"thrust_coeff", kPaperA},
                {"torque_coeff", kPaperB},
                {"thrust_coeff_Ns2", kPaperA * rho * std::pow(cs.units.length_m, 4)},
                {"torque_coeff_Nms2", kPaperB * rho * std::pow(cs.units.length_m, 5)}};
  j["case_law"] = {{"thrust_coeff_Ns2", m.flight.law.thrust_coeff}, {"torque_coeff_Nms2", m.flight.law.torque_coeff}};
  j["definitions"] =
      "thrust: the blades' pressure force along the rotor axis (up); torque: the moment about "
      "the rotor centre the motor supplies against the air; coefficients nondimensional as the "
      "paper's: A / (rho L^4), B / (rho L^5) with w in rad/s; figure of merit T^1.5 / "
      "(sqrt(2 rho pi R^2) Q w)";
  j["wall_time_s"] = wall;
  return j;
}

void log_table(const std::vector<RunSummary>& runs, const fsi::PropellerLawFit& fit) {
  spdlog::info("{:>10} {:>10} {:>10} {:>12} {:>12} {:>8} {:>10}", "w [rad/s]", "T [N]", "Q [N m]", "T/w^2", "Q/w^2",
               "FM", "settled");
  for (const RunSummary& run : runs) {
    const fsi::SpeedResult& r = run.result;
    const double w2 = r.omega_radps * r.omega_radps;
    spdlog::info("{:>10.2f} {:>10.2f} {:>10.3f} {:>12.5g} {:>12.5g} {:>8.3f} {:>9.1f}%", r.omega_radps, r.thrust_N,
                 r.torque_Nm, r.thrust_N / w2, r.torque_Nm / w2, run.figure_of_merit, 100.0 * r.thrust_change);
  }
  spdlog::info("fit: A = {:.4g} N s^2 ({:.3g} nondimensional; paper {:.3g}), B = {:.4g} N m s^2 ({:.3g}; paper {:.3g})",
               fit.thrust_coeff_Ns2, fit.thrust_coeff, kPaperA, fit.torque_coeff_Nms2, fit.torque_coeff, kPaperB);
}

}  // namespace

int run_propcal(const PropcalOptions& options) {
  const auto start = Clock::now();
  const auto preset = grid::parse_preset(options.preset);
  if (!preset) throw CaseError(fmt::format("--preset {}: expected tiny, coarse or paper", options.preset));
  CaseFile c = options.case_path ? CaseFile::from_file(*options.case_path)
                                 : CaseFile::from_string(default_flight_case, "embedded default case alt12.toml");
  c.apply_overrides(options.overrides);
  const MeshCase m = read_mesh_case(c);
  const grid::GridLayout layout = case_layout(m, c.source());
  const PropcalRun& pc = m.propcal;
  const double hover = evtol::control::hover_speed(m.flight.law, m.flight.mass_kg, m.flight.g);
  const fsi::CfdSettings& cs = m.cfd.settings;
  try {
    (void)grid::far_field_cylinder(layout, pc.far_field, m.grid.min_gap_m);
  } catch (const grid::GridError& e) {
    throw CaseError(fmt::format("{}: [propcal] {}", c.source(), e.what()));
  }
  const FigureDisplay display = open_figure_display("propcal", options.figures);

  OutputDir out(options.out_dir);
  PropcalGrid g;
  g.dir = out.file("grid/prop.msh").parent_path();
  spdlog::info("making the propeller grid ({} preset) ...", options.preset);
  grid::GridBuildOptions build_options;
  build_options.progress = [](const std::string& line) { spdlog::debug("{}", line); };
  g.build = grid::build_propeller_grid(layout, grid::preset_sizes(*preset), pc.far_field, m.grid.min_gap_m, g.dir, build_options);
  const fsi::PropellerTestSettings ts = propeller_test_settings(m.cfd.settings, m.propcal);
  fsi::PropellerTest test = [&] {
    try {
      return fsi::PropellerTest(fsi::propeller_tree(g.dir, cs.units.length_m, g.build.prop.centre, g.build.prop.axis),
                                g.build.prop.centre, grid::spin_axis(1), ts);
    } catch (const std::invalid_argument& e) {
      throw CaseError(fmt::format("{}: [propcal] {}", c.source(), e.what()));
    }
  }();
  const int steps = test.steps_for(hover);
  spdlog::info("{} cells (far field {}, propeller {}); {} runs of {} flow steps ({:g} deg each, {:g} revolutions, "
               "spin-up {:g}, the last {:g} averaged); hover speed {:.2f} rad/s",
               test.cells(), g.build.far_field_file.cells, g.build.prop_file.cells, pc.speed_ratios.size(), steps,
               ts.rotor_turn_deg, ts.revolutions, ts.spinup_revolutions, ts.average_revolutions, hover);

  std::vector<const evtol::mgfv::Mesh*> meshes{&test.flow().tree().domain(0).mesh, &test.flow().tree().domain(1).mesh};
  flow::VtkSeries series(meshes, {"farfield", "prop"});
  const double disk = std::numbers::pi * std::pow(layout.geometry.rotor.radius_m, 2);
  std::vector<RunSummary> runs;
  for (std::size_t k = 0; k < pc.speed_ratios.size(); ++k) {
    runs.push_back(run_at(test, pc.speed_ratios[k], hover, steps, k, pc.speed_ratios.size(), m, disk));
    const fsi::SpeedResult& r = runs.back().result;
    series.write(out.folder(), static_cast<int>(k), r.steps.back().t_s, test.nodes(r.steps.back().angle_rad),
                 fsi::to_si(test.state(), cs.units), cs.flow.gas);
  }
  series.write_index(out.folder());
  std::vector<fsi::SpeedResult> results;
  for (const RunSummary& r : runs) results.push_back(r.result);
  const fsi::PropellerLawFit fit = fsi::fit_propeller_law(results, cs.units);

  write_steps_csv(out.file("propcal_steps.csv"), runs);
  if (display.drawing()) write_figure(out.file("propcal.png"), runs);
  const double wall = seconds_since(start);
  write_json(out.file("propcal.json"), propcal_json(c, options.preset, m, layout, g, test, ts, hover, runs, fit, wall));
  out.commit();
  log_table(runs, fit);
  spdlog::info("wrote {} in {:.1f} s", out.final_path().string(), wall);
  return ok;
}

}  // namespace evtol::app
