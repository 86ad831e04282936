// The Gmsh reader on files that gmsh itself writes: a box meshed with tetrahedra, and the same
// box meshed with hexahedra; physical groups become tags, the mesh passes the quality checks,
// its volume is the box's and every boundary face carries its group's name.
#include <catch2/catch.hpp>

#include <gmsh.h>

#include <filesystem>

#include "io/gmsh_mesh_reader.hpp"
#include "mgfv/mesh_geometry.hpp"
#include "mgfv/mesh_quality.hpp"

namespace {

// Writes a 2 x 1 x 1 box with physical surfaces "inlet" (x = 0) and "walls" (the other five) and
// the volume "fluid": tetrahedra, or hexahedra from a transfinite, recombined mesh.
std::filesystem::path write_box(const std::string& name, bool hexahedra) {
  const auto path = std::filesystem::temp_directory_path() / name;
  gmsh::initialize(0, nullptr, false);
  gmsh::option::setNumber("General.Terminal", 0);
  gmsh::model::add("box");
  const int v = gmsh::model::occ::addBox(0, 0, 0, 2, 1, 1);
  gmsh::model::occ::synchronize();
  gmsh::vectorpair faces;
  gmsh::model::getBoundary({{3, v}}, faces, false, false, false);
  std::vector<int> inlet, walls;
  for (const auto& [dim, tag] : faces) {
    double x = 0, y = 0, z = 0;
    gmsh::model::occ::getCenterOfMass(dim, tag, x, y, z);
    (x < 1e-9 ? inlet : walls).push_back(tag);
  }
  gmsh::model::setPhysicalName(2, gmsh::model::addPhysicalGroup(2, inlet), "inlet");
  gmsh::model::setPhysicalName(2, gmsh::model::addPhysicalGroup(2, walls), "walls");
  gmsh::model::setPhysicalName(3, gmsh::model::addPhysicalGroup(3, {v}), "fluid");
  gmsh::option::setNumber("Mesh.MeshSizeMax", 0.3);
  if (hexahedra) {
    gmsh::vectorpair edges;
    gmsh::model::getEntities(edges, 1);
    for (const auto& [dim, tag] : edges) gmsh::model::mesh::setTransfiniteCurve(tag, 4);
    for (const auto& [dim, tag] : faces) {
      gmsh::model::mesh::setTransfiniteSurface(tag);
      gmsh::model::mesh::setRecombine(2, tag);
    }
    gmsh::model::mesh::setTransfiniteVolume(v);
  }
  gmsh::model::mesh::generate(3);
  gmsh::write(path.string());
  gmsh::finalize();
  return path;
}

}  // namespace

TEST_CASE("a Gmsh file becomes a checked mesh with its physical groups as tags", "[app][gmsh]") {
  const bool hexahedra = GENERATE(false, true);
  CAPTURE(hexahedra);
  const auto path = write_box(hexahedra ? "evtol-gmsh-hex.msh" : "evtol-gmsh-tet.msh", hexahedra);
  const evtol::mgfv::Mesh mesh = evtol::io::read_gmsh_mesh(path);
  std::filesystem::remove(path);
  const evtol::mgfv::MeshReport report = evtol::mgfv::check_mesh(mesh);  // throws on any defect
  CHECK(report.total_volume == Approx(2.0).epsilon(1e-12));
  REQUIRE(mesh.num_tags() == 2);
  CHECK(mesh.num_untagged_boundary_faces() == 0);
  const evtol::mgfv::Index inlet = mesh.find_tag("inlet");
  REQUIRE(inlet != evtol::mgfv::no_tag);
  Eigen::Vector3d inlet_area = Eigen::Vector3d::Zero();
  for (evtol::mgfv::Index f = mesh.tag_faces_begin(inlet); f < mesh.tag_faces_end(inlet); ++f) {
    inlet_area += evtol::mgfv::face_area_vector(mesh, mesh.nodes(), f);
  }
  CHECK((inlet_area - Eigen::Vector3d(-1.0, 0.0, 0.0)).norm() <= 1e-12);
  if (hexahedra) CHECK(mesh.cell_type(0) == evtol::mgfv::CellType::hexa);
}

TEST_CASE("a file gmsh cannot read is refused with its name", "[app][gmsh]") {
  CHECK_THROWS_WITH(evtol::io::read_gmsh_mesh("/nonexistent/mesh.msh"), Catch::Contains("/nonexistent/mesh.msh"));
}
