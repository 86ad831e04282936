#pragma once
// Renumbering of cells for memory locality in face loops: reverse Cuthill-McKee on the cell
// adjacency graph (cells sharing an interior face), one pseudo-peripheral start per connected
// component (George-Liu), neighbours visited by increasing degree, ties by index.
// The bandwidth is max |owner - neighbour| over the interior faces.
#include <span>
#include <vector>

#include "mgfv/mesh.hpp"

namespace evtol::mgfv {

struct CellRenumbering {
  std::vector<Index> new_to_old;  // new cell c was cell new_to_old[c]
  std::vector<Index> old_to_new;  // the inverse
  Index bandwidth_before = 0;
  Index bandwidth_after = 0;
  bool applied = false;  // false when the new order would not have lowered the bandwidth
};

/// max |owner - neighbour| over the interior faces (faces built); 0 without interior faces.
[[nodiscard]] Index cell_bandwidth(const Mesh& mesh);

/// The bandwidth the mesh would have with its cells reordered as new_to_old.
[[nodiscard]] Index cell_bandwidth(const Mesh& mesh, std::span<const Index> new_to_old);

/// The reverse Cuthill-McKee order of the cells (new_to_old), faces built.
[[nodiscard]] std::vector<Index> reverse_cuthill_mckee(const Mesh& mesh);

/// Reorders the cells by reverse Cuthill-McKee and rebuilds the faces, unless that would not
/// lower the bandwidth (then the mesh is left as it is and the identity returned). Logs the
/// bandwidth before and after at info level.
CellRenumbering renumber_cells(Mesh& mesh);

}  // namespace evtol::mgfv
