#pragma once
// The headline figures of a flight, computed from its history. Definitions (also in the README):
// - time_to_target_s: first time the altitude is within 1 % of the final target altitude;
// - the climb plateau: samples after the climb rate first comes within 1 % of the Eq. 6 cap,
//   while the target altitude is still more than the yaw-start distance away (Eq. 6 capped);
// - hover: samples from time_to_target_s on (the target altitude held, yawing or not);
// - settled yaw rate: the mean over the flight's last 2 s, where it yaws throughout and the rate
//   varies by at most 2 % of the target;
// - yaw spin-up (for the rudder ratio): from the yaw start until the rate first reaches 98 % of
//   the steady rate, which is the target, or the settled rate where that is more than 2 % of
//   the target away from it (the yaw levelled off short under the flow's damping);
//   steady yaw: the samples of the last 2 s whose rate is within 0.02 x target of the steady
//   rate.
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
  std::optional<double> yaw_rate_settled_radps;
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
