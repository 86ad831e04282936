// PD tuning of the four channels of the 400 kg aircraft against the sampled loop with a motor
// lag and the speed limits: no overshoot, the requested settling time within 5 %, the handling
// within the limits; an infeasible request says what is feasible.
#include <cmath>
#include <numbers>
#include <string>

#include <catch2/catch.hpp>

#include "sd03_fixture.hpp"

using namespace evtol::control;

namespace {

constexpr double kInterval_s = 0.01;
constexpr double kMotorLag_s = 0.05;

LoopSettings loop_for(Channel c) {
  const double w0 = sd03::hover_omega();
  const HandlingRange r = handling_range(c, w0, default_speed_limits(w0));
  return LoopSettings{kInterval_s, kMotorLag_s, r.min, r.max};
}

void check_tuned(const SisoPlant& plant, const LoopSettings& loop, const TuneRequest& req,
                 const TuneResult& t) {
  CAPTURE(t.gains.kp, t.gains.kd, t.response.settling_time_s, t.response.peak_abs_handling,
          t.response.rise_time_s, t.response.overshoot_fraction);
  CHECK(t.gains.kp > 0.0);
  CHECK(t.gains.kd >= 0.0);
  CHECK(t.response.overshoot_fraction <= kOvershootTolerance);
  CHECK(std::abs(t.response.settling_time_s / req.settling_time_s - 1.0) <= 0.05);
  CHECK_FALSE(t.response.saturated);
  for (double h : t.response.handling) {
    CHECK(h >= loop.handling_min);
    CHECK(h <= loop.handling_max);
  }
  // The reported response is the one the gains give.
  const StepResponse again = step_response(plant, t.gains, loop, req.step,
                                           t.response.t_s.back());
  CHECK(again.settling_time_s == t.response.settling_time_s);
  CHECK(again.peak_abs_handling == t.response.peak_abs_handling);
  // The sampled output never exceeds the step by more than the round-off tolerance.
  for (double y : again.output) CHECK(y / req.step <= 1.0 + kOvershootTolerance);
}

}  // namespace

TEST_CASE("tune_pd meets the request on each channel of the 400 kg aircraft", "[control][tuning]") {
  const ChannelPlants plants = linear_plants(sd03::layout(), sd03::law(), sd03::airframe());

  SECTION("climb: 15 km/h step in 3 s") {
    const TuneRequest req{3.0, 15.0 / 3.6};
    const LoopSettings loop = loop_for(Channel::throttle);
    check_tuned(plants.climb, loop, req, tune_pd(plants.climb, loop, req));
  }
  SECTION("roll: 0.5 rad/s step in 1 s") {
    const TuneRequest req{1.0, 0.5};
    const LoopSettings loop = loop_for(Channel::aileron);
    check_tuned(plants.roll, loop, req, tune_pd(plants.roll, loop, req));
  }
  SECTION("pitch: 0.5 rad/s step in 1 s") {
    const TuneRequest req{1.0, 0.5};
    const LoopSettings loop = loop_for(Channel::elevator);
    check_tuned(plants.pitch, loop, req, tune_pd(plants.pitch, loop, req));
  }
  SECTION("yaw: pi rad/s step in 25 s") {
    const TuneRequest req{25.0, std::numbers::pi};
    const LoopSettings loop = loop_for(Channel::rudder);
    check_tuned(plants.yaw, loop, req, tune_pd(plants.yaw, loop, req));
  }
  SECTION("yaw with rotor inertia (feedthrough): pi rad/s step in 25 s") {
    const ChannelPlants with_rotors =
        linear_plants(sd03::layout(), sd03::law(), sd03::airframe(0.6));
    const TuneRequest req{25.0, std::numbers::pi};
    const LoopSettings loop = loop_for(Channel::rudder);
    check_tuned(with_rotors.yaw, loop, req, tune_pd(with_rotors.yaw, loop, req));
  }
  SECTION("descent: -15 km/h step in 3 s uses the lower throttle limit") {
    const TuneRequest req{3.0, -15.0 / 3.6};
    const LoopSettings loop = loop_for(Channel::throttle);
    check_tuned(plants.climb, loop, req, tune_pd(plants.climb, loop, req));
  }
}

TEST_CASE("tune_pd uses the derivative gain when the request is near the limit",
          "[control][tuning]") {
  // A small roll step leaves room for the derivative kick; a request faster than the
  // fastest proportional-only response needs Kd > 0.
  const ChannelPlants plants = linear_plants(sd03::layout(), sd03::law(), sd03::airframe());
  const LoopSettings loop = loop_for(Channel::aileron);
  const TuneRequest req{0.45, 0.1};
  const TuneResult t = tune_pd(plants.roll, loop, req);
  check_tuned(plants.roll, loop, req, t);
  CHECK(t.gains.kd > 0.0);
  // With Kd = 0 the same request cannot be met.
  bool p_only_met = false;
  for (double kp = 1.0; kp < loop.handling_max / req.step; kp *= 1.01) {
    const StepResponse r = step_response(plants.roll, {kp, 0.0}, loop, req.step, 3 * req.settling_time_s);
    if (r.overshoot_fraction <= kOvershootTolerance && !r.saturated &&
        r.settling_time_s <= req.settling_time_s * 1.05)
      p_only_met = true;
  }
  CHECK_FALSE(p_only_met);
}

TEST_CASE("tune_pd reports an infeasible request and the fastest feasible time", "[control][tuning]") {
  const ChannelPlants plants = linear_plants(sd03::layout(), sd03::law(), sd03::airframe());
  const LoopSettings loop = loop_for(Channel::rudder);
  const TuneRequest req{5.0, std::numbers::pi};
  double fastest = 0.0;
  try {
    (void)tune_pd(plants.yaw, loop, req);
    FAIL("an infeasible request was tuned");
  } catch (const TuningError& e) {
    fastest = e.fastest_feasible_settling_s();
    const std::string what = e.what();
    CAPTURE(what);
    CHECK(what.find("fastest feasible settling time") != std::string::npos);
  }
  CAPTURE(fastest);
  // Within +-0.6 w0 of rudder a pi rad/s step needs well over 10 s.
  CHECK(fastest > 10.0);
  CHECK(std::isfinite(fastest));
  // The reported time is indeed feasible.
  const TuneRequest just_feasible{fastest * 1.02, std::numbers::pi};
  check_tuned(plants.yaw, loop, just_feasible, tune_pd(plants.yaw, loop, just_feasible));

  // No room towards the step at all.
  const LoopSettings no_room{kInterval_s, kMotorLag_s, -10.0, 0.0};
  CHECK_THROWS_AS(tune_pd(plants.yaw, no_room, req), TuningError);
  CHECK_THROWS_AS(tune_pd(plants.yaw, loop, TuneRequest{0.0, 1.0}), std::invalid_argument);
}

TEST_CASE("Table 5 is stored verbatim and read in SI saturates the default limits",
          "[control][tuning]") {
  const ChannelGains g = paper_table5_gains();
  CHECK(g.throttle.kp == 2e4);
  CHECK(g.throttle.kd == 1e4);
  CHECK(g.aileron.kp == 3e2);
  CHECK(g.aileron.kd == 1e2);
  CHECK(g.rudder.kp == 5e3);
  CHECK(g.rudder.kd == 8e3);
  CHECK(g.elevator.kp == 2e3);
  CHECK(g.elevator.kd == 8e2);

  const ChannelPlants plants = linear_plants(sd03::layout(), sd03::law(), sd03::airframe());
  const StepResponse climb =
      step_response(plants.climb, g.throttle, loop_for(Channel::throttle), 15.0 / 3.6, 5.0);
  CHECK(climb.saturated);
}
