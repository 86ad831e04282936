// Assembling a body from closed parts: transforms keep the orientation outward, and appended
// non-overlapping parts add their mass properties (parallel-axis theorem).
#include <catch2/catch.hpp>

#include "rigid/mass_properties.hpp"
#include "rigid/surface.hpp"
#include "rigid/surface_check.hpp"
#include "rigid/surface_shapes.hpp"
#include "rigid_test_support.hpp"

namespace {

Eigen::Matrix3d box_inertia_unit_density(const Eigen::Vector3d& s) {
  const double m = s.prod();
  return Eigen::Vector3d(m * (s.y() * s.y() + s.z() * s.z()) / 12.0, m * (s.x() * s.x() + s.z() * s.z()) / 12.0,
                         m * (s.x() * s.x() + s.y() * s.y()) / 12.0)
      .asDiagonal();
}

// Parallel axis: about a point at offset d from the part's centroid, I + m (|d|² 1 − d d^T).
Eigen::Matrix3d shifted(const Eigen::Matrix3d& inertia, double m, const Eigen::Vector3d& d) {
  return inertia + m * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
}

}  // namespace

TEST_CASE("two appended boxes: the composite inertia of the parts", "[rigid][mass][surface]") {
  const Eigen::Vector3d size_a(2.0, 1.0, 1.0), size_b(0.5, 0.5, 3.0);
  const Eigen::Vector3d centre_a(0.0, 0.0, 0.0), centre_b(1.5, 0.2, -0.4);  // disjoint
  const evtol::rigid::Surface body =
      evtol::rigid::merged({evtol::rigid::translated(evtol::rigid::box(size_a), centre_a), evtol::rigid::translated(evtol::rigid::box(size_b), centre_b)});
  const double density = 2.0;
  const double ma = density * size_a.prod(), mb = density * size_b.prod();
  const evtol::rigid::MassProperties mp = evtol::rigid::mass_properties(body, ma + mb);

  const Eigen::Vector3d com = (ma * centre_a + mb * centre_b) / (ma + mb);
  const Eigen::Matrix3d exact = shifted(density * box_inertia_unit_density(size_a), ma, centre_a - com) +
                                shifted(density * box_inertia_unit_density(size_b), mb, centre_b - com);
  const double error = rigid_test::relative_max_error(mp.inertia, exact);
  INFO("relative inertia error " << error << "\ncomputed\n" << mp.inertia << "\nexact\n" << exact);
  CHECK(error <= 1e-12);
  CHECK((mp.centroid - com).norm() <= 1e-13);
  CHECK(mp.density == Approx(density).epsilon(1e-13));
}

TEST_CASE("scaling a unit cube gives the box", "[rigid][surface]") {
  const Eigen::Vector3d size(1.5, 0.7, 0.4);
  const evtol::rigid::MassProperties a = evtol::rigid::mass_properties(evtol::rigid::scaled(evtol::rigid::box(Eigen::Vector3d::Ones()), size), 1.0);
  const evtol::rigid::MassProperties b = evtol::rigid::mass_properties(evtol::rigid::box(size), 1.0);
  CHECK(rigid_test::relative_max_error(a.inertia, b.inertia) <= 1e-13);
}

TEST_CASE("a reflection keeps the surface outward", "[rigid][surface]") {
  const Eigen::Matrix3d mirror = Eigen::Vector3d(1.0, -1.0, 1.0).asDiagonal();
  const evtol::rigid::Surface s =
      evtol::rigid::transformed(evtol::rigid::box(Eigen::Vector3d(1.0, 2.0, 3.0)), mirror, Eigen::Vector3d::Zero());
  CHECK(evtol::rigid::check_closed_surface(s) == Approx(6.0).epsilon(1e-14));
  CHECK_THROWS_AS(evtol::rigid::transformed(s, Eigen::Matrix3d::Zero(), Eigen::Vector3d::Zero()), std::invalid_argument);
}

TEST_CASE("rotating by a quaternion equals rotating by its matrix", "[rigid][surface]") {
  const Eigen::Matrix3d r = rigid_test::generic_rotation();
  const evtol::rigid::Surface s = evtol::rigid::cylinder(0.3, 1.0, 12);
  const evtol::rigid::Surface a = evtol::rigid::rotated(s, r);
  const evtol::rigid::Surface b = evtol::rigid::rotated(s, Eigen::Quaterniond(r));
  CHECK((a.vertices - b.vertices).cwiseAbs().maxCoeff() <= 1e-15);
  CHECK(a.triangles == s.triangles);
}
