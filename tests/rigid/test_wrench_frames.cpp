// Wrenches change frame by the body orientation and keep their meaning.
#include <catch2/catch.hpp>

#include "rigid/wrench.hpp"
#include "rigid_test_support.hpp"

namespace {
const Eigen::Quaterniond orientation(rigid_test::generic_rotation());
}

TEST_CASE("wrench world -> body -> world round trip", "[rigid][wrench]") {
  const evtol::rigid::Wrench w = evtol::rigid::Wrench::in_world(Eigen::Vector3d(1.0, -2.0, 3.0), Eigen::Vector3d(-0.5, 0.25, 4.0));
  const evtol::rigid::Wrench body = evtol::rigid::to_body(w, orientation);
  CHECK(body.frame == evtol::rigid::Frame::body);
  const evtol::rigid::Wrench back = evtol::rigid::to_world(body, orientation);
  CHECK(back.frame == evtol::rigid::Frame::world);
  CHECK((back.force - w.force).norm() <= 1e-15 * w.force.norm());
  CHECK((back.torque - w.torque).norm() <= 1e-15 * w.torque.norm());
  // Body components are the world vector seen in body axes: R^T F.
  const Eigen::Matrix3d r = orientation.toRotationMatrix();
  CHECK((body.force - r.transpose() * w.force).norm() <= 1e-15 * w.force.norm());
  CHECK((body.torque - r.transpose() * w.torque).norm() <= 1e-15 * w.torque.norm());
  // Converting to the frame it is already in changes nothing.
  CHECK(evtol::rigid::to_world(w, orientation).force == w.force);
}

TEST_CASE("a force at a point gives the same torque in either frame", "[rigid][wrench]") {
  const Eigen::Vector3d arm_body(0.8, 0.1, -1.2), force_body(0.0, 50.0, 3.0);
  const evtol::rigid::Wrench body = evtol::rigid::Wrench::force_at(force_body, arm_body, evtol::rigid::Frame::body);
  CHECK(body.torque == arm_body.cross(force_body));
  const evtol::rigid::Wrench world =
      evtol::rigid::Wrench::force_at(orientation * force_body, orientation * arm_body, evtol::rigid::Frame::world);
  const evtol::rigid::Wrench converted = evtol::rigid::to_world(body, orientation);
  CHECK((converted.torque - world.torque).norm() <= 1e-14 * world.torque.norm());
  CHECK((converted.force - world.force).norm() <= 1e-14 * world.force.norm());
}

TEST_CASE("wrench sums respect frames", "[rigid][wrench]") {
  const evtol::rigid::Wrench a = evtol::rigid::Wrench::in_body(Eigen::Vector3d(1.0, 0.0, 0.0));
  const evtol::rigid::Wrench b = evtol::rigid::Wrench::in_world(Eigen::Vector3d(0.0, 2.0, 0.0), Eigen::Vector3d(0.0, 0.0, 1.0));
  CHECK_THROWS_AS(a + b, std::invalid_argument);
  const evtol::rigid::Wrench sum = evtol::rigid::add(a, b, orientation);
  CHECK(sum.frame == evtol::rigid::Frame::body);
  const evtol::rigid::Wrench expected = a + evtol::rigid::to_body(b, orientation);
  CHECK(sum.force == expected.force);
  CHECK(sum.torque == expected.torque);
  const evtol::rigid::Wrench twice = b + b;
  CHECK(twice.force == 2.0 * b.force);
}
