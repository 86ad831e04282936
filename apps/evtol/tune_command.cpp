// evtol tune: the paper's linear SISO models (Eqs. 9-14) and PD gains tuned on them, with the
// Table 5 gains' responses beside them for comparison.
#include <array>
#include <fstream>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "case_file.hpp"
#include "commands.hpp"
#include "embedded_cases.hpp"
#include "figure.hpp"
#include "json_writer.hpp"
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
  control::Channel channel;
  const char* name;    // handling name, also the case section
  const char* target;  // what it controls
  const char* unit;    // unit of the target
};

constexpr std::array<ChannelInfo, 4> channels{{
    {control::Channel::throttle, "throttle", "climb rate", "m/s"},
    {control::Channel::aileron, "aileron", "roll rate", "rad/s"},
    {control::Channel::rudder, "rudder", "yaw rate", "rad/s"},
    {control::Channel::elevator, "elevator", "pitch rate", "rad/s"},
}};

struct TuneCase {
  control::AirframeLinearisation airframe;
  control::PropellerLaw law{};
  control::CoaxialLayoutParams layout{};
  double min_speed_ratio = 0.3;
  double max_speed_ratio = 1.6;
  double interval_s = 0.002;
  double motor_lag_s = 0.0;
  std::array<control::TuneRequest, 4> requests{};
};

TuneCase read_case(CaseFile& c) {
  TuneCase t;
  t.airframe.mass_kg = c.number("aircraft.mass_kg", Bounds::positive());
  t.airframe.g = c.number_or("aircraft.gravity_mps2", 9.80665, Bounds::positive());
  const auto inertia = c.vector3("aircraft.inertia_kgm2", Bounds::positive());
  t.airframe.inertia_diag_kgm2 = Eigen::Vector3d(inertia[0], inertia[1], inertia[2]);
  t.airframe.rotor_inertia_kgm2 = c.number_or("aircraft.rotor_inertia_kgm2", 0.0, Bounds::non_negative());
  t.law.thrust_coeff = c.number("propellers.thrust_coeff_Ns2", Bounds::positive());
  t.law.torque_coeff = c.number("propellers.torque_coeff_Nms2", Bounds::positive());
  t.layout.half_length_x_m = c.number("propellers.half_length_x_m", Bounds::positive());
  t.layout.half_width_z_m = c.number("propellers.half_width_z_m", Bounds::positive());
  t.layout.mid_height_y_m = c.number_or("propellers.mid_height_y_m", 0.0);
  t.layout.coaxial_spacing_m = c.number("propellers.coaxial_spacing_m", Bounds::positive());
  t.min_speed_ratio = c.number_or("propellers.min_speed_ratio", 0.3, Bounds::between(0.0, 1.0));
  t.max_speed_ratio = c.number_or("propellers.max_speed_ratio", 1.6, Bounds{1.0, 10.0, true, "a number in (1, 10]"});
  if (!(t.min_speed_ratio < 1.0)) {
    throw c.error_at("propellers.min_speed_ratio", "must be below 1 so that the aircraft can hover");
  }
  t.interval_s = c.number("control.interval_s", Bounds::positive());
  t.motor_lag_s = c.number_or("control.motor_lag_s", 0.0, Bounds::non_negative());
  for (std::size_t i = 0; i < channels.size(); ++i) {
    const std::string section = std::string("tune.") + channels[i].name;
    t.requests[i].settling_time_s = c.number(section + ".settling_time_s", Bounds::positive());
    t.requests[i].step = c.number(section + ".step", Bounds::positive());
    if (t.requests[i].settling_time_s < 5.0 * t.interval_s) {
      throw c.error_at(section + ".settling_time_s",
                       fmt::format("{:g} s is shorter than five control intervals ({:g} s each)",
                                   t.requests[i].settling_time_s, t.interval_s));
    }
  }
  c.reject_unknown_keys();
  return t;
}

const control::SisoPlant& plant_of(const control::ChannelPlants& p, control::Channel ch) {
  switch (ch) {
    case control::Channel::throttle: return p.climb;
    case control::Channel::aileron: return p.roll;
    case control::Channel::rudder: return p.yaw;
    case control::Channel::elevator: return p.pitch;
  }
  return p.climb;
}

const control::PdGains& gains_of(const control::ChannelGains& g, control::Channel ch) {
  switch (ch) {
    case control::Channel::throttle: return g.throttle;
    case control::Channel::aileron: return g.aileron;
    case control::Channel::rudder: return g.rudder;
    case control::Channel::elevator: return g.elevator;
  }
  return g.throttle;
}

void write_response(JsonWriter& j, const control::PdGains& g, const control::StepResponse& r) {
  j.key("kp").value(g.kp).key("kd").value(g.kd);
  j.key("rise_time_s").value(r.rise_time_s).key("overshoot_fraction").value(r.overshoot_fraction);
  j.key("settling_time_s").value(r.settling_time_s).key("peak_abs_handling_radps").value(r.peak_abs_handling);
  j.key("saturated").value(r.saturated);
}

struct ChannelResult {
  control::SisoPlant plant;
  control::HandlingRange range;
  control::TuneResult tuned;
  control::PdGains paper;
  control::StepResponse paper_response;
};

}  // namespace

int run_tune(const CommandOptions& options) {
  CaseFile c = options.case_path ? CaseFile::from_file(*options.case_path)
                                 : CaseFile::from_string(default_tune_case, "embedded default tune case");
  c.apply_overrides(options.overrides);
  const TuneCase t = read_case(c);
  spdlog::info("case: {}", c.source());

  const control::Layout layout = control::coaxial_quad_layout(t.layout);
  const double w0 = control::hover_speed(t.law, t.airframe.mass_kg, t.airframe.g);
  const control::SpeedLimits limits{t.min_speed_ratio * w0, t.max_speed_ratio * w0};
  const control::ChannelPlants plants = control::linear_plants(layout, t.law, t.airframe);
  const control::ChannelGains paper = control::paper_table5_gains();
  spdlog::info("hover speed w0 = {:.4f} rad/s, speed limits [{:.1f}, {:.1f}] rad/s", w0, limits.min_radps,
               limits.max_radps);

  std::array<ChannelResult, 4> results{};
  for (std::size_t i = 0; i < channels.size(); ++i) {
    ChannelResult& r = results[i];
    r.plant = plant_of(plants, channels[i].channel);
    r.range = control::handling_range(channels[i].channel, w0, limits);
    const control::LoopSettings loop{t.interval_s, t.motor_lag_s, r.range.min, r.range.max};
    try {
      r.tuned = control::tune_pd(r.plant, loop, t.requests[i]);
    } catch (const control::TuningError& e) {
      throw c.error_at(std::string("tune.") + channels[i].name + ".settling_time_s", e.what());
    }
    r.paper = gains_of(paper, channels[i].channel);
    r.paper_response = control::step_response(r.plant, r.paper, loop, t.requests[i].step,
                                              r.tuned.response.t_s.empty() ? 3.0 * t.requests[i].settling_time_s
                                                                           : r.tuned.response.t_s.back());
  }

  OutputDir out(options.out_dir);
  JsonWriter j;
  j.begin_object();
  j.key("case").value(c.source());
  j.key("hover_omega_radps").value(w0);
  j.key("speed_limits_radps").array({limits.min_radps, limits.max_radps});
  j.key("control_interval_s").value(t.interval_s).key("motor_lag_s").value(t.motor_lag_s);
  j.key("K_T_N_per_radps").value(2.0 * t.law.thrust_coeff * w0);
  j.key("K_A_Nm_per_radps").value(2.0 * t.law.torque_coeff * w0);
  j.key("channels").begin_object();
  for (std::size_t i = 0; i < channels.size(); ++i) {
    const ChannelResult& r = results[i];
    j.key(channels[i].name).begin_object();
    j.key("target").value(channels[i].target).key("target_unit").value(channels[i].unit);
    j.key("plant_gain").value(r.plant.gain).key("plant_feedthrough").value(r.plant.feedthrough);
    j.key("handling_range_radps").array({r.range.min, r.range.max});
    j.key("requested_settling_time_s").value(t.requests[i].settling_time_s).key("step").value(t.requests[i].step);
    j.key("tuned").begin_object();
    write_response(j, r.tuned.gains, r.tuned.response);
    j.end_object();
    j.key("paper_table5").begin_object();
    write_response(j, r.paper, r.paper_response);
    j.end_object();
    j.end_object();
  }
  j.end_object();
  j.end_object();
  {
    std::ofstream f(out.file("tune.json"));
    f << j.str();
    if (!f) throw std::runtime_error("could not write " + out.file("tune.json").string());
  }

  Figure fig;
  fig.columns = 2;
  fig.width_px = 1400;
  fig.height_px = 1600;
  for (std::size_t i = 0; i < channels.size(); ++i) {
    const ChannelResult& r = results[i];
    const double step = t.requests[i].step;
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
  write_png(fig, out.file("tune.png"));
  out.commit();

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
  fmt::print("wrote {}/tune.json and tune.png\n", out.final_path().string());
  return ok;
}

}  // namespace evtol::app
