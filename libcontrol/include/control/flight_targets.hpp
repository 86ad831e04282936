#pragma once
// The flight's target values (paper Sec. 3.3): the climb-speed target of Eq. 6, a yaw-rate
// target of pi rad/s once the aircraft is within 1 m of the target altitude, and roll and
// pitch rates held at zero. The target altitude may change in flight.

#include <numbers>

namespace evtol::control {

inline constexpr double kKmPerHourInMps = 1.0 / 3.6;

struct FlightTargetSettings {
  // Eq. 6 with the paper's units: v [km/h] = 15 [1/s] x (y_target - y) [m], i.e. 15/3.6 =
  // 4.1667 1/s in SI.
  double climb_gain_per_s = 15.0 * kKmPerHourInMps;
  // "the maximum climb speed is 15 km/h"; applied to descent as well.
  double max_climb_speed_mps = 15.0 * kKmPerHourInMps;
  // "Start yawing when the aircraft reaches one meter before the target altitude."
  double yaw_start_distance_m = 1.0;
  double yaw_rate_radps = std::numbers::pi;
};

// Eq. 6, capped symmetrically at +-max_climb_speed_mps.
double climb_speed_target(double target_altitude_m, double altitude_m,
                          const FlightTargetSettings& settings = {});

// Targets of the four controlled rates: climb speed (world y), roll, yaw, pitch (body x, y, z).
struct RateTargets {
  double climb_mps, roll_radps, yaw_radps, pitch_radps;
};

class FlightTargets {
 public:
  // Throws std::invalid_argument for non-finite or negative settings.
  explicit FlightTargets(double target_altitude_m, const FlightTargetSettings& settings = {});

  // A new target altitude; a yaw already started keeps going.
  void set_target_altitude(double target_altitude_m);
  double target_altitude_m() const { return target_altitude_m_; }

  // Targets at the current altitude. Yaw starts the first time |y_target - y| <= the start
  // distance (from below on a climb, from above on a descent) and then stays on (latched).
  RateTargets update(double altitude_m);
  bool yawing() const { return yawing_; }

 private:
  FlightTargetSettings settings_;
  double target_altitude_m_;
  bool yawing_ = false;
};

}  // namespace evtol::control
