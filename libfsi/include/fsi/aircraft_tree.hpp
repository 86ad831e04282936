#pragma once
// The eleven domains of an `evtol mesh` grid as a libsliding domain tree, in the flow solver's
// units (coordinates over L): outer (the root) <- middle (a cylinder about world z) <- body (a
// sphere) <- prop1 .. prop8 (cylinders about the rotor axes), each child's interface its
// `interface_parent` faces against its parent's `interface_<child>` faces (aircraft_grid.hpp).
#include <filesystem>

#include "grid/grid_layout.hpp"
#include "sliding/domain_tree.hpp"

namespace evtol::fsi {

/// A domain file of a grid (metres) in the flow solver's units (coordinates over L), its cells
/// renumbered by reverse Cuthill–McKee (mgfv/renumbering.hpp; faces built). Throws
/// std::runtime_error naming the file for a file that cannot be read.
[[nodiscard]] evtol::mgfv::Mesh read_scaled(const std::filesystem::path& file, double length_m);

/// Reads DIR/outer.msh ... DIR/prop8.msh (the `grid` folder of `evtol mesh`) and builds the
/// tree for the layout the grid was made for. Throws std::runtime_error naming the file for a
/// file that cannot be read, evtol::sliding::TreeError for a tag that is missing.
[[nodiscard]] evtol::sliding::DomainTree aircraft_tree(const std::filesystem::path& grid_dir, const grid::GridLayout& layout);

}  // namespace evtol::fsi
