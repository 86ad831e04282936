// The space-time normals by the geometric conservation law: on closed triangulated polyhedra
// whose vertices move linearly (rigidly or not), the swept volumes add up to the change of
// volume and the mean area vectors close, to round-off.
#include <catch2/catch.hpp>

#include <array>
#include <random>
#include <vector>

#include <Eigen/Geometry>

#include "mgfv/space_time.hpp"

namespace {

using Tri = std::array<int, 3>;

// An octahedron (closed, outward triangles) with its vertices perturbed.
struct Polyhedron {
  std::vector<Eigen::Vector3d> nodes;
  std::vector<Tri> tris;
};

Polyhedron octahedron(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-0.2, 0.2);
  Polyhedron p;
  const std::array<Eigen::Vector3d, 6> v{{{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}}};
  for (const auto& x : v) p.nodes.push_back(x + Eigen::Vector3d(u(rng), u(rng), u(rng)));
  p.tris = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  return p;
}

double volume(const std::vector<Eigen::Vector3d>& x, const std::vector<Tri>& tris) {
  double v = 0.0;
  for (const Tri& t : tris) v += x[t[0]].dot(x[t[1]].cross(x[t[2]])) / 6.0;
  return v;
}

struct Totals {
  double swept = 0.0;
  Eigen::Vector3d area = Eigen::Vector3d::Zero();
};

Totals totals(const std::vector<Eigen::Vector3d>& x0, const std::vector<Eigen::Vector3d>& x1,
              const std::vector<Tri>& tris) {
  Totals s;
  for (const Tri& t : tris) {
    const evtol::mgfv::SpaceTimeArea st =
        evtol::mgfv::space_time_triangle(x0[t[0]], x0[t[1]], x0[t[2]], x1[t[0]], x1[t[1]], x1[t[2]]);
    s.swept += st.swept_volume;
    s.area += st.mean_area;
  }
  return s;
}

}  // namespace

TEST_CASE("swept volumes add up to the change of volume for any linear node motion", "[mgfv][space-time]") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  for (int trial = 0; trial < 50; ++trial) {
    const Polyhedron p = octahedron(rng);
    std::vector<Eigen::Vector3d> moved = p.nodes;
    for (auto& x : moved) x += Eigen::Vector3d(u(rng), u(rng), u(rng));  // a deformation
    const Totals s = totals(p.nodes, moved, p.tris);
    const double dv = volume(moved, p.tris) - volume(p.nodes, p.tris);
    CAPTURE(trial, dv);
    CHECK(std::abs(s.swept - dv) <= 1e-15 * 8.0);
    CHECK(s.area.norm() <= 1e-15 * 8.0);
  }
}

TEST_CASE("a rigid motion sweeps no net volume and keeps the mean normal closed", "[mgfv][space-time]") {
  std::mt19937 rng(11);
  const Polyhedron p = octahedron(rng);
  const Eigen::Matrix3d r = Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  std::vector<Eigen::Vector3d> moved;
  for (const auto& x : p.nodes) moved.push_back(r * x + Eigen::Vector3d(0.5, -0.2, 0.1));
  const Totals s = totals(p.nodes, moved, p.tris);
  CHECK(std::abs(s.swept) <= 1e-15 * 8.0);
  CHECK(s.area.norm() <= 1e-15 * 8.0);
}

TEST_CASE("a translating triangle sweeps its area times the displacement along its normal", "[mgfv][space-time]") {
  const Eigen::Vector3d a(0, 0, 0), b(2, 0, 0), c(0, 3, 0), d(0.3, -0.1, 0.5);
  const evtol::mgfv::SpaceTimeArea st = evtol::mgfv::space_time_triangle(a, b, c, a + d, b + d, c + d);
  CHECK((st.mean_area - Eigen::Vector3d(0, 0, 3)).norm() <= 1e-15);
  CHECK(st.swept_volume == Approx(3.0 * 0.5).epsilon(1e-15));
}
