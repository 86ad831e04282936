#include "mgfv/dual_time.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "mgfv/lu_sgs.hpp"
#include "mgfv/newton_krylov.hpp"

namespace evtol::mgfv {

const char* to_string(InnerStop stop) {
  switch (stop) {
    case InnerStop::relative_drop: return "relative drop";
    case InnerStop::absolute_floor: return "absolute floor";
    case InnerStop::iteration_cap: return "iteration cap";
  }
  return "?";
}

const char* to_string(InnerScheme scheme) {
  switch (scheme) {
    case InnerScheme::runge_kutta: return "runge-kutta";
    case InnerScheme::lu_sgs: return "lu-sgs";
    case InnerScheme::newton_krylov: return "newton-krylov";
  }
  return "?";
}

double residual_norm(const States& r) {
  return r.size() == 0 ? 0.0 : std::sqrt(r.squaredNorm() / static_cast<double>(r.size()));
}

namespace {

// One two-stage Runge–Kutta iteration from q with its residual r0, in place: the stages'
// point-implicit factor λ/(1 + λ), λ = Δτ/Δt.
void runge_kutta_update(EulerOperator& op, States& q, const States& r0, double cfl, std::vector<double>& dtau,
                        States& q1, States& r1) {
  const double dt = op.dt();
  op.pseudo_time_steps(q, cfl, dtau);
  q1 = q;
  for (Eigen::Index c = 0; c < q.cols(); ++c) {
    const double lambda = dtau[c] / dt;
    q1.col(c) -= lambda / (1.0 + lambda) * r0.col(c);
  }
  op.residual(q1, r1);
  for (Eigen::Index c = 0; c < q.cols(); ++c) {
    const double lambda = dtau[c] / dt;
    q.col(c) -= 0.5 * lambda / (1.0 + lambda) * (r0.col(c) + r1.col(c));
  }
}

// q += dq, cell by cell, with the increment halved where the full one would leave a density or
// a pressure below kKeptFraction of the cell's (at most kHalvings times; a state that is still
// unphysical then is taken, and the operator reports it). An implicit iteration at a large
// pseudo Courant number can overshoot where a strong wave forms (Toro's test 3 at second
// order); the states the loop converges to are those of R = 0 whatever the path, so this only
// keeps the path physical. Returns the cells whose increment was scaled.
int add_positive_increment(const IdealGas& gas, States& q, const States& dq) {
  constexpr double kKeptFraction = 0.1;
  constexpr int kHalvings = 12;
  int scaled = 0;
#pragma omp parallel for schedule(static) reduction(+ : scaled)
  for (Eigen::Index c = 0; c < q.cols(); ++c) {
    const Conserved now = q.col(c);
    const double rho = now[0], p = gas.pressure(now);
    double alpha = 1.0;
    for (int k = 0; k < kHalvings; ++k) {
      const Conserved next = now + alpha * dq.col(c);
      if (next[0] >= kKeptFraction * rho && gas.pressure(next) >= kKeptFraction * p) break;
      alpha *= 0.5;
    }
    if (alpha < 1.0) ++scaled;
    q.col(c) = now + alpha * dq.col(c);
  }
  return scaled;
}

}  // namespace

InnerReport solve_step(EulerOperator& op, States& q, const DualTimeSettings& s) {
  if (!(s.cfl > 0.0)) throw std::invalid_argument("solve_step: the pseudo Courant number must be positive");
  if (s.min_iterations < 0) throw std::invalid_argument("solve_step: the least iteration count must not be negative");
  if (s.freeze_limiter_after < 0) {
    throw std::invalid_argument("solve_step: the iteration count that freezes the limiters must not be negative");
  }
  if (s.freeze_limiter_span < 1) {
    throw std::invalid_argument("solve_step: the iterations whose limiters the hold takes the minimum of must be at least 1");
  }
  // The operator leaves with its limiters live, however the loop ends.
  struct Thaw {
    EulerOperator& op;
    ~Thaw() { op.freeze_limiter(false); }
  } thaw{op};
  InnerReport report;
  States r0, r1, q1;
  std::vector<double> dtau;
  LuSgs lu_sgs(s.scheme == InnerScheme::runge_kutta ? 1 : s.sweep_blocks);
  // The first of the iterations whose limiters the hold takes the minimum of.
  const bool track = s.freeze_limiter_after > 0 && s.freeze_limiter_span > 1;
  const int track_from = std::max(s.freeze_limiter_after - s.freeze_limiter_span + 1, 0);
  for (int it = 0; it < s.max_iterations; ++it) {
    if (track && it == track_from) op.track_limiter_minimum();
    op.residual(q, r0);
    ++report.residual_evaluations;
    if (s.freeze_limiter_after > 0 && it == s.freeze_limiter_after) op.freeze_limiter(true);
    const double norm = residual_norm(r0);
    if (it == 0) report.first_residual = norm;
    report.final_residual = norm;
    if (it >= s.min_iterations && norm <= s.absolute_floor) {
      report.stop = InnerStop::absolute_floor;
      return report;
    }
    if (it > 0 && norm <= s.relative_drop * report.first_residual) {
      report.stop = InnerStop::relative_drop;
      return report;
    }
    switch (s.scheme) {
      case InnerScheme::runge_kutta:
        runge_kutta_update(op, q, r0, s.cfl, dtau, q1, r1);
        ++report.residual_evaluations;
        break;
      case InnerScheme::lu_sgs:
        lu_sgs.update(op, q, r0, s.cfl, q1);
        report.scaled_updates += add_positive_increment(op.settings().gas, q, q1);
        break;
      case InnerScheme::newton_krylov:
        report.residual_evaluations +=
            newton_krylov_update(op, q, r0, s.cfl, s.krylov_dimension, s.krylov_tolerance, lu_sgs, q1).products;
        report.scaled_updates += add_positive_increment(op.settings().gas, q, q1);
        break;
    }
    report.iterations = it + 1;
  }
  op.residual(q, r0);
  ++report.residual_evaluations;
  report.final_residual = residual_norm(r0);
  report.stop = report.final_residual <= s.absolute_floor ? InnerStop::absolute_floor : InnerStop::iteration_cap;
  return report;
}

}  // namespace evtol::mgfv
