// Surfaces that do not bound a solid are refused with the kind of defect and where it is.
#include <algorithm>
#include <cmath>
#include <limits>

#include <catch2/catch.hpp>

#include "rigid/mass_properties.hpp"
#include "rigid/surface.hpp"
#include "rigid/surface_check.hpp"
#include "rigid/surface_shapes.hpp"

using Catch::Matchers::Contains;
using Kind = evtol::rigid::SurfaceError::Kind;

namespace {

// The SurfaceError that check_closed_surface throws for s (fails the test if none).
evtol::rigid::SurfaceError error_of(const evtol::rigid::Surface& s) {
  try {
    evtol::rigid::check_closed_surface(s);
  } catch (const evtol::rigid::SurfaceError& e) {
    return e;
  }
  FAIL("check_closed_surface accepted the surface");
  return evtol::rigid::SurfaceError(Kind::degenerate, "not reached: FAIL ends the test case", {}, {});
}

bool contains(const std::vector<int>& v, int x) { return std::find(v.begin(), v.end(), x) != v.end(); }

evtol::rigid::Surface unit_box() { return evtol::rigid::box(Eigen::Vector3d(1.0, 2.0, 3.0)); }

}  // namespace

TEST_CASE("the generated shapes pass the check", "[rigid][surface]") {
  CHECK(evtol::rigid::check_closed_surface(unit_box()) == Approx(6.0).epsilon(1e-15));
  CHECK(evtol::rigid::check_closed_surface(evtol::rigid::icosphere(1.0, 2)) > 0.0);
  CHECK(evtol::rigid::check_closed_surface(evtol::rigid::cylinder(1.0, 2.0, 7)) > 0.0);
}

TEST_CASE("an open surface names the edge used once", "[rigid][surface]") {
  evtol::rigid::Surface s = unit_box();
  const Eigen::RowVector3i removed = s.triangles.row(11);
  s.triangles.conservativeResize(11, Eigen::NoChange);
  const evtol::rigid::SurfaceError e = error_of(s);
  CAPTURE(e.what());
  CHECK(e.kind() == Kind::open_edge);
  REQUIRE(e.vertices().size() == 2);
  // The hole's rim is made of the removed triangle's edges.
  CHECK(contains({removed[0], removed[1], removed[2]}, e.vertices()[0]));
  CHECK(contains({removed[0], removed[1], removed[2]}, e.vertices()[1]));
  CHECK_THAT(e.what(), Contains("open surface"));
  CHECK_THROWS_AS(evtol::rigid::mass_properties(s, 1.0), evtol::rigid::SurfaceError);
}

TEST_CASE("one flipped triangle is an inconsistent orientation", "[rigid][surface]") {
  evtol::rigid::Surface s = unit_box();
  std::swap(s.triangles(5, 1), s.triangles(5, 2));
  const evtol::rigid::SurfaceError e = error_of(s);
  CAPTURE(e.what());
  CHECK(e.kind() == Kind::inconsistent_orientation);
  CHECK(contains(e.triangles(), 5));
  CHECK(e.triangles().size() == 2);
  CHECK_THAT(e.what(), Contains("same direction"));
}

TEST_CASE("an inward surface is recognised as such", "[rigid][surface]") {
  const evtol::rigid::SurfaceError e = error_of(evtol::rigid::flipped(evtol::rigid::icosphere(1.0, 1)));
  CAPTURE(e.what());
  CHECK(e.kind() == Kind::inward);
  CHECK_THAT(e.what(), Contains("inward"));
  CHECK_THROWS_AS(evtol::rigid::model_from_surface(evtol::rigid::flipped(unit_box()), 1.0), std::invalid_argument);
}

TEST_CASE("an edge shared by four triangles is non-manifold", "[rigid][surface]") {
  // Two tetrahedra on opposite sides of the common edge (0, 1), sharing nothing else.
  evtol::rigid::Surface s;
  s.vertices.resize(6, 3);
  // clang-format off
  s.vertices << 0, 0, 0,  1, 0, 0,  0.5, 1, 0.2,  0.5, 1, -0.2,  0.5, -1, 0.2,  0.5, -1, -0.2;
  // clang-format on
  s.triangles.resize(8, 3);
  // clang-format off
  s.triangles << 0, 1, 2,  0, 2, 3,  0, 3, 1,  1, 3, 2,  0, 4, 1,  0, 5, 4,  0, 1, 5,  1, 4, 5;
  // clang-format on
  // Orient every face away from the centroid of its own tetrahedron (whatever the order typed
  // above), so that the only defect left is the shared edge.
  const Eigen::Vector3d centre_a = s.vertices.topRows(4).colwise().mean();
  const Eigen::Vector3d centre_b =
      (s.vertices.row(0) + s.vertices.row(1) + s.vertices.row(4) + s.vertices.row(5)) / 4.0;
  for (int t = 0; t < 8; ++t) {
    const Eigen::Vector3d a = s.vertices.row(s.triangles(t, 0));
    const Eigen::Vector3d b = s.vertices.row(s.triangles(t, 1));
    const Eigen::Vector3d c = s.vertices.row(s.triangles(t, 2));
    const Eigen::Vector3d centre = t < 4 ? centre_a : centre_b;
    if ((b - a).cross(c - a).dot(a - centre) < 0.0) std::swap(s.triangles(t, 1), s.triangles(t, 2));
  }
  const evtol::rigid::SurfaceError e = error_of(s);
  CAPTURE(e.what());
  CHECK(e.kind() == Kind::non_manifold_edge);
  CHECK(e.vertices() == std::vector<int>{0, 1});
  CHECK(e.triangles().size() == 4);
  CHECK_THAT(e.what(), Contains("non-manifold"));
}

TEST_CASE("degenerate input is refused", "[rigid][surface]") {
  CHECK(error_of(evtol::rigid::Surface{}).kind() == Kind::degenerate);

  evtol::rigid::Surface bad_index = unit_box();
  bad_index.triangles(3, 1) = 8;
  const evtol::rigid::SurfaceError e1 = error_of(bad_index);
  CHECK(e1.kind() == Kind::degenerate);
  CHECK(e1.triangles() == std::vector<int>{3});

  evtol::rigid::Surface repeated = unit_box();
  repeated.triangles(4, 2) = repeated.triangles(4, 0);
  const evtol::rigid::SurfaceError e2 = error_of(repeated);
  CHECK(e2.kind() == Kind::degenerate);
  CHECK(e2.triangles() == std::vector<int>{4});

  evtol::rigid::Surface not_finite = unit_box();
  not_finite.vertices(6, 1) = std::numeric_limits<double>::quiet_NaN();
  CHECK(error_of(not_finite).kind() == Kind::degenerate);

  // A tetrahedron with its apex on the edge (0, 1): triangle (0, 1, 3) has zero area.
  evtol::rigid::Surface flat_face;
  flat_face.vertices.resize(4, 3);
  // clang-format off
  flat_face.vertices << 0, 0, 0,  1, 0, 0,  0, 1, 0,  0.5, 0, 0;
  // clang-format on
  flat_face.triangles.resize(4, 3);
  // clang-format off
  flat_face.triangles << 0, 2, 1,  0, 1, 3,  1, 2, 3,  0, 3, 2;
  // clang-format on
  const evtol::rigid::SurfaceError e3 = error_of(flat_face);
  CAPTURE(e3.what());
  CHECK(e3.kind() == Kind::degenerate);
  CHECK(e3.triangles() == std::vector<int>{1});
  CHECK_THAT(e3.what(), Contains("zero area"));

  // A closed, consistently oriented but flat "pillow": it encloses no volume.
  evtol::rigid::Surface pillow;
  pillow.vertices.resize(4, 3);
  // clang-format off
  pillow.vertices << 0, 0, 0,  1, 0, 0,  1, 1, 0,  0, 1, 0;
  // clang-format on
  pillow.triangles.resize(4, 3);
  // clang-format off
  pillow.triangles << 0, 1, 2,  0, 2, 3,  0, 3, 1,  1, 3, 2;
  // clang-format on
  const evtol::rigid::SurfaceError e4 = error_of(pillow);
  CAPTURE(e4.what());
  CHECK(e4.kind() == Kind::degenerate);
  CHECK_THAT(e4.what(), Contains("no volume"));
}
