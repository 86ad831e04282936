#pragma once
// Control allocation: handling values -> propeller speeds (one per mixing row) within speed limits.
// Priorities when the limits bind (docs/design.md): roll/pitch first, then thrust, then yaw.
//   1. roll/pitch: if their speed spread exceeds the limit range they are scaled down together
//      (direction kept);
//   2. thrust: the collective is moved as little as needed to fit the roll/pitch spread;
//   3. yaw: the rudder is clipped to what the remaining room allows, nothing else is moved.
// Roll/pitch are put before thrust because losing attitude authority diverges while a short
// thrust deficit does not; thrust and roll/pitch are never given up for yaw. What could not be
// allocated is reported per channel, so a caller can see what saturated (as PX4 does).

#include <vector>

#include "control/handling.hpp"
#include "control/mixing.hpp"

namespace evtol::control {

struct SpeedLimits {
  double min_radps;
  double max_radps;
};

// Default limits as fractions of the hover speed: 0.3 w0 keeps every rotor turning with
// positive thrust; 1.6 w0 (2.56 times hover thrust) is a plausible electric-motor ceiling.
// Neither is stated in the paper.
inline constexpr double kDefaultMinSpeedFraction = 0.3;
inline constexpr double kDefaultMaxSpeedFraction = 1.6;
SpeedLimits default_speed_limits(double hover_omega_radps);

struct Allocation {
  std::vector<double> omega_radps;  // one per mixing row, index 0 = propeller 1, always within the limits
  Handling allocated;                 // what the speeds realise, channel by channel
  Handling unallocated;               // demand - allocated
};

// omega = M * allocated. Requires the throttle column to be one positive constant (a
// collective) and min <= max; throws std::invalid_argument otherwise or for non-finite input.
Allocation allocate(const MixingTable& mixing, const Handling& demand, const SpeedLimits& limits);

struct HandlingRange {
  double min, max;
};

// What the speed limits leave to one channel alone at hover, with a mixing whose largest entry
// per channel is 1 (mixing_table's):
// throttle as an increment around w0 (the PD output's range), [min - w0, max - w0]; a
// differential channel raises some rotors and lowers others, the outermost by 1 each, so it gets
// +-min(max - w0, w0 - min). Throws std::invalid_argument if w0 lies outside the limits.
HandlingRange handling_range(Channel channel, double hover_omega_radps, const SpeedLimits& limits);

}  // namespace evtol::control
