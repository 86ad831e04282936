// The mesh quality checks fire on broken meshes, and each message names the cell or face.
#include <catch2/catch.hpp>

#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "mgfv/mesh.hpp"
#include "mgfv/mesh_generators.hpp"
#include "mgfv/mesh_quality.hpp"

namespace {

using evtol::mgfv::Index;
using Catch::Matchers::Contains;

// The message check_mesh (or build_faces) throws, or "" when nothing is thrown.
template <class F>
std::string error_of(F&& f) {
  try {
    std::forward<F>(f)();
  } catch (const evtol::mgfv::MeshError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("a sound mesh passes and reports", "[mgfv][mesh][quality]") {
  const auto m = evtol::mgfv::box_hexahedra(3, 3, 3);
  const auto r = evtol::mgfv::check_mesh(m);
  CHECK(r.cells == 27);
  CHECK(r.faces == 108);
  CHECK(r.boundary_faces == 54);
  CHECK(r.interior_faces == 54);
  CHECK(r.cells_by_type[static_cast<std::size_t>(evtol::mgfv::CellType::hexa)] == 27);
  CHECK(r.min_volume == Approx(1.0 / 27.0).epsilon(1e-14));
  CHECK(r.max_volume == Approx(1.0 / 27.0).epsilon(1e-14));
  CHECK(r.total_volume == Approx(1.0).epsilon(1e-14));
  CHECK(r.worst_closure < 1e-15);
  CHECK_THAT(evtol::mgfv::describe(r), Contains("27 cells"));
}

TEST_CASE("an inverted cell: non-positive volume, named", "[mgfv][mesh][quality]") {
  auto m = evtol::mgfv::box_hexahedra(3, 3, 3);
  // cell 0 upside down: it owns all its faces, so they close, but its volume is negative
  const auto cn = m.cell_nodes(0);
  const std::vector<Index> flipped = {cn[4], cn[5], cn[6], cn[7], cn[0], cn[1], cn[2], cn[3]};
  m.set_cell_nodes(0, flipped);
  m.build_faces();
  const std::string msg = error_of([&] { (void)evtol::mgfv::check_mesh(m); });
  CHECK_THAT(msg, Contains("cell 0 (hexa"));
  CHECK_THAT(msg, Contains("non-positive volume -3.703704e-02"));

  // an inverted tetrahedron on its own
  evtol::mgfv::Mesh t;
  t.add_node(0, 0, 0);
  t.add_node(1, 0, 0);
  t.add_node(0, 1, 0);
  t.add_node(0, 0, 1);
  t.add_cell(evtol::mgfv::CellType::tetra, {0, 2, 1, 3});
  t.build_faces();
  CHECK_THAT(error_of([&] { (void)evtol::mgfv::check_mesh(t, {1e-12, false}); }),
             Contains("cell 0 (tetra, nodes 0 2 1 3): non-positive volume -1.666667e-01"));
}

TEST_CASE("a cell in the middle turned over does not close with its neighbours", "[mgfv][mesh][quality]") {
  auto m = evtol::mgfv::box_hexahedra(3, 3, 3);
  const auto cn = m.cell_nodes(13);
  const std::vector<Index> flipped = {cn[4], cn[5], cn[6], cn[7], cn[0], cn[1], cn[2], cn[3]};
  m.set_cell_nodes(13, flipped);
  m.build_faces();
  const std::string msg = error_of([&] { (void)evtol::mgfv::check_mesh(m); });
  CHECK_THAT(msg, Contains("cell 13 (hexa"));
  CHECK_THAT(msg, Contains("do not close"));
  CHECK_THAT(msg, Contains("-3.703704e-02"));  // what its own faces enclose
}

TEST_CASE("a cell with two nodes swapped does not close", "[mgfv][mesh][quality]") {
  auto m = evtol::mgfv::box_hexahedra(3, 3, 3);
  const auto cn = m.cell_nodes(13);
  std::vector<Index> swapped(cn.begin(), cn.end());
  std::swap(swapped[0], swapped[1]);
  m.set_cell_nodes(13, swapped);
  m.build_faces();
  const std::string msg = error_of([&] { (void)evtol::mgfv::check_mesh(m); });
  CHECK_THAT(msg, Contains("cell 13 (hexa"));
  CHECK_THAT(msg, Contains("do not close"));
}

TEST_CASE("a boundary face without a tag, named", "[mgfv][mesh][quality]") {
  auto m = evtol::mgfv::box_hexahedra(2, 2, 2);
  const auto tags = m.boundary_face_tags();
  m.clear_boundary_face_tags();
  for (std::size_t k = 1; k < tags.size(); ++k) {  // all but the first
    const auto& key = tags[k].first;
    m.tag_boundary_face(std::span<const Index>(key.data(), key[3] < 0 ? 3 : 4), tags[k].second);
  }
  m.build_faces();
  REQUIRE(m.num_untagged_boundary_faces() == 1);
  const Index f = m.num_faces() - 1;  // the untagged faces come last
  const std::string msg = error_of([&] { (void)evtol::mgfv::check_mesh(m); });
  CHECK_THAT(msg, Contains("face " + std::to_string(f) + " (boundary, owner cell " + std::to_string(m.owner(f))));
  CHECK_THAT(msg, Contains("no boundary tag"));
  CHECK_NOTHROW(evtol::mgfv::check_mesh(m, {1e-12, false}));
}

TEST_CASE("a face shared by three cells is refused by build_faces", "[mgfv][mesh][quality]") {
  evtol::mgfv::Mesh m;
  m.add_node(0, 0, 0);   // 0
  m.add_node(1, 0, 0);   // 1
  m.add_node(0, 1, 0);   // 2
  m.add_node(0, 0, 1);   // 3 above
  m.add_node(0, 0, -1);  // 4 below
  m.add_node(0.2, 0.2, 1);  // 5 above again
  m.add_cell(evtol::mgfv::CellType::tetra, {0, 1, 2, 3});
  m.add_cell(evtol::mgfv::CellType::tetra, {0, 2, 1, 4});
  m.add_cell(evtol::mgfv::CellType::tetra, {0, 1, 2, 5});
  const std::string msg = error_of([&] { m.build_faces(); });
  CHECK_THAT(msg, Contains("face (0, 1, 2) is shared by 3 cells: 0, 1, 2"));
}

TEST_CASE("inconsistent input is refused with the face or cell named", "[mgfv][mesh][quality]") {
  auto m = evtol::mgfv::box_hexahedra(2, 1, 1);
  // a tag on the interior face between the two cells
  const Index wall = m.add_tag("wall");
  m.tag_boundary_face({1, 4, 7, 10}, wall);
  CHECK_THAT(error_of([&] { m.build_faces(); }), Contains("face (1, 4, 7, 10) is given tag 'wall' but is an interior face"));
  m.clear_boundary_face_tags();
  m.tag_boundary_face({0, 1, 4, 3}, wall);
  m.tag_boundary_face({3, 0, 1, 4}, m.find_tag("zmin"));
  CHECK_THAT(error_of([&] { m.build_faces(); }), Contains("face (0, 1, 3, 4) is given two tags"));
  m.clear_boundary_face_tags();
  m.tag_boundary_face({0, 1, 2}, wall);
  CHECK_THAT(error_of([&] { m.build_faces(); }), Contains("face (0, 1, 2) is given tag 'wall' but is no face"));
  m.clear_boundary_face_tags();
  const std::vector<Index> repeated = {0, 1, 4, 3, 6, 7, 10, 6};
  m.set_cell_nodes(0, repeated);
  CHECK_THAT(error_of([&] { m.build_faces(); }), Contains("cell 0 (hexa): node 6 appears twice"));
  const std::vector<Index> outside = {0, 1, 4, 3, 6, 7, 10, 99};
  m.set_cell_nodes(0, outside);
  CHECK_THAT(error_of([&] { m.build_faces(); }), Contains("cell 0 (hexa): node index 99 out of range"));
  CHECK_THAT(error_of([&] { m.add_cell(evtol::mgfv::CellType::prism, {0, 1, 2}); }), Contains("3 nodes given, 6 expected"));
}

TEST_CASE("two cells that meet along an edge alone: a non-manifold boundary, named", "[mgfv][mesh][quality]") {
  // Two unit cubes, the second shifted by (1, 1, 0): they share the edge x = y = 1 and nothing
  // else, so that edge joins four boundary faces.
  evtol::mgfv::Mesh m;
  for (const double s : {0.0, 1.0}) {
    for (const double z : {0.0, 1.0}) {
      m.add_node(s, s, z);
      m.add_node(s + 1, s, z);
      m.add_node(s + 1, s + 1, z);
      m.add_node(s, s + 1, z);
    }
  }
  // The shared edge's nodes: (1, 1, 0) and (1, 1, 1) are node 2 and 6 of the first cube and
  // node 0 and 4 of the second; the second cube uses the first's.
  m.add_cell(evtol::mgfv::CellType::hexa, {0, 1, 2, 3, 4, 5, 6, 7});
  m.add_cell(evtol::mgfv::CellType::hexa, {2, 9, 10, 11, 6, 13, 14, 15});
  const Index wall = m.add_tag("wall");
  m.build_faces();
  for (Index f = m.num_interior_faces(); f < m.num_faces(); ++f) m.tag_boundary_face(m.face_nodes(f), wall);
  m.build_faces();
  REQUIRE(m.num_interior_faces() == 0);
  const std::string msg = error_of([&] { (void)evtol::mgfv::check_mesh(m); });
  CHECK_THAT(msg, Contains("the boundary edge of nodes 2 and 6 joins 4 boundary faces, not 2"));
  CHECK_THAT(msg, Contains("non-manifold"));
  evtol::mgfv::MeshCheckOptions lenient;
  lenient.require_manifold_boundary = false;
  CHECK(error_of([&] { (void)evtol::mgfv::check_mesh(m, lenient); }).empty());
}

TEST_CASE("a NaN coordinate is refused with its cell", "[mgfv][mesh][quality]") {
  auto m = evtol::mgfv::box_hexahedra(2, 2, 2);
  m.nodes().x[0] = std::numeric_limits<double>::quiet_NaN();
  const std::string msg = error_of([&] { (void)evtol::mgfv::check_mesh(m); });
  CHECK_THAT(msg, Contains("cell 0 "));
}
