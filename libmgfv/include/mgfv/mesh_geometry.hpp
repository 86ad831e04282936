#pragma once
// Face and cell geometry of a Mesh at given node positions, all from the one canonical face
// triangulation the mesh stores (Mesh::face_triangles), so that both cells of a face see the
// same triangles and every closed cell's area vectors sum to zero to round-off.
//
//   triangle area vector  S_t = (b - a) x (c - a) / 2, oriented like the face;
//   face area vector      S_f = sum of its triangles' S_t (out of the owner);
//   face centroid         x_f = sum |S_t| x_t / sum |S_t|, x_t = (a + b + c) / 3;
//   cell volume           V   = sum over its faces' triangles of (a - r) . ((b - r) x (c - r)) / 6,
//                               each triangle signed with the face orientation seen from the
//                               cell (+ for the owner, - for the neighbour), r the mean of the
//                               cell's nodes: the divergence theorem on the triangulated
//                               surface, i.e. the exact volume of the polyhedron bounded by
//                               those triangles, whatever r;
//   cell centroid         the volume-weighted centroid of the same tetrahedra (r, a, b, c).
//
// For a linear field f, sum over a cell's triangles of f(x_t) S_t = V grad f exactly (the
// basis of exact Green-Gauss gradients on linear fields); a face centroid alone does not give
// that on a non-planar quadrilateral, the triangles do.
#include <span>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "mgfv/mesh.hpp"

namespace evtol::mgfv {

/// Area vector of the triangle (a, b, c), right-handed: (b - a) x (c - a) / 2.
[[nodiscard]] inline Eigen::Vector3d triangle_area_vector(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                                          const Eigen::Vector3d& c) {
  return 0.5 * (b - a).cross(c - a);
}

/// Per-face geometry, structure of arrays, one entry per face of the mesh.
struct FaceGeometry {
  std::vector<double> sx, sy, sz;  // area vector, pointing out of the owner
  std::vector<double> area;        // |S|
  std::vector<double> cx, cy, cz;  // area-weighted centroid of the face's triangles

  [[nodiscard]] Index size() const { return static_cast<Index>(area.size()); }
  [[nodiscard]] Eigen::Vector3d area_vector(Index f) const {
    const auto i = static_cast<std::size_t>(f);
    return {sx[i], sy[i], sz[i]};
  }
  [[nodiscard]] Eigen::Vector3d centroid(Index f) const {
    const auto i = static_cast<std::size_t>(f);
    return {cx[i], cy[i], cz[i]};
  }
};

/// Per-cell geometry, structure of arrays.
struct CellGeometry {
  std::vector<double> volume;
  std::vector<double> cx, cy, cz;  // centroid

  [[nodiscard]] Index size() const { return static_cast<Index>(volume.size()); }
  [[nodiscard]] Eigen::Vector3d centroid(Index c) const {
    const auto i = static_cast<std::size_t>(c);
    return {cx[i], cy[i], cz[i]};
  }
};

/// Face geometry at node positions x (x.size() == mesh.num_nodes(); faces built).
[[nodiscard]] FaceGeometry face_geometry(const Mesh& mesh, const NodeCoords& x);
/// The same into existing storage (resized as needed), for repeated evaluation.
void compute_face_geometry(const Mesh& mesh, const NodeCoords& x, FaceGeometry& out);

/// Cell volumes and centroids at node positions x (faces built).
[[nodiscard]] CellGeometry cell_geometry(const Mesh& mesh, const NodeCoords& x);
void compute_cell_geometry(const Mesh& mesh, const NodeCoords& x, CellGeometry& out);

/// Area vector of one face of the mesh at positions x (sum of its triangles).
[[nodiscard]] Eigen::Vector3d face_area_vector(const Mesh& mesh, const NodeCoords& x, Index f);

/// Area vector of a face given as a node cycle (3 or 4 nodes, any start), through the same
/// canonical triangulation (triangulate_face) the mesh uses.
[[nodiscard]] Eigen::Vector3d polygon_area_vector(std::span<const Index> face, const NodeCoords& x);

/// Volume of cell c from its own local faces (canonical triangulation), independent of the
/// derived faces: what the cell's node ordering says, even when a neighbour disagrees.
/// Six times the signed volumes of the tetrahedra that the triangles of cell c's own faces
/// (from its node list, not the built faces) make with the mean of its nodes.
[[nodiscard]] std::vector<double> own_face_tetrahedra(const Mesh& mesh, const NodeCoords& x, Index c);
[[nodiscard]] double cell_volume_from_own_faces(const Mesh& mesh, const NodeCoords& x, Index c);

}  // namespace evtol::mgfv
