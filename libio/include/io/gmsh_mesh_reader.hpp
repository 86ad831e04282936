#pragma once
// Reads a Gmsh mesh file (MSH 4, or anything Gmsh opens) through the gmsh API into an mgfv
// mesh: the linear volume elements (tetrahedra, hexahedra, prisms, pyramids) become cells and
// the 2-D physical groups become named boundary tags.
#include <filesystem>

#include "mgfv/mesh.hpp"

namespace evtol::io {

/// Throws std::runtime_error naming the file for an unreadable file, a mesh without volume
/// elements, or elements that are not linear.
[[nodiscard]] evtol::mgfv::Mesh read_gmsh_mesh(const std::filesystem::path& path);

}  // namespace evtol::io
