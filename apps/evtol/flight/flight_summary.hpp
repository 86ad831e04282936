#pragma once
// The headline figures of a flight, computed from its history. Definitions (also in the README):
// - time_to_target_s: first time the altitude is within 1 % of the final target altitude;
// - the climb plateau: samples after the climb rate first comes within 1 % of the Eq. 6 cap,
//   while the target altitude is still more than the yaw-start distance away (Eq. 6 capped);
// - hover: samples from time_to_target_s on (the target altitude held, yawing or not);
// - yaw spin-up: from the yaw start until the yaw rate first reaches 98 % of its target;
//   steady yaw: the last 2 s of the flight, where the rate is within 2 % of its target.
#include <optional>
#include <vector>

#include "flight/flight_sim.hpp"

namespace evtol::flight {

struct SummaryInputs {
  double max_climb_speed_mps;  // the Eq. 6 cap
  double yaw_rate_target_radps;
  double yaw_start_distance_m;
  double hover_omega_radps;
};

struct FlightSummary {
  double target_altitude_m = 0.0;
  double max_altitude_m = 0.0;
  double altitude_overshoot_m = 0.0;
  std::optional<double> time_to_target_s;
  double max_climb_rate_mps = 0.0;
  std::optional<double> climb_plateau_max_error_fraction;  // max |v - cap| / cap on the plateau
  std::optional<double> yaw_start_s;
  std::optional<double> yaw_start_altitude_m;
  double max_yaw_rate_radps = 0.0;
  double final_yaw_rate_radps = 0.0;
  std::optional<double> yaw_rate_rise_s;  // from the yaw start to 98 % of the target
  double max_abs_roll_deg = 0.0;
  double max_abs_pitch_deg = 0.0;
  std::optional<double> throttle_climb_to_hover;
  std::optional<double> rudder_spinup_to_steady;
  double hover_omega_radps = 0.0;
  double max_unallocated_rudder_radps = 0.0;
  long steps = 0;
};

FlightSummary summarize(const std::vector<FlightSample>& history, const SummaryInputs& inputs);

}  // namespace evtol::flight
