// The flight's targets: Eq. 6 climb speed, the yaw start latch, a changing target altitude.
#include <numbers>

#include <catch2/catch.hpp>

#include <control/flight_targets.hpp>

using namespace evtol::control;

TEST_CASE("Eq. 6: v [km/h] = 15 (y_target - y) [m], capped at 15 km/h both ways",
          "[control][targets]") {
  const double kmh = 1.0 / 3.6;
  CHECK(climb_speed_target(12.0, 11.5) == Approx(7.5 * kmh).epsilon(1e-15));
  CHECK(climb_speed_target(12.0, 11.8) == Approx(3.0 * kmh).epsilon(1e-12));
  CHECK(climb_speed_target(12.0, 12.0) == 0.0);
  CHECK(climb_speed_target(12.0, 11.0) == Approx(15.0 * kmh).epsilon(1e-15));  // exactly at the cap
  CHECK(climb_speed_target(12.0, 0.0) == Approx(15.0 * kmh).epsilon(1e-15));
  CHECK(climb_speed_target(12.0, 12.3) == Approx(-4.5 * kmh).epsilon(1e-12));
  CHECK(climb_speed_target(12.0, 30.0) == Approx(-15.0 * kmh).epsilon(1e-15));
  // In SI the gain is 4.1667 1/s and the cap 4.1667 m/s.
  CHECK(FlightTargetSettings{}.climb_gain_per_s == Approx(4.16667).epsilon(1e-5));
  CHECK(FlightTargetSettings{}.max_climb_speed_mps == Approx(4.16667).epsilon(1e-5));
}

TEST_CASE("yaw starts 1 m before the target altitude and stays on", "[control][targets]") {
  FlightTargets targets(12.0);
  RateTargets r = targets.update(0.0);
  CHECK(r.yaw_radps == 0.0);
  CHECK(r.roll_radps == 0.0);
  CHECK(r.pitch_radps == 0.0);
  CHECK(targets.update(10.99).yaw_radps == 0.0);
  CHECK_FALSE(targets.yawing());
  r = targets.update(11.0);
  CHECK(targets.yawing());
  CHECK(r.yaw_radps == std::numbers::pi);
  CHECK(r.roll_radps == 0.0);
  CHECK(r.pitch_radps == 0.0);
  // Latched: a dip below the start altitude does not stop the yaw.
  CHECK(targets.update(9.0).yaw_radps == std::numbers::pi);
  CHECK(targets.update(9.0).climb_mps == Approx(15.0 / 3.6).epsilon(1e-15));
}

TEST_CASE("the target altitude may change in flight", "[control][targets]") {
  FlightTargets targets(12.0);
  CHECK(targets.update(8.0).climb_mps == Approx(15.0 / 3.6).epsilon(1e-15));
  targets.set_target_altitude(18.0);  // the paper's second case, changed while climbing
  CHECK(targets.target_altitude_m() == 18.0);
  CHECK(targets.update(11.5).yaw_radps == 0.0);  // 11 m no longer starts the yaw
  CHECK(targets.update(16.9).yaw_radps == 0.0);
  CHECK(targets.update(17.5).climb_mps == Approx(7.5 / 3.6).epsilon(1e-12));
  CHECK(targets.yawing());

  // A descent starts the yaw within 1 m from above.
  FlightTargets down(5.0);
  CHECK(down.update(7.0).climb_mps == Approx(-15.0 / 3.6).epsilon(1e-15));
  CHECK_FALSE(down.yawing());
  CHECK(down.update(5.9).yaw_radps == std::numbers::pi);
}
