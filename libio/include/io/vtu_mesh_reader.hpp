#pragma once
// Reads a VTK XML unstructured grid (.vtu) into an mgfv mesh. Volume cells (tetrahedra,
// pyramids, wedges, hexahedra) become cells; triangles and quadrangles are boundary faces whose
// tag is the integer cell array "boundary_tag", named by the field-data string array
// "boundary_tag_names" (index = tag value) or "tag_<value>" without it.
#include <filesystem>

#include "mgfv/mesh.hpp"

namespace evtol::io {

/// Throws std::runtime_error naming the file (and the cell) for an unreadable file, a cell type
/// other than those above, or boundary faces without a "boundary_tag" array.
[[nodiscard]] evtol::mgfv::Mesh read_vtu_mesh(const std::filesystem::path& path);

}  // namespace evtol::io
