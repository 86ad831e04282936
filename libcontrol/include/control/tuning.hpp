#pragma once
// PD tuning against the sampled loop of step_response.hpp, in the spirit of the paper's
// procedure (tune the SISO model while checking its step response): for a requested settling
// time and step size, find Kp, Kd >= 0 whose response has no overshoot, settles in the
// requested time (within kSettlingTolerance) and keeps the handling inside
// [handling_min, handling_max] without clipping; among those, the one with the smallest peak
// handling value.
//
// Method: Kd runs over a log-spaced grid (plus 0) up to the largest value whose derivative
// kick alone stays within the limit; for each Kd the largest admissible Kp (no overshoot, no
// clipping) is found by bisection, and if that is fast enough the smallest Kp meeting the
// settling request by a second bisection (the peak grows with Kp). The best grid point is
// refined on a finer grid between its neighbours. On a pure integrator Kd mostly slows the
// dominant pole, so Kd = 0 wins unless the request is close to the fastest achievable.

#include <stdexcept>
#include <string>

#include "control/step_response.hpp"

namespace evtol::control {

inline constexpr double kSettlingTolerance = 0.05;    // |settling / request - 1| accepted
inline constexpr double kOvershootTolerance = 1e-9;  // "no overshoot", against round-off

struct TuneRequest {
  double settling_time_s;
  double step;  // size of the reference step the gains must handle (sign matters for limits)
};

struct TuneResult {
  PdGains gains;
  StepResponse response;
};

// No gains meet the request. fastest_feasible_settling_s() is the fastest settling time
// achievable without overshoot and clipping for this step (+inf if none at all).
class TuningError : public std::runtime_error {
 public:
  TuningError(const std::string& what, double fastest_feasible_settling_s)
      : std::runtime_error(what), fastest_(fastest_feasible_settling_s) {}
  double fastest_feasible_settling_s() const noexcept { return fastest_; }

 private:
  double fastest_;
};

// Throws TuningError when infeasible, std::invalid_argument for malformed settings (see
// step_response) or a non-positive settling request.
TuneResult tune_pd(const SisoPlant& plant, const LoopSettings& settings,
                   const TuneRequest& request);

}  // namespace evtol::control
