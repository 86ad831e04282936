#pragma once
// Nested domains built in code for the sliding-mesh tests: a box (the root) holding a sphere
// domain that holds a cylinder domain, each side of every interface meshed at its own
// resolution so that no two sides match, and the motions that turn them: the root
// translating, the sphere about a tilted axis through its centre, the cylinder about its own
// (another) axis.
#include <array>
#include <cmath>
#include <numbers>
#include <string>

#include <Eigen/Geometry>

#include "mgfv/star_meshes.hpp"
#include "sliding/domain_tree.hpp"
#include "sliding/rigid_motion.hpp"

namespace nested {

inline const Eigen::Vector3d sphere_axis = Eigen::Vector3d(0.3, 1.0, 0.4).normalized();
inline const Eigen::Vector3d cylinder_axis = Eigen::Vector3d(1.0, -0.2, 0.5).normalized();
constexpr double sphere_radius = 0.6, cylinder_radius = 0.3, cylinder_half_height = 0.22;

inline std::array<std::string, 6> six(const std::string& tag) { return {tag, tag, tag, tag, tag, tag}; }

/// Box [-1, 1]^3 with tags "wall", sphere of radius 0.6, cylinder of radius 0.3, all centred
/// at the origin. `n` scales the resolution.
inline evtol::sliding::DomainTree three_levels(int n = 1) {
  using evtol::mgfv::Index;
  const Eigen::Vector3d o = Eigen::Vector3d::Zero();
  const evtol::mgfv::StarShape box = evtol::mgfv::star_box(o, Eigen::Vector3d::Ones());
  const evtol::mgfv::StarShape sphere = evtol::mgfv::star_sphere(o, sphere_radius);
  const evtol::mgfv::StarShape cylinder = evtol::mgfv::star_cylinder(o, cylinder_axis, cylinder_radius, cylinder_half_height);
  evtol::sliding::DomainTree tree;
  tree.add_root("box", evtol::mgfv::star_shell(sphere, box, {{Index(6 * n), Index(6 * n), Index(6 * n)}, Index(3 * n), 1.0},
                                        "interface_sphere", six("wall")));
  tree.add_child("sphere",
                 evtol::mgfv::star_shell(cylinder, sphere, {{Index(5 * n), Index(5 * n), Index(4 * n)}, Index(3 * n), 1.0},
                                  "interface_cylinder", six("interface_parent")),
                 0, evtol::sliding::DomainShape::sphere, o, sphere_axis, "interface_parent", "interface_sphere");
  tree.add_child("cylinder",
                 evtol::mgfv::star_ball(cylinder, {{Index(4 * n), Index(4 * n), Index(3 * n)}, Index(2 * n), 1.0},
                                 "interface_parent"),
                 1, evtol::sliding::DomainShape::cylinder, o, cylinder_axis, "interface_parent", "interface_cylinder");
  return tree;
}

/// The motions at time t: the root translating at `grid_velocity`, the sphere turning at
/// `sphere_rate`, the cylinder at `cylinder_rate` (rad per unit time).
inline evtol::sliding::RelativeMotions motions(double t, const Eigen::Vector3d& grid_velocity, double sphere_rate,
                                        double cylinder_rate) {
  const Eigen::Vector3d o = Eigen::Vector3d::Zero();
  return {evtol::sliding::translation(t * grid_velocity), evtol::sliding::rotation_about(o, sphere_axis, sphere_rate * t),
          evtol::sliding::rotation_about(o, cylinder_axis, cylinder_rate * t)};
}

}  // namespace nested
