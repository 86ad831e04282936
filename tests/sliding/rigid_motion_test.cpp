// Rigid domain motions by identities: fixed points, invariant cylinders, inverses, composition.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include <Eigen/Geometry>

#include "sliding/rigid_motion.hpp"

namespace {

const Eigen::Vector3d centre(0.4, -1.2, 2.5);
const Eigen::Vector3d axis = Eigen::Vector3d(0.3, 1.0, -0.2).normalized();

double distance_to_axis(const Eigen::Vector3d& x) {
  const Eigen::Vector3d r = x - centre;
  return (r - r.dot(axis) * axis).norm();
}

}  // namespace

TEST_CASE("a rotation about a line keeps the line and maps its cylinders onto themselves", "[sliding][motion]") {
  const evtol::sliding::RigidMotion m = evtol::sliding::rotation_about(centre, axis * 3.0, 0.7);
  CHECK((m.apply(centre) - centre).norm() <= 1e-15);
  CHECK((m.apply(centre + 2.0 * axis) - (centre + 2.0 * axis)).norm() <= 1e-14);
  const Eigen::Vector3d x(1.7, 0.3, -0.8);
  const Eigen::Vector3d y = m.apply(x);
  CHECK(distance_to_axis(y) == Approx(distance_to_axis(x)).epsilon(1e-14));
  CHECK((y - centre).dot(axis) == Approx((x - centre).dot(axis)).epsilon(1e-14));
  CHECK(m.rotation.determinant() == Approx(1.0).epsilon(1e-15));
  CHECK((m.rotation.transpose() * m.rotation - Eigen::Matrix3d::Identity()).norm() <= 1e-15);
}

TEST_CASE("the rotation follows the right-hand rule", "[sliding][motion]") {
  const evtol::sliding::RigidMotion quarter = evtol::sliding::rotation_about(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitY(),
                                                               std::numbers::pi / 2.0);
  // About +y, x goes to -z.
  CHECK((quarter.apply(Eigen::Vector3d::UnitX()) + Eigen::Vector3d::UnitZ()).norm() <= 1e-15);
}

TEST_CASE("a motion composed with its inverse is the identity", "[sliding][motion]") {
  const evtol::sliding::RigidMotion m = evtol::sliding::translation(Eigen::Vector3d(3.0, -1.0, 0.5)) *
                                 evtol::sliding::rotation_about(centre, axis, -1.3);
  const evtol::sliding::RigidMotion id = m * m.inverse();
  CHECK((id.rotation - Eigen::Matrix3d::Identity()).norm() <= 1e-15);
  CHECK(id.translation.norm() <= 1e-14);
  const Eigen::Vector3d x(-0.2, 0.9, 4.0);
  CHECK((m.inverse().apply(m.apply(x)) - x).norm() <= 1e-14);
}

TEST_CASE("turns about one line add up and composition is associative", "[sliding][motion]") {
  const auto a = evtol::sliding::rotation_about(centre, axis, 0.4);
  const auto b = evtol::sliding::rotation_about(centre, axis, 1.1);
  const auto ab = evtol::sliding::rotation_about(centre, axis, 1.5);
  CHECK(((a * b).rotation - ab.rotation).norm() <= 1e-15);
  CHECK(((a * b).translation - ab.translation).norm() <= 1e-14);
  const auto c = evtol::sliding::rotation_about(Eigen::Vector3d(1.0, 0.0, 0.0), Eigen::Vector3d::UnitZ(), 0.3);
  const Eigen::Vector3d x(0.5, 0.5, -1.0);
  CHECK((((a * b) * c).apply(x) - (a * (b * c)).apply(x)).norm() <= 1e-14);
}

TEST_CASE("a child's pose composes its parent's with its own turn", "[sliding][motion]") {
  // Parent: the whole grid translates; child: a cylinder turning about its own axis.
  const auto parent = evtol::sliding::translation(Eigen::Vector3d(0.0, 2.0, -1.0));
  const auto own = evtol::sliding::rotation_about(centre, axis, 0.9);
  const auto world = parent * own;
  // The child's centre in the world is the parent's image of it.
  CHECK((world.apply(centre) - parent.apply(centre)).norm() <= 1e-14);
}

TEST_CASE("a degenerate axis is refused", "[sliding][motion]") {
  CHECK_THROWS_AS(evtol::sliding::rotation_about(centre, Eigen::Vector3d::Zero(), 1.0), std::invalid_argument);
  CHECK_THROWS_AS(evtol::sliding::rotation_about(centre, Eigen::Vector3d(NAN, 0.0, 0.0), 1.0), std::invalid_argument);
}
