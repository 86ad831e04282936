#include "fsi/aircraft_tree.hpp"

#include "io/gmsh_mesh_reader.hpp"
#include "mgfv/renumbering.hpp"

namespace evtol::fsi {
evtol::mgfv::Mesh read_scaled(const std::filesystem::path& file, double length_m) {
  evtol::mgfv::Mesh mesh = io::read_gmsh_mesh(file);
  evtol::mgfv::NodeCoords& x = mesh.nodes();
  for (evtol::mgfv::Index n = 0; n < x.size(); ++n) x.set(n, x[n] / length_m);
  // Reverse Cuthill–McKee: gmsh's cell order scatters neighbours over the whole index range,
  // which costs the face loops their cache and LU-SGS its convergence (its sweep blocks are
  // contiguous index ranges, and many neighbours then lay in other blocks: on the tiny grid 45
  // iterations dropped a step's residual 3.4-fold in gmsh's order, 20-fold in this one).
  evtol::mgfv::renumber_cells(mesh);
  return mesh;
}

evtol::sliding::DomainTree aircraft_tree(const std::filesystem::path& dir, const grid::GridLayout& layout) {
  const double length = layout.length_scale_m;
  const auto file = [&](int k) { return dir / (grid::domain_name(k) + ".msh"); };
  evtol::sliding::DomainTree tree;
  tree.add_root(grid::domain_name(grid::kOuter), read_scaled(file(grid::kOuter), length));
  const auto child = [&](int k, evtol::sliding::DomainShape shape, const Eigen::Vector3d& centre, const Eigen::Vector3d& axis) {
    const std::string name = grid::domain_name(k);
    tree.add_child(name, read_scaled(file(k), length), grid::parent_of(k), shape, centre / length, axis,
                   "interface_parent", "interface_" + name);
  };
  child(grid::kMiddle, evtol::sliding::DomainShape::cylinder, layout.middle.centre, layout.middle.axis);
  child(grid::kBody, evtol::sliding::DomainShape::sphere, layout.body.centre, Eigen::Vector3d::UnitY());
  for (int k = 0; k < 8; ++k) {
    const grid::CylinderShape& c = layout.props[static_cast<std::size_t>(k)];
    child(grid::kFirstProp + k, evtol::sliding::DomainShape::cylinder, c.centre, c.axis);
  }
  return tree;
}

}  // namespace evtol::fsi
