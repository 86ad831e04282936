#include "io/vtu_mesh_reader.hpp"

#include <map>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>
#include <vtkCellType.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkCellData.h>
#include <vtkPoints.h>
#include <vtkStringArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

namespace evtol::io {

evtol::mgfv::Mesh read_vtu_mesh(const std::filesystem::path& path) {
  const std::string name = path.string();
  if (!std::filesystem::exists(path)) throw std::runtime_error(fmt::format("{}: no such mesh file", name));
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->SetFileName(name.c_str());
  reader->Update();
  vtkUnstructuredGrid* grid = reader->GetOutput();
  if (reader->GetErrorCode() != 0 || grid == nullptr || grid->GetNumberOfPoints() == 0) {
    throw std::runtime_error(fmt::format("{}: not a readable VTK unstructured grid", name));
  }

  evtol::mgfv::Mesh mesh;
  for (vtkIdType p = 0; p < grid->GetNumberOfPoints(); ++p) {
    double x[3];
    grid->GetPoint(p, x);
    mesh.add_node(x[0], x[1], x[2]);
  }
  vtkDataArray* tags = grid->GetCellData()->GetArray("boundary_tag");
  auto* names = vtkStringArray::SafeDownCast(grid->GetFieldData()->GetAbstractArray("boundary_tag_names"));
  std::map<long long, evtol::mgfv::Index> tag_index;
  vtkNew<vtkIdList> ids;
  std::vector<evtol::mgfv::Index> nodes;
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c) {
    grid->GetCellPoints(c, ids);
    nodes.clear();
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k) nodes.push_back(static_cast<evtol::mgfv::Index>(ids->GetId(k)));
    switch (grid->GetCellType(c)) {
      case VTK_TETRA: mesh.add_cell(evtol::mgfv::CellType::tetra, nodes); break;
      case VTK_PYRAMID: mesh.add_cell(evtol::mgfv::CellType::pyramid, nodes); break;
      case VTK_HEXAHEDRON: mesh.add_cell(evtol::mgfv::CellType::hexa, nodes); break;
      case VTK_WEDGE: {
        std::vector<evtol::mgfv::Index> prism(6);
        for (std::size_t k = 0; k < 6; ++k) prism[k] = nodes[static_cast<std::size_t>(evtol::mgfv::vtk_wedge_to_prism[k])];
        mesh.add_cell(evtol::mgfv::CellType::prism, prism);
        break;
      }
      case VTK_TRIANGLE:
      case VTK_QUAD: {
        if (tags == nullptr) {
          throw std::runtime_error(fmt::format("{}: boundary face (cell {}) but no integer cell array \"boundary_tag\"",
                                               name, c));
        }
        const auto value = static_cast<long long>(tags->GetTuple1(c));
        auto it = tag_index.find(value);
        if (it == tag_index.end()) {
          const bool named = names != nullptr && value >= 0 && value < names->GetNumberOfValues();
          const std::string tag_name = named ? names->GetValue(value) : fmt::format("tag_{}", value);
          it = tag_index.emplace(value, mesh.add_tag(tag_name)).first;
        }
        mesh.tag_boundary_face(nodes, it->second);
        break;
      }
      default:
        throw std::runtime_error(fmt::format("{}: cell {} has VTK type {}, which is not supported (tetra, pyramid, "
                                             "wedge, hexahedron; triangle and quad as boundary faces)",
                                             name, c, grid->GetCellType(c)));
    }
  }
  if (mesh.num_cells() == 0) throw std::runtime_error(fmt::format("{}: the file holds no volume cells", name));
  mesh.build_faces();
  return mesh;
}

}  // namespace evtol::io
