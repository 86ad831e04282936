#include "mgfv/euler_operator.hpp"

#include <cmath>
#include <stdexcept>

#include <Eigen/Geometry>
#include <fmt/format.h>

#include "mgfv/flow_error.hpp"

namespace mgfv {

EulerOperator::EulerOperator(SolverTopology topology, std::vector<BoundaryCondition> conditions,
                             OperatorSettings settings)
    : topology_(std::move(topology)), conditions_(std::move(conditions)), settings_(settings) {
  for (std::int32_t f = 0; f < topology_.faces(); ++f) {
    const std::int32_t tag = topology_.boundary_tag[f];
    if (topology_.neighbour[f] < 0 && (tag < 0 || tag >= static_cast<std::int32_t>(conditions_.size()))) {
      throw std::invalid_argument(fmt::format("boundary face {} has tag {}, which has no boundary condition", f, tag));
    }
  }
  source_.setZero(5, topology_.cells);
}

void EulerOperator::begin_step(const NodePositions& old_nodes, const NodePositions& new_nodes, double dt,
                               const States& q_old) {
  if (!(dt > 0.0)) throw std::invalid_argument("EulerOperator::begin_step: the time step must be positive");
  geometry_ = step_geometry(topology_, old_nodes, new_nodes);
  dt_ = dt;
  q_old_ = q_old;
}

void EulerOperator::half_level_primitives(const States& q) {
  const std::int32_t n = topology_.cells;
  w_.resize(5, n);
  for (std::int32_t c = 0; c < n; ++c) {
    const Conserved mid = 0.5 * (q_old_.col(c) + q.col(c));
    const Primitive p = settings_.gas.primitive(mid);
    if (!(p.rho > 0.0) || !(p.p > 0.0) || !std::isfinite(p.u.squaredNorm())) {
      throw FlowError(c, geometry_.cell_centre.col(c), mid);
    }
    w_.col(c) << p.rho, p.u, p.p;
  }
}

void EulerOperator::gradients_and_limiters() {
  const std::int32_t n = topology_.cells;
  const auto& g = geometry_;
  grad_.setZero(15, n);
  psi_.setOnes(5, n);
  if (!settings_.second_order) return;
  // Green–Gauss at the half level, with the mean area vectors (which close for every cell, so
  // a uniform field has exactly zero gradient).
  for (std::int32_t f = 0; f < topology_.faces(); ++f) {
    const std::int32_t o = topology_.owner[f], nb = topology_.neighbour[f];
    const Eigen::Matrix<double, 5, 1> wf = nb >= 0 ? Eigen::Matrix<double, 5, 1>(0.5 * (w_.col(o) + w_.col(nb)))
                                                   : Eigen::Matrix<double, 5, 1>(w_.col(o));
    const Eigen::Vector3d s = g.mean_area.col(f);
    for (int k = 0; k < 3; ++k) {
      grad_.block<5, 1>(5 * k, o) += wf * s[k];
      if (nb >= 0) grad_.block<5, 1>(5 * k, nb) -= wf * s[k];
    }
  }
  for (std::int32_t c = 0; c < n; ++c) grad_.col(c) /= g.volume_half[c];
  if (settings_.limiter == Limiter::none) return;

  // Neighbour extremes (0 included) and the limiter, the smallest over the cell's faces.
  Eigen::Matrix<double, 5, Eigen::Dynamic> dmax = Eigen::Matrix<double, 5, Eigen::Dynamic>::Zero(5, n);
  Eigen::Matrix<double, 5, Eigen::Dynamic> dmin = Eigen::Matrix<double, 5, Eigen::Dynamic>::Zero(5, n);
  for (std::int32_t f = 0; f < topology_.faces(); ++f) {
    const std::int32_t o = topology_.owner[f], nb = topology_.neighbour[f];
    if (nb < 0) continue;
    const Eigen::Matrix<double, 5, 1> d = w_.col(nb) - w_.col(o);
    dmax.col(o) = dmax.col(o).cwiseMax(d);
    dmin.col(o) = dmin.col(o).cwiseMin(d);
    dmax.col(nb) = dmax.col(nb).cwiseMax(-d);
    dmin.col(nb) = dmin.col(nb).cwiseMin(-d);
  }
  for (std::int32_t f = 0; f < topology_.faces(); ++f) {
    for (const std::int32_t c : {topology_.owner[f], topology_.neighbour[f]}) {
      if (c < 0) continue;
      const Eigen::Vector3d r = g.face_centre.col(f) - g.cell_centre.col(c);
      const double dx = std::cbrt(g.volume_half[c]);
      const double eps2 = std::pow(settings_.venkatakrishnan_k * dx, 3.0);
      for (int v = 0; v < 5; ++v) {
        const double d2 = grad_(v, c) * r.x() + grad_(5 + v, c) * r.y() + grad_(10 + v, c) * r.z();
        psi_(v, c) = std::min(psi_(v, c), limiter_value(settings_.limiter, d2, dmax(v, c), dmin(v, c), eps2));
      }
    }
  }
}

Primitive EulerOperator::reconstruct(std::int32_t c, std::int32_t f) const {
  const Eigen::Matrix<double, 5, 1> w0 = w_.col(c);
  Eigen::Matrix<double, 5, 1> w = w0;
  if (settings_.second_order) {
    const Eigen::Vector3d r = geometry_.face_centre.col(f) - geometry_.cell_centre.col(c);
    for (int v = 0; v < 5; ++v) {
      w[v] += psi_(v, c) * (grad_(v, c) * r.x() + grad_(5 + v, c) * r.y() + grad_(10 + v, c) * r.z());
    }
    if (!(w[0] > 0.0) || !(w[4] > 0.0)) w = w0;  // keep the face states physical
  }
  return Primitive{w[0], Eigen::Vector3d(w[1], w[2], w[3]), w[4]};
}

Primitive EulerOperator::boundary_state(const Primitive& in, const BoundaryCondition& bc, const Eigen::Vector3d& n,
                                        double vgn, bool& physical) const {
  const double gamma = settings_.gas.gamma;
  if (bc.kind != BoundaryKind::far_field) {
    // Mirror the velocity relative to the moving face: the ghost moves into the wall as fast as
    // the inside moves out of it, so the Riemann problem has no mass flux through the face.
    physical = false;
    Primitive ghost = in;
    ghost.u = in.u - 2.0 * (in.u.dot(n) - vgn) * n;
    return ghost;
  }
  physical = true;
  const Primitive& far = bc.far;
  const double ci = settings_.gas.sound_speed(in), cf = settings_.gas.sound_speed(far);
  const double ti = in.u.dot(n) - vgn, tf = far.u.dot(n) - vgn;
  if (std::abs(ti) >= ci) return ti > 0.0 ? in : far;  // supersonic: all from one side
  const double r_plus = ti + 2.0 * ci / (gamma - 1.0);
  const double r_minus = tf - 2.0 * cf / (gamma - 1.0);
  const double tb = 0.5 * (r_plus + r_minus);
  const double cb = 0.25 * (gamma - 1.0) * (r_plus - r_minus);
  const Primitive& ref = tb > 0.0 ? in : far;  // outflow takes entropy and tangential velocity from inside
  const double entropy = ref.p / std::pow(ref.rho, gamma);
  Primitive b;
  b.rho = std::pow(cb * cb / (gamma * entropy), 1.0 / (gamma - 1.0));
  b.p = b.rho * cb * cb / gamma;
  b.u = ref.u - ref.u.dot(n) * n + (tb + vgn) * n;
  return b;
}

void EulerOperator::residual(const States& q, States& r) {
  half_level_primitives(q);
  gradients_and_limiters();
  const auto& g = geometry_;
  const std::int32_t n = topology_.cells;
  r.resize(5, n);
  for (std::int32_t c = 0; c < n; ++c) r.col(c) = g.volume_new[c] * q.col(c) - g.volume_old[c] * q_old_.col(c);
  for (std::int32_t f = 0; f < topology_.faces(); ++f) {
    const Eigen::Vector3d s = g.mean_area.col(f);
    const double area = s.norm();
    if (area == 0.0) continue;
    const Eigen::Vector3d unit = s / area;
    const double vgn = g.swept[f] / (dt_ * area);
    const std::int32_t o = topology_.owner[f], nb = topology_.neighbour[f];
    const Primitive left = reconstruct(o, f);
    Conserved flux;
    if (nb >= 0) {
      flux = roe_flux(settings_.gas, left, reconstruct(nb, f), unit, vgn, settings_.roe);
    } else {
      bool physical = false;
      const Primitive b = boundary_state(left, conditions_[topology_.boundary_tag[f]], unit, vgn, physical);
      flux = physical ? settings_.gas.moving_normal_flux(b, unit, vgn)
                      : roe_flux(settings_.gas, left, b, unit, vgn, settings_.roe);
    }
    const Conserved h = (dt_ * area) * flux;
    r.col(o) += h;
    if (nb >= 0) r.col(nb) -= h;
  }
  for (std::int32_t c = 0; c < n; ++c) r.col(c) = r.col(c) / g.volume_new[c] - dt_ * source_.col(c);
}

void EulerOperator::pseudo_time_steps(const States& q, double cfl, std::vector<double>& dtau) const {
  const auto& g = geometry_;
  std::vector<double> sum(static_cast<std::size_t>(topology_.cells), 0.0);
  const auto prim = [&](std::int32_t c) { return settings_.gas.primitive(0.5 * (q_old_.col(c) + q.col(c))); };
  for (std::int32_t f = 0; f < topology_.faces(); ++f) {
    const double area = g.mean_area.col(f).norm();
    if (area == 0.0) continue;
    const Eigen::Vector3d unit = g.mean_area.col(f) / area;
    const double vgn = g.swept[f] / (dt_ * area);
    const std::int32_t o = topology_.owner[f], nb = topology_.neighbour[f];
    const Primitive wo = prim(o);
    const double speed = max_wave_speed(settings_.gas, wo, nb >= 0 ? prim(nb) : wo, unit, vgn) * area;
    sum[o] += speed;
    if (nb >= 0) sum[nb] += speed;
  }
  dtau.resize(sum.size());
  for (std::size_t c = 0; c < sum.size(); ++c) dtau[c] = cfl * g.volume_new[c] / sum[c];
}

EulerOperator::Loads EulerOperator::wall_loads(const States& q, int tag, const Eigen::Vector3d& centre) const {
  Loads loads;
  for (std::int32_t f = 0; f < topology_.faces(); ++f) {
    if (topology_.boundary_tag[f] != tag) continue;
    const std::int32_t o = topology_.owner[f];
    const double p = settings_.gas.pressure(0.5 * (q_old_.col(o) + q.col(o)));
    const Eigen::Vector3d force = p * geometry_.mean_area.col(f);
    loads.force += force;
    loads.moment += (geometry_.face_centre.col(f) - centre).cross(force);
  }
  return loads;
}

}  // namespace mgfv
