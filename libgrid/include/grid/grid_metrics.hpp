#pragma once
// What `mesh_report.json` says about one domain mesh (libmgfv only): libmgfv's quality checks,
// the worst cell shape, the smallest cell and the area of each tagged surface. Computed on the
// meshes as read back from their files, so the report describes what was written.
#include <map>
#include <string>

#include "mgfv/mesh.hpp"
#include "mgfv/mesh_quality.hpp"

namespace evtol::grid {

struct MeshMetrics {
  evtol::mgfv::MeshReport check;  // evtol::mgfv::check_mesh's report (it throws MeshError where a check fails)
  // Mean-ratio shape quality of the worst tetrahedron: 12 (3 V)^(2/3) / sum of squared edge
  // lengths, 1 for the regular tetrahedron, 0 for a flat one.
  double worst_quality = 1.0;
  double smallest_cell_m = 0.0;  // the smallest mean edge length of a cell (the paper's "cell width")
  double shortest_edge_m = 0.0;
  std::map<std::string, double> tag_area_m2;  // each boundary tag's total area
};

// Runs evtol::mgfv::check_mesh (throws evtol::mgfv::MeshError naming the cell or face that fails) and measures.
[[nodiscard]] MeshMetrics measure_mesh(const evtol::mgfv::Mesh& mesh);

// The total area of the boundary faces tagged `tag` (0 when the mesh has no such tag).
[[nodiscard]] double tagged_area(const evtol::mgfv::Mesh& mesh, const std::string& tag);

}  // namespace evtol::grid
