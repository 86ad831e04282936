// The overlap of two star-shaped surfaces by identities: the overlaps of every triangle tile it
// exactly on either side, whatever the two triangulations and their relative rotation.
#include <catch2/catch.hpp>

#include <Eigen/Geometry>

#include "rigid/surface_shapes.hpp"
#include "sliding/star_intersection.hpp"

namespace {

evtol::sliding::StarTriangles triangles_of(const evtol::rigid::Surface& s, const Eigen::Matrix3d& rotation,
                                    const Eigen::Vector3d& centre) {
  evtol::sliding::StarTriangles t;
  const auto n = s.triangles.rows();
  t.a.resize(3, n);
  t.b.resize(3, n);
  t.c.resize(3, n);
  for (Eigen::Index k = 0; k < n; ++k) {
    t.a.col(k) = centre + rotation * s.vertices.row(s.triangles(k, 0)).transpose();
    t.b.col(k) = centre + rotation * s.vertices.row(s.triangles(k, 1)).transpose();
    t.c.col(k) = centre + rotation * s.vertices.row(s.triangles(k, 2)).transpose();
  }
  return t;
}

Eigen::Vector3d area_vector(const evtol::sliding::StarTriangles& t, Eigen::Index k) {
  return 0.5 * (t.b.col(k) - t.a.col(k)).cross(t.c.col(k) - t.a.col(k));
}

// Every triangle's overlaps add up to its area vector; returns the worst relative mismatch.
double worst_tiling(const evtol::sliding::StarTriangles& a, const evtol::sliding::StarTriangles& b,
                    const std::vector<evtol::sliding::TriangleOverlap>& overlaps) {
  Eigen::Matrix3Xd sum_a = Eigen::Matrix3Xd::Zero(3, a.size()), sum_b = Eigen::Matrix3Xd::Zero(3, b.size());
  for (const auto& o : overlaps) {
    sum_a.col(o.tri_a) += o.area_on_a;
    sum_b.col(o.tri_b) += o.area_on_b;
  }
  double worst = 0.0;
  for (Eigen::Index k = 0; k < a.size(); ++k) {
    worst = std::max(worst, (sum_a.col(k) - area_vector(a, k)).norm() / area_vector(a, k).norm());
  }
  for (Eigen::Index k = 0; k < b.size(); ++k) {
    worst = std::max(worst, (sum_b.col(k) - area_vector(b, k)).norm() / area_vector(b, k).norm());
  }
  return worst;
}

}  // namespace

TEST_CASE("two icospheres of different resolution and orientation tile each other exactly", "[sliding][intersection]") {
  const Eigen::Vector3d centre(0.3, -1.0, 2.0);
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1.0, 2.0, -0.5).normalized()).toRotationMatrix();
  const auto a = triangles_of(evtol::rigid::icosphere(1.0, 3), Eigen::Matrix3d::Identity(), centre);
  const auto b = triangles_of(evtol::rigid::icosphere(1.0, 2), turn, centre);
  const auto overlaps = evtol::sliding::intersect_star_surfaces(a, b, centre).overlaps;
  CHECK(worst_tiling(a, b, overlaps) < 1e-12);
  // Each overlap lies on both triangles' planes with the same orientation.
  for (const auto& o : overlaps) CHECK(o.area_on_a.dot(o.area_on_b) > 0.0);
}

TEST_CASE("a turned cylinder against a finer one: caps and sides tile each other exactly", "[sliding][intersection]") {
  const Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  // Turned about its own axis by a fraction of a segment: every face overlaps two or more.
  const Eigen::Matrix3d spin = Eigen::AngleAxisd(0.123, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const auto a = triangles_of(evtol::rigid::cylinder(0.8, 0.3, 24), spin, centre);
  const auto b = triangles_of(evtol::rigid::cylinder(0.8, 0.3, 40), Eigen::Matrix3d::Identity(), centre);
  const auto overlaps = evtol::sliding::intersect_star_surfaces(a, b, centre).overlaps;
  CHECK(worst_tiling(a, b, overlaps) < 1e-12);
}

TEST_CASE("the overlaps one at a time are those of the list, in its order, to the last bit", "[sliding][intersection]") {
  const Eigen::Vector3d centre(0.3, -1.0, 2.0);
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(0.4, Eigen::Vector3d(0.0, 1.0, 0.2).normalized()).toRotationMatrix();
  const auto a = triangles_of(evtol::rigid::cylinder(0.8, 0.3, 24), turn, centre);
  const auto b = triangles_of(evtol::rigid::cylinder(0.8, 0.3, 40), Eigen::Matrix3d::Identity(), centre);
  const auto listed = evtol::sliding::intersect_star_surfaces(a, b, centre).overlaps;
  std::vector<evtol::sliding::TriangleOverlap> visited;
  evtol::sliding::for_each_overlap(a, b, centre, [&](const evtol::sliding::TriangleOverlap& o) { visited.push_back(o); });
  REQUIRE(visited.size() == listed.size());
  REQUIRE(!listed.empty());
  for (std::size_t k = 0; k < listed.size(); ++k) {
    CHECK(visited[k].tri_a == listed[k].tri_a);
    CHECK(visited[k].tri_b == listed[k].tri_b);
    CHECK(visited[k].area_on_a == listed[k].area_on_a);
    CHECK(visited[k].centroid_on_b == listed[k].centroid_on_b);
  }
  // By side a's triangle, as the interface's gathering of sub-faces relies on.
  for (std::size_t k = 1; k < listed.size(); ++k) CHECK(listed[k - 1].tri_a <= listed[k].tri_a);
}

TEST_CASE("a surface that faces the centre is refused, naming the triangle", "[sliding][intersection]") {
  const auto a = triangles_of(evtol::rigid::icosphere(1.0, 1), Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero());
  auto b = a;
  b.b.swap(b.c);  // every triangle inward
  CHECK_THROWS_WITH(evtol::sliding::intersect_star_surfaces(a, b, Eigen::Vector3d::Zero()),
                    Catch::Contains("triangle 0 of side b") && Catch::Contains("star-shaped"));
}
