#pragma once
// The wall clock of the step timings (monotonic: a clock change does not bend a timing).
#include <chrono>

namespace evtol {

using Clock = std::chrono::steady_clock;

/// Seconds from `start` to now.
[[nodiscard]] inline double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

}  // namespace evtol
