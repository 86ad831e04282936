#pragma once
// Closed triangulated surfaces: the geometry mass properties are computed from, and the
// operations that assemble an aircraft from several parts.

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace evtol::rigid {

// Vertices (N x 3) [m] and triangles (M x 3 zero-based vertex indices). Orientation: each
// triangle's vertices run counter-clockwise seen from outside, so that (b − a) × (c − a) points
// out of the enclosed volume. Vertices not used by any triangle are allowed and ignored.
struct Surface {
  Eigen::MatrixX3d vertices;
  Eigen::MatrixX3i triangles;
};

// x -> linear * x + translation for every vertex. A reflection (det < 0) would turn the
// surface inside out, so the triangles are then reversed to stay outward; a singular map
// throws std::invalid_argument.
Surface transformed(const Surface& surface, const Eigen::Matrix3d& linear, const Eigen::Vector3d& translation);
Surface translated(const Surface& surface, const Eigen::Vector3d& offset);
// Rotation about the origin (the matrix is used as given; pass a proper rotation).
Surface rotated(const Surface& surface, const Eigen::Matrix3d& rotation);
Surface rotated(const Surface& surface, const Eigen::Quaterniond& rotation);
// Scaling along the axes about the origin (e.g. a sphere into an ellipsoid).
Surface scaled(const Surface& surface, const Eigen::Vector3d& factors);
// The same surface with every triangle's orientation reversed.
Surface flipped(const Surface& surface);

// Appends `part` to `into` (its vertex indices are shifted; no vertices are welded, so each
// part stays a closed surface of its own).
//
// Mass properties of the result are the sum of the parts' (the divergence theorem integrates
// each closed part separately). Parts must therefore not overlap: an overlap is counted twice.
// Ensuring that is the caller's responsibility; it is not checked.
void append(Surface& into, const Surface& part);
Surface merged(const std::vector<Surface>& parts);

}  // namespace evtol::rigid
