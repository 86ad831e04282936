#pragma once
// Structured hexahedral meshes of star-shaped regions generated in code: solid boxes, spheres
// and cylinders (star_ball), and the shell between two nested such shapes (star_shell), for
// the nested domains of sliding-mesh tests and examples (a box with a spherical hole, a sphere
// with a cylindrical hole, ...).
//
// Both are built on the surface lattice of the unit cube [-1, 1]^3 of a "grid frame" (an
// origin and three orthonormal axes): cells[a] equal intervals along local axis a. Each
// lattice point p of the cube surface is sent to a point of each shape's surface, and the
// straight segment between the inner and the outer surface point is cut into `layers` layers.
// Nodes on the cube's edges and corners are single nodes, so the mesh is conforming.
//
// Surface maps (star_surface_point), for a cube surface point p in the shape's local frame:
//   box:      p (.) half_extents;
//   sphere:   radius p / |p|;
//   cylinder: caps (|p_z| = 1): (x, y) s / |(x, y)| radius with s = max(|x|, |y|) (0 at the
//             centre), z = +-half_height; sides: (x, y) / |(x, y)| radius, z = p_z half_height.
// They are continuous on the cube surface and send the cube's edges to the box's edges and
// the cylinder's rims.
//
// Node spacing: before the surface map the lattice point is warped on the cube surface, by
// the shape that gives the grid frame, so that the nodes on a curved surface are spread
// evenly in angle (the warp keeps each cube face, edge and corner in place):
//   sphere:   every coordinate u -> tan(pi/4 u) (the equal-angle cubed sphere);
//   cylinder: on the sides x, y -> tan(pi/4 x), tan(pi/4 y) (equal angles about the axis,
//             uniform along it); on the caps each square ring s = max(|x|, |y|) keeps its
//             size and its points get equal angles, v -> s tan(pi/4 v / s) for the coordinate
//             v that is not the larger one (so the rings are evenly spaced in radius and the
//             rim matches the sides);
//   box:      none (uniform spacing on the flat faces).
//
// Layers: with growth g the layer thicknesses along each segment are in ratio g (the first,
// thinnest for g > 1, at the inner surface): layer surface l of L sits at the fraction
// (g^l - 1) / (g^L - 1) of the segment (l / L for g = 1).
//
// Numbering: star_ball's nodes are the core block's, lexicographic with the local x index
// fastest, then the layer surfaces 1..L outward, each in the order of the cube surface lattice
// points (lexicographic); star_shell's are the layer surfaces 0..L. The cells: the core block
// (star_ball), then layer by layer outward, cube face by cube face (-x, +x, -y, +y, -z, +z).
// The faces are built.
//
// Validity: every hexahedron has (0,1,2,3) on the inner side and positive volume for a
// right-handed frame; a left-handed frame (axes with determinant -1) is accepted and the
// node order reflected so that the volumes stay positive.
#include <array>
#include <string>
#include <string_view>

#include <Eigen/Core>

#include "mgfv/mesh.hpp"

namespace evtol::mgfv {

enum class StarKind { box, sphere, cylinder };

struct StarShape {
  StarKind kind = StarKind::sphere;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  /// Columns: the shape's local x, y, z (orthonormal); a cylinder's axis is local z.
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
  Eigen::Vector3d half_extents = Eigen::Vector3d::Ones();  // box
  double radius = 1.0;                                     // sphere, cylinder
  double half_height = 1.0;                                // cylinder, along local z
};

/// An axis-aligned box. Throws std::invalid_argument for a nonpositive half extent.
[[nodiscard]] StarShape star_box(const Eigen::Vector3d& centre, const Eigen::Vector3d& half_extents);
/// A sphere. Throws std::invalid_argument for a nonpositive radius.
[[nodiscard]] StarShape star_sphere(const Eigen::Vector3d& centre, double radius);
/// A cylinder along `axis` (any nonzero vector): a right-handed orthonormal frame with local
/// z = axis / |axis| (local x: the world axis least aligned with it, made orthogonal).
/// Throws std::invalid_argument for a zero axis or a nonpositive radius or half height.
[[nodiscard]] StarShape star_cylinder(const Eigen::Vector3d& centre, const Eigen::Vector3d& axis, double radius,
                                      double half_height);

/// The surface point (world coordinates) that the cube surface point `cube_point` (shape's
/// local frame, max |p_i| = 1, else std::invalid_argument) maps to; no warp (see above).
[[nodiscard]] Eigen::Vector3d star_surface_point(const StarShape& shape, const Eigen::Vector3d& cube_point);

/// Distance from the shape's centre to its surface along `unit_direction` (world; normalised
/// here, std::invalid_argument if zero).
[[nodiscard]] double star_radius_along(const StarShape& shape, const Eigen::Vector3d& unit_direction);

struct StarGrid {
  std::array<Index, 3> cells{8, 8, 8};  // along local x, y, z of the grid frame's cube
  Index layers = 4;                     // between the inner and the outer surface
  double growth = 1.0;                  // ratio of successive layer thicknesses (1: uniform)
  // The equal-angle warp above; off, the lattice points are mapped as they are, so that a
  // ball and a shell whose frames agree share their surface nodes (a conforming pair).
  bool equal_angle_spacing = true;
};

/// A solid star-shaped region in the shape's own frame: a core block of cells[0] x cells[1] x
/// cells[2] hexahedra and `layers` layers from the core's surface out to the shape's. The core
/// is the shape's inscribed box (half extents I: the box's own; the sphere's R / sqrt 3; the
/// cylinder's R / sqrt 2, R / sqrt 2, h) shrunk by min(I) / 2 on every side: half the
/// inscribed box for a cube or a sphere, and for an elongated shape a gap to the surface that
/// is about the same all round (halving the box would leave long gaps at the ends, and shear
/// the layers there). The surface faces get the tag `surface_tag`. Throws
/// std::invalid_argument for an invalid shape or grid.
[[nodiscard]] Mesh star_ball(const StarShape& shape, const StarGrid& grid, std::string_view surface_tag);

/// The region between `inner` and `outer` (inner strictly inside outer): `layers` layers from
/// the inner surface to the outer.
///
/// Grid frame: that of the shape with edges (box or cylinder), so that its edges and rims are
/// lattice lines; two spheres use the outer's. If both have edges both are mapped from the same
/// cube point and their frames must agree up to the shapes' symmetries (else
/// std::invalid_argument): two boxes' axes must be parallel in some order (the outer's frame is
/// used); two cylinders' axes parallel (the outer's frame); a box and a cylinder, the cylinder's
/// axis parallel to one of the box's axes (the box's frame is used, the cylinder seen along
/// that axis). A sphere is sampled along the rays from the frame shape's centre, which must lie
/// strictly inside it, through the frame shape's surface points.
///
/// Tags: inner faces `inner_tag`; outer faces outer_tags[f] for the grid frame's cube faces f
/// in the order -x, +x, -y, +y, -z, +z (repeat a name to give several faces one tag).
///
/// Throws std::invalid_argument for an invalid shape or grid, mismatched frames, a ray origin
/// outside a sampled sphere, or an inner surface node that is not strictly inside the outer
/// shape, i.e. within 1e-9 of the distance to the outer surface along the ray from the outer's
/// centre (the message names the node, its cube point and the ray; the check is at the nodes,
/// not between them).
[[nodiscard]] Mesh star_shell(const StarShape& inner, const StarShape& outer, const StarGrid& grid,
                              std::string_view inner_tag, const std::array<std::string, 6>& outer_tags);

}  // namespace evtol::mgfv
