#include <stdexcept>

#include "mgfv/mesh.hpp"
#include "mgfv/topology.hpp"

namespace evtol::mgfv {

SolverTopology solver_topology(const Mesh& mesh) {
  if (!mesh.faces_built()) throw std::invalid_argument("solver_topology: the mesh's faces are not built");
  SolverTopology t;
  t.cells = mesh.num_cells();
  t.nodes = mesh.num_nodes();
  t.owner = mesh.owners();
  t.neighbour = mesh.neighbours();
  t.boundary_tag = mesh.face_tags();
  t.tri_offset = mesh.face_triangle_offsets();
  t.tris.reserve(mesh.triangles().size());
  for (const Triangle& tri : mesh.triangles()) t.tris.push_back({tri[0], tri[1], tri[2]});
  t.cell_reference_node.resize(static_cast<std::size_t>(t.cells));
  for (Index c = 0; c < t.cells; ++c) t.cell_reference_node[static_cast<std::size_t>(c)] = mesh.cell_nodes(c)[0];
  t.cell_face_offset = mesh.cell_face_offsets();
  t.cell_faces = mesh.cell_face_indices();
  return t;
}

Eigen::Matrix3Xd node_positions(const NodeCoords& coords) {
  Eigen::Matrix3Xd x(3, coords.size());
  for (Index n = 0; n < coords.size(); ++n) x.col(n) = coords[n];
  return x;
}

}  // namespace evtol::mgfv
