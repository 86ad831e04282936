#pragma once
// What the flow operator needs of a mesh: faces with their owner, neighbour or boundary tag,
// and the one triangulation of each face (oriented out of the owner) that every geometric
// quantity is built from. A mesh provides it once; node positions change from step to step.
#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace evtol::mgfv {

class Mesh;
struct NodeCoords;

struct SolverTopology {
  std::int32_t cells = 0;
  std::int32_t nodes = 0;
  std::vector<std::int32_t> owner;         // per face
  std::vector<std::int32_t> neighbour;     // per face, -1 on the boundary
  std::vector<std::int32_t> boundary_tag;  // per face, -1 inside
  std::vector<std::int32_t> tri_offset;    // per face + 1: its triangles are tris[tri_offset[f] .. tri_offset[f+1])
  std::vector<std::array<std::int32_t, 3>> tris;
  std::vector<std::int32_t> cell_reference_node;  // a node of each cell: origin of its volume sums
  // The faces of each cell (CSR, cells + 1 offsets), in a fixed order: loops that gather face
  // values per cell run in parallel without races and sum in the same order on any thread count.
  std::vector<std::int32_t> cell_face_offset;
  std::vector<std::int32_t> cell_faces;

  [[nodiscard]] std::int32_t faces() const { return static_cast<std::int32_t>(owner.size()); }
};

/// The topology of a mesh whose faces are built (Mesh::build_faces).
[[nodiscard]] SolverTopology solver_topology(const Mesh& mesh);

/// Node positions as one column per node.
[[nodiscard]] Eigen::Matrix3Xd node_positions(const NodeCoords& coords);

}  // namespace evtol::mgfv
