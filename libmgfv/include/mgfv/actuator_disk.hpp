#pragma once
// Actuator disks: a propeller's thrust T and torque Q spread as volume sources over the cells of
// its disk (the `disk` aerodynamic model), for EulerOperator::set_source.
//
// A disk is a cylinder of radius R and thickness t about its centre and unit axis; the axis is
// the direction of the thrust on the rotor, so the air in it is pushed along -axis. Its cells are
// those whose centre lies in the cylinder: r <= R and |axial distance| <= t / 2 (r measured from
// the axis through the centre). On those cells the force density on the air (per unit volume) is
//   f_i = -T phi_i / (sum_j V_j phi_j) axis  +  alpha phi_i (e_theta,i - m),
// with phi the radial loading law, e_theta = axis x e_r the unit tangent in the right-handed sense
// about the axis, m = sum_j V_j phi_j e_theta,j / sum_j V_j phi_j (its weighted mean, ~0), and
// alpha fixed by the torque. Hence, whatever the mesh, to round-off:
//   sum_i V_i f_i = -T axis                                (the air gets exactly -T axis),
//   sum_i V_i ((x_i - c) x f_i) . axis = Q                 (and exactly the torque Q about it).
// The m term removes the small net side force that a discrete, irregular set of tangents leaves.
//
// Loading laws (thrust per unit disk area as a function of r; the swirl force per unit area has
// the same shape, so the torque per unit area grows like r phi):
//   uniform: phi = 1. The ideal rotor of momentum theory (uniform inflow, least induced power);
//            the one the validation compares with v_h = sqrt(T / (2 rho A)).
//   linear:  phi = r / R. Closer to a real untwisted or lightly twisted blade: at uniform inflow
//            blade-element lift per unit span grows like r^2, i.e. per unit area like r, and it
//            puts no load on the hub.
//
// Torque sign: Q is the moment about +axis (right-handed) that the disk exerts on the air. A
// rotor spinning right-handed about its thrust axis drags the air along: Q > 0, and the air's
// reaction on the rotor is -Q about the axis.
//
// Energy: the disk does work on the air at the rate f . u per unit volume; u is the velocity of
// the state passed to add_to (the coupled loop and the validation pass q^n: the source is held
// over the step, see euler_operator.hpp, so the work lags half a step; the momentum source, the
// part that sets the thrust, does not depend on the state at all).
//
// The disks move with the aircraft: build a DiskSources for each grid pose (the cell centres
// and volumes at the half level, StepGeometry::cell_centre and volume_half) with the disks at
// that pose; it holds the selected cells and their force densities for the step.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "mgfv/euler_operator.hpp"

namespace evtol::mgfv {

enum class DiskLoading {
  uniform,  // thrust per unit area constant over the disk
  linear,   // thrust per unit area proportional to r / R
};

struct ActuatorDisk {
  std::string name = "disk";                            // names the disk in error messages
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitY();      // thrust on the rotor (any nonzero length)
  double radius = 1.0;
  double thickness = 0.1;                               // of the cell layer, along the axis
  double thrust = 0.0;                                  // T, solver units (rho_inf c_inf^2 L^2)
  double torque = 0.0;                                  // Q on the air about +axis (see above)
  DiskLoading loading = DiskLoading::uniform;
};

/// A disk needs at least this many cells: fewer cannot spread a load over a disk at all.
inline constexpr std::int32_t min_disk_cells = 8;

class DiskSources {
 public:
  DiskSources() = default;
  /// Selects each disk's cells among `centres` (3 x cells) with volumes `volumes` and computes
  /// their force densities. Throws std::invalid_argument, naming the disk, for a zero or
  /// non-finite axis, a non-finite centre, thrust or torque, a nonpositive or non-finite radius
  /// or thickness, fewer than min_disk_cells selected cells, or a loading that vanishes on all
  /// of them (a linear law on cells at r = 0 only); and for volumes of the wrong length or a
  /// nonpositive volume among the selected cells.
  DiskSources(std::span<const ActuatorDisk> disks, const Eigen::Matrix3Xd& centres, const std::vector<double>& volumes);

  [[nodiscard]] std::size_t disks() const { return disks_.size(); }
  [[nodiscard]] std::int32_t cells() const { return cells_; }
  [[nodiscard]] const ActuatorDisk& disk(std::size_t k) const { return disks_[k]; }  // axis normalised
  /// The cells of disk k and their force densities (one column per selected cell).
  [[nodiscard]] const std::vector<std::int32_t>& disk_cells(std::size_t k) const { return selected_[k].cells; }
  [[nodiscard]] const Eigen::Matrix3Xd& force_density(std::size_t k) const { return selected_[k].force; }

  /// Adds every disk's source to s (5 x cells, conserved components, per unit volume and time):
  /// momentum f, energy f . u with u from q (5 x cells). Throws std::invalid_argument for
  /// arrays of the wrong size.
  void add_to(const States& q, States& s) const;
  /// The sources alone (zero outside the disks).
  [[nodiscard]] States sources(const States& q) const;

  /// The volume-weighted mean velocity of the air through disk k along -axis (the induced
  /// velocity, positive for a lifting rotor in hover), over its cells, from q.
  [[nodiscard]] double mean_induced_velocity(std::size_t k, const States& q) const;
  /// The rate of work of disk k on the air, sum_i V_i f_i . u_i, from q.
  [[nodiscard]] double power(std::size_t k, const States& q) const;

 private:
  struct Selected {
    std::vector<std::int32_t> cells;
    std::vector<double> volume;
    Eigen::Matrix3Xd force;
  };
  void check_state(const States& q) const;

  std::int32_t cells_ = 0;
  std::vector<ActuatorDisk> disks_;
  std::vector<Selected> selected_;
};

}  // namespace evtol::mgfv
