#pragma once
// The flight controller of the paper's Sec. 3.4: one discrete PD law per channel on the error
// of its rate, run once per control interval; the handling values go through the Table 4
// mixing (by the layout's geometry, mixing.hpp) and the speed limits to one speed per propeller.
//   throttle = w0 + PD(climb speed),  aileron = PD(roll rate),
//   rudder   = PD(yaw rate),          elevator = PD(pitch rate).
// The paper's controller holds rates, not angles; no attitude loop is included here.

#include "control/allocation.hpp"
#include "control/flight_targets.hpp"
#include "control/mixing.hpp"
#include "control/paper_gains.hpp"
#include "control/pd_law.hpp"

namespace evtol::control {

struct ControllerSettings {
  ChannelGains gains;
  double interval_s;          // one update() per interval
  double hover_omega_radps;   // the throttle's feed-forward w0
  SpeedLimits limits;
  MixingTable mixing;
};

// Measured rates: climb speed (world y velocity) and body angular velocity components.
struct RateMeasurement {
  double climb_mps, roll_radps, yaw_radps, pitch_radps;
};

struct ControlOutput {
  Handling demanded;      // the PD outputs, throttle absolute
  Allocation allocation;  // the speeds, and what the limits left unallocated
};

class Controller {
 public:
  // Throws std::invalid_argument for a non-positive interval or hover speed.
  explicit Controller(const ControllerSettings& settings);

  // One control interval. The first update after construction or reset() has no derivative
  // term (pd_law.hpp); afterwards target jumps kick the derivative, as in the paper.
  ControlOutput update(const RateTargets& targets, const RateMeasurement& measured);
  void reset();

  const ControllerSettings& settings() const { return settings_; }

 private:
  ControllerSettings settings_;
  PdLaw climb_, roll_, yaw_, pitch_;
};

}  // namespace evtol::control
