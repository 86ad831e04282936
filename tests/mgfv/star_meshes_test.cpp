// Structured hexahedral meshes of balls and shells of star shapes: valid (check_mesh), the
// volume converging at second order, the tagged nodes on their shapes, the errors named.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <numbers>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "mgfv/mesh.hpp"
#include "mgfv/mesh_geometry.hpp"
#include "mgfv/mesh_quality.hpp"
#include "mgfv/star_meshes.hpp"

namespace {

using Eigen::Vector3d;
using evtol::mgfv::Index;
using Catch::Matchers::Contains;
constexpr double pi = std::numbers::pi;

const std::array<std::string, 6> face_tags = {"-x", "+x", "-y", "+y", "-z", "+z"};
const std::array<std::string, 6> one_tag = {"far", "far", "far", "far", "far", "far"};

// Surface lattice points of a cube of n0 x n1 x n2 cells.
Index surface_points(const std::array<Index, 3>& n) {
  return (n[0] + 1) * (n[1] + 1) * (n[2] + 1) - (n[0] - 1) * (n[1] - 1) * (n[2] - 1);
}

// The distinct nodes of the faces with tag `name`.
std::vector<Index> tag_nodes(const evtol::mgfv::Mesh& m, std::string_view name) {
  const Index t = m.find_tag(name);
  REQUIRE(t != evtol::mgfv::no_tag);
  std::set<Index> nodes;
  for (Index f = m.tag_faces_begin(t); f < m.tag_faces_end(t); ++f) {
    for (const Index n : m.face_nodes(f)) nodes.insert(n);
  }
  return {nodes.begin(), nodes.end()};
}

// |sum of the tag's area vectors| / sum of their areas: 0 for a closed surface.
double tag_closure(const evtol::mgfv::Mesh& m, std::string_view name) {
  const Index t = m.find_tag(name);
  Vector3d s = Vector3d::Zero();
  double a = 0.0;
  for (Index f = m.tag_faces_begin(t); f < m.tag_faces_end(t); ++f) {
    const Vector3d sf = evtol::mgfv::face_area_vector(m, m.nodes(), f);
    s += sf;
    a += sf.norm();
  }
  return s.norm() / a;
}

// The largest distance of the tag's nodes from the shape, by the shape's own measure.
double worst_off(const evtol::mgfv::Mesh& m, std::string_view name, const std::function<double(const Vector3d&)>& off) {
  double worst = 0.0;
  for (const Index n : tag_nodes(m, name)) worst = std::max(worst, off(m.nodes()[n]));
  return worst;
}

// Distance from the surface of each shape, for a point supposed to be on it.
double off_sphere(const evtol::mgfv::StarShape& s, const Vector3d& x) { return std::abs((x - s.centre).norm() - s.radius); }
double off_box(const evtol::mgfv::StarShape& s, const Vector3d& x) {
  const Vector3d q = (s.axes.transpose() * (x - s.centre)).cwiseAbs();
  const double outside = (q - s.half_extents).cwiseMax(0.0).norm();
  return std::max(outside, std::abs((q - s.half_extents).maxCoeff()));
}
double off_cylinder(const evtol::mgfv::StarShape& s, const Vector3d& x) {
  const Vector3d q = s.axes.transpose() * (x - s.centre);
  const double r = q.head<2>().norm(), z = std::abs(q.z());
  const double lateral = std::abs(r - s.radius) + std::max(0.0, z - s.half_height);
  const double cap = std::abs(z - s.half_height) + std::max(0.0, r - s.radius);
  return std::min(lateral, cap);
}

// A valid mesh (closed cells, positive volumes, all boundary faces tagged): its volume.
double checked_volume(const evtol::mgfv::Mesh& m) {
  evtol::mgfv::MeshReport r;
  REQUIRE_NOTHROW(r = evtol::mgfv::check_mesh(m));
  CHECK(r.min_volume > 0.0);
  CHECK(r.cells_by_type[static_cast<std::size_t>(evtol::mgfv::CellType::hexa)] == r.cells);
  return r.total_volume;
}

// Every cell star-shaped about the mean of its nodes (the tetrahedra of that point and its
// face triangles positive): stricter than a positive volume, it fails on strongly twisted cells.
bool all_star_shaped(const evtol::mgfv::Mesh& m) {
  for (Index c = 0; c < m.num_cells(); ++c) {
    for (const double v : evtol::mgfv::own_face_tetrahedra(m, m.nodes(), c)) {
      if (!(v > 0.0)) return false;
    }
  }
  return true;
}

// Volume errors at successive refinements by 2: they fall, the last observed order is
// about 2. Returns the observed orders.
std::vector<double> check_second_order(const std::vector<double>& errors) {
  std::vector<double> orders;
  for (std::size_t i = 1; i < errors.size(); ++i) {
    CHECK(std::abs(errors[i]) < std::abs(errors[i - 1]));
    orders.push_back(std::log2(std::abs(errors[i - 1]) / std::abs(errors[i])));
  }
  INFO("observed orders " << orders.front() << ", " << orders.back());
  CHECK(orders.back() > 1.7);
  CHECK(orders.back() < 2.3);
  return orders;
}

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

evtol::mgfv::StarShape rotated(evtol::mgfv::StarShape s, const Eigen::Matrix3d& r) {
  s.axes = r * s.axes;
  return s;
}

}  // namespace

TEST_CASE("star shapes: surface maps and radii", "[mgfv][mesh][star]") {
  const auto box = evtol::mgfv::star_box(Vector3d(1, 2, 3), Vector3d(0.5, 0.25, 2));
  CHECK((evtol::mgfv::star_surface_point(box, Vector3d(1, -1, 1)) - Vector3d(1.5, 1.75, 5)).norm() < 1e-15);
  CHECK(evtol::mgfv::star_radius_along(box, Vector3d(0, 1, 0)) == Approx(0.25));
  CHECK(evtol::mgfv::star_radius_along(box, Vector3d(1, 1, 0)) == Approx(0.25 * std::sqrt(2.0)));

  const auto sphere = evtol::mgfv::star_sphere(Vector3d(0, 0, 1), 2.0);
  CHECK((evtol::mgfv::star_surface_point(sphere, Vector3d(1, 1, 1)) - Vector3d(0, 0, 1) - 2.0 / std::sqrt(3.0) * Vector3d::Ones())
            .norm() < 1e-15);
  CHECK(evtol::mgfv::star_radius_along(sphere, Vector3d(0.3, -0.4, 0.5).normalized()) == Approx(2.0));

  const Vector3d axis = Vector3d(1, 2, 2) / 3.0;
  const auto cyl = evtol::mgfv::star_cylinder(Vector3d(0, 1, 0), 3.0 * axis, 0.5, 0.2);
  CHECK((cyl.axes.transpose() * cyl.axes - Eigen::Matrix3d::Identity()).norm() < 1e-15);
  CHECK(cyl.axes.determinant() == Approx(1.0));
  CHECK((cyl.axes.col(2) - axis).norm() < 1e-15);
  // the cap's centre, the rim (from the cap and from the side: the same point), the side
  CHECK((evtol::mgfv::star_surface_point(cyl, Vector3d(0, 0, 1)) - (cyl.centre + 0.2 * axis)).norm() < 1e-15);
  const Vector3d rim_cap = evtol::mgfv::star_surface_point(cyl, Vector3d(1, 0.5, 1));
  const Vector3d rim_side = evtol::mgfv::star_surface_point(cyl, Vector3d(1, 0.5, 1.0 - 1e-15));
  CHECK((rim_cap - rim_side).norm() < 1e-14);
  CHECK(off_cylinder(cyl, rim_cap) < 1e-15);
  CHECK(evtol::mgfv::star_radius_along(cyl, axis) == Approx(0.2));
  CHECK(evtol::mgfv::star_radius_along(cyl, -cyl.axes.col(0)) == Approx(0.5));

  CHECK_THAT(message_of([&] { (void)evtol::mgfv::star_surface_point(box, Vector3d(0.5, 0, 0)); }),
             Contains("not on the unit cube's surface"));
  CHECK_THAT(message_of([&] { (void)evtol::mgfv::star_radius_along(box, Vector3d::Zero()); }), Contains("is zero"));
}

TEST_CASE("star_ball of a sphere: valid, closed, on the sphere, second order in volume", "[mgfv][mesh][star]") {
  const auto sphere = evtol::mgfv::star_sphere(Vector3d(0.1, -0.2, 0.3), 0.7);
  const double exact = 4.0 / 3.0 * pi * std::pow(0.7, 3);
  std::vector<double> errors;
  for (const Index n : {4, 8, 16}) {
    const evtol::mgfv::StarGrid grid{{n, n, n}, n / 2, 1.0};
    const auto m = evtol::mgfv::star_ball(sphere, grid, "wall");
    CHECK(all_star_shaped(m));
    // shared edge and corner nodes: the core lattice plus one surface lattice per layer
    CHECK(m.num_nodes() == (n + 1) * (n + 1) * (n + 1) + grid.layers * surface_points(grid.cells));
    CHECK(m.num_cells() == n * n * n + grid.layers * 6 * n * n);
    errors.push_back(exact - checked_volume(m));
    CHECK(tag_closure(m, "wall") < 1e-14);
    CHECK(worst_off(m, "wall", [&](const Vector3d& x) { return off_sphere(sphere, x); }) < 1e-14);
  }
  CHECK(errors.front() > 0.0);  // the faces are chords
  (void)check_second_order(errors);
}

TEST_CASE("star_ball of a flat tilted cylinder: valid, on the cylinder, second order", "[mgfv][mesh][star]") {
  const auto cyl = evtol::mgfv::star_cylinder(Vector3d(0.2, 0.0, -0.1), Vector3d(1, 1, 2), 0.8, 0.15);
  const double exact = pi * 0.8 * 0.8 * 2.0 * 0.15;
  std::vector<double> errors;
  for (const Index n : {8, 16, 32}) {
    const evtol::mgfv::StarGrid grid{{n, n, n / 4}, 4, 1.0};
    const auto m = evtol::mgfv::star_ball(cyl, grid, "skin");
    errors.push_back(exact - checked_volume(m));
    CHECK(all_star_shaped(m));
    CHECK(tag_closure(m, "skin") < 1e-14);
    CHECK(worst_off(m, "skin", [&](const Vector3d& x) { return off_cylinder(cyl, x); }) < 1e-14);
  }
  (void)check_second_order(errors);
}

TEST_CASE("star_ball of boxes: exact volume, also in a left-handed frame", "[mgfv][mesh][star]") {
  auto box = evtol::mgfv::star_box(Vector3d(1, 0, 0), Vector3d(0.5, 0.1, 0.2));
  const evtol::mgfv::StarGrid grid{{10, 2, 4}, 3, 1.5};
  CHECK(checked_volume(evtol::mgfv::star_ball(box, grid, "b")) == Approx(0.08).epsilon(1e-13));
  box.axes = Eigen::Vector3d(1, 1, -1).asDiagonal();  // left-handed
  const auto m = evtol::mgfv::star_ball(box, grid, "b");
  CHECK(checked_volume(m) == Approx(0.08).epsilon(1e-13));
  CHECK(worst_off(m, "b", [&](const Vector3d& x) { return off_box(box, x); }) < 1e-15);
}

TEST_CASE("star_shell of a box around a sphere: tags on the right faces, second order", "[mgfv][mesh][star]") {
  const auto box = evtol::mgfv::star_box(Vector3d(0.5, -1.0, 2.0), Vector3d(1.0, 0.8, 0.6));
  // slightly off the box's centre: the rays start at the box's centre
  const auto sphere = evtol::mgfv::star_sphere(Vector3d(0.55, -0.98, 2.0), 0.4);
  const double exact = 8.0 * 1.0 * 0.8 * 0.6 - 4.0 / 3.0 * pi * std::pow(0.4, 3);
  std::vector<double> errors;
  for (const Index m : {1, 2, 4}) {
    const evtol::mgfv::StarGrid grid{{5 * m, 4 * m, 3 * m}, 3 * m, 1.0};
    const auto mesh = evtol::mgfv::star_shell(sphere, box, grid, "ball", face_tags);
    errors.push_back(exact - checked_volume(mesh));
    CHECK(worst_off(mesh, "ball", [&](const Vector3d& x) { return off_sphere(sphere, x); }) < 1e-14);
    for (int f = 0; f < 6; ++f) {
      const int a = f / 2;
      const double plane = box.centre[a] + (f % 2 == 1 ? 1.0 : -1.0) * box.half_extents[a];
      for (const Index n : tag_nodes(mesh, face_tags[static_cast<std::size_t>(f)])) {
        REQUIRE(std::abs(mesh.nodes()[n][a] - plane) < 1e-14);
      }
    }
  }
  (void)check_second_order(errors);
}

TEST_CASE("star_shell of a sphere around a tilted cylinder", "[mgfv][mesh][star]") {
  const auto sphere = evtol::mgfv::star_sphere(Vector3d(-0.3, 0.2, 0.1), 1.0);
  const auto cyl = evtol::mgfv::star_cylinder(sphere.centre, Vector3d(0, 1, 1), 0.3, 0.4);
  const double exact = 4.0 / 3.0 * pi - pi * 0.09 * 0.8;
  std::vector<double> errors;
  for (const Index n : {6, 12, 24}) {
    const evtol::mgfv::StarGrid grid{{n, n, n}, n / 2, 1.0};
    const auto m = evtol::mgfv::star_shell(cyl, sphere, grid, "rotor", one_tag);
    errors.push_back(exact - checked_volume(m));
    CHECK(worst_off(m, "rotor", [&](const Vector3d& x) { return off_cylinder(cyl, x); }) < 1e-14);
    CHECK(worst_off(m, "far", [&](const Vector3d& x) { return off_sphere(sphere, x); }) < 1e-14);
    CHECK(tag_closure(m, "far") < 1e-14);
    CHECK(tag_closure(m, "rotor") < 1e-14);
  }
  (void)check_second_order(errors);
}

TEST_CASE("star_shell of two spheres: layers in the growth ratio", "[mgfv][mesh][star]") {
  const auto outer = evtol::mgfv::star_sphere(Vector3d(1, 1, 1), 1.0);
  const auto inner = evtol::mgfv::star_sphere(Vector3d(1, 1, 1), 0.5);
  const double exact = 4.0 / 3.0 * pi * (1.0 - 0.125);
  std::vector<double> errors;
  for (const Index n : {4, 8, 16}) {
    const evtol::mgfv::StarGrid grid{{n, n, n}, 5, 1.2};
    const auto m = evtol::mgfv::star_shell(inner, outer, grid, "in", one_tag);
    CHECK(m.num_nodes() == (grid.layers + 1) * surface_points(grid.cells));
    errors.push_back(exact - checked_volume(m));
    CHECK(all_star_shaped(m));
    CHECK(worst_off(m, "in", [&](const Vector3d& x) { return off_sphere(inner, x); }) < 1e-14);
    CHECK(worst_off(m, "far", [&](const Vector3d& x) { return off_sphere(outer, x); }) < 1e-14);
    // along each ray the layer thicknesses grow by 1.2 (node of layer l, point s: l Ns + s)
    const Index ns = surface_points(grid.cells);
    for (const Index s : {Index{0}, ns / 3, ns - 1}) {
      std::vector<double> r;
      for (Index l = 0; l <= grid.layers; ++l) r.push_back((m.nodes()[l * ns + s] - outer.centre).norm());
      CHECK(r.front() == Approx(0.5));
      CHECK(r.back() == Approx(1.0));
      for (std::size_t l = 2; l < r.size(); ++l) CHECK((r[l] - r[l - 1]) / (r[l - 1] - r[l - 2]) == Approx(1.2));
    }
  }
  (void)check_second_order(errors);
}

TEST_CASE("star_shell of an elongated box around a cylinder along x", "[mgfv][mesh][star]") {
  const auto box = evtol::mgfv::star_box(Vector3d(0.0, 0.3, 0.0), Vector3d(0.5, 0.1, 0.1));
  const auto cyl = evtol::mgfv::star_cylinder(box.centre, Vector3d(1, 0, 0), 0.08, 0.25);
  const double exact = 8.0 * 0.5 * 0.1 * 0.1 - pi * 0.08 * 0.08 * 0.5;
  std::vector<double> errors;
  for (const Index m : {1, 2, 4}) {
    const evtol::mgfv::StarGrid grid{{16 * m, 4 * m, 4 * m}, 3 * m, 1.0};
    const auto mesh = evtol::mgfv::star_shell(cyl, box, grid, "rod", face_tags);
    errors.push_back(exact - checked_volume(mesh));
    CHECK(all_star_shaped(mesh));
    CHECK(worst_off(mesh, "rod", [&](const Vector3d& x) { return off_cylinder(cyl, x); }) < 1e-15);
    // the box's frame: -x is the end at x = -0.5
    for (const Index n : tag_nodes(mesh, "-x")) REQUIRE(std::abs(mesh.nodes()[n].x() + 0.5) < 1e-15);
    for (const Index n : tag_nodes(mesh, "+y")) REQUIRE(std::abs(mesh.nodes()[n].y() - 0.4) < 1e-15);
  }
  (void)check_second_order(errors);
}

TEST_CASE("star_shell of boxes and cylinders in frames equal up to symmetry", "[mgfv][mesh][star]") {
  const Eigen::Matrix3d r = Eigen::AngleAxisd(0.4, Vector3d(1, -2, 0.5).normalized()).toRotationMatrix();
  const auto outer = rotated(evtol::mgfv::star_box(Vector3d(0, 0, 0), Vector3d(1.0, 0.7, 0.5)), r);
  // the inner box's axes are the outer's in another order and with other signs
  auto inner = evtol::mgfv::star_box(Vector3d(0.05, 0, 0), Vector3d(0.3, 0.4, 0.2));
  inner.axes << r.col(1), r.col(2), r.col(0);
  inner.axes.col(0) *= -1.0;
  inner.axes.col(1) *= -1.0;
  const evtol::mgfv::StarGrid grid{{6, 5, 4}, 3, 1.0};
  CHECK(checked_volume(evtol::mgfv::star_shell(inner, outer, grid, "in", face_tags)) ==
        Approx(8.0 * (0.35 - 0.024)).epsilon(1e-13));
  // a cylinder along the box's local y, and coaxial cylinders
  const auto cyl = evtol::mgfv::star_cylinder(Vector3d::Zero(), -r.col(1), 0.3, 0.5);
  (void)checked_volume(evtol::mgfv::star_shell(cyl, outer, grid, "in", face_tags));
  const auto big = evtol::mgfv::star_cylinder(Vector3d::Zero(), r.col(1), 0.6, 0.65);
  (void)checked_volume(evtol::mgfv::star_shell(cyl, big, grid, "in", face_tags));
  // a left-handed frame: the node order is reflected, the volumes stay positive
  auto mirrored = outer;
  mirrored.axes.col(2) *= -1.0;
  CHECK(checked_volume(evtol::mgfv::star_shell(evtol::mgfv::star_sphere(Vector3d::Zero(), 0.4), mirrored, grid, "in", face_tags)) ==
        Approx(8.0 * 0.35 - 4.0 / 3.0 * pi * 0.064).epsilon(0.05));
}

TEST_CASE("star meshes: errors are named", "[mgfv][mesh][star]") {
  const auto sphere = evtol::mgfv::star_sphere(Vector3d::Zero(), 1.0);
  const auto box = evtol::mgfv::star_box(Vector3d::Zero(), Vector3d::Constant(0.8));
  const evtol::mgfv::StarGrid grid{{4, 4, 4}, 2, 1.0};

  // inner not inside outer
  CHECK_THAT(message_of([&] { (void)evtol::mgfv::star_shell(sphere, box, grid, "in", one_tag); }),
             Contains("the inner sphere is not strictly inside the outer box: its surface node"));
  CHECK_THAT(message_of([&] { (void)evtol::mgfv::star_shell(box, box, grid, "in", one_tag); }), Contains("not strictly inside"));
  const auto far_sphere = evtol::mgfv::star_sphere(Vector3d(5, 0, 0), 0.5);
  CHECK_THAT(message_of([&] { (void)evtol::mgfv::star_shell(far_sphere, box, grid, "in", one_tag); }),
             Contains("which is not strictly inside the inner sphere"));

  // sizes and counts
  CHECK_THAT(message_of([] { (void)evtol::mgfv::star_sphere(Vector3d::Zero(), 0.0); }), Contains("radius must be finite and positive"));
  CHECK_THAT(message_of([] { (void)evtol::mgfv::star_box(Vector3d::Zero(), Vector3d(1, -1, 1)); }),
             Contains("half extent 1 must be finite and positive"));
  CHECK_THAT(message_of([] { (void)evtol::mgfv::star_cylinder(Vector3d::Zero(), Vector3d::UnitZ(), 1.0, 0.0); }),
             Contains("half height must be finite and positive"));
  CHECK_THAT(message_of([] { (void)evtol::mgfv::star_cylinder(Vector3d::Zero(), Vector3d::Zero(), 1.0, 1.0); }),
             Contains("has no direction"));
  auto bad = sphere;
  bad.radius = -1.0;
  CHECK_THAT(message_of([&] { (void)evtol::mgfv::star_ball(bad, grid, "s"); }), Contains("radius must be finite and positive"));
  bad = sphere;
  bad.axes(0, 1) = 0.1;
  CHECK_THAT(message_of([&] { (void)evtol::mgfv::star_ball(bad, grid, "s"); }), Contains("not orthonormal"));
  CHECK_THAT(message_of([&] { (void)evtol::mgfv::star_ball(sphere, {{4, 0, 4}, 2, 1.0}, "s"); }),
             Contains("at least one cell along each axis, got 0 along axis 1"));
  CHECK_THAT(message_of([&] { (void)evtol::mgfv::star_ball(sphere, {{4, 4, 4}, 0, 1.0}, "s"); }),
             Contains("at least one layer"));
  CHECK_THAT(message_of([&] { (void)evtol::mgfv::star_ball(sphere, {{4, 4, 4}, 2, 0.0}, "s"); }),
             Contains("growth ratio must be finite and positive"));
  CHECK_THAT(message_of([&] { (void)evtol::mgfv::star_ball(sphere, grid, ""); }), Contains("tag name is empty"));

  // mismatched edge frames
  const Eigen::Matrix3d rz = Eigen::AngleAxisd(pi / 6, Vector3d::UnitZ()).toRotationMatrix();
  const auto turned = rotated(evtol::mgfv::star_box(Vector3d::Zero(), Vector3d(2, 1, 1)), rz);
  const auto rod = evtol::mgfv::star_cylinder(Vector3d::Zero(), Vector3d::UnitX(), 0.2, 0.5);
  CHECK_THAT(message_of([&] { (void)evtol::mgfv::star_shell(rod, turned, grid, "in", one_tag); }),
             Contains("frames must be the same"));
  const auto small = evtol::mgfv::star_box(Vector3d::Zero(), Vector3d::Constant(0.3));
  CHECK_THAT(message_of([&] { (void)evtol::mgfv::star_shell(small, turned, grid, "in", one_tag); }),
             Contains("frames must be the same"));
  const auto fat = evtol::mgfv::star_cylinder(Vector3d::Zero(), Vector3d::UnitY(), 0.9, 0.9);
  CHECK_THAT(message_of([&] { (void)evtol::mgfv::star_shell(rod, fat, grid, "in", one_tag); }),
             Contains("frames must be the same"));
}
