// The flow series read back with VTK's own readers: a tree's domains come back as named blocks
// of a .vtm with their own cells, nodes, states and domain index; one mesh as a plain .vtu; the
// .pvd lists every step written.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <vtkCellData.h>
#include <vtkCompositeDataSet.h>
#include <vtkDataArray.h>
#include <vtkInformation.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLMultiBlockDataReader.h>
#include <vtkXMLUnstructuredGridReader.h>

#include "io/vtk_series.hpp"
#include "mgfv/mesh_generators.hpp"

namespace {

using evtol::io::VtkSeries;

// A state that differs in every cell: rho = 1 + cell / 1000, u = (cell, 0, 0) / 100, p = 1.
evtol::mgfv::States states(Eigen::Index cells, const evtol::mgfv::IdealGas& gas) {
  evtol::mgfv::States q(5, cells);
  for (Eigen::Index c = 0; c < cells; ++c) {
    q.col(c) = gas.conserved({1.0 + 0.001 * static_cast<double>(c), Eigen::Vector3d(0.01 * static_cast<double>(c), 0, 0), 1.0});
  }
  return q;
}

Eigen::Matrix3Xd side_by_side(const evtol::mgfv::Mesh& a, const evtol::mgfv::Mesh& b, const Eigen::Vector3d& shift_b) {
  Eigen::Matrix3Xd x(3, a.num_nodes() + b.num_nodes());
  for (evtol::mgfv::Index n = 0; n < a.num_nodes(); ++n) x.col(n) = a.nodes()[n];
  for (evtol::mgfv::Index n = 0; n < b.num_nodes(); ++n) x.col(a.num_nodes() + n) = b.nodes()[n] + shift_b;
  return x;
}

std::string text_of(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST_CASE("a tree's flow is written as one named block per domain and reads back", "[app][vtk]") {
  const evtol::mgfv::IdealGas gas;
  const evtol::mgfv::Mesh a = evtol::mgfv::box_hexahedra(3, 2, 2);
  const evtol::mgfv::Mesh b = evtol::mgfv::box_mixed(3, 2, 2);
  const Eigen::Vector3d shift(5.0, 0.0, 0.0);
  const Eigen::Matrix3Xd x = side_by_side(a, b, shift);
  const evtol::mgfv::States q = states(a.num_cells() + b.num_cells(), gas);
  const auto dir = std::filesystem::temp_directory_path() / "evtol-vtk-series-test";
  std::filesystem::remove_all(dir);
  {
    const std::filesystem::path& out = dir;
    VtkSeries series({&a, &b}, {"outer", "prop1"});
    REQUIRE(series.multiblock());
    series.write(out, 0, 0.0, x, q, gas);
    series.write(out, 7, 0.25, x, q, gas);
    series.write_index(out);
    // All cells in one grid for pictures, domains in order.
    CHECK(series.grid()->GetNumberOfCells() == a.num_cells() + b.num_cells());
    CHECK(series.grid()->GetCellData()->GetArray("domain")->GetTuple1(a.num_cells()) == 1.0);
  }
  const std::string index = text_of(dir / "flow.pvd");
  CHECK(index.find("timestep=\"0\" group=\"\" part=\"0\" file=\"flow/step_000000.vtm\"") != std::string::npos);
  CHECK(index.find("timestep=\"0.25\" group=\"\" part=\"0\" file=\"flow/step_000007.vtm\"") != std::string::npos);

  vtkNew<vtkXMLMultiBlockDataReader> reader;
  reader->SetFileName((dir / "flow/step_000007.vtm").string().c_str());
  reader->Update();
  auto* all = vtkMultiBlockDataSet::SafeDownCast(reader->GetOutput());
  REQUIRE(all != nullptr);
  REQUIRE(all->GetNumberOfBlocks() == 2);
  const evtol::mgfv::Mesh* meshes[] = {&a, &b};
  const char* names[] = {"outer", "prop1"};
  Eigen::Index first_cell = 0, first_node = 0;
  for (unsigned k = 0; k < 2; ++k) {
    INFO("block " << k);
    CHECK(std::string(all->GetMetaData(k)->Get(vtkCompositeDataSet::NAME())) == names[k]);
    auto* g = vtkUnstructuredGrid::SafeDownCast(all->GetBlock(k));
    REQUIRE(g != nullptr);
    const evtol::mgfv::Mesh& m = *meshes[k];
    REQUIRE(g->GetNumberOfCells() == m.num_cells());
    REQUIRE(g->GetNumberOfPoints() == m.num_nodes());
    for (vtkIdType n = 0; n < g->GetNumberOfPoints(); ++n) {
      double p[3];
      g->GetPoints()->GetPoint(n, p);
      CHECK((Eigen::Vector3d(p[0], p[1], p[2]) - x.col(first_node + n)).norm() == 0.0);
    }
    vtkDataArray* rho = g->GetCellData()->GetArray("rho");
    vtkDataArray* velocity = g->GetCellData()->GetArray("velocity");
    vtkDataArray* domain = g->GetCellData()->GetArray("domain");
    REQUIRE((rho && velocity && domain && g->GetCellData()->GetArray("p") && g->GetCellData()->GetArray("Mach")));
    for (vtkIdType c = 0; c < g->GetNumberOfCells(); ++c) {
      const evtol::mgfv::Primitive w = gas.primitive(q.col(first_cell + c));
      CHECK(rho->GetTuple1(c) == w.rho);
      CHECK(velocity->GetComponent(c, 0) == w.u.x());
      CHECK(domain->GetTuple1(c) == static_cast<double>(k));
    }
    first_cell += m.num_cells();
    first_node += m.num_nodes();
  }
  std::filesystem::remove_all(dir);
}

TEST_CASE("one mesh's flow is written as a plain .vtu", "[app][vtk]") {
  const evtol::mgfv::IdealGas gas;
  const evtol::mgfv::Mesh a = evtol::mgfv::box_tetrahedra(2, 2, 2);
  Eigen::Matrix3Xd x(3, a.num_nodes());
  for (evtol::mgfv::Index n = 0; n < a.num_nodes(); ++n) x.col(n) = a.nodes()[n];
  const evtol::mgfv::States q = states(a.num_cells(), gas);
  const auto dir = std::filesystem::temp_directory_path() / "evtol-vtk-series-one";
  std::filesystem::remove_all(dir);
  {
    const std::filesystem::path& out = dir;
    VtkSeries series(a);
    CHECK_FALSE(series.multiblock());
    series.write(out, 3, 0.5, x, q, gas);
    series.write_index(out);
    // A state that does not match the grid is refused, not written past its end.
    CHECK_THROWS_WITH(series.write(out, 4, 0.6, x, states(a.num_cells() - 1, gas), gas),
                      Catch::Contains("for a grid of"));
  }
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->SetFileName((dir / "flow/step_000003.vtu").string().c_str());
  reader->Update();
  REQUIRE(reader->GetOutput()->GetNumberOfCells() == a.num_cells());
  CHECK(reader->GetOutput()->GetCellData()->GetArray("domain") == nullptr);
  CHECK(reader->GetOutput()->GetCellData()->GetArray("rho")->GetTuple1(a.num_cells() - 1) ==
        gas.primitive(q.col(a.num_cells() - 1)).rho);
  std::filesystem::remove_all(dir);
}

TEST_CASE("a series needs one name per domain", "[app][vtk]") {
  const evtol::mgfv::Mesh a = evtol::mgfv::box_hexahedra(1, 1, 1);
  CHECK_THROWS_WITH(VtkSeries({&a, &a}, {"outer"}), Catch::Contains("2 meshes but 1 names"));
}
