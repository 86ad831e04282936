#pragma once
// Quality checks of a Mesh with built faces: each failure throws MeshError naming the cell or
// face and the offending value. Checked, in this order:
//   per cell, in cell order: its faces close (|sum of its outward area vectors| within
//     round-off of the sum of its face areas) and its volume is positive;
//   every boundary face has a tag (unless options.require_boundary_tags is false);
//   every edge of the boundary joins exactly two boundary faces (a manifold boundary, unless
//     options.require_manifold_boundary is false).
// A face shared by more than two cells is refused earlier, by Mesh::build_faces.
//
// Closure tolerance: |sum S| <= closure_tolerance * sum |S| * max(1, X / h), with X the largest
// absolute node coordinate of the cell and h its bounding-box size: area vectors are cross
// products of coordinate differences, whose round-off grows with X / h.
#include <array>
#include <string>

#include "mgfv/mesh.hpp"

namespace evtol::mgfv {

struct MeshCheckOptions {
  double closure_tolerance = 1e-12;
  bool require_boundary_tags = true;
  bool require_manifold_boundary = true;
};

/// What a passing check saw.
struct MeshReport {
  Index nodes = 0, cells = 0, faces = 0, interior_faces = 0, boundary_faces = 0;
  std::array<Index, num_cell_types> cells_by_type{};  // indexed by CellType
  double min_volume = 0.0, max_volume = 0.0, total_volume = 0.0;
  Index min_volume_cell = -1, max_volume_cell = -1;
  double worst_closure = 0.0;  // max over cells of |sum S| / sum |S|
  Index worst_closure_cell = -1;
};

/// Checks the mesh at its own node positions, or at positions x (e.g. a moved grid).
MeshReport check_mesh(const Mesh& mesh, const MeshCheckOptions& options = {});
MeshReport check_mesh(const Mesh& mesh, const NodeCoords& x, const MeshCheckOptions& options = {});

/// One line for a log.
[[nodiscard]] std::string describe(const MeshReport& report);

}  // namespace evtol::mgfv
