// The .vtu reader against a mesh written with VTK itself: a box of all four cell types with its
// boundary faces as tagged triangles and quadrangles. Reading it back gives the same cells,
// volume, tags and faces per tag as the generator's mesh.
#include <catch2/catch.hpp>

#include <filesystem>

#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkStringArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include "mgfv/mesh_generators.hpp"
#include "mgfv/mesh_quality.hpp"
#include "io/vtu_mesh_reader.hpp"

namespace {

std::filesystem::path write_vtu(const evtol::mgfv::Mesh& mesh, const std::string& file) {
  vtkNew<vtkUnstructuredGrid> grid;
  vtkNew<vtkPoints> points;
  for (evtol::mgfv::Index n = 0; n < mesh.num_nodes(); ++n) {
    const Eigen::Vector3d p = mesh.nodes()[n];
    points->InsertNextPoint(p.x(), p.y(), p.z());
  }
  grid->SetPoints(points);
  vtkNew<vtkIntArray> tag;
  tag->SetName("boundary_tag");
  for (evtol::mgfv::Index c = 0; c < mesh.num_cells(); ++c) {
    const auto nodes = mesh.cell_nodes(c);
    std::vector<vtkIdType> ids(nodes.begin(), nodes.end());
    int type = VTK_TETRA;
    switch (mesh.cell_type(c)) {
      case evtol::mgfv::CellType::tetra: type = VTK_TETRA; break;
      case evtol::mgfv::CellType::pyramid: type = VTK_PYRAMID; break;
      case evtol::mgfv::CellType::hexa: type = VTK_HEXAHEDRON; break;
      case evtol::mgfv::CellType::prism:
        type = VTK_WEDGE;
        for (std::size_t k = 0; k < 6; ++k) ids[static_cast<std::size_t>(evtol::mgfv::vtk_wedge_to_prism[k])] = nodes[k];
        break;
    }
    grid->InsertNextCell(type, static_cast<vtkIdType>(ids.size()), ids.data());
    tag->InsertNextValue(-1);
  }
  for (evtol::mgfv::Index f = mesh.num_interior_faces(); f < mesh.num_faces(); ++f) {
    const auto nodes = mesh.face_nodes(f);
    std::vector<vtkIdType> ids(nodes.begin(), nodes.end());
    grid->InsertNextCell(ids.size() == 3 ? VTK_TRIANGLE : VTK_QUAD, static_cast<vtkIdType>(ids.size()), ids.data());
    tag->InsertNextValue(mesh.face_tag(f));
  }
  grid->GetCellData()->AddArray(tag);
  vtkNew<vtkStringArray> names;
  names->SetName("boundary_tag_names");
  for (const std::string& n : mesh.tag_names()) names->InsertNextValue(n);
  grid->GetFieldData()->AddArray(names);
  const auto path = std::filesystem::temp_directory_path() / file;
  vtkNew<vtkXMLUnstructuredGridWriter> writer;
  writer->SetFileName(path.string().c_str());
  writer->SetInputData(grid);
  REQUIRE(writer->Write() == 1);
  return path;
}

}  // namespace

TEST_CASE("a .vtu written by VTK reads back as the same mesh with its tags", "[app][vtu]") {
  evtol::mgfv::Mesh original = evtol::mgfv::box_mixed(4, 3, 2, Eigen::Vector3d(2.0, 1.0, 0.5));
  evtol::mgfv::jitter(original, 0.2, 4);
  const auto path = write_vtu(original, "evtol-vtu-reader-test.vtu");
  const evtol::mgfv::Mesh mesh = evtol::io::read_vtu_mesh(path);
  std::filesystem::remove(path);
  const evtol::mgfv::MeshReport a = evtol::mgfv::check_mesh(original), b = evtol::mgfv::check_mesh(mesh);
  CHECK(b.cells == a.cells);
  CHECK(b.faces == a.faces);
  for (int t = 0; t < evtol::mgfv::num_cell_types; ++t) CHECK(b.cells_by_type[t] == a.cells_by_type[t]);
  CHECK(b.total_volume == Approx(1.0).epsilon(1e-12));
  REQUIRE(mesh.tag_names() == original.tag_names());
  for (evtol::mgfv::Index t = 0; t < mesh.num_tags(); ++t) {
    CHECK(mesh.tag_faces_end(t) - mesh.tag_faces_begin(t) == original.tag_faces_end(t) - original.tag_faces_begin(t));
  }
}

TEST_CASE("a .vtu that is not there is refused with its name", "[app][vtu]") {
  CHECK_THROWS_WITH(evtol::io::read_vtu_mesh("/nonexistent/grid.vtu"), Catch::Contains("/nonexistent/grid.vtu"));
}
