#pragma once
// Step response of one channel's sampled loop: the discrete PD law (pd_law.hpp) updated every
// control interval and held in between (zero-order hold), the handling command clipped to the
// handling limits, then an optional first-order motor lag, then the SisoPlant. The lag and the
// plant are integrated exactly over each interval, so the result does not depend on a solver
// step. This is the model the PD gains are tuned against: a PD law on a pure integrator in
// continuous time is first order and cannot overshoot; the sampling, the lag and the limits
// are what can make it.

#include <vector>

#include "control/linear_plants.hpp"
#include "control/pd_law.hpp"

namespace evtol::control {

struct LoopSettings {
  double interval_s;    // control interval (the PD update period) > 0
  double motor_lag_s;   // first-order lag of the handling reaching the rotors, 0 = none
  double handling_min;  // clip of the handling command (increment, rad/s)
  double handling_max;
};

struct StepResponse {
  // One entry per control sample t_k = k * interval, k = 0..N: the output measured at t_k and
  // the (clipped) handling command computed from it.
  std::vector<double> t_s, output, handling;
  double rise_time_s;         // 10 % -> 90 % of the step, interpolated; +inf if not reached
  double overshoot_fraction;  // max(y)/step - 1 over continuous time (exact within intervals), >= 0
  double settling_time_s;     // first time after which y stays within 2 % of the step
                              // (on the samples, interpolated); +inf if not settled in time
  double peak_abs_handling;   // max |handling command| after clipping
  bool saturated;             // a command was clipped
};

inline constexpr double kSettlingBand = 0.02;

// The loop is at rest before t = 0 (zero target, output and handling), the target steps to
// `step` at t = 0, so the first command includes the derivative kick Kd * step / interval:
// the same kick the flight controller sees when a target changes in flight. Throws
// std::invalid_argument for a non-positive interval or duration, a negative lag, a zero step
// or handling_min > handling_max.
StepResponse step_response(const SisoPlant& plant, const PdGains& gains,
                           const LoopSettings& settings, double step, double duration_s);

}  // namespace evtol::control
