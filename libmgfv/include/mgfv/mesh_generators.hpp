#pragma once
// Meshes generated in code, for tests and simple cases: boxes of hexahedra, of tetrahedra and
// of all four cell types, with the boundary tags "xmin", "xmax", "ymin", "ymax", "zmin", "zmax"
// (tag indices 0..5 in that order) and faces built. Nodes are numbered lexicographically
// (i fastest), node (i, j, k) at origin + lengths * (i / nx, j / ny, k / nz).
#include <array>
#include <cstdint>
#include <string_view>

#include <Eigen/Core>

#include "mgfv/mesh.hpp"

namespace evtol::mgfv {

inline constexpr std::array<std::string_view, 6> box_tag_names = {"xmin", "xmax", "ymin", "ymax", "zmin", "zmax"};

/// nx * ny * nz hexahedra, cell (i, j, k) at index i + nx (j + ny k).
[[nodiscard]] Mesh box_hexahedra(Index nx, Index ny, Index nz, const Eigen::Vector3d& lengths = Eigen::Vector3d::Ones(),
                                 const Eigen::Vector3d& origin = Eigen::Vector3d::Zero());

/// Each hexahedron of box_hexahedra split into 6 tetrahedra around its diagonal from node
/// (i, j, k) to (i+1, j+1, k+1) (the Kuhn split; it conforms across neighbouring cubes because
/// every cube uses the same diagonal direction). 6 nx ny nz cells, cube by cube.
[[nodiscard]] Mesh box_tetrahedra(Index nx, Index ny, Index nz,
                                  const Eigen::Vector3d& lengths = Eigen::Vector3d::Ones(),
                                  const Eigen::Vector3d& origin = Eigen::Vector3d::Zero());

/// A conforming box with all four cell types (nx >= 3): the cubes with i = 0 are split into two
/// prisms along their diagonal (i, j) - (i+1, j+1) (whole columns, so the triangles match in
/// z); the cubes with i = nx - 1 into six pyramids around an added centre node, except that in
/// the bottom layer (k = 0) the pyramid on the zmin face is split into two tetrahedra; the rest
/// are hexahedra. Cells: 2 ny nz prisms, (6 nz - 1) ny pyramids, 2 ny tetrahedra and
/// (nx - 2) ny nz hexahedra.
[[nodiscard]] Mesh box_mixed(Index nx, Index ny, Index nz, const Eigen::Vector3d& lengths = Eigen::Vector3d::Ones(),
                             const Eigen::Vector3d& origin = Eigen::Vector3d::Zero());

/// Moves every node that lies on no boundary face by a pseudo-random vector with components
/// uniform in [-a h, a h], a = amplitude_fraction and h the shortest edge at the node; the
/// same seed gives the same mesh on every platform. Cells stay valid: wherever a cell would no
/// longer be star-shaped about the mean of its nodes (a tetrahedron of that point and one of
/// its face triangles with non-positive volume), the displacements of its nodes are halved,
/// repeatedly. Boundary nodes stay, so the domain, its volume and the tags stay. Builds the
/// faces if they are not built.
void jitter(Mesh& mesh, double amplitude_fraction, std::uint64_t seed);

}  // namespace evtol::mgfv
