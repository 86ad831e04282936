// The mixed unstructured mesh: face derivation, the shared canonical triangulation, geometry
// by the divergence theorem, and the generators. Analytic identities only.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <set>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "mgfv/mesh.hpp"
#include "mgfv/mesh_generators.hpp"
#include "mgfv/mesh_geometry.hpp"
#include "mgfv/mesh_quality.hpp"

namespace {

using evtol::mgfv::Index;

// The orientation of face f seen from cell c: +1 for its owner, -1 for its neighbour.
double side(const evtol::mgfv::Mesh& m, Index f, Index c) { return m.owner(f) == c ? 1.0 : -1.0; }

// max over cells of |sum of outward area vectors| / sum of face areas.
double worst_closure(const evtol::mgfv::Mesh& m, const evtol::mgfv::FaceGeometry& fg) {
  double worst = 0.0;
  for (Index c = 0; c < m.num_cells(); ++c) {
    Eigen::Vector3d s = Eigen::Vector3d::Zero();
    double a = 0.0;
    for (const Index f : m.cell_faces(c)) {
      s += side(m, f, c) * fg.area_vector(f);
      a += fg.area[static_cast<std::size_t>(f)];
    }
    worst = std::max(worst, s.norm() / a);
  }
  return worst;
}

double total_volume(const evtol::mgfv::CellGeometry& cg) {
  double v = 0.0;
  for (const double x : cg.volume) v += x;
  return v;
}

// Nodes minus edges plus faces minus cells: 1 for a mesh of a box.
long euler_characteristic(const evtol::mgfv::Mesh& m) {
  std::set<std::pair<Index, Index>> edges;
  for (Index f = 0; f < m.num_faces(); ++f) {
    const auto fn = m.face_nodes(f);
    for (std::size_t k = 0; k < fn.size(); ++k) {
      const Index a = fn[k], b = fn[(k + 1) % fn.size()];
      edges.emplace(std::min(a, b), std::max(a, b));
    }
  }
  return static_cast<long>(m.num_nodes()) - static_cast<long>(edges.size()) + m.num_faces() - m.num_cells();
}

Index count_tag(const evtol::mgfv::Mesh& m, std::string_view name) {
  const Index t = m.find_tag(name);
  return t == evtol::mgfv::no_tag ? -1 : m.tag_faces_end(t) - m.tag_faces_begin(t);
}

// The face layout promised by mesh.hpp.
void check_layout(const evtol::mgfv::Mesh& m) {
  for (Index f = 0; f < m.num_faces(); ++f) {
    const auto fn = m.face_nodes(f);
    REQUIRE(fn[0] == *std::min_element(fn.begin(), fn.end()));
    const auto tri = m.face_triangles(f);
    REQUIRE(tri.size() == fn.size() - 2);
    for (const auto& t : tri) REQUIRE(t[0] == fn[0]);
    if (f < m.num_interior_faces()) {
      REQUIRE(m.neighbour(f) > m.owner(f));
      REQUIRE(m.face_tag(f) == evtol::mgfv::no_tag);
      if (f > 0) REQUIRE(m.owner(f) >= m.owner(f - 1));
    } else {
      REQUIRE(m.neighbour(f) == evtol::mgfv::no_cell);
    }
  }
  for (Index t = 0; t < m.num_tags(); ++t) {
    for (Index f = m.tag_faces_begin(t); f < m.tag_faces_end(t); ++f) REQUIRE(m.face_tag(f) == t);
  }
  REQUIRE(m.tag_faces_begin(0) == m.num_interior_faces());
  REQUIRE(m.tag_faces_end(m.num_tags()) == m.num_faces());
}

// Every interior face, triangulated from the neighbour's own local face (the other way round),
// has exactly the negative area vector.
void check_neighbour_sees_negative(const evtol::mgfv::Mesh& m, const evtol::mgfv::FaceGeometry& fg) {
  const evtol::mgfv::NodeCoords& x = m.nodes();
  for (Index f = 0; f < m.num_interior_faces(); ++f) {
    const Index nb = m.neighbour(f);
    const evtol::mgfv::CellShape& shape = evtol::mgfv::cell_shape(m.cell_type(nb));
    const auto cn = m.cell_nodes(nb);
    const evtol::mgfv::FaceKey key = evtol::mgfv::face_key(m.face_nodes(f));
    int matches = 0;
    for (std::size_t lf = 0; lf < shape.num_faces; ++lf) {
      std::vector<Index> local;
      for (std::size_t k = 0; k < shape.faces[lf].size; ++k) local.push_back(cn[shape.faces[lf].nodes[k]]);
      if (evtol::mgfv::face_key(local) != key) continue;
      ++matches;
      const Eigen::Vector3d s = evtol::mgfv::polygon_area_vector(local, x);
      REQUIRE(s.x() == -fg.sx[static_cast<std::size_t>(f)]);
      REQUIRE(s.y() == -fg.sy[static_cast<std::size_t>(f)]);
      REQUIRE(s.z() == -fg.sz[static_cast<std::size_t>(f)]);
    }
    REQUIRE(matches == 1);
  }
}

// Sum over a cell's triangles of f(triangle centroid) S_t, divided by its volume, for the
// linear f(x) = a.x + b: exactly a.
double worst_green_gauss_error(const evtol::mgfv::Mesh& m, const Eigen::Vector3d& a, double b) {
  const evtol::mgfv::NodeCoords& x = m.nodes();
  const evtol::mgfv::CellGeometry cg = evtol::mgfv::cell_geometry(m, x);
  std::vector<Eigen::Vector3d> sum(static_cast<std::size_t>(m.num_cells()), Eigen::Vector3d::Zero());
  for (Index f = 0; f < m.num_faces(); ++f) {
    Eigen::Vector3d flux = Eigen::Vector3d::Zero();
    for (const auto& t : m.face_triangles(f)) {
      const Eigen::Vector3d p = x[t[0]], q = x[t[1]], r = x[t[2]];
      flux += (a.dot((p + q + r) / 3.0) + b) * evtol::mgfv::triangle_area_vector(p, q, r);
    }
    sum[static_cast<std::size_t>(m.owner(f))] += flux;
    if (m.neighbour(f) != evtol::mgfv::no_cell) sum[static_cast<std::size_t>(m.neighbour(f))] -= flux;
  }
  double worst = 0.0;
  for (Index c = 0; c < m.num_cells(); ++c) {
    const Eigen::Vector3d g = sum[static_cast<std::size_t>(c)] / cg.volume[static_cast<std::size_t>(c)];
    worst = std::max(worst, (g - a).norm() / a.norm());
  }
  return worst;
}

struct Case {
  const char* name;
  evtol::mgfv::Mesh mesh;
};

std::vector<Case> jittered_cases() {
  const Eigen::Vector3d lengths(1.0, 0.8, 1.2);
  const Eigen::Vector3d origin(-0.3, 0.2, 0.1);
  std::vector<Case> cases;
  cases.push_back({"hexahedra", evtol::mgfv::box_hexahedra(5, 4, 3, lengths, origin)});
  cases.push_back({"tetrahedra", evtol::mgfv::box_tetrahedra(4, 3, 3, lengths, origin)});
  cases.push_back({"mixed", evtol::mgfv::box_mixed(4, 3, 3, lengths, origin)});
  for (auto& c : cases) evtol::mgfv::jitter(c.mesh, 0.25, 12345);
  return cases;
}

}  // namespace

TEST_CASE("cell shapes are closed and outward in the documented node ordering", "[mgfv][mesh]") {
  // The reference cells of mesh.hpp; each one alone, all faces on the boundary.
  struct Ref {
    evtol::mgfv::CellType type;
    std::vector<Eigen::Vector3d> nodes;
    double volume;
  };
  const std::vector<Ref> refs = {
      {evtol::mgfv::CellType::tetra, {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, 1.0 / 6.0},
      {evtol::mgfv::CellType::pyramid, {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}, {0, 0, 1}}, 4.0 / 3.0},
      {evtol::mgfv::CellType::prism, {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {0, 1, 1}}, 0.5},
      {evtol::mgfv::CellType::hexa,
       {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}},
       1.0},
  };
  for (const Ref& ref : refs) {
    evtol::mgfv::Mesh m;
    std::vector<Index> ids;
    for (const auto& p : ref.nodes) ids.push_back(m.add_node(p));
    m.add_cell(ref.type, ids);
    m.add_tag("wall");
    m.build_faces();
    REQUIRE(m.num_faces() == evtol::mgfv::cell_shape(ref.type).num_faces);
    for (Index f = 0; f < m.num_faces(); ++f) m.tag_boundary_face(m.face_nodes(f), 0);
    m.build_faces();
    const auto fg = evtol::mgfv::face_geometry(m, m.nodes());
    const auto cg = evtol::mgfv::cell_geometry(m, m.nodes());
    CHECK(cg.volume[0] == Approx(ref.volume).epsilon(1e-15));
    CHECK(evtol::mgfv::cell_volume_from_own_faces(m, m.nodes(), 0) == Approx(ref.volume).epsilon(1e-15));
    // each face's area vector points away from the cell centroid
    for (Index f = 0; f < m.num_faces(); ++f) CHECK(fg.area_vector(f).dot(fg.centroid(f) - cg.centroid(0)) > 0.0);
    CHECK(worst_closure(m, fg) < 1e-15);
    const auto report = evtol::mgfv::check_mesh(m);
    CHECK(report.cells_by_type[static_cast<std::size_t>(ref.type)] == 1);
  }
  // A VTK wedge with positive VTK orientation, mapped to our prism ordering.
  const std::array<Eigen::Vector3d, 6> vtk = {
      {{0, 0, 0}, {0, 1, 0}, {1, 0, 0}, {0, 0, 1}, {0, 1, 1}, {1, 0, 1}}};
  evtol::mgfv::Mesh m;
  std::vector<Index> ids;
  for (const int k : evtol::mgfv::vtk_wedge_to_prism) ids.push_back(m.add_node(vtk[static_cast<std::size_t>(k)]));
  m.add_cell(evtol::mgfv::CellType::prism, ids);
  CHECK(evtol::mgfv::cell_volume_from_own_faces(m, m.nodes(), 0) == Approx(0.5).epsilon(1e-15));
}

TEST_CASE("canonical triangulation starts at the smallest node and keeps the orientation", "[mgfv][mesh]") {
  std::array<evtol::mgfv::Triangle, 2> t{};
  const std::vector<Index> quad = {7, 3, 9, 5};
  REQUIRE(evtol::mgfv::triangulate_face(quad, t) == 2);
  CHECK(t[0] == evtol::mgfv::Triangle{3, 9, 5});
  CHECK(t[1] == evtol::mgfv::Triangle{3, 5, 7});
  const std::vector<Index> reversed = {5, 9, 3, 7};
  REQUIRE(evtol::mgfv::triangulate_face(reversed, t) == 2);
  CHECK(t[0] == evtol::mgfv::Triangle{3, 7, 5});  // the same two triangles, each reversed
  CHECK(t[1] == evtol::mgfv::Triangle{3, 5, 9});
  const std::vector<Index> tri = {4, 2, 8};
  REQUIRE(evtol::mgfv::triangulate_face(tri, t) == 1);
  CHECK(t[0] == evtol::mgfv::Triangle{2, 8, 4});
}

TEST_CASE("hexahedral box: face counts, tags, exact geometry", "[mgfv][mesh]") {
  const Index n = 4;
  const auto m = evtol::mgfv::box_hexahedra(n, n, n);
  CHECK(m.num_cells() == n * n * n);
  CHECK(m.num_faces() == 3 * n * n * (n + 1));
  CHECK(m.num_boundary_faces() == 6 * n * n);
  CHECK(m.num_untagged_boundary_faces() == 0);
  REQUIRE(m.num_tags() == 6);
  for (std::size_t t = 0; t < evtol::mgfv::box_tag_names.size(); ++t) {
    CHECK(m.tag_names()[t] == evtol::mgfv::box_tag_names[t]);
    CHECK(count_tag(m, evtol::mgfv::box_tag_names[t]) == n * n);
  }
  CHECK(euler_characteristic(m) == 1);
  check_layout(m);

  const Index nx = 3, ny = 4, nz = 5;
  const Eigen::Vector3d lengths(1.5, 2.0, 2.5), origin(1.0, -2.0, 0.5);
  const auto b = evtol::mgfv::box_hexahedra(nx, ny, nz, lengths, origin);
  CHECK(b.num_faces() == (nx + 1) * ny * nz + nx * (ny + 1) * nz + nx * ny * (nz + 1));
  CHECK(count_tag(b, "xmin") == ny * nz);
  CHECK(count_tag(b, "ymax") == nx * nz);
  CHECK(count_tag(b, "zmin") == nx * ny);
  const auto fg = evtol::mgfv::face_geometry(b, b.nodes());
  const auto cg = evtol::mgfv::cell_geometry(b, b.nodes());
  const Eigen::Vector3d h = lengths.cwiseQuotient(Eigen::Vector3d(nx, ny, nz));
  for (Index k = 0; k < nz; ++k) {
    for (Index j = 0; j < ny; ++j) {
      for (Index i = 0; i < nx; ++i) {
        const Index c = i + nx * (j + ny * k);
        CHECK(cg.volume[static_cast<std::size_t>(c)] == Approx(h.prod()).epsilon(1e-14));
        const Eigen::Vector3d expected = origin + (Eigen::Vector3d(i, j, k) + Eigen::Vector3d::Constant(0.5)).cwiseProduct(h);
        CHECK((cg.centroid(c) - expected).norm() < 1e-14);
      }
    }
  }
  // boundary area vectors along the outward axis, area h_y h_z etc.
  for (Index f = b.tag_faces_begin(b.find_tag("xmin")); f < b.tag_faces_end(b.find_tag("xmin")); ++f) {
    CHECK(fg.sx[static_cast<std::size_t>(f)] == Approx(-h.y() * h.z()).epsilon(1e-14));
    CHECK(std::abs(fg.sy[static_cast<std::size_t>(f)]) + std::abs(fg.sz[static_cast<std::size_t>(f)]) < 1e-15);
    CHECK(fg.cx[static_cast<std::size_t>(f)] == origin.x());
  }
  for (Index f = b.tag_faces_begin(b.find_tag("zmax")); f < b.tag_faces_end(b.find_tag("zmax")); ++f) {
    CHECK(fg.sz[static_cast<std::size_t>(f)] == Approx(h.x() * h.y()).epsilon(1e-14));
  }
  // every area vector points from its owner's centroid towards the face
  for (Index f = 0; f < b.num_faces(); ++f) {
    CHECK(fg.area_vector(f).dot(fg.centroid(f) - cg.centroid(b.owner(f))) > 0.0);
  }
  CHECK(total_volume(cg) == Approx(lengths.prod()).epsilon(1e-14));
}

TEST_CASE("tetrahedral box: Kuhn split conforms; Euler counting", "[mgfv][mesh]") {
  const Index n = 3;
  const auto m = evtol::mgfv::box_tetrahedra(n, n, n);
  const Index cells = 6 * n * n * n;
  CHECK(m.num_cells() == cells);
  CHECK(m.num_boundary_faces() == 12 * n * n);  // two triangles per boundary square
  CHECK(4 * cells == 2 * m.num_interior_faces() + m.num_boundary_faces());
  CHECK(m.num_faces() == 12 * n * n * n + 6 * n * n);
  for (const auto name : evtol::mgfv::box_tag_names) CHECK(count_tag(m, name) == 2 * n * n);
  CHECK(euler_characteristic(m) == 1);
  check_layout(m);
  const auto report = evtol::mgfv::check_mesh(m);
  CHECK(report.min_volume == Approx(1.0 / (6.0 * n * n * n)).epsilon(1e-14));
  CHECK(report.max_volume == Approx(1.0 / (6.0 * n * n * n)).epsilon(1e-14));
}

TEST_CASE("mixed box: all four cell types, conforming", "[mgfv][mesh]") {
  const Index nx = 4, ny = 3, nz = 2;
  const auto m = evtol::mgfv::box_mixed(nx, ny, nz);
  const auto report = evtol::mgfv::check_mesh(m);
  CHECK(report.cells_by_type[static_cast<std::size_t>(evtol::mgfv::CellType::prism)] == 2 * ny * nz);
  CHECK(report.cells_by_type[static_cast<std::size_t>(evtol::mgfv::CellType::pyramid)] == (6 * nz - 1) * ny);
  CHECK(report.cells_by_type[static_cast<std::size_t>(evtol::mgfv::CellType::tetra)] == 2 * ny);
  CHECK(report.cells_by_type[static_cast<std::size_t>(evtol::mgfv::CellType::hexa)] == (nx - 2) * ny * nz);
  CHECK(count_tag(m, "xmin") == ny * nz);
  CHECK(count_tag(m, "xmax") == ny * nz);
  CHECK(count_tag(m, "ymin") == nx * nz);
  CHECK(count_tag(m, "ymax") == nx * nz);
  CHECK(count_tag(m, "zmin") == (nx + 2) * ny);
  CHECK(count_tag(m, "zmax") == (nx + 1) * ny);
  CHECK(m.num_untagged_boundary_faces() == 0);
  CHECK(euler_characteristic(m) == 1);
  check_layout(m);
  CHECK(report.total_volume == Approx(1.0).epsilon(1e-14));
}

TEST_CASE("jittered meshes: cells close, volumes add up, neighbours see exact negatives", "[mgfv][mesh]") {
  const Eigen::Vector3d lengths(1.0, 0.8, 1.2);
  const Eigen::Vector3d centre = Eigen::Vector3d(-0.3, 0.2, 0.1) + 0.5 * lengths;
  for (auto& [name, m] : jittered_cases()) {
    INFO(name);
    const auto fg = evtol::mgfv::face_geometry(m, m.nodes());
    const auto cg = evtol::mgfv::cell_geometry(m, m.nodes());
    CHECK(worst_closure(m, fg) < 1e-14);
    CHECK(std::abs(total_volume(cg) - lengths.prod()) < 1e-13 * lengths.prod());
    // first moment: the cells tile the box exactly
    Eigen::Vector3d moment = Eigen::Vector3d::Zero();
    for (Index c = 0; c < m.num_cells(); ++c) moment += cg.volume[static_cast<std::size_t>(c)] * cg.centroid(c);
    CHECK((moment / lengths.prod() - centre).norm() < 1e-13);
    check_neighbour_sees_negative(m, fg);
    const auto report = evtol::mgfv::check_mesh(m);
    CHECK(report.worst_closure < 1e-14);
    CHECK(report.min_volume > 0.0);
  }
}

TEST_CASE("Green-Gauss over the face triangles is exact for linear fields", "[mgfv][mesh]") {
  const Eigen::Vector3d a(0.3, -1.7, 2.1);
  for (auto& [name, m] : jittered_cases()) {
    INFO(name);
    CHECK(worst_green_gauss_error(m, a, 0.5) < 1e-12);
  }
}

TEST_CASE("jitter is deterministic, keeps the boundary and moves the interior", "[mgfv][mesh]") {
  const auto base = evtol::mgfv::box_mixed(4, 4, 4);
  auto a = base, b = base, c = base;
  evtol::mgfv::jitter(a, 0.3, 7);
  evtol::mgfv::jitter(b, 0.3, 7);
  evtol::mgfv::jitter(c, 0.3, 8);
  CHECK(a.nodes().x == b.nodes().x);
  CHECK(a.nodes().y == b.nodes().y);
  CHECK(a.nodes().z == b.nodes().z);
  CHECK(a.nodes().x != c.nodes().x);
  std::vector<char> on_boundary(static_cast<std::size_t>(base.num_nodes()), 0);
  for (Index f = base.num_interior_faces(); f < base.num_faces(); ++f) {
    for (const Index v : base.face_nodes(f)) on_boundary[static_cast<std::size_t>(v)] = 1;
  }
  Index moved = 0;
  for (Index v = 0; v < base.num_nodes(); ++v) {
    const double d = (a.nodes()[v] - base.nodes()[v]).norm();
    if (on_boundary[static_cast<std::size_t>(v)] != 0) CHECK(d == 0.0);
    else if (d > 0.0) ++moved;
  }
  CHECK(moved == base.num_nodes() - std::count(on_boundary.begin(), on_boundary.end(), 1));
  // a large amplitude is tamed so that every cell stays valid
  auto wild = base;
  evtol::mgfv::jitter(wild, 0.9, 3);
  const auto report = evtol::mgfv::check_mesh(wild);
  CHECK(report.min_volume > 0.0);
}

TEST_CASE("geometry is evaluated at given node positions (moving grids)", "[mgfv][mesh]") {
  auto m = evtol::mgfv::box_tetrahedra(3, 3, 3);
  evtol::mgfv::jitter(m, 0.2, 99);
  const Eigen::Matrix3d rot = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const Eigen::Vector3d shift(0.4, -1.1, 2.0);
  evtol::mgfv::NodeCoords moved = m.nodes();
  for (Index v = 0; v < moved.size(); ++v) moved.set(v, rot * m.nodes()[v] + shift);
  const auto fg0 = evtol::mgfv::face_geometry(m, m.nodes());
  const auto cg0 = evtol::mgfv::cell_geometry(m, m.nodes());
  evtol::mgfv::FaceGeometry fg1;
  evtol::mgfv::CellGeometry cg1;
  evtol::mgfv::compute_face_geometry(m, moved, fg1);
  evtol::mgfv::compute_cell_geometry(m, moved, cg1);
  for (Index f = 0; f < m.num_faces(); ++f) {
    CHECK((fg1.area_vector(f) - rot * fg0.area_vector(f)).norm() < 1e-14);
    CHECK((fg1.centroid(f) - (rot * fg0.centroid(f) + shift)).norm() < 1e-14);
  }
  for (Index c = 0; c < m.num_cells(); ++c) {
    CHECK(cg1.volume[static_cast<std::size_t>(c)] ==
          Approx(cg0.volume[static_cast<std::size_t>(c)]).epsilon(1e-12));
    CHECK((cg1.centroid(c) - (rot * cg0.centroid(c) + shift)).norm() < 1e-14);
  }
  for (Index f = 0; f < m.num_faces(); ++f) {
    const Eigen::Vector3d s = evtol::mgfv::face_area_vector(m, moved, f);
    CHECK(s.x() == fg1.sx[static_cast<std::size_t>(f)]);
  }
  CHECK_NOTHROW(evtol::mgfv::check_mesh(m, moved));
}
