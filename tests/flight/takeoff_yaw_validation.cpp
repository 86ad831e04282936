// The paper's flight in model mode, both cases, against the requirements of the scenario: the
// Eq. 6 climb at 15 km/h, the altitude reached without more than 0.3 m of overshoot, the yaw
// started within one control step of target - 1 m and held at pi rad/s, the attitude level,
// and the hover speed of the propeller law.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <optional>

#include "case_file.hpp"
#include "flight/flight_summary.hpp"
#include "flight_case_reader.hpp"

namespace {

struct Flown {
  evtol::flight::FlightCase input;
  evtol::flight::PreparedFlight prepared;
  std::vector<evtol::flight::FlightSample> history;
  evtol::flight::FlightSummary summary;
};

Flown fly(const std::string& file, std::optional<evtol::control::RingLayoutParams> ring = {}) {
  evtol::app::CaseFile c = evtol::app::CaseFile::from_file(std::string(EVTOL_EXAMPLES_DIR) + "/takeoff_yaw/" + file);
  evtol::flight::FlightCase input = evtol::app::read_flight_case(c);
  input.rotor_ring = ring;
  evtol::flight::PreparedFlight prepared = evtol::flight::prepare(input);
  Flown f{std::move(input), std::move(prepared), {}, {}};
  const evtol::flight::PropellerLawModel aero(f.prepared.mass.layout, f.input.law, f.input.drag);
  auto schedule = evtol::flight::scenario_schedule(f.input);
  f.history = evtol::flight::simulate(f.prepared.airframe, f.prepared.settings, aero, schedule);
  f.summary = evtol::flight::summarize(f.history, {f.input.targets.max_climb_speed_mps, f.input.targets.yaw_rate_radps,
                                                   f.input.targets.yaw_start_distance_m, f.prepared.hover_omega_radps});
  return f;
}

}  // namespace

TEST_CASE("the takeoff, climb and yaw of the paper in model mode", "[flight][validation]") {
  const std::string file = GENERATE(as<std::string>{}, "alt12.toml", "alt12to18.toml");
  CAPTURE(file);
  const Flown f = fly(file);
  const auto& s = f.summary;
  const double final_target = f.input.change ? f.input.change->new_target_altitude_m : f.input.target_altitude_m;
  REQUIRE(s.target_altitude_m == final_target);

  SECTION("the altitude is reached with less than 0.3 m of overshoot") {
    REQUIRE(s.time_to_target_s.has_value());
    CHECK(s.altitude_overshoot_m < 0.3);
    CHECK(std::abs(f.history.back().state.position.y() - final_target) < 0.01);
  }
  SECTION("the climb holds 15 km/h within 1 % on the plateau") {
    REQUIRE(s.climb_plateau_max_error_fraction.has_value());
    CHECK(*s.climb_plateau_max_error_fraction <= 0.01);
    CHECK(s.max_climb_rate_mps <= f.input.targets.max_climb_speed_mps * 1.01);
  }
  SECTION("the yaw starts within one control step of passing target - 1 m") {
    REQUIRE(s.yaw_start_s.has_value());
    double crossing = -1.0;
    for (const auto& r : f.history) {
      if (r.state.position.y() >= final_target - f.input.targets.yaw_start_distance_m) {
        crossing = r.t_s;
        break;
      }
    }
    REQUIRE(crossing >= 0.0);
    CHECK(std::abs(*s.yaw_start_s - crossing) <= f.input.interval_s * 1.0000001);
    // Not before the target change: with 12 -> 18 m the yaw starts near 17 m, not 11 m.
    CHECK(*s.yaw_start_altitude_m >= final_target - f.input.targets.yaw_start_distance_m - 0.02);
  }
  SECTION("the yaw rate reaches pi rad/s within 2 % and never overshoots it by more than 2 %") {
    const double target = std::numbers::pi;
    CHECK(s.final_yaw_rate_radps >= 0.98 * target);
    CHECK(s.max_yaw_rate_radps <= 1.02 * target);
  }
  SECTION("the attitude stays level") {
    CHECK(s.max_abs_roll_deg < 0.5);
    CHECK(s.max_abs_pitch_deg < 0.5);
  }
  SECTION("the hover speed is the propeller law's w0 = sqrt(m g / (8 A))") {
    const double w0 = std::sqrt(f.input.mass_kg * f.input.g / (8.0 * f.input.law.thrust_coeff));
    double mean = 0.0;
    for (double w : f.history.back().omega_radps) mean += w / 8.0;
    CHECK(mean == Approx(w0).epsilon(0.005));
    CHECK(s.hover_omega_radps == Approx(w0).epsilon(1e-12));
  }
}

// The same case with a quadrotor in X and a hexacopter for the four coaxial pairs, on the pairs'
// circle (1.2 m fore-aft and sideways) at their mid height: the same controller, tuned on the
// new layout's plants, and the mixing by its geometry (mixing.hpp) fly the same scenario.
TEST_CASE("a quadrotor and a hexacopter fly the paper's takeoff, climb and yaw in model mode", "[flight][validation]") {
  const int rotors = GENERATE(4, 6);
  CAPTURE(rotors);
  const Flown f = fly("alt12.toml", evtol::control::RingLayoutParams{rotors, std::hypot(1.2, 1.2), 0.25, rotors == 4 ? 45.0 : 0.0});
  const auto& s = f.summary;
  REQUIRE(f.prepared.mass.layout.count() == rotors);
  REQUIRE(f.history.back().omega_radps.size() == static_cast<std::size_t>(rotors));
  CHECK(s.hover_omega_radps == Approx(std::sqrt(f.input.mass_kg * f.input.g / (rotors * f.input.law.thrust_coeff))).epsilon(1e-12));
  REQUIRE(s.time_to_target_s.has_value());
  CHECK(s.altitude_overshoot_m < 0.3);
  CHECK(std::abs(f.history.back().state.position.y() - f.input.target_altitude_m) < 0.01);
  REQUIRE(s.climb_plateau_max_error_fraction.has_value());
  CHECK(*s.climb_plateau_max_error_fraction <= 0.01);
  CHECK(s.max_abs_roll_deg < 0.5);
  CHECK(s.max_abs_pitch_deg < 0.5);
  CHECK(s.final_yaw_rate_radps >= 0.98 * std::numbers::pi);
  CHECK(s.max_yaw_rate_radps <= 1.02 * std::numbers::pi);
}
