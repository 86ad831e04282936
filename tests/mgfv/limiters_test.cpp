// Slope limiters at exact points and over a deterministic sweep of (delta2, delta_max,
// delta_min): values, bounds, monotonicity and the face-value bounds they exist for.
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include <catch2/catch.hpp>

#include "mgfv/limiters.hpp"

namespace {

using evtol::mgfv::Limiter;

/// psi as a function of r >= 0 (delta2 = 1, delta_max = r).
double psi(Limiter lim, double r, double eps2 = 0.0) { return evtol::mgfv::limiter_value(lim, 1.0, r, -1.0, eps2); }

/// r = 0, 0.01, ..., 6 and a few large ratios.
std::vector<double> ratios() {
  std::vector<double> r;
  for (int i = 0; i <= 600; ++i) {
    r.push_back(0.01 * i);
  }
  for (const double big : {10.0, 100.0, 1e6}) {
    r.push_back(big);
  }
  return r;
}

/// Venkatakrishnan's smooth function with eps = 0, unclipped.
double venkat0(double r) { return (r * r + 2.0 * r) / (r * r + r + 2.0); }

const std::array<Limiter, 4> all = {Limiter::none, Limiter::barth_jespersen, Limiter::venkatakrishnan,
                                    Limiter::van_leer_recast};

}  // namespace

TEST_CASE("van Leer recast at exact points", "[mgfv][limiter]") {
  const auto vl = Limiter::van_leer_recast;
  CHECK(psi(vl, 0.0) == 0.0);
  CHECK(psi(vl, 0.5) == 7.0 / 16.0);
  CHECK(psi(vl, 1.0) == 0.75);
  CHECK(psi(vl, 1.5) == 15.0 / 16.0);
  CHECK(psi(vl, 2.0) == 1.0);
  CHECK(psi(vl, 3.0) == 1.0);
  CHECK(psi(vl, 1e6) == 1.0);
  // C^1 at r = 2: the one-sided slope below 2 tends to 0 (psi'(r) = 1 - r/2).
  const double h = 1e-6;
  CHECK((psi(vl, 2.0) - psi(vl, 2.0 - h)) / h == Approx(0.0).margin(1e-6));
}

TEST_CASE("Barth-Jespersen is min(1, r)", "[mgfv][limiter]") {
  for (const double r : ratios()) {
    CHECK(psi(Limiter::barth_jespersen, r) == Approx(std::min(1.0, r)).epsilon(1e-15));
  }
}

TEST_CASE("Venkatakrishnan at eps = 0 lies within 3/4 min(1, r) and min(1, r)", "[mgfv][limiter]") {
  const auto vk = Limiter::venkatakrishnan;
  CHECK(psi(vk, 0.0) == 0.0);
  CHECK(psi(vk, 0.5) == Approx(5.0 / 11.0).epsilon(1e-15));
  CHECK(psi(vk, 1.0) == Approx(0.75).epsilon(1e-15));
  CHECK(psi(vk, 2.0) == 1.0);
  for (const double r : ratios()) {
    const double v = psi(vk, r);
    const double bj = std::min(1.0, r);
    CHECK(v == Approx(std::min(1.0, venkat0(r))).epsilon(1e-14));
    CHECK(v <= bj * (1.0 + 1e-15));
    CHECK(v >= 0.75 * bj * (1.0 - 1e-15));
    CHECK(v <= 1.0);
  }
}

TEST_CASE("Venkatakrishnan tends to its eps = 0 form and to 1 for large eps", "[mgfv][limiter]") {
  const auto vk = Limiter::venkatakrishnan;
  for (const double r : {0.0, 0.3, 1.0, 1.7, 2.5}) {
    double previous = psi(vk, r, 0.0);
    for (const double eps2 : {1e-12, 1e-6, 1e-3, 1e-1, 1.0, 1e3}) {
      const double v = psi(vk, r, eps2);
      CHECK(v >= previous);  // non-decreasing in eps2
      CHECK(v <= 1.0);
      previous = v;
    }
    CHECK(psi(vk, r, 1e-12) == Approx(psi(vk, r, 0.0)).margin(1e-12));
    CHECK(psi(vk, r, 1e12) == Approx(1.0).margin(1e-11));
  }
}

TEST_CASE("Every limiter gives 1 where there is nothing to limit", "[mgfv][limiter]") {
  for (const auto lim : all) {
    CHECK(evtol::mgfv::limiter_value(lim, 0.0, 0.3, -0.2) == 1.0);
    CHECK(evtol::mgfv::limiter_value(lim, 0.0, 0.0, 0.0, 0.01) == 1.0);
  }
  for (const double d2 : {-3.0, -0.1, 0.2, 5.0}) {
    CHECK(evtol::mgfv::limiter_value(Limiter::none, d2, 0.0, 0.0) == 1.0);
  }
}

TEST_CASE("Limiters are monotone in r, bounded by min(1, r), and mirror for delta2 < 0", "[mgfv][limiter]") {
  for (const auto lim : {Limiter::barth_jespersen, Limiter::venkatakrishnan, Limiter::van_leer_recast}) {
    double previous = 0.0;
    for (const double r : ratios()) {
      const double v = psi(lim, r);
      CHECK(v >= previous);
      CHECK(v >= 0.0);
      CHECK(v <= std::min(1.0, r) * (1.0 + 1e-15));
      previous = v;
      // delta2 < 0 uses delta_min: psi(-d2, -dmin, -dmax) = psi(d2, dmax, dmin).
      CHECK(evtol::mgfv::limiter_value(lim, -0.7, 0.4, -0.7 * r) == Approx(evtol::mgfv::limiter_value(lim, 0.7, 0.7 * r, -0.4)).epsilon(1e-15));
    }
  }
  // With eps2 > 0, Venkatakrishnan stays monotone in r and is 1 from r = 2 on.
  double previous = 0.0;
  for (const double r : ratios()) {
    const double v = psi(Limiter::venkatakrishnan, r, 0.05);
    CHECK(v >= previous);
    previous = v;
    if (r >= 2.0) {
      CHECK(v == 1.0);
    }
  }
}

TEST_CASE("The limited face value stays within the neighbour bounds", "[mgfv][limiter]") {
  // q_f = q_i + psi delta2 must lie in [q_i + delta_min, q_i + delta_max] for every limiter
  // that bounds (Barth-Jespersen, the van Leer recast, Venkatakrishnan at eps = 0); `none` is
  // by definition unbounded (psi = 1). Venkatakrishnan with eps2 > 0 may pass a bound by at
  // most sqrt(eps2)/(2 sqrt 2), by design.
  const double qi = 0.4;
  const std::array<double, 9> d2s = {-2.0, -1.0, -0.37, -1e-3, 1e-9, 1e-3, 0.37, 1.0, 2.0};
  const std::array<double, 6> spans = {0.0, 1e-6, 0.1, 0.37, 0.9, 3.0};
  for (const double d2 : d2s) {
    for (const double dmax : spans) {
      for (const double dmin_abs : spans) {
        const double dmin = -dmin_abs;
        const double lo = qi + dmin;
        const double hi = qi + dmax;
        const double tol = 1e-15;
        for (const auto lim : {Limiter::barth_jespersen, Limiter::venkatakrishnan, Limiter::van_leer_recast}) {
          const double v = evtol::mgfv::limiter_value(lim, d2, dmax, dmin);
          REQUIRE(v >= 0.0);
          REQUIRE(v <= 1.0);
          const double qf = qi + v * d2;
          CHECK(qf >= lo - tol);
          CHECK(qf <= hi + tol);
        }
        for (const double eps2 : {1e-6, 1e-3, 0.1}) {
          const double v = evtol::mgfv::limiter_value(Limiter::venkatakrishnan, d2, dmax, dmin, eps2);
          const double overshoot_bound = std::sqrt(eps2) / (2.0 * std::sqrt(2.0));
          CHECK(v <= 1.0);
          CHECK(qi + v * d2 >= lo - overshoot_bound - tol);
          CHECK(qi + v * d2 <= hi + overshoot_bound + tol);
        }
        CHECK(evtol::mgfv::limiter_value(Limiter::none, d2, dmax, dmin) == 1.0);
      }
    }
  }
}
