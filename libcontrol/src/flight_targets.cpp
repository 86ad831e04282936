#include "control/flight_targets.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace evtol::control {

namespace {

void require_finite(double v, const char* what) {
  if (!std::isfinite(v)) throw std::invalid_argument(what);
}

}  // namespace

double climb_speed_target(double target_altitude_m, double altitude_m,
                          const FlightTargetSettings& settings) {
  const double v = settings.climb_gain_per_s * (target_altitude_m - altitude_m);
  return std::clamp(v, -settings.max_climb_speed_mps, settings.max_climb_speed_mps);
}

FlightTargets::FlightTargets(double target_altitude_m, const FlightTargetSettings& settings)
    : settings_(settings), target_altitude_m_(target_altitude_m) {
  require_finite(target_altitude_m, "FlightTargets: target altitude must be finite");
  if (!(std::isfinite(settings.climb_gain_per_s) && settings.climb_gain_per_s >= 0.0 &&
        std::isfinite(settings.max_climb_speed_mps) && settings.max_climb_speed_mps >= 0.0 &&
        std::isfinite(settings.yaw_start_distance_m) && settings.yaw_start_distance_m >= 0.0 &&
        std::isfinite(settings.yaw_rate_radps)))
    throw std::invalid_argument("FlightTargets: settings must be finite and non-negative");
}

void FlightTargets::set_target_altitude(double target_altitude_m) {
  require_finite(target_altitude_m, "FlightTargets: target altitude must be finite");
  target_altitude_m_ = target_altitude_m;
}

RateTargets FlightTargets::update(double altitude_m) {
  require_finite(altitude_m, "FlightTargets: altitude must be finite");
  if (std::abs(target_altitude_m_ - altitude_m) <= settings_.yaw_start_distance_m) yawing_ = true;
  return RateTargets{climb_speed_target(target_altitude_m_, altitude_m, settings_), 0.0,
                     yawing_ ? settings_.yaw_rate_radps : 0.0, 0.0};
}

}  // namespace evtol::control
