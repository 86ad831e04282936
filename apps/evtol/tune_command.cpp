// evtol tune: the paper's linear SISO models (Eqs. 9-14) and PD gains tuned on them, with the
// Table 5 gains' responses beside them for comparison.
#include <array>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "case_file.hpp"
#include "commands.hpp"
#include "display_check.hpp"
#include "embedded_cases.hpp"
#include "figure.hpp"
#include "flight/flight_case.hpp"
#include "flight_case_reader.hpp"
#include "json_file.hpp"
#include "output_dir.hpp"

#include "control/allocation.hpp"
#include "control/layout.hpp"
#include "control/linear_plants.hpp"
#include "control/paper_gains.hpp"
#include "control/propeller_law.hpp"
#include "control/step_response.hpp"
#include "control/tuning.hpp"

namespace evtol::app {
namespace {

struct ChannelInfo {
  evtol::control::Channel channel;
  const char* name;    // handling name, also the case section
  const char* target;  // what it controls
  const char* unit;    // unit of the target
};

constexpr std::array<ChannelInfo, 4> channels{{
    {evtol::control::Channel::throttle, "throttle", "climb rate", "m/s"},
    {evtol::control::Channel::aileron, "aileron", "roll rate", "rad/s"},
    {evtol::control::Channel::rudder, "rudder", "yaw rate", "rad/s"},
    {evtol::control::Channel::elevator, "elevator", "pitch rate", "rad/s"},
}};

ordered_json response_json(const evtol::control::PdGains& g, const evtol::control::StepResponse& r) {
  ordered_json j;
  j["kp"] = g.kp;
  j["kd"] = g.kd;
  j["rise_time_s"] = r.rise_time_s;
  j["overshoot_fraction"] = r.overshoot_fraction;
  j["settling_time_s"] = r.settling_time_s;
  j["peak_abs_handling_radps"] = r.peak_abs_handling;
  j["saturated"] = r.saturated;
  return j;
}

struct ChannelResult {
  evtol::control::SisoPlant plant;
  evtol::control::HandlingRange range;
  evtol::control::TuneResult tuned;
  evtol::control::PdGains paper;
  evtol::control::StepResponse paper_response;
};

// The nonlinear 6-DOF response to the same step as the linear model's: the whole aircraft
// flown by the controller with the tuned gains, only the one target stepped (the paper's Fig. 6).
std::vector<double> six_dof_step(const flight::PreparedFlight& p, const flight::FlightCase& c, std::size_t channel,
                                 double step, double duration, std::vector<double>& t_out) {
  evtol::control::RateTargets after{0.0, 0.0, 0.0, 0.0};
  (channel == 0 ? after.climb_mps : after.yaw_radps) = step;
  flight::StepSchedule schedule(0.0, after);
  flight::FlightSettings settings = p.settings;
  settings.end_time_s = duration;
  const flight::PropellerLawModel aero(p.mass.layout, c.law, c.drag);
  const auto history = flight::simulate(p.airframe, settings, aero, schedule);
  std::vector<double> y;
  t_out.clear();
  for (const auto& r : history) {
    t_out.push_back(r.t_s);
    y.push_back(channel == 0 ? r.state.velocity.y() : r.state.angular_velocity.y());
  }
  return y;
}

}  // namespace

namespace {

ordered_json tune_json(const CaseFile& c, const flight::FlightCase& fc, const flight::PreparedFlight& p,
                       const std::array<ChannelResult, 4>& results) {
  const double w0 = p.hover_omega_radps;
  const evtol::control::SpeedLimits& limits = p.limits;
  ordered_json j;
  j["case"] = c.source();
  j["hover_omega_radps"] = w0;
  j["speed_limits_radps"] = ordered_json::array({limits.min_radps, limits.max_radps});
  j["control_interval_s"] = fc.interval_s;
  j["motor_lag_s"] = fc.motor_lag_s;
  j["K_T_N_per_radps"] = 2.0 * fc.law.thrust_coeff * w0;
  j["K_A_Nm_per_radps"] = 2.0 * fc.law.torque_coeff * w0;
  ordered_json by_channel = ordered_json::object();
  for (std::size_t i = 0; i < channels.size(); ++i) {
    const ChannelResult& r = results[i];
    ordered_json o;
    o["target"] = channels[i].target;
    o["target_unit"] = channels[i].unit;
    o["plant_gain"] = r.plant.gain;
    o["plant_feedthrough"] = r.plant.feedthrough;
    o["handling_range_radps"] = ordered_json::array({r.range.min, r.range.max});
    o["requested_settling_time_s"] = fc.tune[i].settling_time_s;
    o["step"] = fc.tune[i].step;
    o["tuned"] = response_json(r.tuned.gains, r.tuned.response);
    o["paper_table5"] = response_json(r.paper, r.paper_response);
    by_channel[channels[i].name] = std::move(o);
  }
  j["channels"] = std::move(by_channel);

  return j;
}

Figure tune_figure(const flight::FlightCase& fc, const std::array<ChannelResult, 4>& results) {
  Figure fig;
  fig.columns = 2;
  fig.width_px = 1400;
  fig.height_px = 1600;
  for (std::size_t i = 0; i < channels.size(); ++i) {
    const ChannelResult& r = results[i];
    const double step = fc.tune[i].step;
    Panel output{fmt::format("{}: {} step of {:g} {}", channels[i].name, channels[i].target, step, channels[i].unit),
                 "time [s]", fmt::format("{} [{}]", channels[i].target, channels[i].unit), {}};
    output.series.push_back({"tuned PD", r.tuned.response.t_s, r.tuned.response.output, false});
    output.series.push_back({"Table 5 gains", r.paper_response.t_s, r.paper_response.output, true});
    output.series.push_back({"target", {0.0, r.tuned.response.t_s.back()}, {step, step}, true});
    Panel handling{fmt::format("{} handling", channels[i].name), "time [s]", "handling increment [rad/s]", {}};
    handling.series.push_back({"tuned PD", r.tuned.response.t_s, r.tuned.response.handling, false});
    handling.series.push_back({"Table 5 gains", r.paper_response.t_s, r.paper_response.handling, true});
    fig.panels.push_back(std::move(output));
    fig.panels.push_back(std::move(handling));
  }

  return fig;
}

// The paper's Fig. 6: the linear model against the 6-DOF flight, climb speed and yaw rate.
Figure fig6_figure(const flight::PreparedFlight& p, const flight::FlightCase& fc, const std::array<ChannelResult, 4>& results) {
  Figure fig6;
  fig6.columns = 2;
  fig6.width_px = 1400;
  fig6.height_px = 600;
  for (std::size_t i : {std::size_t{0}, std::size_t{2}}) {
    const ChannelResult& r = results[i];
    std::vector<double> t6;
    const std::vector<double> y6 =
        six_dof_step(p, fc, i, fc.tune[i].step, r.tuned.response.t_s.back(), t6);
    Panel panel{fmt::format("{}: linear model vs 6-DOF flight", channels[i].target), "time [s]",
                fmt::format("{} [{}]", channels[i].target, channels[i].unit), {}};
    panel.series.push_back({"linear SISO model", r.tuned.response.t_s, r.tuned.response.output, false});
    panel.series.push_back({"6-DOF flight", t6, y6, true});
    fig6.panels.push_back(std::move(panel));
  }
  return fig6;
}

void print_table(const flight::PreparedFlight& p, const std::array<ChannelResult, 4>& results) {
  const double w0 = p.hover_omega_radps;
  const evtol::control::SpeedLimits& limits = p.limits;
  fmt::print("hover speed w0 = {:.2f} rad/s ({:.0f} rpm); speed limits {:.1f} .. {:.1f} rad/s\n", w0,
             w0 * 30.0 / 3.141592653589793, limits.min_radps, limits.max_radps);
  fmt::print("{:<9} {:>11} {:>10} {:>10} {:>9} {:>9} {:>10} {:>10}\n", "channel", "plant gain", "Kp", "Kd",
             "rise [s]", "settle[s]", "overshoot", "peak h");
  for (std::size_t i = 0; i < channels.size(); ++i) {
    const auto& r = results[i];
    const auto& s = r.tuned.response;
    fmt::print("{:<9} {:>11.4g} {:>10.4g} {:>10.4g} {:>9.3f} {:>9.3f} {:>9.2f}% {:>10.2f}\n", channels[i].name,
               r.plant.gain, r.tuned.gains.kp, r.tuned.gains.kd, s.rise_time_s, s.settling_time_s,
               100.0 * s.overshoot_fraction, s.peak_abs_handling);
  }
}

}  // namespace

int run_tune(const CommandOptions& options) {
  CaseFile c = options.case_path ? CaseFile::from_file(*options.case_path)
                                 : CaseFile::from_string(default_flight_case, "embedded default case alt12.toml");
  c.apply_overrides(options.overrides);
  flight::FlightCase fc = read_flight_case(c);
  const FigureDisplay display = open_figure_display("tune", options.figures);
  fc.gains = flight::GainSource::tuned;  // tuning is what this command is for
  spdlog::info("case: {}", c.source());
  const flight::PreparedFlight p = [&] {
    try {
      return flight::prepare(fc);
    } catch (const evtol::control::TuningError& e) {
      throw CaseError(fmt::format("{}: the PD tuning cannot meet the [tune] requests: {}", c.source(), e.what()));
    }
  }();
  const evtol::control::ChannelGains paper = evtol::control::paper_table5_gains();
  const Eigen::Matrix3d& inertia = p.mass.model.inertia();
  spdlog::info("inertia diagonal (I_xx, I_yy, I_zz) = ({:.3f}, {:.3f}, {:.3f}) kg m^2, rotor inertia {:.4f} kg m^2",
               inertia(0, 0), inertia(1, 1), inertia(2, 2), p.mass.rotor_inertia_kgm2);

  std::array<ChannelResult, 4> results{};
  for (std::size_t i = 0; i < channels.size(); ++i) {
    ChannelResult& r = results[i];
    r.plant = evtol::control::plant_of(p.plants, channels[i].channel);
    r.range = p.handling_ranges[i];
    r.tuned = *p.tuned[i];
    const evtol::control::LoopSettings loop{fc.interval_s, fc.motor_lag_s, r.range.min, r.range.max};
    r.paper = evtol::control::gains_of(paper, channels[i].channel);
    r.paper_response = evtol::control::step_response(r.plant, r.paper, loop, fc.tune[i].step, r.tuned.response.t_s.back());
  }

  OutputDir out(options.out_dir);
  write_json(out.file("tune.json"), tune_json(c, fc, p, results));
  if (display.drawing()) {
    write_png(tune_figure(fc, results), out.file("tune.png"));
    write_png(fig6_figure(p, fc, results), out.file("fig6_model_vs_flight.png"));
  }
  out.commit();
  print_table(p, results);
  fmt::print("wrote {}/tune.json{}\n", out.final_path().string(),
             display.drawing() ? ", tune.png and fig6_model_vs_flight.png" : "");
  return ok;
}

}  // namespace evtol::app
