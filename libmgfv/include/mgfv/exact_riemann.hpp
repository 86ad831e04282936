#pragma once
// The exact solution of the 1-D Riemann problem of a perfect gas (Toro, "Riemann Solvers and
// Numerical Methods for Fluid Dynamics", ch. 4): the star pressure by Newton's method on the
// pressure function, then the self-similar solution sampled at x/t. The reference of the
// shock-tube tests and of `evtol flow`'s error norms; nothing in it is fitted.
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace evtol::mgfv {

struct State1d {
  double rho, u, p;
};

class ExactRiemann {
 public:
  ExactRiemann(State1d left, State1d right, double gamma) : l_(left), r_(right), g_(gamma) {
    cl_ = std::sqrt(g_ * l_.p / l_.rho);
    cr_ = std::sqrt(g_ * r_.p / r_.rho);
    if (2.0 / (g_ - 1.0) * (cl_ + cr_) <= r_.u - l_.u) throw std::invalid_argument("vacuum is generated");
    solve_star();
  }

  [[nodiscard]] double star_pressure() const { return ps_; }
  [[nodiscard]] double star_velocity() const { return us_; }

  /// The state at similarity coordinate s = x / t.
  [[nodiscard]] State1d sample(double s) const {
    if (s <= us_) return sample_side(s, l_, cl_, -1.0);
    return sample_side(s, r_, cr_, 1.0);
  }

 private:
  // f_K(p) and its derivative for side K (Toro 4.6, 4.7).
  void pressure_function(double p, const State1d& k, double ck, double& f, double& df) const {
    if (p > k.p) {
      const double a = 2.0 / ((g_ + 1.0) * k.rho), b = (g_ - 1.0) / (g_ + 1.0) * k.p;
      const double q = std::sqrt(a / (p + b));
      f = (p - k.p) * q;
      df = q * (1.0 - 0.5 * (p - k.p) / (b + p));
    } else {
      const double pr = p / k.p;
      f = 2.0 * ck / (g_ - 1.0) * (std::pow(pr, (g_ - 1.0) / (2.0 * g_)) - 1.0);
      df = 1.0 / (k.rho * ck) * std::pow(pr, -(g_ + 1.0) / (2.0 * g_));
    }
  }

  void solve_star() {
    double p = std::max(1e-12, 0.5 * (l_.p + r_.p));
    for (int it = 0; it < 100; ++it) {
      double fl, dfl, fr, dfr;
      pressure_function(p, l_, cl_, fl, dfl);
      pressure_function(p, r_, cr_, fr, dfr);
      const double next = std::max(1e-14, p - (fl + fr + r_.u - l_.u) / (dfl + dfr));
      const bool done = std::abs(next - p) <= 1e-15 * (next + p);
      p = next;
      if (done) break;
    }
    ps_ = p;
    double fl, dfl, fr, dfr;
    pressure_function(p, l_, cl_, fl, dfl);
    pressure_function(p, r_, cr_, fr, dfr);
    us_ = 0.5 * (l_.u + r_.u) + 0.5 * (fr - fl);
  }

  // The side of the contact that s lies on; dir = -1 for the left wave, +1 for the right.
  [[nodiscard]] State1d sample_side(double s, const State1d& k, double ck, double dir) const {
    const double gm = (g_ - 1.0) / (g_ + 1.0);
    if (ps_ > k.p) {  // shock
      const double pr = ps_ / k.p;
      const double shock = k.u + dir * ck * std::sqrt((g_ + 1.0) / (2.0 * g_) * pr + (g_ - 1.0) / (2.0 * g_));
      if (dir * (s - shock) >= 0.0) return k;
      return {k.rho * (pr + gm) / (gm * pr + 1.0), us_, ps_};
    }
    // rarefaction
    const double head = k.u + dir * ck;
    const double cs = ck * std::pow(ps_ / k.p, (g_ - 1.0) / (2.0 * g_));
    const double tail = us_ + dir * cs;
    if (dir * (s - head) >= 0.0) return k;
    if (dir * (s - tail) <= 0.0) return {k.rho * std::pow(ps_ / k.p, 1.0 / g_), us_, ps_};
    const double c = 2.0 / (g_ + 1.0) * (ck - dir * (g_ - 1.0) / 2.0 * (k.u - s));
    const double u = 2.0 / (g_ + 1.0) * (-dir * ck + (g_ - 1.0) / 2.0 * k.u + s);
    const double rho = k.rho * std::pow(c / ck, 2.0 / (g_ - 1.0));
    return {rho, u, k.p * std::pow(c / ck, 2.0 * g_ / (g_ - 1.0))};
  }

  State1d l_, r_;
  double g_, cl_ = 0.0, cr_ = 0.0, ps_ = 0.0, us_ = 0.0;
};

}  // namespace evtol::mgfv
