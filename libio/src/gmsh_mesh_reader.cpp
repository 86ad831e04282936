#include "io/gmsh_mesh_reader.hpp"

#include <gmsh.h>

#include <stdexcept>
#include <unordered_map>

#include <fmt/format.h>

#include "io/gmsh_session.hpp"

namespace evtol::io {
namespace {

struct VolumeType {
  int msh_type;
  evtol::mgfv::CellType cell;
  int nodes;
};
// MSH element types of the linear volume elements; Gmsh's node ordering is mgfv's.
constexpr VolumeType kVolumeTypes[] = {{4, evtol::mgfv::CellType::tetra, 4},
                                       {5, evtol::mgfv::CellType::hexa, 8},
                                       {6, evtol::mgfv::CellType::prism, 6},
                                       {7, evtol::mgfv::CellType::pyramid, 5}};

}  // namespace

evtol::mgfv::Mesh read_gmsh_mesh(const std::filesystem::path& path) {
  if (!std::filesystem::exists(path)) throw std::runtime_error(fmt::format("{}: no such mesh file", path.string()));
  GmshSession session;
  try {
    gmsh::open(path.string());
  } catch (const std::exception& e) {
    throw std::runtime_error(fmt::format("{}: gmsh cannot read it: {}", path.string(), e.what()));
  } catch (...) {
    throw std::runtime_error(fmt::format("{}: gmsh cannot read it", path.string()));
  }

  evtol::mgfv::Mesh mesh;
  std::vector<std::size_t> node_tags;
  std::vector<double> coords, parametric;
  gmsh::model::mesh::getNodes(node_tags, coords, parametric, -1, -1, false, false);
  std::unordered_map<std::size_t, evtol::mgfv::Index> index_of;
  index_of.reserve(node_tags.size());
  for (std::size_t i = 0; i < node_tags.size(); ++i) {
    index_of[node_tags[i]] = mesh.add_node(coords[3 * i], coords[3 * i + 1], coords[3 * i + 2]);
  }
  const auto node = [&](std::size_t tag) {
    const auto it = index_of.find(tag);
    if (it == index_of.end()) throw std::runtime_error(fmt::format("{}: element refers to unknown node {}", path.string(), tag));
    return it->second;
  };

  std::vector<int> types;
  std::vector<std::vector<std::size_t>> element_tags, element_nodes;
  gmsh::model::mesh::getElements(types, element_tags, element_nodes, 3, -1);
  std::vector<evtol::mgfv::Index> cell_nodes;
  for (std::size_t k = 0; k < types.size(); ++k) {
    const VolumeType* vt = nullptr;
    for (const VolumeType& v : kVolumeTypes) {
      if (v.msh_type == types[k]) vt = &v;
    }
    if (vt == nullptr) {
      throw std::runtime_error(fmt::format("{}: volume elements of MSH type {} (element {}) are not supported: only "
                                           "linear tetrahedra, hexahedra, prisms and pyramids",
                                           path.string(), types[k], element_tags[k].front()));
    }
    const auto n = static_cast<std::size_t>(vt->nodes);
    for (std::size_t e = 0; e < element_tags[k].size(); ++e) {
      cell_nodes.clear();
      for (std::size_t j = 0; j < n; ++j) cell_nodes.push_back(node(element_nodes[k][e * n + j]));
      mesh.add_cell(vt->cell, cell_nodes);
    }
  }
  if (mesh.num_cells() == 0) throw std::runtime_error(fmt::format("{}: the file holds no volume elements", path.string()));

  gmsh::vectorpair groups;
  gmsh::model::getPhysicalGroups(groups, 2);
  for (const auto& [dim, group] : groups) {
    std::string name;
    gmsh::model::getPhysicalName(dim, group, name);
    if (name.empty()) name = fmt::format("physical_{}", group);
    const evtol::mgfv::Index tag = mesh.add_tag(name);
    std::vector<int> entities;
    gmsh::model::getEntitiesForPhysicalGroup(dim, group, entities);
    for (const int entity : entities) {
      gmsh::model::mesh::getElements(types, element_tags, element_nodes, 2, entity);
      for (std::size_t k = 0; k < types.size(); ++k) {
        const std::size_t n = types[k] == 2 ? 3 : types[k] == 3 ? 4 : 0;
        if (n == 0) continue;  // not a linear triangle or quadrangle
        for (std::size_t e = 0; e < element_tags[k].size(); ++e) {
          std::vector<evtol::mgfv::Index> face;
          for (std::size_t j = 0; j < n; ++j) face.push_back(node(element_nodes[k][e * n + j]));
          mesh.tag_boundary_face(face, tag);
        }
      }
    }
  }
  mesh.build_faces();
  return mesh;
}

}  // namespace evtol::io
