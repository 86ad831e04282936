#include "mgfv/lu_sgs.hpp"

#include <algorithm>
#include <stdexcept>

namespace evtol::mgfv {
namespace {

using Vec5 = Eigen::Matrix<double, 5, 1>;

// F·n - v_gn q of a conserved state q with velocity u and pressure p.
inline Vec5 normal_flux(const Vec5& q, const Eigen::Vector3d& u, double p, const Eigen::Vector3d& n, double vgn) {
  const double un = u.dot(n);
  Vec5 f = (un - vgn) * q;
  f.segment<3>(1) += p * n;
  f[4] += p * un;
  return f;
}

// u and p of a conserved state (ideal_gas.hpp's primitive, from q directly).
inline Eigen::Vector4d velocity_pressure(double gamma_minus_1, const Vec5& q) {
  const Eigen::Vector3d u = q.segment<3>(1) / q[0];
  Eigen::Vector4d up;
  up << u, gamma_minus_1 * (q[4] - 0.5 * q[0] * u.squaredNorm());
  return up;
}

// The same from q alone (ideal_gas.hpp's moving_normal_flux, from q directly).
inline Vec5 normal_flux(double gamma_minus_1, const Vec5& q, const Eigen::Vector3d& n, double vgn) {
  const Eigen::Vector4d up = velocity_pressure(gamma_minus_1, q);
  return normal_flux(q, up.head<3>(), up[3], n, vgn);
}

}  // namespace

LuSgs::LuSgs(int blocks) : blocks_(blocks) {
  if (blocks < 1) throw std::invalid_argument("LuSgs: the number of sweep blocks must be at least 1");
}

void LuSgs::update(const EulerOperator& op, const States& q, const States& r, double cfl, States& dq) {
  prepare(op, q, cfl);
  apply(-r, dq);
}

void LuSgs::prepare(const EulerOperator& op, const States& q, double cfl) {
  if (!(cfl > 0.0)) throw std::invalid_argument("LuSgs: the pseudo Courant number must be positive");
  const SolverTopology& t = op.topology();
  const StepGeometry& g = op.geometry();
  const double dt = op.dt();
  const std::int32_t n = t.cells;
  op_ = &op;
  const double theta = op.settings().flux_level;
  op.face_wave_speeds(q, speed_);
  level_.resize(5, n);
  diagonal_.resize(static_cast<std::size_t>(n));
  pseudo_.resize(static_cast<std::size_t>(n));
  level_velocity_pressure_.resize(4, n);
  const double gm1 = op.settings().gas.gamma - 1.0;
#pragma omp parallel for schedule(static)
  for (std::int32_t c = 0; c < n; ++c) {
    level_.col(c) = op.flux_level_state(q, c);
    level_velocity_pressure_.col(c) = velocity_pressure(gm1, level_.col(c));
    double sum = 0.0;
    for (std::int32_t k = t.cell_face_offset[c]; k < t.cell_face_offset[c + 1]; ++k) sum += speed_[t.cell_faces[k]];
    const double sigma = dt * sum / g.volume_new[c];
    pseudo_[c] = sigma / cfl;
    diagonal_[c] = 1.0 + pseudo_[c] + 0.5 * theta * sigma;
  }
}

void LuSgs::apply(const States& rhs, States& out) const {
  if (op_ == nullptr) throw std::logic_error("LuSgs::apply before prepare");
  const EulerOperator& op = *op_;
  const SolverTopology& t = op.topology();
  const StepGeometry& g = op.geometry();
  const std::vector<double>& area = op.face_areas();
  const Eigen::Matrix3Xd& unit = op.face_normals();
  const std::vector<double>& vgn = op.face_grid_speeds();
  const double dt = op.dt(), gm1 = op.settings().gas.gamma - 1.0, theta = op.settings().flux_level;
  const std::int32_t n = t.cells;

  // The off-diagonal term of row c for its neighbour j across face f, applied to x = Δq_j.
  const auto off_diagonal = [&](std::int32_t c, std::int32_t f, std::int32_t j, const Vec5& x) -> Vec5 {
    const double s = t.owner[f] == c ? 1.0 : -1.0;
    const Eigen::Vector3d nn = s * unit.col(f);
    const double vg = s * vgn[f];
    const Vec5 qj = level_.col(j);
    const Eigen::Vector4d up = level_velocity_pressure_.col(j);
    const Vec5 flux_change = normal_flux(gm1, qj + theta * x, nn, vg) - normal_flux(qj, up.head<3>(), up[3], nn, vg);
    return (0.5 * dt / g.volume_new[c]) * (area[f] * flux_change - theta * speed_[f] * x);
  };

  out.resize(5, n);
  const std::int32_t blocks = std::max<std::int32_t>(1, std::min<std::int32_t>(blocks_, n));
#pragma omp parallel for schedule(dynamic, 1)
  for (std::int32_t b = 0; b < blocks; ++b) {
    const auto begin = static_cast<std::int32_t>(static_cast<std::int64_t>(n) * b / blocks);
    const auto end = static_cast<std::int32_t>(static_cast<std::int64_t>(n) * (b + 1) / blocks);
    // Forward: (D + L) x* = rhs, L the neighbours of lower index in the block.
    for (std::int32_t c = begin; c < end; ++c) {
      Vec5 sum = rhs.col(c);
      for (std::int32_t k = t.cell_face_offset[c]; k < t.cell_face_offset[c + 1]; ++k) {
        const std::int32_t f = t.cell_faces[k];
        if (area[f] == 0.0) continue;
        const std::int32_t j = t.owner[f] == c ? t.neighbour[f] : t.owner[f];
        if (j < begin || j >= c) continue;  // boundary (j = -1), other block, self or upper
        sum -= off_diagonal(c, f, j, out.col(j));
      }
      out.col(c) = sum / diagonal_[c];
    }
    // Backward: (D + U) x = D x*, U the neighbours of higher index in the block.
    for (std::int32_t c = end - 1; c >= begin; --c) {
      Vec5 sum = Vec5::Zero();
      for (std::int32_t k = t.cell_face_offset[c]; k < t.cell_face_offset[c + 1]; ++k) {
        const std::int32_t f = t.cell_faces[k];
        if (area[f] == 0.0) continue;
        const std::int32_t j = t.owner[f] == c ? t.neighbour[f] : t.owner[f];
        if (j <= c || j >= end) continue;
        sum += off_diagonal(c, f, j, out.col(j));
      }
      out.col(c) -= sum / diagonal_[c];
    }
  }
}

std::size_t LuSgs::bytes() const {
  return (speed_.capacity() + diagonal_.capacity() + pseudo_.capacity()) * sizeof(double) +
         static_cast<std::size_t>(level_.size() + level_velocity_pressure_.size()) * sizeof(double);
}

}  // namespace evtol::mgfv
