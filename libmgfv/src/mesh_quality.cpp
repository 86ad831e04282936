#include "mgfv/mesh_quality.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_map>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "mgfv/log.hpp"
#include "mgfv/mesh_geometry.hpp"

namespace evtol::mgfv {

namespace {

// Every edge of the boundary surface must join exactly two boundary faces. The boundary of
// conforming cells is closed (each edge on it an even number of times), so another count means
// cells that meet along an edge or at a node alone, pinching the surface: a gmsh export of two
// volumes that touch, say, where the solver would see two walls through one edge.
void check_manifold_boundary(const Mesh& mesh, const FaceGeometry& fg) {
  std::unordered_map<std::uint64_t, std::pair<int, Index>> edges;  // (lo, hi) -> faces, the first face
  edges.reserve(static_cast<std::size_t>(2 * mesh.num_boundary_faces()));
  for (Index f = mesh.num_interior_faces(); f < mesh.num_faces(); ++f) {
    const auto n = mesh.face_nodes(f);
    for (std::size_t k = 0; k < n.size(); ++k) {
      const auto a = static_cast<std::uint64_t>(n[k]), b = static_cast<std::uint64_t>(n[(k + 1) % n.size()]);
      auto& e = edges[std::min(a, b) << 32 | std::max(a, b)];
      if (e.first++ == 0) e.second = f;
    }
  }
  for (const auto& [key, e] : edges) {
    if (e.first == 2) continue;
    const Eigen::Vector3d xc = fg.centroid(e.second);
    throw MeshError(fmt::format(
        "mesh check: the boundary edge of nodes {} and {} joins {} boundary faces, not 2 (a non-manifold boundary; "
        "face {}, owner cell {}, centroid ({:.6g}, {:.6g}, {:.6g}))",
        key >> 32, key & 0xffffffffu, e.first, e.second, mesh.owner(e.second), xc.x(), xc.y(), xc.z()));
  }
}

}  // namespace

MeshReport check_mesh(const Mesh& mesh, const MeshCheckOptions& options) {
  return check_mesh(mesh, mesh.nodes(), options);
}

MeshReport check_mesh(const Mesh& mesh, const NodeCoords& x, const MeshCheckOptions& options) {
  if (!mesh.faces_built()) throw MeshError("mesh check: the faces are not built (call Mesh::build_faces)");
  const FaceGeometry fg = face_geometry(mesh, x);
  const CellGeometry cg = cell_geometry(mesh, x);

  MeshReport report;
  report.nodes = mesh.num_nodes();
  report.cells = mesh.num_cells();
  report.faces = mesh.num_faces();
  report.interior_faces = mesh.num_interior_faces();
  report.boundary_faces = mesh.num_boundary_faces();
  report.min_volume = std::numeric_limits<double>::infinity();
  report.max_volume = -std::numeric_limits<double>::infinity();

  for (Index c = 0; c < mesh.num_cells(); ++c) {
    ++report.cells_by_type[static_cast<std::size_t>(mesh.cell_type(c))];
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    double areas = 0.0;
    for (const Index f : mesh.cell_faces(c)) {
      const Eigen::Vector3d s = fg.area_vector(f);
      sum += mesh.owner(f) == c ? s : Eigen::Vector3d(-s);
      areas += fg.area[static_cast<std::size_t>(f)];
    }
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
    Eigen::Vector3d hi = -lo;
    for (const Index v : mesh.cell_nodes(c)) {
      lo = lo.cwiseMin(x[v]);
      hi = hi.cwiseMax(x[v]);
    }
    const double size = (hi - lo).maxCoeff();
    const double magnitude = std::max(lo.cwiseAbs().maxCoeff(), hi.cwiseAbs().maxCoeff());
    const double scale = size > 0.0 ? std::max(1.0, magnitude / size) : 1.0;
    const double closure = sum.norm();
    const double relative = areas > 0.0 ? closure / areas : (closure > 0.0 ? 1.0 : 0.0);
    if (!(closure <= options.closure_tolerance * areas * scale) || !std::isfinite(relative)) {
      throw MeshError(fmt::format(
          "mesh check: cell {} ({}, nodes {}): its faces do not close: |sum of area vectors| = {:.6e}, {:.3e} of its "
          "face areas (tolerance {:.1e}); the volume its own faces enclose is {:.6e} (a node out of order, an inverted "
          "cell or a neighbour that disagrees)",
          c, to_string(mesh.cell_type(c)), fmt::join(mesh.cell_nodes(c), " "), closure, relative,
          options.closure_tolerance * scale, cell_volume_from_own_faces(mesh, x, c)));
    }
    if (relative > report.worst_closure || report.worst_closure_cell < 0) {
      report.worst_closure = relative;
      report.worst_closure_cell = c;
    }
    const double v = cg.volume[static_cast<std::size_t>(c)];
    if (!(v > 0.0)) {
      throw MeshError(fmt::format("mesh check: cell {} ({}, nodes {}): non-positive volume {:.6e}", c,
                                  to_string(mesh.cell_type(c)), fmt::join(mesh.cell_nodes(c), " "), v));
    }
    report.total_volume += v;
    if (v < report.min_volume) {
      report.min_volume = v;
      report.min_volume_cell = c;
    }
    if (v > report.max_volume) {
      report.max_volume = v;
      report.max_volume_cell = c;
    }
  }
  if (mesh.num_cells() == 0) report.min_volume = report.max_volume = 0.0;

  if (options.require_boundary_tags && mesh.num_untagged_boundary_faces() > 0) {
    const Index f = mesh.tag_faces_begin(mesh.num_tags());
    const Eigen::Vector3d xc = fg.centroid(f);
    throw MeshError(fmt::format(
        "mesh check: face {} (boundary, owner cell {}, nodes {}, centroid ({:.6g}, {:.6g}, {:.6g})): no boundary tag "
        "({} boundary faces without a tag)",
        f, mesh.owner(f), fmt::join(mesh.face_nodes(f), " "), xc.x(), xc.y(), xc.z(),
        mesh.num_untagged_boundary_faces()));
  }
  if (options.require_manifold_boundary) check_manifold_boundary(mesh, fg);
  logger().info("mesh check: {}", describe(report));
  return report;
}

std::string describe(const MeshReport& r) {
  return fmt::format(
      "{} nodes, {} cells ({} tetra, {} pyramid, {} prism, {} hexa), {} faces ({} interior, {} boundary); volume "
      "{:.6e} in [{:.3e} (cell {}), {:.3e} (cell {})]; worst closure {:.2e} (cell {})",
      r.nodes, r.cells, r.cells_by_type[0], r.cells_by_type[1], r.cells_by_type[2], r.cells_by_type[3], r.faces,
      r.interior_faces, r.boundary_faces, r.total_volume, r.min_volume, r.min_volume_cell, r.max_volume,
      r.max_volume_cell, r.worst_closure, r.worst_closure_cell);
}

}  // namespace evtol::mgfv
