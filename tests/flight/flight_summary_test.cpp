// The yaw figures of the flight summary against the analytic yaw response of a rate loop
// h = kp (w_t - w) with a linear yaw damping c w: I dw/dt = K h - c w gives
//   w(t) = w_s (1 - exp(-t / tau)),  w_s = K kp w_t / (K kp + c),  tau = I / (K kp + c),
// so the spin-up to 98 % of w_s lasts tau ln 50, its mean rudder is
//   kp [(w_t - w_s) + 0.98 w_s tau / (tau ln 50)],
// and the steady rudder is kp (w_t - w_s).
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "flight/flight_summary.hpp"

namespace {

using evtol::flight::FlightSample;

constexpr double kTarget = std::numbers::pi;
constexpr double kKp = 28.0;      // rudder [rad/s] per rad/s of yaw-rate error
constexpr double kTau = 0.8;      // [s]
constexpr double kYawStart = 1.0; // [s]
constexpr double kDt = 1e-3;      // [s], the history's sampling

// A hovering aircraft that starts yawing at kYawStart and settles at `settled` rad/s.
std::vector<FlightSample> yaw_history(double settled, double end_s) {
  std::vector<FlightSample> h;
  const long n = std::lround(end_s / kDt);
  for (long i = 0; i <= n; ++i) {
    FlightSample r;
    r.t_s = static_cast<double>(i) * kDt;
    r.target_altitude_m = 12.0;
    r.state.position.y() = 12.0;
    r.yawing = r.t_s >= kYawStart;
    const double w = r.yawing ? settled * (1.0 - std::exp(-(r.t_s - kYawStart) / kTau)) : 0.0;
    r.state.angular_velocity.y() = w;
    r.handling.throttle = 190.0;
    r.handling.rudder = r.yawing ? kKp * (kTarget - w) : 0.0;
    h.push_back(r);
  }
  return h;
}

evtol::flight::FlightSummary summarize(const std::vector<FlightSample>& h) {
  return evtol::flight::summarize(h, {15.0 / 3.6, kTarget, 1.0, 190.0});
}

}  // namespace

TEST_CASE("the yaw that levels off short of its target gives the rudder ratio of its settled rate",
          "[flight][unit]") {
  const double settled = 0.82 * kTarget;  // damping c = 0.22 K kp
  const auto s = summarize(yaw_history(settled, 20.0));
  REQUIRE(s.yaw_rate_settled_radps.has_value());
  CHECK(*s.yaw_rate_settled_radps == Approx(settled).epsilon(1e-9));
  CHECK_FALSE(s.yaw_rate_rise_s.has_value());  // the target itself is never reached
  const double spinup_s = kTau * std::log(50.0);
  const double spinup_rudder = kKp * ((kTarget - settled) + 0.98 * settled * kTau / spinup_s);
  const double steady_rudder = kKp * (kTarget - settled);
  REQUIRE(s.rudder_spinup_to_steady.has_value());
  // The mean over 1 ms samples stands for the integral: within dt / spinup_s.
  CHECK(*s.rudder_spinup_to_steady == Approx(spinup_rudder / steady_rudder).epsilon(2e-3));
}

TEST_CASE("the yaw that reaches its target keeps the target as the steady rate", "[flight][unit]") {
  SECTION("without damping the steady rudder vanishes and the ratio is not reported") {
    const auto s = summarize(yaw_history(kTarget, 20.0));
    REQUIRE(s.yaw_rate_settled_radps.has_value());
    CHECK(*s.yaw_rate_settled_radps == Approx(kTarget).epsilon(1e-9));
    REQUIRE(s.yaw_rate_rise_s.has_value());
    CHECK(*s.yaw_rate_rise_s == Approx(kTau * std::log(50.0)).margin(kDt));
    CHECK_FALSE(s.rudder_spinup_to_steady.has_value());
  }
  SECTION("settled within 2 % of the target, the spin-up still ends at 98 % of the target") {
    const double settled = 0.99 * kTarget;
    const auto s = summarize(yaw_history(settled, 20.0));
    REQUIRE(s.yaw_rate_rise_s.has_value());
    // 98 % of the target is 0.98 / 0.99 of the settled rate.
    const double rise_s = -kTau * std::log(1.0 - 0.98 / 0.99);
    CHECK(*s.yaw_rate_rise_s == Approx(rise_s).margin(kDt));
    const double spinup_rudder = kKp * ((kTarget - settled) + settled * kTau * (0.98 / 0.99) / rise_s);
    REQUIRE(s.rudder_spinup_to_steady.has_value());
    CHECK(*s.rudder_spinup_to_steady == Approx(spinup_rudder / (kKp * (kTarget - settled))).epsilon(2e-3));
  }
}

TEST_CASE("a yaw still rising at the flight's end has no settled rate and no rudder ratio", "[flight][unit]") {
  // Two time constants after the start the rate still climbs by more than 2 % of the target in
  // the last 2 s.
  const auto s = summarize(yaw_history(0.82 * kTarget, kYawStart + 2.5 * kTau + 0.5));
  CHECK_FALSE(s.yaw_rate_settled_radps.has_value());
  CHECK_FALSE(s.rudder_spinup_to_steady.has_value());
}

TEST_CASE("a flight whose last 2 s are not all yawing has no settled yaw rate", "[flight][unit]") {
  const auto s = summarize(yaw_history(kTarget, kYawStart + 1.5));
  CHECK_FALSE(s.yaw_rate_settled_radps.has_value());
  CHECK_FALSE(s.rudder_spinup_to_steady.has_value());
}
