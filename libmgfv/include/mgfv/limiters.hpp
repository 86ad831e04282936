#pragma once
// Slope limiters for the MUSCL reconstruction q_f = q_i + psi_i grad(q_i).(x_f - x_i)
// (docs/method-notes.md §4). For one face of cell i:
//   delta2    = grad(q_i).(x_f - x_i), the unlimited increment to the face;
//   delta_max = max over neighbours (and 0) of q_nb - q_i  (>= 0);
//   delta_min = min over neighbours (and 0) of q_nb - q_i  (<= 0);
//   r = delta_max/delta2 when delta2 > 0, delta_min/delta2 when delta2 < 0 (so r >= 0).
// The cell's psi_i is the minimum of limiter_value over its faces.
//
// - barth_jespersen: psi = min(1, r).
// - venkatakrishnan: psi = [(D^2 + eps2) delta2 + 2 delta2^2 D] / [delta2 (D^2 + 2 delta2^2 +
//   D delta2 + eps2)], D = delta_max or delta_min as for r, eps2 = (K dx)^3; clipped at 1
//   (it exceeds 1 exactly when r > 2, for every eps2). With eps2 = 0 it reads
//   (r^2 + 2r)/(r^2 + r + 2), which lies in [3/4 min(1, r), min(1, r)]. With eps2 > 0 it lets
//   the face value pass the neighbour bounds by at most sqrt(eps2)/(2 sqrt 2): by design, so
//   that smooth extrema are not clipped.
// - van_leer_recast: psi = r (4 - r)/4 for r < 2, 1 for r >= 2 -- the 1-D van Leer limiter
//   recast into this r-framework (C^1 at r = 2, psi <= min(1, r)). It stands in for Hishida's
//   van Leer-like limiter (JAXA FaSTAR), whose exact published form was not found; it is not
//   claimed to be that form.
// - none: psi = 1.
// delta2 == 0 gives psi = 1 for every limiter (nothing to limit). Inputs that break
// delta_max >= 0 >= delta_min are not diagnosed; psi is still kept in [0, 1].
// Barth-Jespersen and the van Leer recast are functions of r alone that do not decrease with
// r (limits_by_ratio), so the minimum over a cell's faces is their value at the smallest r,
// which for each sign of delta2 belongs to the face with the largest |delta2|: the operator
// needs two divisions per cell and variable instead of one per face.
#include <algorithm>

namespace evtol::mgfv {

enum class Limiter { none, barth_jespersen, venkatakrishnan, van_leer_recast };

/// Whether psi is a function of r alone that does not decrease with r (see the file comment).
[[nodiscard]] constexpr bool limits_by_ratio(Limiter limiter) { return limiter != Limiter::venkatakrishnan; }

/// psi of the ratio r (negative r counts as 0) for a limiter that limits_by_ratio.
[[nodiscard]] inline double ratio_limiter_value(Limiter limiter, double r) {
  r = std::max(0.0, r);
  switch (limiter) {
    case Limiter::barth_jespersen: return std::min(r, 1.0);
    case Limiter::van_leer_recast: return r < 2.0 ? 0.25 * r * (4.0 - r) : 1.0;
    case Limiter::venkatakrishnan:
    case Limiter::none: break;
  }
  return 1.0;
}

/// The limiter value psi in [0, 1] for one face of a cell (see the file comment).
[[nodiscard]] inline double limiter_value(Limiter limiter, double delta2, double delta_max,
                                          double delta_min, double eps2 = 0.0) {
  if (limiter == Limiter::none || delta2 == 0.0) {
    return 1.0;
  }
  const double bound = delta2 > 0.0 ? delta_max : delta_min;
  switch (limiter) {
    case Limiter::barth_jespersen:
    case Limiter::van_leer_recast:
      return ratio_limiter_value(limiter, bound / delta2);
    case Limiter::venkatakrishnan: {
      // bound and delta2 have the same sign (or bound = 0): both brackets are >= 0 and the
      // denominator is > 0. Dividing numerator and denominator by delta2 once is exact algebra.
      const double num = bound * bound + eps2 + 2.0 * delta2 * bound;
      const double den = bound * bound + 2.0 * delta2 * delta2 + bound * delta2 + eps2;
      return std::clamp(num / den, 0.0, 1.0);
    }
    case Limiter::none:
      break;
  }
  return 1.0;
}

}  // namespace evtol::mgfv
