#include "sliding/composite_grid.hpp"

#include <algorithm>
#include <stdexcept>

namespace evtol::sliding {

std::int32_t CompositeGrid::global_tag(int domain, const std::string& tag) const {
  if (domain < 0 || domain >= static_cast<int>(tag_of.size())) return -1;
  for (const std::int32_t g : tag_of[static_cast<std::size_t>(domain)]) {
    if (tag_local_names[static_cast<std::size_t>(g)] == tag) return g;
  }
  return -1;
}

int CompositeGrid::domain_of_cell(std::int32_t cell) const {
  const auto it = std::upper_bound(cell_begin.begin(), cell_begin.end(), cell);
  return static_cast<int>(it - cell_begin.begin()) - 1;
}

CompositeGrid composite_grid(const DomainTree& tree) {
  CompositeGrid g;
  auto& t = g.topology;
  g.cell_begin.push_back(0);
  g.node_begin.push_back(0);
  g.face_begin.push_back(0);
  t.tri_offset.push_back(0);
  t.cell_face_offset.push_back(0);
  for (int k = 0; k < tree.size(); ++k) {
    const Domain& d = tree.domain(k);
    const evtol::mgfv::SolverTopology local = evtol::mgfv::solver_topology(d.mesh);
    const std::int32_t c0 = t.cells, n0 = t.nodes, f0 = t.faces(), tri0 = static_cast<std::int32_t>(t.tris.size());
    const std::int32_t k0 = static_cast<std::int32_t>(t.cell_faces.size());
    std::vector<std::int32_t> tags;
    for (std::size_t lt = 0; lt < d.mesh.tag_names().size(); ++lt) {
      tags.push_back(static_cast<std::int32_t>(g.tag_names.size()));
      g.tag_names.push_back(d.name + "/" + d.mesh.tag_names()[lt]);
      g.tag_domain.push_back(k);
      g.tag_local_names.push_back(d.mesh.tag_names()[lt]);
    }
    for (std::int32_t f = 0; f < local.faces(); ++f) {
      t.owner.push_back(local.owner[f] + c0);
      t.neighbour.push_back(local.neighbour[f] < 0 ? -1 : local.neighbour[f] + c0);
      const std::int32_t lt = local.boundary_tag[f];
      t.boundary_tag.push_back(lt < 0 ? -1 : tags[static_cast<std::size_t>(lt)]);
      t.tri_offset.push_back(local.tri_offset[f + 1] + tri0);
    }
    for (const auto& tri : local.tris) t.tris.push_back({tri[0] + n0, tri[1] + n0, tri[2] + n0});
    for (std::int32_t c = 0; c < local.cells; ++c) {
      t.cell_reference_node.push_back(local.cell_reference_node[c] + n0);
      t.cell_face_offset.push_back(local.cell_face_offset[c + 1] + k0);
    }
    for (const std::int32_t f : local.cell_faces) t.cell_faces.push_back(f + f0);
    t.cells += local.cells;
    t.nodes += local.nodes;
    g.tag_of.push_back(std::move(tags));
    g.cell_begin.push_back(t.cells);
    g.node_begin.push_back(t.nodes);
    g.face_begin.push_back(t.faces());
  }
  return g;
}

Eigen::Matrix3Xd composite_nodes(const DomainTree& tree, const CompositeGrid& grid, const std::vector<RigidMotion>& poses) {
  if (static_cast<int>(poses.size()) != tree.size()) throw std::invalid_argument("composite_nodes: one pose per domain");
  Eigen::Matrix3Xd x(3, grid.topology.nodes);
  for (int k = 0; k < tree.size(); ++k) {
    const evtol::mgfv::NodeCoords& nodes = tree.domain(k).mesh.nodes();
    const RigidMotion& p = poses[static_cast<std::size_t>(k)];
    const std::int32_t n0 = grid.node_begin[static_cast<std::size_t>(k)];
    for (evtol::mgfv::Index n = 0; n < nodes.size(); ++n) x.col(n0 + n) = p.apply(nodes[n]);
  }
  return x;
}

}  // namespace evtol::sliding
