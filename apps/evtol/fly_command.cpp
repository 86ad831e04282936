// evtol fly: the takeoff -> climb -> yaw flight of the paper, integrated with librigid and
// libcontrol under an aerodynamic model. Writes history.csv, summary.json and the paper's
// Figs. 7-9 for each case (overlaid when several cases are flown).
#include <chrono>
#include <fstream>
#include <numbers>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "case_file.hpp"
#include "commands.hpp"
#include "display_check.hpp"
#include "embedded_cases.hpp"
#include "figure.hpp"
#include "flight/flight_summary.hpp"
#include "flight_case_reader.hpp"
#include "fly_outputs.hpp"
#include "output_dir.hpp"
#include "rigid/euler_angles.hpp"

namespace evtol::app {
namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

struct FlownCase {
  std::string name;  // file stem, or "alt12" for the embedded default
  flight::FlightCase input;
  flight::PreparedFlight prepared;
  std::vector<flight::FlightSample> history;
  flight::FlightSummary summary;
  double wall_time_s = 0.0;
};

FlownCase load_case(const std::optional<std::filesystem::path>& path, const std::vector<std::string>& overrides) {
  CaseFile c = path ? CaseFile::from_file(*path) : CaseFile::from_string(default_flight_case, "embedded default case alt12.toml");
  c.apply_overrides(overrides);
  flight::FlightCase input = read_flight_case(c);
  try {
    flight::PreparedFlight prepared = flight::prepare(input);
    return FlownCase{path ? path->stem().string() : "alt12", std::move(input), std::move(prepared), {}, {}, 0.0};
  } catch (const evtol::control::TuningError& e) {
    throw CaseError(fmt::format("{}: the PD tuning cannot meet the [tune] requests: {}", c.source(), e.what()));
  }
}

void log_aircraft(const FlownCase& f) {
  const auto& m = f.prepared.mass;
  const Eigen::Matrix3d& I = m.model.inertia();
  spdlog::info("{}: mass {:g} kg, surface volume {:.4f} m^3 (overlaps counted twice at most {:.2e} m^3)", f.name,
               m.model.mass(), m.volume_m3, m.overlap_volume_bound_m3);
  spdlog::info("  centre of mass ({:.4f}, {:.4f}, {:.4f}) m; lowest point {:.3f} m below it", m.centre_of_mass_m.x(),
               m.centre_of_mass_m.y(), m.centre_of_mass_m.z(), m.bottom_below_centre_of_mass_m);
  spdlog::info("  inertia about the centre of mass [kg m^2]:");
  for (int r = 0; r < 3; ++r) spdlog::info("    [{:12.5f} {:12.5f} {:12.5f}]", I(r, 0), I(r, 1), I(r, 2));
  spdlog::info("  products I_xy {:.3e}, I_yz {:.3e}, I_xz {:.3e}; rotor inertia {:.4f} kg m^2 each", I(0, 1), I(1, 2),
               I(0, 2), m.rotor_inertia_kgm2);
  spdlog::info("  hover speed {:.3f} rad/s, speed limits {:.1f} .. {:.1f} rad/s", f.prepared.hover_omega_radps,
               f.prepared.limits.min_radps, f.prepared.limits.max_radps);
  const auto& g = f.prepared.settings.controller.gains;
  spdlog::info("  gains (Kp, Kd): throttle ({:.4g}, {:.4g}) aileron ({:.4g}, {:.4g}) rudder ({:.4g}, {:.4g}) "
               "elevator ({:.4g}, {:.4g})",
               g.throttle.kp, g.throttle.kd, g.aileron.kp, g.aileron.kd, g.rudder.kp, g.rudder.kd, g.elevator.kp,
               g.elevator.kd);
}

void warn_unreachable_yaw(const FlownCase& f) {
  const auto& c = f.input;
  const double final_target = c.change ? c.change->new_target_altitude_m : c.target_altitude_m;
  const double yaw_start_estimate = (final_target - c.targets.yaw_start_distance_m) / c.targets.max_climb_speed_mps;
  const flight::YawReach reach = flight::yaw_reach(f.prepared, c.targets.yaw_rate_radps);
  if (!(reach.available_rudder_radps > 0.0)) {
    spdlog::warn("{}: the speed limits leave no rudder at hover: the yaw-rate target {:g} rad/s cannot be reached",
                 f.name, c.targets.yaw_rate_radps);
  } else if (yaw_start_estimate + reach.time_at_full_rudder_s > c.end_time_s) {
    spdlog::warn("{}: even at full rudder ({:.1f} rad/s) the yaw rate needs {:.1f} s to reach {:g} rad/s, "
                 "more than the {:.1f} s left after the yaw starts (about t = {:.1f} s)",
                 f.name, reach.available_rudder_radps, reach.time_at_full_rudder_s, c.targets.yaw_rate_radps,
                 c.end_time_s - yaw_start_estimate, yaw_start_estimate);
  }
}

void fly_one(FlownCase& f) {
  flight::PropellerLawModel aero(f.prepared.mass.layout, f.input.law, f.input.drag);
  flight::TakeoffYawSchedule schedule = flight::scenario_schedule(f.input);
  const auto start = std::chrono::steady_clock::now();
  bool shown = false;
  const auto progress = [&](double t) {
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (wall > 2.0) {
      fmt::print(stderr, "\r  {}: t = {:6.2f} of {:.2f} s ({:3.0f} %), {:.0f} s elapsed", f.name, t,
                 f.input.end_time_s, 100.0 * t / f.input.end_time_s, wall);
      shown = true;
    }
    return true;
  };
  f.history = flight::simulate(f.prepared.airframe, f.prepared.settings, aero, schedule, evtol::rigid::State{}, progress);
  if (shown) fmt::print(stderr, "\n");
  f.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  f.summary = flight::summarize(f.history, {f.input.targets.max_climb_speed_mps, f.input.targets.yaw_rate_radps,
                                            f.input.targets.yaw_start_distance_m, f.prepared.hover_omega_radps});
}

}  // namespace

void write_history(const std::vector<flight::FlightSample>& history, double start_clearance_m,
                   const std::filesystem::path& path, const HistoryColumns& extra) {
  fmt::memory_buffer b;
  fmt::format_to(std::back_inserter(b),
                 "t_s,altitude_m,climb_rate_mps,roll_deg,pitch_deg,yaw_deg,roll_rate_radps,yaw_rate_radps,"
                 "pitch_rate_radps,throttle,aileron,rudder,elevator");
  const std::size_t rotors = history.empty() ? 0 : history.front().omega_radps.size();
  for (std::size_t i = 1; i <= rotors; ++i) fmt::format_to(std::back_inserter(b), ",omega{}_radps", i);
  fmt::format_to(std::back_inserter(b),
                 ",force_y_N,torque_y_Nm,rotor_torque_y_Nm,target_altitude_m,yawing,ground_clearance_m,x_m,z_m,"
                 "unallocated_rudder_radps{}\n", extra.header);
  const double clearance0 = start_clearance_m;
  for (std::size_t i = 0; i < history.size(); ++i) {
    const flight::FlightSample& r = history[i];
    const evtol::rigid::EulerAngles a = evtol::rigid::euler_angles(r.state.orientation);
    const Eigen::Vector3d& w = r.state.angular_velocity;
    fmt::format_to(std::back_inserter(b), "{:.4f},{:.9g},{:.9g},{:.6g},{:.6g},{:.6g},{:.6g},{:.9g},{:.6g},{:.9g},{:.6g},{:.6g},{:.6g}",
                   r.t_s, r.state.position.y(), r.state.velocity.y(), a.roll * kDeg, a.pitch * kDeg, a.yaw * kDeg,
                   w.x(), w.y(), w.z(), r.handling.throttle, r.handling.aileron, r.handling.rudder,
                   r.handling.elevator);
    for (double om : r.omega_radps) fmt::format_to(std::back_inserter(b), ",{:.9g}", om);
    fmt::format_to(std::back_inserter(b), ",{:.9g},{:.9g},{:.9g},{:.6g},{},{:.9g},{:.6g},{:.6g},{:.6g}",
                   r.aero_force_world_N.y(), r.aero_torque_body_Nm.y(), r.rotor_torque_y_Nm, r.target_altitude_m,
                   r.yawing ? 1 : 0, clearance0 + r.state.position.y(), r.state.position.x(), r.state.position.z(),
                   r.unallocated.rudder);
    if (extra.row) extra.row(b, i);
    fmt::format_to(std::back_inserter(b), "\n");
  }
  std::ofstream out(path, std::ios::binary);
  out.write(b.data(), static_cast<std::streamsize>(b.size()));
  out.flush();  // a write that fails may only show when the buffer goes to disk
  if (!out) throw std::runtime_error("could not write " + path.string());
}

ordered_json flight_summary_json(const std::string& name, const std::string& aero, const flight::FlightSummary& s,
                                 const flight::PreparedFlight& prepared, double wall_time_s) {
  const auto& m = prepared.mass;
  ordered_json j;
  j["case"] = name;
  j["aero"] = aero;
  j["target_altitude_m"] = s.target_altitude_m;
  j["max_altitude_m"] = s.max_altitude_m;
  j["altitude_overshoot_m"] = s.altitude_overshoot_m;
  j["time_to_target_s"] = or_null(s.time_to_target_s);
  j["max_climb_rate_mps"] = s.max_climb_rate_mps;
  j["climb_plateau_max_error_fraction"] = or_null(s.climb_plateau_max_error_fraction);
  j["yaw_start_s"] = or_null(s.yaw_start_s);
  j["yaw_start_altitude_m"] = or_null(s.yaw_start_altitude_m);
  j["max_yaw_rate_radps"] = s.max_yaw_rate_radps;
  j["final_yaw_rate_radps"] = s.final_yaw_rate_radps;
  j["yaw_rate_rise_s"] = or_null(s.yaw_rate_rise_s);
  j["yaw_rate_settled_radps"] = or_null(s.yaw_rate_settled_radps);
  j["max_abs_roll_deg"] = s.max_abs_roll_deg;
  j["max_abs_pitch_deg"] = s.max_abs_pitch_deg;
  j["throttle_climb_to_hover"] = or_null(s.throttle_climb_to_hover);
  j["rudder_spinup_to_steady"] = or_null(s.rudder_spinup_to_steady);
  j["max_unallocated_rudder_radps"] = s.max_unallocated_rudder_radps;
  j["hover_omega_radps"] = s.hover_omega_radps;
  j["steps"] = s.steps;
  j["wall_time_s"] = wall_time_s;
  j["mass_kg"] = m.model.mass();
  ordered_json inertia = ordered_json::array();
  for (int r = 0; r < 3; ++r) inertia.push_back(xyz(m.model.inertia().row(r).transpose()));
  j["inertia_kgm2"] = std::move(inertia);
  j["centre_of_mass_m"] = xyz(m.centre_of_mass_m);
  j["rotor_inertia_kgm2"] = m.rotor_inertia_kgm2;
  const auto& g = prepared.settings.controller.gains;
  const auto pd = [](const auto& gains) { return ordered_json::array({gains.kp, gains.kd}); };
  j["gains"] = {
      {"throttle", pd(g.throttle)}, {"aileron", pd(g.aileron)}, {"rudder", pd(g.rudder)}, {"elevator", pd(g.elevator)}};
  return j;
}

namespace {

void write_summary(const FlownCase& f, const std::string& aero, const std::filesystem::path& path) {
  write_json(path, flight_summary_json(f.name, aero, f.summary, f.prepared, f.wall_time_s));
}

Series series(const NamedHistory& f, double (*pick)(const flight::FlightSample&)) {
  Series s{f.name, {}, {}, false};
  // Every 10th sample is plenty for a figure (0.02 s at the default interval).
  const std::size_t every = f.rows->size() > 2000 ? 10 : 1;
  for (std::size_t i = 0; i < f.rows->size(); i += every) {
    s.x.push_back((*f.rows)[i].t_s);
    s.y.push_back(pick((*f.rows)[i]));
  }
  return s;
}

}  // namespace

void write_figures(const std::vector<NamedHistory>& cases, const OutputDir& out) {
  struct Quantity {
    const char* title;
    const char* axis;
    double (*pick)(const flight::FlightSample&);
  };
  const auto figure = [&](const std::vector<Quantity>& qs, int columns, int w, int h, const char* file) {
    Figure fig;
    fig.columns = columns;
    fig.width_px = w;
    fig.height_px = h;
    for (const Quantity& q : qs) {
      Panel p{q.title, "time [s]", q.axis, {}};
      for (const NamedHistory& f : cases) p.series.push_back(series(f, q.pick));
      fig.panels.push_back(std::move(p));
    }
    write_png(fig, out.file(std::filesystem::path("figures") / file));
  };
  figure({{"Altitude", "altitude [m]", [](const flight::FlightSample& r) { return r.state.position.y(); }},
          {"Yaw rate", "yaw rate [rad/s]", [](const flight::FlightSample& r) { return r.state.angular_velocity.y(); }}},
         2, 1400, 600, "altitude_yaw.png");
  figure({{"Throttle (collective speed)", "throttle [rad/s]", [](const flight::FlightSample& r) { return r.handling.throttle; }},
          {"Aileron", "aileron [rad/s]", [](const flight::FlightSample& r) { return r.handling.aileron; }},
          {"Rudder", "rudder [rad/s]", [](const flight::FlightSample& r) { return r.handling.rudder; }},
          {"Elevator", "elevator [rad/s]", [](const flight::FlightSample& r) { return r.handling.elevator; }}},
         2, 1400, 1000, "handling.png");
  figure({{"Climbing force (aerodynamic, world y)", "force [N]",
           [](const flight::FlightSample& r) { return r.aero_force_world_N.y(); }},
          {"Yaw torque (aerodynamic, body y)", "torque [N m]",
           [](const flight::FlightSample& r) { return r.aero_torque_body_Nm.y(); }}},
         2, 1400, 600, "force_torque.png");
}

namespace {

std::string opt(const std::optional<double>& v, const char* format) {
  return v ? fmt::format(fmt::runtime(format), *v) : std::string("-");
}

void print_summary(const FlownCase& f) {
  const auto& s = f.summary;
  fmt::print("\n{}  ({} steps in {:.3f} s of wall time)\n", f.name, s.steps, f.wall_time_s);
  fmt::print("  target altitude     {:8.3f} m     max altitude     {:8.3f} m  (overshoot {:.3f} m)\n",
             s.target_altitude_m, s.max_altitude_m, s.altitude_overshoot_m);
  fmt::print("  time to target      {:>8} s     max climb rate   {:8.3f} m/s (plateau error {})\n",
             opt(s.time_to_target_s, "{:.2f}"), s.max_climb_rate_mps,
             opt(s.climb_plateau_max_error_fraction ? std::optional<double>(100.0 * *s.climb_plateau_max_error_fraction)
                                                    : std::nullopt,
                 "{:.3f} %"));
  fmt::print("  yaw start           {:>8} s     at altitude      {:>8} m\n", opt(s.yaw_start_s, "{:.3f}"),
             opt(s.yaw_start_altitude_m, "{:.3f}"));
  fmt::print("  max yaw rate        {:8.4f} rad/s final yaw rate   {:8.4f} rad/s (rise {} s, settled {} rad/s)\n",
             s.max_yaw_rate_radps, s.final_yaw_rate_radps, opt(s.yaw_rate_rise_s, "{:.2f}"),
             opt(s.yaw_rate_settled_radps, "{:.4f}"));
  fmt::print("  max |roll|          {:8.2e} deg   max |pitch|      {:8.2e} deg\n", s.max_abs_roll_deg,
             s.max_abs_pitch_deg);
  fmt::print("  throttle climb/hover {:>7}       rudder spin-up/steady {:>7}\n", opt(s.throttle_climb_to_hover, "{:.4f}"),
             opt(s.rudder_spinup_to_steady, "{:.3f}"));
}

}  // namespace

int run_fly(const FlyOptions& options) {
  if (options.aero != "model") return run_fly_cfd(options);
  std::vector<FlownCase> cases;
  if (options.case_paths.empty()) {
    cases.push_back(load_case(std::nullopt, options.overrides));
  } else {
    for (const auto& p : options.case_paths) cases.push_back(load_case(p, options.overrides));
  }
  for (std::size_t i = 0; i < cases.size(); ++i) {
    for (std::size_t k = 0; k < i; ++k) {
      if (cases[k].name == cases[i].name) throw CaseError("two cases share the name '" + cases[i].name + "'");
    }
  }
  const FigureDisplay display = open_figure_display("fly", options.figures);
  for (const FlownCase& f : cases) {
    log_aircraft(f);
    warn_unreachable_yaw(f);
  }

  OutputDir out(options.out_dir);
  for (FlownCase& f : cases) {
    fly_one(f);
    const std::filesystem::path folder = cases.size() == 1 ? std::filesystem::path() : std::filesystem::path(f.name);
    write_history(f.history, f.input.start_clearance_m, out.file(folder / "history.csv"));
    write_summary(f, options.aero, out.file(folder / "summary.json"));
  }
  std::vector<NamedHistory> named;
  for (const FlownCase& f : cases) named.push_back({f.name, &f.history});
  if (display.drawing()) write_figures(named, out);
  out.commit();
  for (const FlownCase& f : cases) print_summary(f);
  fmt::print("\nwrote {} (history.csv, summary.json{})\n", out.final_path().string(), display.drawing() ? ", figures/" : "");
  return ok;
}

}  // namespace evtol::app
