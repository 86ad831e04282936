#pragma once
// How the eleven domains move for a pose of the aircraft (paper Fig. 3; docs/method-notes.md §6): the
// body sphere is fixed to the aircraft, so its centre follows the aircraft's centre of mass and
// attitude. Its height comes from turning the middle domain about its horizontal axis (world z)
// by phi - phi0, with cos phi = (axis height - body centre height) / r; the drift r (sin phi -
// sin phi0) that the turn brings along x, and any horizontal motion of the aircraft, the whole
// grid takes up by translating (the root only translates; a slip-wall ground cannot feel it).
// The body domain turns relative to the middle one so that it carries the aircraft's attitude,
// and each propeller domain turns about its rotor axis by the rotor's angle.
//
// Everything here is in the grid's reference frame at the start pose (world metres); the
// motions come out in the flow solver's units (lengths over L).
#include <array>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "grid/grid_layout.hpp"
#include "sliding/domain_tree.hpp"

namespace evtol::fsi {

struct AircraftPose {
  Eigen::Vector3d centre_of_mass_m = Eigen::Vector3d::Zero();  // world
  Eigen::Quaterniond attitude = Eigen::Quaterniond::Identity();  // body to world
  std::array<double, 8> rotor_angle_rad{};  // propeller k+1's turn since the start, right-handed about +y of the body
};

/// A motion in metres, expressed in solver units (x* = x / L): the rotation stays, the
/// translation scales.
[[nodiscard]] evtol::sliding::RigidMotion to_solver(const evtol::sliding::RigidMotion& m, double length_m);

/// The start pose of the layout (attitude level, rotors at zero).
[[nodiscard]] AircraftPose start_pose(const grid::GridLayout& layout);

/// The relative motions of the domains (kOuter, kMiddle, kBody, kFirstProp + k order) for the
/// pose, in solver units. Throws std::domain_error if the body centre's height is out of the
/// middle domain's reach (|cos phi| > 1) or the turn would pass the circle's lowest or highest
/// point (phi outside (0, pi)), where vertical motion is singular.
[[nodiscard]] evtol::sliding::RelativeMotions domain_motions(const grid::GridLayout& layout, const AircraftPose& pose);

/// The middle domain's angle phi (from the lowest point of its circle) for the pose.
[[nodiscard]] double middle_angle(const grid::GridLayout& layout, const AircraftPose& pose);

}  // namespace evtol::fsi
