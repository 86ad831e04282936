#pragma once
// The overlap of two closed triangulated surfaces that are star-shaped about one centre: the
// two sides of a sliding interface (a sphere or a cylinder, each side discretised by its own
// mesh). Each triangle stands for the cone of directions from the centre through it; the cones
// of either side partition all directions, so intersecting them pairwise partitions both
// sides at once. A pair is intersected in the gnomonic chart of the first triangle (the
// central projection onto the plane normal to its mean direction), which maps the planar
// triangles of both sides to straight-edged triangles: the overlap is a convex polygon, mapped
// back onto the plane of either triangle. Summed over a triangle's overlaps, the polygons on
// its plane tile it exactly, so their area vectors add up to its own to round-off.
#include <cstdint>
#include <functional>
#include <vector>

#include <Eigen/Core>

namespace evtol::sliding {

/// Triangles of one side, oriented away from the centre (counter-clockwise seen from outside).
struct StarTriangles {
  Eigen::Matrix3Xd a, b, c;  // the vertices, one column per triangle

  [[nodiscard]] std::int32_t size() const { return static_cast<std::int32_t>(a.cols()); }
};

struct TriangleOverlap {
  std::int32_t tri_a = 0, tri_b = 0;  // indices into the two sides
  Eigen::Vector3d area_on_a = Eigen::Vector3d::Zero();    // the overlap on triangle a's plane: area vector (outward)
  Eigen::Vector3d area_on_b = Eigen::Vector3d::Zero();    // ... on triangle b's plane
  Eigen::Vector3d centroid_on_a = Eigen::Vector3d::Zero();
  Eigen::Vector3d centroid_on_b = Eigen::Vector3d::Zero();
};

/// Two triangles whose cones touch along a segment without overlapping (an edge of one on an
/// edge of the other in direction space): the segment's ends lifted onto triangle a's plane.
struct TriangleContact {
  std::int32_t tri_a = 0, tri_b = 0;
  Eigen::Vector3d end0 = Eigen::Vector3d::Zero(), end1 = Eigen::Vector3d::Zero();
};

struct StarIntersection {
  std::vector<TriangleOverlap> overlaps;  // every overlap of positive area
  std::vector<TriangleContact> contacts;  // with_contacts: every contact along a segment
};

/// The overlaps, and with `with_contacts` the contacts too (a contact is taken within 1e-9 of
/// the triangle's size, so that edges which coincide in exact arithmetic are found), in the
/// order of side a's triangles. Throws std::invalid_argument naming the side and triangle for a
/// triangle that does not face away from the centre (the surface is not star-shaped about it,
/// or wrongly oriented).
[[nodiscard]] StarIntersection intersect_star_surfaces(const StarTriangles& side_a, const StarTriangles& side_b,
                                                       const Eigen::Vector3d& centre, bool with_contacts = false);

/// The same overlaps handed to `visit` one at a time, in the same order (by side a's triangle),
/// without storing them: for a caller that reduces them at once (an interface's sub-faces), so
/// that no step holds the vector of all overlaps. Throws as intersect_star_surfaces.
void for_each_overlap(const StarTriangles& side_a, const StarTriangles& side_b, const Eigen::Vector3d& centre,
                      const std::function<void(const TriangleOverlap&)>& visit);

}  // namespace evtol::sliding
