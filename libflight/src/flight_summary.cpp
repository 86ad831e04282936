#include "flight/flight_summary.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include "rigid/euler_angles.hpp"

namespace evtol::flight {
namespace {

// The steady yaw is judged on the flight's last seconds, once the approach has died out.
constexpr double kSteadyWindowS = 2.0;

struct Mean {
  double sum = 0.0;
  long n = 0;
  void add(double x) { sum += x, ++n; }
  [[nodiscard]] std::optional<double> value() const { return n > 0 ? std::optional<double>(sum / n) : std::nullopt; }
};

// The yaw rate the flight settles at: the mean over the last kSteadyWindowS, where every sample
// yaws and the rate varies by at most 2 % of the target. Model mode settles on the target; with
// the flow's yaw damping against a P-type rate loop it levels off below it.
std::optional<double> settled_yaw_rate(const std::vector<FlightSample>& h, double target) {
  const double from = h.back().t_s - kSteadyWindowS;
  if (h.front().t_s > from) return std::nullopt;
  Mean rate;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const FlightSample& r : h) {
    if (r.t_s < from) continue;
    if (!r.yawing) return std::nullopt;
    const double w = r.state.angular_velocity.y();
    rate.add(w), lo = std::min(lo, w), hi = std::max(hi, w);
  }
  if (!rate.value() || hi - lo > 0.02 * std::abs(target)) return std::nullopt;
  return rate.value();
}

}  // namespace

FlightSummary summarize(const std::vector<FlightSample>& h, const SummaryInputs& in) {
  FlightSummary s;
  if (h.empty()) return s;
  s.steps = static_cast<long>(h.size()) - 1;
  s.hover_omega_radps = in.hover_omega_radps;
  s.target_altitude_m = h.back().target_altitude_m;
  const double target = s.target_altitude_m;
  const double deg = 180.0 / std::numbers::pi;

  // The rudder ratio's spin-up ends at 98 % of the rate the yaw settles at: the target where the
  // settled rate is within 2 % of it, else the settled rate itself (the yaw levelled off short).
  s.yaw_rate_settled_radps = settled_yaw_rate(h, in.yaw_rate_target_radps);
  const double tolerance = 0.02 * in.yaw_rate_target_radps;
  const double steady_rate = s.yaw_rate_settled_radps && std::abs(*s.yaw_rate_settled_radps - in.yaw_rate_target_radps) > tolerance
                                 ? *s.yaw_rate_settled_radps
                                 : in.yaw_rate_target_radps;

  bool plateau_started = false;
  double plateau_error = 0.0;
  Mean climb_throttle, hover_throttle, spinup_rudder, steady_rudder;
  std::optional<double> rise_end, spinup_end;
  s.max_altitude_m = h.front().state.position.y();
  for (const FlightSample& r : h) {
    const double y = r.state.position.y();
    const double vy = r.state.velocity.y();
    const double yaw_rate = r.state.angular_velocity.y();
    s.max_altitude_m = std::max(s.max_altitude_m, y);
    s.max_climb_rate_mps = std::max(s.max_climb_rate_mps, vy);
    s.max_yaw_rate_radps = std::max(s.max_yaw_rate_radps, yaw_rate);
    const evtol::rigid::EulerAngles a = evtol::rigid::euler_angles(r.state.orientation);
    s.max_abs_roll_deg = std::max(s.max_abs_roll_deg, std::abs(a.roll) * deg);
    s.max_abs_pitch_deg = std::max(s.max_abs_pitch_deg, std::abs(a.pitch) * deg);
    s.max_unallocated_rudder_radps = std::max(s.max_unallocated_rudder_radps, std::abs(r.unallocated.rudder));
    if (!s.time_to_target_s && std::abs(y - target) <= 0.01 * target) s.time_to_target_s = r.t_s;

    const bool capped = r.target_altitude_m - y > in.yaw_start_distance_m;
    if (!plateau_started && capped && std::abs(vy - in.max_climb_speed_mps) <= 0.01 * in.max_climb_speed_mps) {
      plateau_started = true;
    }
    if (plateau_started && capped) {
      plateau_error = std::max(plateau_error, std::abs(vy - in.max_climb_speed_mps) / in.max_climb_speed_mps);
      climb_throttle.add(r.handling.throttle);
    }
    if (s.time_to_target_s) hover_throttle.add(r.handling.throttle);

    if (r.yawing && !s.yaw_start_s) {
      s.yaw_start_s = r.t_s;
      s.yaw_start_altitude_m = y;
    }
    if (s.yaw_start_s) {
      if (!rise_end && yaw_rate >= 0.98 * in.yaw_rate_target_radps) rise_end = r.t_s;
      if (!spinup_end && yaw_rate >= 0.98 * steady_rate) spinup_end = r.t_s;
      if (!spinup_end) spinup_rudder.add(std::abs(r.handling.rudder));
      else if (r.t_s >= h.back().t_s - kSteadyWindowS && std::abs(yaw_rate - steady_rate) <= tolerance) {
        steady_rudder.add(std::abs(r.handling.rudder));
      }
    }
  }
  s.altitude_overshoot_m = std::max(0.0, s.max_altitude_m - target);
  if (plateau_started) s.climb_plateau_max_error_fraction = plateau_error;
  s.final_yaw_rate_radps = h.back().state.angular_velocity.y();
  if (s.yaw_start_s && rise_end) s.yaw_rate_rise_s = *rise_end - *s.yaw_start_s;
  if (climb_throttle.value() && hover_throttle.value()) {
    s.throttle_climb_to_hover = *climb_throttle.value() / *hover_throttle.value();
  }
  // Without aerodynamic yaw damping (model mode) the steady rudder is ~0 and the ratio says
  // nothing: report it only where the steady value is at least 1 % of the spin-up value.
  if (spinup_rudder.value() && steady_rudder.value() && *steady_rudder.value() >= 0.01 * *spinup_rudder.value()) {
    s.rudder_spinup_to_steady = *spinup_rudder.value() / *steady_rudder.value();
  }
  return s;
}

}  // namespace evtol::flight
