#include "mgfv/euler_operator.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <fmt/format.h>

#include "mgfv/flow_error.hpp"

namespace evtol::mgfv {
namespace {

using Vec5 = Eigen::Matrix<double, 5, 1>;

// The least fraction of a cell's density and pressure that its MUSCL face states keep.
constexpr double kPositivityFloor = 0.1;

// The sign with which face f counts for cell c: +1 for its owner (the area vector points out
// of it), -1 for its neighbour.
inline double side(const SolverTopology& t, std::int32_t f, std::int32_t c) { return t.owner[f] == c ? 1.0 : -1.0; }

}  // namespace

EulerOperator::EulerOperator(SolverTopology topology, std::vector<BoundaryCondition> conditions,
                             OperatorSettings settings)
    : topology_(std::move(topology)), conditions_(std::move(conditions)), settings_(settings) {
  for (std::int32_t f = 0; f < topology_.faces(); ++f) {
    const std::int32_t tag = topology_.boundary_tag[f];
    if (topology_.neighbour[f] < 0 && (tag < 0 || tag >= static_cast<std::int32_t>(conditions_.size()))) {
      throw std::invalid_argument(fmt::format("boundary face {} has tag {}, which has no boundary condition", f, tag));
    }
  }
  if (!(settings_.flux_level >= 0.5 && settings_.flux_level <= 1.0)) {
    throw std::invalid_argument(fmt::format("EulerOperator: the flux level {} is not in [0.5, 1]", settings_.flux_level));
  }
  if (topology_.cell_face_offset.size() != static_cast<std::size_t>(topology_.cells) + 1) {
    throw std::invalid_argument("EulerOperator: the topology has no cell-to-face lists");
  }
  own_faces_ = topology_.faces();
  gap_tag_ = static_cast<std::int32_t>(conditions_.size());
  conditions_.push_back(BoundaryCondition{BoundaryKind::slip_wall, {}});
  for (std::int32_t f = 0; f < own_faces_; ++f) {
    if (topology_.neighbour[f] < 0 && conditions_[topology_.boundary_tag[f]].kind == BoundaryKind::interface) {
      has_interface_faces_ = true;
      break;
    }
  }
  source_.setZero(5, topology_.cells);
}

void EulerOperator::drop_coupling_faces() {
  auto& t = topology_;
  if (t.faces() == own_faces_) return;
  t.owner.resize(static_cast<std::size_t>(own_faces_));
  t.neighbour.resize(static_cast<std::size_t>(own_faces_));
  t.boundary_tag.resize(static_cast<std::size_t>(own_faces_));
  // Each cell lists its own faces first, so dropping the coupling faces keeps a prefix.
  std::int32_t out = 0;
  std::int32_t begin = t.cell_face_offset[0];
  for (std::int32_t c = 0; c < t.cells; ++c) {
    const std::int32_t end = t.cell_face_offset[c + 1];
    t.cell_face_offset[c] = out;
    for (std::int32_t k = begin; k < end; ++k) {
      if (t.cell_faces[k] < own_faces_) t.cell_faces[out++] = t.cell_faces[k];
    }
    begin = end;
  }
  t.cell_face_offset[t.cells] = out;
  t.cell_faces.resize(static_cast<std::size_t>(out));
}

void EulerOperator::set_coupling_faces(const CouplingFaces& cf) {
  const std::int32_t m = cf.size();
  if (cf.cell_b.size() != cf.cell_a.size() || cf.swept.size() != cf.cell_a.size() || cf.mean_area.cols() != m ||
      cf.centre.cols() != m) {
    throw std::invalid_argument("EulerOperator::set_coupling_faces: the arrays of the coupling faces differ in length");
  }
  auto& t = topology_;
  for (std::int32_t k = 0; k < m; ++k) {
    const std::int32_t a = cf.cell_a[k], b = cf.cell_b[k];
    if (a < 0 || a >= t.cells || b < -1 || b >= t.cells) {
      throw std::invalid_argument(fmt::format("EulerOperator::set_coupling_faces: coupling face {} names cell {} of {}",
                                              k, a < 0 || a >= t.cells ? a : b, t.cells));
    }
  }
  drop_coupling_faces();
  limiter_ready_ = limiter_frozen_ = tracking_minimum_ = minimum_ready_ = false;  // the cells' neighbours change
  const std::int32_t nf = own_faces_ + m;
  t.owner.insert(t.owner.end(), cf.cell_a.begin(), cf.cell_a.end());
  t.neighbour.insert(t.neighbour.end(), cf.cell_b.begin(), cf.cell_b.end());
  for (std::int32_t k = 0; k < m; ++k) t.boundary_tag.push_back(cf.cell_b[k] < 0 ? gap_tag_ : -1);
  // The cells' lists: own faces first, then their coupling faces in coupling order.
  std::vector<std::int32_t> count(static_cast<std::size_t>(t.cells) + 1, 0);
  for (std::int32_t k = 0; k < m; ++k) {
    ++count[cf.cell_a[k] + 1];
    if (cf.cell_b[k] >= 0) ++count[cf.cell_b[k] + 1];
  }
  std::vector<std::int32_t> offset(static_cast<std::size_t>(t.cells) + 1, 0);
  for (std::int32_t c = 0; c < t.cells; ++c) {
    offset[c + 1] = offset[c] + (t.cell_face_offset[c + 1] - t.cell_face_offset[c]) + count[c + 1];
  }
  std::vector<std::int32_t> faces(static_cast<std::size_t>(offset[t.cells]));
  std::vector<std::int32_t> fill(static_cast<std::size_t>(t.cells));
  for (std::int32_t c = 0; c < t.cells; ++c) {
    std::int32_t out = offset[c];
    for (std::int32_t k = t.cell_face_offset[c]; k < t.cell_face_offset[c + 1]; ++k) faces[out++] = t.cell_faces[k];
    fill[c] = out;
  }
  for (std::int32_t k = 0; k < m; ++k) {
    faces[fill[cf.cell_a[k]]++] = own_faces_ + k;
    if (cf.cell_b[k] >= 0 && cf.cell_b[k] != cf.cell_a[k]) faces[fill[cf.cell_b[k]]++] = own_faces_ + k;
  }
  t.cell_face_offset = std::move(offset);
  t.cell_faces = std::move(faces);

  auto& g = geometry_;
  g.mean_area.conservativeResize(3, nf);
  g.face_centre.conservativeResize(3, nf);
  g.swept.resize(static_cast<std::size_t>(nf));
  area_.resize(static_cast<std::size_t>(nf));
  vgn_.resize(static_cast<std::size_t>(nf));
  unit_.conservativeResize(3, nf);
  if (face_velocity_.cols() > 0) face_velocity_.conservativeResize(3, nf);
  for (std::int32_t k = 0; k < m; ++k) {
    const std::int32_t f = own_faces_ + k;
    g.mean_area.col(f) = cf.mean_area.col(k);
    g.face_centre.col(f) = cf.centre.col(k);
    g.swept[f] = cf.swept[k];
    const double a = cf.mean_area.col(k).norm();
    area_[f] = a;
    unit_.col(f).setZero();
    vgn_[f] = 0.0;
    if (a > 0.0) {
      unit_.col(f) = cf.mean_area.col(k) / a;
      vgn_[f] = cf.swept[k] / (dt_ * a);
    }
    // A sub-face belongs to two grids that slide past each other: only its normal motion is
    // shared by both, so the low-Mach fix measures the flow against that (docs/method-notes.md §3).
    if (face_velocity_.cols() > 0) face_velocity_.col(f) = vgn_[f] * unit_.col(f);
  }
  coupled_ = true;
  fluxes_ready_ = false;
}

void EulerOperator::begin_step(const NodePositions& old_nodes, const NodePositions& new_nodes, double dt,
                               const States& q_old) {
  if (!(dt > 0.0)) throw std::invalid_argument("EulerOperator::begin_step: the time step must be positive");
  drop_coupling_faces();
  coupled_ = false;
  limiter_ready_ = limiter_frozen_ = tracking_minimum_ = minimum_ready_ = false;
  geometry_ = step_geometry(topology_, old_nodes, new_nodes);
  dt_ = dt;
  q_old_ = q_old;
  fluxes_ready_ = false;
  const std::int32_t nf = topology_.faces();
  area_.assign(static_cast<std::size_t>(nf), 0.0);
  vgn_.assign(static_cast<std::size_t>(nf), 0.0);
  unit_.setZero(3, nf);
#pragma omp parallel for schedule(static)
  for (std::int32_t f = 0; f < nf; ++f) {
    // An interface face's flux is carried by its coupling faces: it takes no part itself.
    const bool passive = topology_.neighbour[f] < 0 &&
                         conditions_[topology_.boundary_tag[f]].kind == BoundaryKind::interface;
    const double a = passive ? 0.0 : geometry_.mean_area.col(f).norm();
    area_[f] = a;
    if (a > 0.0) {
      unit_.col(f) = geometry_.mean_area.col(f) / a;
      vgn_[f] = geometry_.swept[f] / (dt * a);
    }
  }
  const bool moving = old_nodes.cols() > 0 && !(old_nodes.array() == new_nodes.array()).all();
  if (settings_.roe.low_mach == LowMach::lmroe && moving) {
    face_velocity_ = face_velocities(topology_, old_nodes, new_nodes, dt);
  } else {
    face_velocity_.resize(3, 0);
  }
}

void EulerOperator::flux_level_primitives(const States& q) {
  const std::int32_t n = topology_.cells;
  w_.resize(5, n);
  std::int32_t bad = std::numeric_limits<std::int32_t>::max();
#pragma omp parallel for schedule(static) reduction(min : bad)
  for (std::int32_t c = 0; c < n; ++c) {
    const Conserved mid = flux_level_state(q, c);
    const Primitive p = settings_.gas.primitive(mid);
    if (!(p.rho > 0.0) || !(p.p > 0.0) || !std::isfinite(p.u.squaredNorm())) bad = std::min(bad, c);
    w_.col(c) << p.rho, p.u, p.p;
  }
  if (bad != std::numeric_limits<std::int32_t>::max()) {
    throw FlowError(bad, geometry_.cell_centre.col(bad), flux_level_state(q, bad));
  }
}

void EulerOperator::green_gauss_gradients() {
  const std::int32_t n = topology_.cells, nf = topology_.faces();
  const auto& t = topology_;
  const auto& g = geometry_;
  // At the half level, with the mean area vectors (which close for every cell, so a uniform
  // field has exactly zero gradient). Face values first, then each cell gathers.
  face_work_.resize(5, nf);
#pragma omp parallel for schedule(static)
  for (std::int32_t f = 0; f < nf; ++f) {
    const std::int32_t o = t.owner[f], nb = t.neighbour[f];
    face_work_.col(f) = nb >= 0 ? Vec5(0.5 * (w_.col(o) + w_.col(nb))) : Vec5(w_.col(o));
  }
#pragma omp parallel for schedule(static)
  for (std::int32_t c = 0; c < n; ++c) {
    Eigen::Matrix<double, 15, 1> sum = Eigen::Matrix<double, 15, 1>::Zero();
    for (std::int32_t k = t.cell_face_offset[c]; k < t.cell_face_offset[c + 1]; ++k) {
      const std::int32_t f = t.cell_faces[k];
      if (area_[f] == 0.0) continue;  // an interface face: its coupling faces stand in for it
      const Eigen::Vector3d s = side(t, f, c) * g.mean_area.col(f);
      for (int d = 0; d < 3; ++d) sum.segment<5>(5 * d) += face_work_.col(f) * s[d];
    }
    grad_.col(c) = sum / g.volume_half[c];
  }
}

void EulerOperator::least_squares_gradients() {
  const std::int32_t n = topology_.cells;
  const auto& t = topology_;
  const auto& g = geometry_;
  // Each cell fits its gradient to the differences to its neighbours, weights 1/|d|^2; a
  // boundary face contributes at a wall or symmetry plane the cell's mirror image in the face
  // plane, its velocity relative to the face mirrored (the ghost of boundary_state), and at a
  // far field the far state at the face centre. A uniform flow at the far state gets exactly
  // zero gradient where no wall turns it.
#pragma omp parallel for schedule(static)
  for (std::int32_t c = 0; c < n; ++c) {
    Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
    Eigen::Matrix<double, 3, 5> b = Eigen::Matrix<double, 3, 5>::Zero();
    for (std::int32_t k = t.cell_face_offset[c]; k < t.cell_face_offset[c + 1]; ++k) {
      const std::int32_t f = t.cell_faces[k];
      const std::int32_t other = t.owner[f] == c ? t.neighbour[f] : t.owner[f];
      Eigen::Vector3d d;
      Vec5 dw = Vec5::Zero();
      if (other >= 0) {
        d = g.cell_centre.col(other) - g.cell_centre.col(c);
        dw = w_.col(other) - w_.col(c);
      } else {
        if (area_[f] == 0.0) continue;
        const Eigen::Vector3d nn = unit_.col(f);  // out of c, the owner of a boundary face
        const BoundaryCondition& bc = conditions_[t.boundary_tag[f]];
        if (bc.kind != BoundaryKind::far_field) {
          d = 2.0 * (g.face_centre.col(f) - g.cell_centre.col(c)).dot(nn) * nn;
          dw.segment<3>(1) = -2.0 * (w_.col(c).segment<3>(1).dot(nn) - vgn_[f]) * nn;
        } else {
          // The far state at the face centre. A mirror image of the cell itself (no
          // difference) pinned the normal gradient to zero against a boundary that holds the
          // far state, and where a far field met a symmetry plane on tetrahedra the scheme grew
          // an unstable mode at M <= 0.1 (tests/mgfv/low_mach_validation.cpp). The far state,
          // not the characteristic one of boundary_state: that switches with the sign of the
          // normal velocity, and on faces the flow runs along, R would not be smooth in q.
          d = g.face_centre.col(f) - g.cell_centre.col(c);
          dw << bc.far.rho - w_(0, c), bc.far.u - w_.col(c).segment<3>(1), bc.far.p - w_(4, c);
        }
      }
      const double weight = 1.0 / d.squaredNorm();
      m += weight * d * d.transpose();
      b += weight * d * dw.transpose();
    }
    const Eigen::Matrix<double, 3, 5> gradient = m.ldlt().solve(b);
    for (int d = 0; d < 3; ++d) grad_.block<5, 1>(5 * d, c) = gradient.row(d).transpose();
  }
}

void EulerOperator::gradients() {
  grad_.setZero(15, topology_.cells);
  if (!settings_.second_order) return;
  if (settings_.gradient == Gradient::least_squares) least_squares_gradients();
  else green_gauss_gradients();
}

void EulerOperator::freeze_limiter(bool frozen) {
  if (frozen && !limiter_ready_) {
    throw std::logic_error("EulerOperator::freeze_limiter: no residual of this step to take the limiters from");
  }
  if (frozen && !limiter_frozen_ && minimum_ready_) psi_ = psi_minimum_;
  limiter_frozen_ = frozen;
}

void EulerOperator::track_limiter_minimum() { tracking_minimum_ = true; }

void EulerOperator::limiters() {
  const std::int32_t n = topology_.cells;
  const auto& t = topology_;
  const auto& g = geometry_;
  psi_.setOnes(5, n);
  if (!settings_.second_order || settings_.limiter == Limiter::none) return;

  // Neighbour extremes (0 included) and the limiter, the smallest over the cell's faces.
  const Limiter limiter = settings_.limiter;
  const bool by_ratio = limits_by_ratio(limiter);
  const double k3 = std::pow(settings_.venkatakrishnan_k, 3.0);
#pragma omp parallel for schedule(static)
  for (std::int32_t c = 0; c < n; ++c) {
    Vec5 dmax = Vec5::Zero(), dmin = Vec5::Zero();
    const std::int32_t begin = t.cell_face_offset[c], end = t.cell_face_offset[c + 1];
    for (std::int32_t k = begin; k < end; ++k) {
      const std::int32_t f = t.cell_faces[k];
      const std::int32_t other = t.owner[f] == c ? t.neighbour[f] : t.owner[f];
      if (other < 0) continue;
      const Vec5 d = w_.col(other) - w_.col(c);
      dmax = dmax.cwiseMax(d);
      dmin = dmin.cwiseMin(d);
    }
    const auto increment = [&](std::int32_t f) -> Vec5 {  // delta2 of the five variables at face f
      const Eigen::Vector3d r = g.face_centre.col(f) - g.cell_centre.col(c);
      return grad_.block<5, 1>(0, c) * r.x() + grad_.block<5, 1>(5, c) * r.y() + grad_.block<5, 1>(10, c) * r.z();
    };
    if (by_ratio) {
      // The smallest r of each sign of delta2 is at the face with the largest |delta2| (the file
      // comment of limiters.hpp); no face of a sign: nothing to limit on that side.
      Vec5 up = Vec5::Zero(), down = Vec5::Zero();
      for (std::int32_t k = begin; k < end; ++k) {
        const Vec5 d2 = increment(t.cell_faces[k]);
        up = up.cwiseMax(d2);
        down = down.cwiseMin(d2);
      }
      for (int v = 0; v < 5; ++v) {
        double psi = 1.0;
        if (up[v] > 0.0) psi = std::min(psi, ratio_limiter_value(limiter, dmax[v] / up[v]));
        if (down[v] < 0.0) psi = std::min(psi, ratio_limiter_value(limiter, dmin[v] / down[v]));
        psi_(v, c) = psi;
      }
    } else {
      const double eps2 = k3 * g.volume_half[c];  // (K dx)^3 with dx the cube root of the volume
      for (std::int32_t k = begin; k < end; ++k) {
        const Vec5 d2 = increment(t.cell_faces[k]);
        for (int v = 0; v < 5; ++v) psi_(v, c) = std::min(psi_(v, c), limiter_value(limiter, d2[v], dmax[v], dmin[v], eps2));
      }
    }
  }
}

Primitive EulerOperator::reconstruct(std::int32_t c, std::int32_t f) const {
  const Vec5 w0 = w_.col(c);
  Vec5 w = w0;
  if (settings_.second_order) {
    const Eigen::Vector3d r = geometry_.face_centre.col(f) - geometry_.cell_centre.col(c);
    for (int v = 0; v < 5; ++v) {
      w[v] += psi_(v, c) * (grad_(v, c) * r.x() + grad_(5 + v, c) * r.y() + grad_(10 + v, c) * r.z());
    }
    // The positivity limit: the increment scaled back so that the face's density and
    // pressure keep at least kPositivityFloor of the cell's (a smooth limit, not a switch to
    // first order; the cell values are positive, flux_level_primitives checks them).
    double scale = 1.0;
    for (const int v : {0, 4}) {
      const double drop = w0[v] - w[v];
      const double room = (1.0 - kPositivityFloor) * w0[v];
      if (drop > room) scale = std::min(scale, room / drop);
    }
    if (scale < 1.0) w = w0 + scale * (w - w0);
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

void EulerOperator::face_fluxes(std::int32_t begin, std::int32_t end, bool decide) {
  const auto& t = topology_;
  const bool own_velocity = face_velocity_.cols() > 0;
#pragma omp parallel for schedule(static)
  for (std::int32_t f = begin; f < end; ++f) {
    if (area_[f] == 0.0) {
      face_work_.col(f).setZero();
      continue;
    }
    const Eigen::Vector3d unit = unit_.col(f);
    const std::int32_t o = t.owner[f], nb = t.neighbour[f];
    const Primitive left = reconstruct(o, f);
    const Eigen::Vector3d vg = own_velocity ? Eigen::Vector3d(face_velocity_.col(f)) : Eigen::Vector3d(vgn_[f] * unit);
    Conserved flux;
    if (nb >= 0) {
      flux = face_flux(settings_.gas, left, reconstruct(nb, f), unit, vgn_[f], vg, settings_.roe, flux_choice_[f], decide);
    } else {
      bool physical = false;
      const Primitive b = boundary_state(left, conditions_[t.boundary_tag[f]], unit, vgn_[f], physical);
      flux = physical ? settings_.gas.moving_normal_flux(b, unit, vgn_[f])
                      : face_flux(settings_.gas, left, b, unit, vgn_[f], vg, settings_.roe, flux_choice_[f], decide);
    }
    face_work_.col(f) = (dt_ * area_[f]) * flux;
  }
}

void EulerOperator::residual(const States& q, States& r) {
  fluxes_ready_ = false;
  if (has_interface_faces_ && !coupled_) {
    throw std::logic_error("EulerOperator::residual: the topology has interface faces but no coupling faces were set "
                           "for this step (set_coupling_faces after begin_step)");
  }
  using Clock = std::chrono::steady_clock;
  auto mark = Clock::now();
  const auto lap = [&mark](double& into) {
    const auto now = Clock::now();
    into += std::chrono::duration<double>(now - mark).count();
    mark = now;
  };
  flux_level_primitives(q);
  lap(times_.primitives);
  gradients();
  lap(times_.gradients);
  if (!limiter_frozen_) {
    limiters();
    limiter_ready_ = true;
    if (tracking_minimum_) {
      if (minimum_ready_) psi_minimum_ = psi_minimum_.cwiseMin(psi_);
      else psi_minimum_ = psi_;
      minimum_ready_ = true;
    }
  }
  lap(times_.limiters);
  const auto& t = topology_;
  const auto& g = geometry_;
  const std::int32_t n = t.cells, nf = t.faces();
  face_work_.resize(5, nf);
  // The flux choice goes with the limiters: made where they are computed, held where they are.
  const bool decide = !limiter_frozen_ || flux_choice_.size() != static_cast<std::size_t>(nf);
  if (decide) flux_choice_.assign(static_cast<std::size_t>(nf), FaceFlux::roe);
  face_fluxes(0, own_faces_, decide);
  lap(times_.own_fluxes);
  face_fluxes(own_faces_, nf, decide);
  lap(times_.coupling_fluxes);
  if (decide) {
    hlle_faces_ = static_cast<std::int32_t>(std::count(flux_choice_.begin(), flux_choice_.end(), FaceFlux::hlle));
  }
  r.resize(5, n);
#pragma omp parallel for schedule(static)
  for (std::int32_t c = 0; c < n; ++c) {
    Vec5 sum = g.volume_new[c] * q.col(c) - g.volume_old[c] * q_old_.col(c);
    for (std::int32_t k = t.cell_face_offset[c]; k < t.cell_face_offset[c + 1]; ++k) {
      const std::int32_t f = t.cell_faces[k];
      sum += side(t, f, c) * face_work_.col(f);
    }
    r.col(c) = sum / g.volume_new[c] - dt_ * source_.col(c);
  }
  lap(times_.gather);
  ++times_.residuals;
  fluxes_ready_ = true;
}

void EulerOperator::face_wave_speeds(const States& q, std::vector<double>& speed) const {
  const auto& t = topology_;
  const std::int32_t n = t.cells, nf = t.faces();
  // Each cell's share once (a division and three square roots), not once per face side.
  wave_states_.resize(static_cast<std::size_t>(n));
#pragma omp parallel for schedule(static)
  for (std::int32_t c = 0; c < n; ++c) {
    wave_states_[c] = wave_state(settings_.gas, settings_.gas.primitive(flux_level_state(q, c)));
  }
  speed.assign(static_cast<std::size_t>(nf), 0.0);
#pragma omp parallel for schedule(static)
  for (std::int32_t f = 0; f < nf; ++f) {
    if (area_[f] == 0.0) continue;
    const std::int32_t o = t.owner[f], nb = t.neighbour[f];
    const WaveState& wo = wave_states_[o];
    speed[f] = max_wave_speed(settings_.gas, wo, nb >= 0 ? wave_states_[nb] : wo, unit_.col(f), vgn_[f]) * area_[f];
  }
}

void EulerOperator::pseudo_time_steps(const States& q, double cfl, std::vector<double>& dtau) const {
  const auto& t = topology_;
  const std::int32_t n = t.cells;
  std::vector<double> speed;
  face_wave_speeds(q, speed);
  dtau.resize(static_cast<std::size_t>(n));
#pragma omp parallel for schedule(static)
  for (std::int32_t c = 0; c < n; ++c) {
    double sum = 0.0;
    for (std::int32_t k = t.cell_face_offset[c]; k < t.cell_face_offset[c + 1]; ++k) sum += speed[t.cell_faces[k]];
    dtau[c] = cfl * geometry_.volume_new[c] / sum;
  }
}

EulerOperator::Loads EulerOperator::wall_loads(int tag, const Eigen::Vector3d& centre) const {
  if (!fluxes_ready_) throw std::logic_error("EulerOperator::wall_loads: no residual has been evaluated this step");
  Loads loads;
  for (std::int32_t f = 0; f < topology_.faces(); ++f) {
    if (topology_.boundary_tag[f] != tag) continue;
    const Eigen::Vector3d force = face_work_.col(f).segment<3>(1) / dt_;
    loads.force += force;
    loads.moment += (geometry_.face_centre.col(f) - centre).cross(force);
    loads.work -= face_work_(4, f);
  }
  return loads;
}

std::size_t EulerOperator::bytes() const {
  const auto vec = [](const auto& v) { return v.capacity() * sizeof(v[0]); };
  const auto mat = [](const auto& m) { return static_cast<std::size_t>(m.size()) * sizeof(double); };
  const auto& t = topology_;
  const auto& g = geometry_;
  return vec(t.owner) + vec(t.neighbour) + vec(t.boundary_tag) + vec(t.tri_offset) + vec(t.tris) +
         vec(t.cell_reference_node) + vec(t.cell_face_offset) + vec(t.cell_faces) + mat(g.mean_area) + vec(g.swept) +
         mat(g.face_centre) + vec(g.volume_old) + vec(g.volume_new) + vec(g.volume_half) + mat(g.cell_centre) +
         vec(area_) + vec(vgn_) + vec(wave_states_) + mat(unit_) + mat(face_velocity_) + vec(flux_choice_) + mat(q_old_) + mat(source_) + mat(w_) + mat(face_work_) + mat(grad_) +
         mat(psi_);
}

}  // namespace evtol::mgfv
