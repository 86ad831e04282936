#include "mgfv/actuator_disk.hpp"

#include <cmath>
#include <stdexcept>

#include <Eigen/Geometry>
#include <fmt/format.h>

namespace evtol::mgfv {
namespace {

bool finite(const Eigen::Vector3d& v) { return v.allFinite(); }

void check_disk(const ActuatorDisk& d) {
  const auto fail = [&d](const std::string& what) {
    throw std::invalid_argument(fmt::format("actuator disk '{}': {}", d.name, what));
  };
  if (!finite(d.centre)) fail("the centre is not finite");
  if (!finite(d.axis) || d.axis.norm() == 0.0 || !std::isfinite(d.axis.norm())) fail("the axis is zero or not finite");
  if (!std::isfinite(d.radius) || !(d.radius > 0.0)) fail(fmt::format("radius {} is not positive and finite", d.radius));
  if (!std::isfinite(d.thickness) || !(d.thickness > 0.0)) {
    fail(fmt::format("thickness {} is not positive and finite", d.thickness));
  }
  if (!std::isfinite(d.thrust)) fail(fmt::format("thrust {} is not finite", d.thrust));
  if (!std::isfinite(d.torque)) fail(fmt::format("torque {} is not finite", d.torque));
}

double loading(DiskLoading law, double r, double radius) {
  switch (law) {
    case DiskLoading::uniform: return 1.0;
    case DiskLoading::linear: return r / radius;
  }
  return 1.0;
}

}  // namespace

DiskSources::DiskSources(std::span<const ActuatorDisk> disks, const Eigen::Matrix3Xd& centres,
                         const std::vector<double>& volumes)
    : cells_(static_cast<std::int32_t>(centres.cols())), disks_(disks.begin(), disks.end()) {
  if (volumes.size() != static_cast<std::size_t>(centres.cols())) {
    throw std::invalid_argument(
        fmt::format("DiskSources: {} cell volumes for {} cell centres", volumes.size(), centres.cols()));
  }
  selected_.resize(disks_.size());
  for (std::size_t k = 0; k < disks_.size(); ++k) {
    ActuatorDisk& d = disks_[k];
    check_disk(d);
    d.axis.normalize();
    Selected& sel = selected_[k];
    // Select the cells and keep, per cell, its loading weight, radius and unit tangent.
    std::vector<double> phi, radius;
    std::vector<Eigen::Vector3d> tangent, offset;
    for (Eigen::Index c = 0; c < centres.cols(); ++c) {
      const Eigen::Vector3d x = centres.col(c) - d.centre;
      const double a = x.dot(d.axis);
      const Eigen::Vector3d radial = x - a * d.axis;
      const double r = radial.norm();
      if (std::abs(a) > 0.5 * d.thickness || r > d.radius) continue;
      const double v = volumes[static_cast<std::size_t>(c)];
      if (!(v > 0.0) || !std::isfinite(v)) {
        throw std::invalid_argument(fmt::format("actuator disk '{}': cell {} has volume {}", d.name, c, v));
      }
      sel.cells.push_back(static_cast<std::int32_t>(c));
      sel.volume.push_back(v);
      phi.push_back(loading(d.loading, r, d.radius));
      radius.push_back(r);
      // On the axis the tangent is undefined; such a cell carries no torque (its lever is 0).
      tangent.push_back(r > 0.0 ? Eigen::Vector3d(d.axis.cross(radial / r)) : Eigen::Vector3d::Zero());
      offset.push_back(radial);
    }
    const auto n = static_cast<std::int32_t>(sel.cells.size());
    if (n < min_disk_cells) {
      throw std::invalid_argument(fmt::format(
          "actuator disk '{}' (centre ({}, {}, {}), radius {}, thickness {}) selects {} cell centres; it needs at "
          "least {}: refine the mesh there or thicken the disk",
          d.name, d.centre.x(), d.centre.y(), d.centre.z(), d.radius, d.thickness, n, min_disk_cells));
    }
    double vphi = 0.0;
    Eigen::Vector3d mean_tangent = Eigen::Vector3d::Zero();
    for (std::int32_t i = 0; i < n; ++i) {
      vphi += sel.volume[i] * phi[i];
      mean_tangent += sel.volume[i] * phi[i] * tangent[i];
    }
    if (!(vphi > 0.0)) {
      throw std::invalid_argument(
          fmt::format("actuator disk '{}': its loading law vanishes on all of its {} cells", d.name, n));
    }
    mean_tangent /= vphi;
    // The torque of the tangential part per unit alpha: sum V phi ((x - c) x (e_theta - m)) . axis.
    double lever = 0.0;
    for (std::int32_t i = 0; i < n; ++i) {
      lever += sel.volume[i] * phi[i] * (radius[i] - offset[i].cross(mean_tangent).dot(d.axis));
    }
    double alpha = 0.0;
    if (d.torque != 0.0) {
      if (!(lever > 0.0)) {
        throw std::invalid_argument(
            fmt::format("actuator disk '{}': its cells have no lever arm about the axis for the torque", d.name));
      }
      alpha = d.torque / lever;
    }
    const double axial = -d.thrust / vphi;
    sel.force.resize(3, n);
    for (std::int32_t i = 0; i < n; ++i) {
      sel.force.col(i) = phi[i] * (axial * d.axis + alpha * (tangent[i] - mean_tangent));
    }
  }
}

void DiskSources::check_state(const States& q) const {
  if (q.cols() != cells_) {
    throw std::invalid_argument(fmt::format("DiskSources: a state of {} cells for a grid of {}", q.cols(), cells_));
  }
}

void DiskSources::add_to(const States& q, States& s) const {
  check_state(q);
  if (s.cols() != cells_) {
    throw std::invalid_argument(fmt::format("DiskSources: a source array of {} cells for a grid of {}", s.cols(), cells_));
  }
  for (const Selected& sel : selected_) {
    for (std::size_t i = 0; i < sel.cells.size(); ++i) {
      const std::int32_t c = sel.cells[i];
      const Eigen::Vector3d f = sel.force.col(static_cast<Eigen::Index>(i));
      s.block<3, 1>(1, c) += f;
      s(4, c) += f.dot(q.block<3, 1>(1, c)) / q(0, c);
    }
  }
}

States DiskSources::sources(const States& q) const {
  States s = States::Zero(5, cells_);
  add_to(q, s);
  return s;
}

double DiskSources::mean_induced_velocity(std::size_t k, const States& q) const {
  check_state(q);
  const Selected& sel = selected_.at(k);
  const Eigen::Vector3d axis = disks_[k].axis;
  double sum = 0.0, volume = 0.0;
  for (std::size_t i = 0; i < sel.cells.size(); ++i) {
    const std::int32_t c = sel.cells[i];
    sum -= sel.volume[i] * axis.dot(q.block<3, 1>(1, c)) / q(0, c);
    volume += sel.volume[i];
  }
  return sum / volume;
}

double DiskSources::power(std::size_t k, const States& q) const {
  check_state(q);
  const Selected& sel = selected_.at(k);
  double sum = 0.0;
  for (std::size_t i = 0; i < sel.cells.size(); ++i) {
    const std::int32_t c = sel.cells[i];
    sum += sel.volume[i] * sel.force.col(static_cast<Eigen::Index>(i)).dot(q.block<3, 1>(1, c)) / q(0, c);
  }
  return sum;
}

}  // namespace evtol::mgfv
