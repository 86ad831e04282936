#include "mgfv/newton_krylov.hpp"

#include <cmath>
#include <stdexcept>
#include <vector>

#include <Eigen/Dense>

namespace evtol::mgfv {
namespace {

double dot(const States& a, const States& b) { return (a.array() * b.array()).sum(); }

double rms(const States& a) { return a.size() == 0 ? 0.0 : std::sqrt(a.squaredNorm() / static_cast<double>(a.size())); }

}  // namespace

KrylovReport newton_krylov_update(EulerOperator& op, const States& q, const States& r, double cfl, int dimension,
                                  double tolerance, LuSgs& preconditioner, States& dq) {
  if (dimension < 1) throw std::invalid_argument("newton_krylov_update: the Krylov dimension must be at least 1");
  KrylovReport report;
  preconditioner.prepare(op, q, cfl);
  const std::vector<double>& pseudo = preconditioner.pseudo_term();
  dq.setZero(5, q.cols());
  const double beta = std::sqrt(r.squaredNorm());
  if (beta == 0.0) {
    report.relative_residual = 0.0;
    return report;
  }
  const double scale = 1.0 + rms(q);
  States perturbed, r_perturbed, z;
  // A z = Δt/Δτ z + (R(q + ε z) - R(q)) / ε.
  const auto product = [&](const States& x, States& out) {
    const double size = rms(x);
    if (size == 0.0) {
      out.setZero(5, x.cols());
      return;
    }
    const double eps = 1e-7 * scale / size;
    perturbed = q + eps * x;
    op.residual(perturbed, r_perturbed);
    out = (r_perturbed - r) / eps;
    for (Eigen::Index c = 0; c < x.cols(); ++c) out.col(c) += pseudo[static_cast<std::size_t>(c)] * x.col(c);
    ++report.products;
  };

  // Right-preconditioned GMRES from Δq = 0: A M^{-1} y = -r, Δq = M^{-1} y. Modified
  // Gram–Schmidt, Givens rotations for the small least-squares problem.
  const int m = dimension;
  std::vector<States> v;
  v.reserve(static_cast<std::size_t>(m) + 1);
  v.push_back(-r / beta);
  Eigen::MatrixXd h = Eigen::MatrixXd::Zero(m + 1, m);
  Eigen::VectorXd g = Eigen::VectorXd::Zero(m + 1), cs = Eigen::VectorXd::Zero(m), sn = Eigen::VectorXd::Zero(m);
  g[0] = beta;
  int k = 0;
  States w;
  for (; k < m; ++k) {
    preconditioner.apply(v[static_cast<std::size_t>(k)], z);
    product(z, w);
    for (int i = 0; i <= k; ++i) {
      h(i, k) = dot(w, v[static_cast<std::size_t>(i)]);
      w -= h(i, k) * v[static_cast<std::size_t>(i)];
    }
    const double next = std::sqrt(w.squaredNorm());
    h(k + 1, k) = next;
    for (int i = 0; i < k; ++i) {
      const double a = cs[i] * h(i, k) + sn[i] * h(i + 1, k);
      h(i + 1, k) = -sn[i] * h(i, k) + cs[i] * h(i + 1, k);
      h(i, k) = a;
    }
    const double denom = std::hypot(h(k, k), h(k + 1, k));
    cs[k] = h(k, k) / denom;
    sn[k] = h(k + 1, k) / denom;
    h(k, k) = denom;
    h(k + 1, k) = 0.0;
    g[k + 1] = -sn[k] * g[k];
    g[k] = cs[k] * g[k];
    const bool converged = std::abs(g[k + 1]) <= tolerance * beta;
    if (converged || k + 1 == m || next == 0.0) {  // next = 0: the Krylov space holds the solution
      ++k;
      break;
    }
    v.push_back(w / next);
  }
  report.relative_residual = std::abs(g[k]) / beta;
  const Eigen::VectorXd y = h.topLeftCorner(k, k).triangularView<Eigen::Upper>().solve(g.head(k));
  States combination = States::Zero(5, q.cols());
  for (int i = 0; i < k; ++i) combination += y[i] * v[static_cast<std::size_t>(i)];
  preconditioner.apply(combination, dq);
  return report;
}

}  // namespace evtol::mgfv
