#include "mgfv/dual_time.hpp"

#include <cmath>

namespace mgfv {

const char* to_string(InnerStop stop) {
  switch (stop) {
    case InnerStop::relative_drop: return "relative drop";
    case InnerStop::absolute_floor: return "absolute floor";
    case InnerStop::iteration_cap: return "iteration cap";
  }
  return "?";
}

double residual_norm(const States& r) {
  return r.size() == 0 ? 0.0 : std::sqrt(r.squaredNorm() / static_cast<double>(r.size()));
}

InnerReport solve_step(EulerOperator& op, States& q, const DualTimeSettings& s) {
  InnerReport report;
  States r0, r1, q1;
  std::vector<double> dtau;
  const double dt = op.dt();
  for (int it = 0; it < s.max_iterations; ++it) {
    op.residual(q, r0);
    const double norm = residual_norm(r0);
    if (it == 0) report.first_residual = norm;
    report.final_residual = norm;
    if (norm <= s.absolute_floor) {
      report.stop = InnerStop::absolute_floor;
      return report;
    }
    if (it > 0 && norm <= s.relative_drop * report.first_residual) {
      report.stop = InnerStop::relative_drop;
      return report;
    }
    op.pseudo_time_steps(q, s.cfl, dtau);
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
    report.iterations = it + 1;
  }
  op.residual(q, r0);
  report.final_residual = residual_norm(r0);
  report.stop = report.final_residual <= s.absolute_floor ? InnerStop::absolute_floor : InnerStop::iteration_cap;
  return report;
}

}  // namespace mgfv
