#include "control/tuning.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <vector>

namespace evtol::control {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kKdGridPoints = 8;       // log-spaced, plus Kd = 0
constexpr double kKdGridSpan = 1e-4;   // smallest non-zero Kd relative to the largest
constexpr int kRefineRounds = 2;
constexpr int kRefinePoints = 4;
constexpr double kBisectionRelTol = 1e-4;
constexpr double kSimulatedSettlingTimes = 3.0;  // simulate 3x the request
constexpr double kMaxWindowIntervals = 2e4;      // longest window for slow responses

struct Candidate {
  PdGains gains;
  StepResponse response;
};

class Tuner {
 public:
  Tuner(const SisoPlant& plant, const LoopSettings& settings, const TuneRequest& request)
      : plant_(plant), settings_(settings), request_(request) {
    limit_ = request.step > 0.0 ? settings.handling_max : -settings.handling_min;
  }

  double limit() const { return limit_; }
  double fastest() const { return fastest_; }

  // The first command is (Kp + Kd/dt) * step, so the kick alone bounds Kd.
  double kd_ceiling() const { return limit_ * settings_.interval_s / std::abs(request_.step); }

  std::optional<Candidate> best_for_kd(double kd) {
    const double kp_ceiling = limit_ / std::abs(request_.step) - kd / settings_.interval_s;
    if (!(kp_ceiling > 0.0)) return std::nullopt;

    // Largest admissible Kp (assumes admissibility is lost once, as Kp grows), judged on a
    // window long enough to see the whole response settle.
    double kp_hi = kp_ceiling;
    StepResponse r_hi = simulate_to_settling(kp_hi, kd);
    if (!admissible(r_hi)) {
      double lo = 0.0, hi = kp_ceiling;
      std::optional<StepResponse> r_lo;
      // With lo still 0 the relative test never ends (hi only halves): stop once hi is a
      // negligible part of the ceiling, where nothing admissible was found.
      while (hi - lo > kBisectionRelTol * hi && hi > kBisectionRelTol * kp_ceiling) {
        const double mid = 0.5 * (lo + hi);
        StepResponse r = simulate_to_settling(mid, kd);
        if (admissible(r)) {
          lo = mid;
          r_lo = std::move(r);
        } else {
          hi = mid;
        }
      }
      if (!r_lo) return std::nullopt;
      kp_hi = lo;
      r_hi = std::move(*r_lo);
    }
    fastest_ = std::min(fastest_, r_hi.settling_time_s);

    const double target = request_.settling_time_s;
    if (r_hi.settling_time_s > target * (1.0 + kSettlingTolerance)) return std::nullopt;
    if (r_hi.settling_time_s > target)  // only within the tolerance: report the usual window
      return Candidate{{kp_hi, kd}, simulate(kp_hi, kd)};

    // Smallest Kp that still settles in time: the peak handling grows with Kp.
    double lo = 0.0, hi = kp_hi;
    StepResponse r_best = simulate(kp_hi, kd);
    while (hi - lo > kBisectionRelTol * hi) {
      const double mid = 0.5 * (lo + hi);
      StepResponse r = simulate(mid, kd);
      if (admissible(r) && r.settling_time_s <= target) {
        hi = mid;
        r_best = std::move(r);
      } else {
        lo = mid;
      }
    }
    return Candidate{{hi, kd}, std::move(r_best)};
  }

 private:
  // The reported window: kSimulatedSettlingTimes x the request.
  StepResponse simulate(double kp, double kd) const {
    return step_response(plant_, PdGains{kp, kd}, settings_, request_.step,
                         kSimulatedSettlingTimes * request_.settling_time_s);
  }
  // A window of at least kSimulatedSettlingTimes x the response's own settling time, so that
  // slow responses (and the fastest-feasible figure of an infeasible request) are measured
  // whole; capped at kMaxWindowIntervals control intervals.
  StepResponse simulate_to_settling(double kp, double kd) const {
    const double cap = std::max(kSimulatedSettlingTimes * request_.settling_time_s,
                                kMaxWindowIntervals * settings_.interval_s);
    double window = kSimulatedSettlingTimes * request_.settling_time_s;
    for (;;) {
      StepResponse r = step_response(plant_, PdGains{kp, kd}, settings_, request_.step, window);
      const double needed = kSimulatedSettlingTimes * r.settling_time_s;
      if (needed <= window || window >= cap) return r;
      window = std::min(cap, std::max(4.0 * window, needed));
    }
  }
  static bool admissible(const StepResponse& r) {
    return r.overshoot_fraction <= kOvershootTolerance && !r.saturated;
  }

  SisoPlant plant_;
  LoopSettings settings_;
  TuneRequest request_;
  double limit_ = 0.0;
  double fastest_ = kInf;
};

// Candidates that meet the request outright beat those only within the tolerance; within
// a tier, the smaller peak handling wins.
bool better(const Candidate& a, const Candidate& b, double request_s) {
  const bool a_meets = a.response.settling_time_s <= request_s;
  const bool b_meets = b.response.settling_time_s <= request_s;
  if (a_meets != b_meets) return a_meets;
  return a.response.peak_abs_handling < b.response.peak_abs_handling;
}

// Keeps c if it beats best; returns whether it did.
bool keep_better(std::optional<Candidate>& best, std::optional<Candidate> c, double request_s) {
  if (c && (!best || better(*c, *best, request_s))) {
    best = std::move(c);
    return true;
  }
  return false;
}

}  // namespace

TuneResult tune_pd(const SisoPlant& plant, const LoopSettings& settings,
                   const TuneRequest& request) {
  if (!(std::isfinite(request.settling_time_s) && request.settling_time_s > 0.0))
    throw std::invalid_argument("tune_pd: settling_time_s must be positive");
  // Validates the settings and the step once, before the search.
  (void)step_response(plant, PdGains{0.0, 0.0}, settings, request.step, settings.interval_s);

  Tuner tuner(plant, settings, request);
  if (!(tuner.limit() > 0.0))
    throw TuningError("tune_pd: the handling range leaves no room to move towards the step", kInf);

  // Coarse grid: Kd = 0 and log-spaced values below the kick ceiling.
  const double kd_max = tuner.kd_ceiling();
  std::vector<double> grid{0.0};
  for (int i = 0; i < kKdGridPoints; ++i) {
    const double frac = static_cast<double>(i) / (kKdGridPoints - 1);
    grid.push_back(kd_max * std::pow(kKdGridSpan, 1.0 - frac) * (1.0 - 1e-6));
  }

  std::optional<Candidate> best;
  std::size_t best_index = 0;
  for (std::size_t i = 0; i < grid.size(); ++i)
    if (keep_better(best, tuner.best_for_kd(grid[i]), request.settling_time_s)) best_index = i;

  // Refine between the best grid point's neighbours.
  if (best) {
    double lo = grid[best_index == 0 ? 0 : best_index - 1];
    double hi = grid[std::min(best_index + 1, grid.size() - 1)];
    for (int round = 0; round < kRefineRounds; ++round) {
      double best_kd = best->gains.kd;
      for (int j = 1; j <= kRefinePoints; ++j) {
        const double kd = lo + (hi - lo) * j / (kRefinePoints + 1);
        if (keep_better(best, tuner.best_for_kd(kd), request.settling_time_s)) best_kd = kd;
      }
      // Next round: one spacing of this round on either side of the best Kd so far.
      const double spacing = (hi - lo) / (kRefinePoints + 1);
      lo = std::max(0.0, best_kd - spacing);
      hi = best_kd + spacing;
    }
  }

  if (!best) {
    std::ostringstream msg;
    msg << "tune_pd: no PD gains settle within " << request.settling_time_s
        << " s without overshoot while keeping the handling in [" << settings.handling_min << ", "
        << settings.handling_max << "] for a step of " << request.step << "; ";
    if (std::isfinite(tuner.fastest()))
      msg << "the fastest feasible settling time is " << tuner.fastest() << " s";
    else
      msg << "no gains settle without overshoot and clipping at all";
    throw TuningError(msg.str(), tuner.fastest());
  }
  return TuneResult{best->gains, std::move(best->response)};
}

}  // namespace evtol::control
