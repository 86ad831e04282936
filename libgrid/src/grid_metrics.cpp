#include "grid/grid_metrics.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include <Eigen/Geometry>
#include <limits>

namespace evtol::grid {

double tagged_area(const evtol::mgfv::Mesh& mesh, const std::string& tag) {
  const evtol::mgfv::Index t = mesh.find_tag(tag);
  if (t == evtol::mgfv::no_tag) return 0.0;
  const evtol::mgfv::NodeCoords& x = mesh.nodes();
  double area = 0.0;
  for (evtol::mgfv::Index f = mesh.tag_faces_begin(t); f < mesh.tag_faces_end(t); ++f) {
    for (const evtol::mgfv::Triangle& tri : mesh.face_triangles(f)) {
      area += 0.5 * (x[tri[1]] - x[tri[0]]).cross(x[tri[2]] - x[tri[0]]).norm();
    }
  }
  return area;
}

MeshMetrics measure_mesh(const evtol::mgfv::Mesh& mesh) {
  MeshMetrics m;
  m.check = evtol::mgfv::check_mesh(mesh);
  const evtol::mgfv::NodeCoords& x = mesh.nodes();
  m.smallest_cell_m = std::numeric_limits<double>::infinity();
  m.shortest_edge_m = std::numeric_limits<double>::infinity();
  constexpr std::array<std::array<int, 2>, 6> edges{{{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}}};
  for (evtol::mgfv::Index c = 0; c < mesh.num_cells(); ++c) {
    if (mesh.cell_type(c) != evtol::mgfv::CellType::tetra) continue;
    const auto n = mesh.cell_nodes(c);
    const Eigen::Vector3d p0 = x[n[0]], p1 = x[n[1]], p2 = x[n[2]], p3 = x[n[3]];
    const std::array<Eigen::Vector3d, 4> p{p0, p1, p2, p3};
    double sum_sq = 0.0, sum = 0.0, shortest = std::numeric_limits<double>::infinity();
    for (const auto& [i, j] : edges) {
      const double l = (p[static_cast<std::size_t>(j)] - p[static_cast<std::size_t>(i)]).norm();
      sum_sq += l * l;
      sum += l;
      shortest = std::min(shortest, l);
    }
    const double volume = (p1 - p0).dot((p2 - p0).cross(p3 - p0)) / 6.0;
    m.worst_quality = std::min(m.worst_quality, 12.0 * std::cbrt(9.0 * volume * volume) / sum_sq);
    m.smallest_cell_m = std::min(m.smallest_cell_m, sum / 6.0);
    m.shortest_edge_m = std::min(m.shortest_edge_m, shortest);
  }
  for (const std::string& tag : mesh.tag_names()) m.tag_area_m2[tag] = tagged_area(mesh, tag);
  return m;
}

}  // namespace evtol::grid
