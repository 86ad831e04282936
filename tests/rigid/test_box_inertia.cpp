// The divergence-theorem mass properties are exact for a box, wherever and however it is placed.
#include <catch2/catch.hpp>

#include "rigid/mass_properties.hpp"
#include "rigid/surface.hpp"
#include "rigid/surface_shapes.hpp"
#include "rigid_test_support.hpp"

namespace {

const Eigen::Vector3d box_size(1.5, 0.7, 0.4);
constexpr double box_mass = 3.2;

// m(b² + c²)/12, m(a² + c²)/12, m(a² + b²)/12 about the centroid, box axes.
Eigen::Matrix3d analytic_box_inertia(const Eigen::Vector3d& s, double m) {
  return Eigen::Vector3d(m * (s.y() * s.y() + s.z() * s.z()) / 12.0, m * (s.x() * s.x() + s.z() * s.z()) / 12.0,
                         m * (s.x() * s.x() + s.y() * s.y()) / 12.0)
      .asDiagonal();
}

}  // namespace

TEST_CASE("box mass properties are exact", "[rigid][mass]") {
  const evtol::rigid::Surface surface = evtol::rigid::box(box_size);
  REQUIRE(surface.triangles.rows() == 12);
  const evtol::rigid::MassProperties mp = evtol::rigid::mass_properties(surface, box_mass);
  const double volume = box_size.prod();
  const Eigen::Matrix3d exact = analytic_box_inertia(box_size, box_mass);
  INFO("inertia\n" << mp.inertia << "\nvolume " << mp.volume);
  CHECK(std::abs(mp.volume - volume) <= 1e-15 * volume);
  CHECK(mp.density == Approx(box_mass / volume).epsilon(1e-14));
  CHECK(mp.centroid.norm() <= 1e-15 * box_size.norm());
  // Every entry, the zero products of inertia included, relative to the largest moment.
  CHECK(rigid_test::relative_max_error(mp.inertia, exact) <= 1e-12);
}

TEST_CASE("translated box: same inertia about its centroid", "[rigid][mass]") {
  const Eigen::Vector3d offset(120.0, -35.0, 8.25);
  const evtol::rigid::MassProperties mp = evtol::rigid::mass_properties(evtol::rigid::translated(evtol::rigid::box(box_size), offset), box_mass);
  const Eigen::Matrix3d exact = analytic_box_inertia(box_size, box_mass);
  const double error = rigid_test::relative_max_error(mp.inertia, exact);
  INFO("relative inertia error " << error << ", centroid " << mp.centroid.transpose());
  CHECK(error <= 1e-12);
  CHECK((mp.centroid - offset).norm() <= 1e-12 * offset.norm());
  CHECK(std::abs(mp.volume - box_size.prod()) <= 1e-12 * box_size.prod());
}

TEST_CASE("rotated and translated box: inertia is R I R^T", "[rigid][mass]") {
  const Eigen::Matrix3d r = rigid_test::generic_rotation();
  const Eigen::Vector3d offset(-3.0, 14.0, 0.5);
  const evtol::rigid::Surface surface = evtol::rigid::transformed(evtol::rigid::box(box_size), r, offset);
  const evtol::rigid::MassProperties mp = evtol::rigid::mass_properties(surface, box_mass);
  const Eigen::Matrix3d exact = r * analytic_box_inertia(box_size, box_mass) * r.transpose();
  const double error = rigid_test::relative_max_error(mp.inertia, exact);
  INFO("relative inertia error " << error << "\ncomputed\n" << mp.inertia << "\nexact\n" << exact);
  // The products of inertia are not zero here: the comparison covers them.
  REQUIRE(std::abs(exact(0, 1)) > 0.01 * exact.cwiseAbs().maxCoeff());
  CHECK(error <= 1e-12);
  CHECK((mp.centroid - offset).norm() <= 1e-13 * offset.norm());

  // Principal moments: the analytic ones, ascending; axes: the box's, right-handed.
  const Eigen::Vector3d moments = analytic_box_inertia(box_size, box_mass).diagonal();
  // Box axes sorted by their moment: x has the smallest (b, c smallest), then y, then z.
  REQUIRE(moments[0] < moments[1]);
  REQUIRE(moments[1] < moments[2]);
  for (int k = 0; k < 3; ++k) {
    CHECK(std::abs(mp.principal.moments[k] - moments[k]) <= 1e-12 * moments[2]);
    CHECK(std::abs(std::abs(mp.principal.axes.col(k).dot(r.col(k))) - 1.0) <= 1e-12);
  }
  CHECK(mp.principal.axes.determinant() == Approx(1.0).epsilon(1e-14));
  const Eigen::Matrix3d rebuilt = mp.principal.axes * mp.principal.moments.asDiagonal() * mp.principal.axes.transpose();
  CHECK(rigid_test::relative_max_error(rebuilt, mp.inertia) <= 1e-13);
}

TEST_CASE("model_from_surface scales the box to the mass", "[rigid][mass]") {
  const evtol::rigid::Model model = evtol::rigid::model_from_surface(evtol::rigid::box(box_size), 400.0);
  CHECK(model.mass() == 400.0);
  CHECK(rigid_test::relative_max_error(model.inertia(), analytic_box_inertia(box_size, 400.0)) <= 1e-12);
}

TEST_CASE("mass_properties rejects a non-positive mass", "[rigid][mass]") {
  CHECK_THROWS_AS(evtol::rigid::mass_properties(evtol::rigid::box(box_size), 0.0), std::invalid_argument);
  CHECK_THROWS_AS(evtol::rigid::mass_properties(evtol::rigid::box(box_size), -2.0), std::invalid_argument);
}
