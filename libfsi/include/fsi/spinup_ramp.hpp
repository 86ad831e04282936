#pragma once
// The rotors' spin-up from rest, shared by the coupled flight's held start and the standalone
// propeller test: over a ramp of time T the speed rises as w (3 x^2 - 2 x^3), x = t / T, so that
// the thrust and its rate start smoothly, and the rotor turns by its integral, w T (x^3 - x^4 / 2),
// which is w T / 2 at the end of the ramp.
#include <algorithm>

namespace evtol::fsi {

/// The speed at x = t / T (clamped to [0, 1]) of a ramp to w.
[[nodiscard]] inline double spinup_speed(double omega, double x) {
  const double s = std::clamp(x, 0.0, 1.0);
  return omega * s * s * (3.0 - 2.0 * s);
}

/// The turn by x = t / T (clamped to [0, 1]) of a ramp to w that lasts `ramp_s`.
[[nodiscard]] inline double spinup_turn(double omega, double ramp_s, double x) {
  const double s = std::clamp(x, 0.0, 1.0);
  return omega * ramp_s * (s * s * s - 0.5 * s * s * s * s);
}

}  // namespace evtol::fsi
