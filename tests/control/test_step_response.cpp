// The sampled step response used for tuning: exact discretisation and its metrics.
#include <cmath>

#include <catch2/catch.hpp>

#include <control/step_response.hpp>

using namespace evtol::control;

namespace {

// Reference: the same loop with the lag and plant integrated by RK4 on many sub-steps.
struct Reference {
  std::vector<double> output;
  double y_max;
};

Reference fine_reference(const SisoPlant& p, const PdGains& gains, const LoopSettings& s,
                         double step, int samples, int substeps) {
  Reference ref{{}, 0.0};
  double y = 0.0, u = 0.0, e_prev = 0.0;
  const double h_sub = s.interval_s / substeps;
  for (int k = 0; k <= samples; ++k) {
    ref.output.push_back(y);
    const double e = step - y;
    double h = gains.kp * e + gains.kd * (e - e_prev) / s.interval_s;
    e_prev = e;
    h = std::min(std::max(h, s.handling_min), s.handling_max);
    // State (y, u); du/dt = (h - u)/lag, dy/dt = g u + f du/dt.
    const auto rhs = [&](double /*yy*/, double uu, double& dy, double& du) {
      du = (h - uu) / s.motor_lag_s;
      dy = p.gain * uu + p.feedthrough * du;
    };
    for (int j = 0; j < substeps && k < samples; ++j) {
      double k1y, k1u, k2y, k2u, k3y, k3u, k4y, k4u;
      rhs(y, u, k1y, k1u);
      rhs(y + 0.5 * h_sub * k1y, u + 0.5 * h_sub * k1u, k2y, k2u);
      rhs(y + 0.5 * h_sub * k2y, u + 0.5 * h_sub * k2u, k3y, k3u);
      rhs(y + h_sub * k3y, u + h_sub * k3u, k4y, k4u);
      y += h_sub / 6.0 * (k1y + 2 * k2y + 2 * k3y + k4y);
      u += h_sub / 6.0 * (k1u + 2 * k2u + 2 * k3u + k4u);
      ref.y_max = std::max(ref.y_max, y);
    }
  }
  return ref;
}

}  // namespace

TEST_CASE("step_response without lag is the exact discrete P loop", "[control][step]") {
  const SisoPlant plant{0.2};
  const LoopSettings s{0.01, 0.0, -1e9, 1e9};
  const double kp = 40.0, step = 2.0;
  const StepResponse r = step_response(plant, {kp, 0.0}, s, step, 3.0);
  REQUIRE(r.output.size() == 301);
  const double ratio = 1.0 - plant.gain * s.interval_s * kp;  // e_{k+1} = ratio e_k
  for (std::size_t k = 0; k < r.output.size(); ++k) {
    CAPTURE(k);
    CHECK(r.t_s[k] == Approx(0.01 * static_cast<double>(k)).margin(1e-12));
    CHECK(r.output[k] == Approx(step * (1.0 - std::pow(ratio, static_cast<double>(k)))).margin(1e-12));
    CHECK(r.handling[k] == Approx(kp * step * std::pow(ratio, static_cast<double>(k))).margin(1e-9));
  }
  CHECK(r.overshoot_fraction == 0.0);
  CHECK_FALSE(r.saturated);
  CHECK(r.peak_abs_handling == kp * step);
  // The 2 % band is entered between the samples that bracket ratio^k = 0.02.
  const double k_settle = std::log(0.02) / std::log(ratio);
  CAPTURE(r.settling_time_s, k_settle);
  CHECK(r.settling_time_s >= 0.01 * std::floor(k_settle));
  CHECK(r.settling_time_s <= 0.01 * std::ceil(k_settle));
  const double k10 = std::log(0.9) / std::log(ratio), k90 = std::log(0.1) / std::log(ratio);
  CHECK(r.rise_time_s == Approx(0.01 * (k90 - k10)).margin(0.01));
}

TEST_CASE("step_response detects overshoot, saturation and the derivative kick", "[control][step]") {
  const SisoPlant plant{0.2};
  SECTION("gain past the sampled stability margin's half way overshoots") {
    // g T Kp = 1.5: e_k = (-0.5)^k step, so y_1 = 1.5 step.
    const StepResponse r = step_response(plant, {750.0, 0.0}, {0.01, 0.0, -1e9, 1e9}, 1.0, 1.0);
    CHECK(r.overshoot_fraction == Approx(0.5).epsilon(1e-12));
  }
  SECTION("clipping is reported and bounds the handling") {
    const StepResponse r = step_response(plant, {40.0, 0.0}, {0.01, 0.0, -30.0, 30.0}, 2.0, 3.0);
    CHECK(r.saturated);
    CHECK(r.peak_abs_handling == 30.0);
    for (double h : r.handling) CHECK(std::abs(h) <= 30.0);
  }
  SECTION("the first command carries Kd * step / interval") {
    const StepResponse r = step_response(plant, {3.0, 0.5}, {0.01, 0.05, -1e9, 1e9}, 2.0, 0.5);
    CHECK(r.handling[0] == Approx((3.0 + 0.5 / 0.01) * 2.0).epsilon(1e-14));
  }
  SECTION("negative steps mirror positive ones") {
    const LoopSettings s{0.01, 0.05, -1e9, 1e9};
    const StepResponse up = step_response(plant, {20.0, 0.1}, s, 1.5, 2.0);
    const StepResponse down = step_response(plant, {20.0, 0.1}, s, -1.5, 2.0);
    for (std::size_t k = 0; k < up.output.size(); ++k) CHECK(down.output[k] == -up.output[k]);
    CHECK(down.settling_time_s == up.settling_time_s);
    CHECK(down.overshoot_fraction == up.overshoot_fraction);
  }
  CHECK_THROWS_AS(step_response(plant, {1, 0}, {0.0, 0.0, -1, 1}, 1.0, 1.0), std::invalid_argument);
  CHECK_THROWS_AS(step_response(plant, {1, 0}, {0.01, -0.1, -1, 1}, 1.0, 1.0), std::invalid_argument);
  CHECK_THROWS_AS(step_response(plant, {1, 0}, {0.01, 0.0, 1, -1}, 1.0, 1.0), std::invalid_argument);
  CHECK_THROWS_AS(step_response(plant, {1, 0}, {0.01, 0.0, -1, 1}, 0.0, 1.0), std::invalid_argument);
}

TEST_CASE("step_response integrates lag and feedthrough exactly", "[control][step]") {
  // Against RK4 with 200 sub-steps per interval, for an underdamped case so that the
  // intra-interval maximum matters too.
  const SisoPlant plant{0.09, 0.001};
  const LoopSettings s{0.02, 0.05, -150.0, 150.0};
  const PdGains gains{150.0, 0.3};
  const double step = 0.5;
  const StepResponse r = step_response(plant, gains, s, step, 2.0);
  const Reference ref = fine_reference(plant, gains, s, step, 100, 200);
  REQUIRE(r.output.size() == ref.output.size());
  for (std::size_t k = 0; k < r.output.size(); ++k) {
    CAPTURE(k);
    CHECK(r.output[k] == Approx(ref.output[k]).margin(1e-9));
  }
  CAPTURE(r.overshoot_fraction);
  REQUIRE(r.overshoot_fraction > 0.01);
  CHECK(r.overshoot_fraction == Approx(ref.y_max / step - 1.0).margin(1e-6));
}
