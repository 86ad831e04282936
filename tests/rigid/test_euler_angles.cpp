// Euler angles yaw(y)–pitch(z)–roll(x): the sequence, the sign conventions and the ranges.
#include <cmath>
#include <numbers>

#include <catch2/catch.hpp>

#include "rigid/euler_angles.hpp"

using std::numbers::pi;

TEST_CASE("Euler angles are R = Ry(yaw) Rz(pitch) Rx(roll) and round-trip", "[rigid][euler]") {
  for (double roll : {-3.0, -1.2, 0.0, 0.4, 2.9}) {
    for (double yaw : {-2.8, -0.3, 0.0, 1.0, 3.1}) {
      for (double pitch : {-1.5, -0.6, 0.0, 0.2, 1.4}) {
        const evtol::rigid::EulerAngles in{roll, yaw, pitch};
        const Eigen::Quaterniond q = evtol::rigid::from_euler_angles(in);
        const Eigen::Matrix3d expected = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitY()).toRotationMatrix() *
                                          Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
                                          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()).toRotationMatrix());
        CHECK((q.toRotationMatrix() - expected).cwiseAbs().maxCoeff() <= 1e-15);
        const evtol::rigid::EulerAngles out = evtol::rigid::euler_angles(q);
        CAPTURE(roll, yaw, pitch, out.roll, out.yaw, out.pitch);
        CHECK(std::abs(out.roll - roll) <= 1e-13);
        CHECK(std::abs(out.yaw - yaw) <= 1e-13);
        CHECK(std::abs(out.pitch - pitch) <= 1e-13);
      }
    }
  }
}

TEST_CASE("positive Euler angles follow the design's sign conventions", "[rigid][euler]") {
  const Eigen::Vector3d nose = Eigen::Vector3d::UnitX(), starboard = Eigen::Vector3d::UnitZ();
  // Positive roll lowers the starboard side (y down).
  CHECK((evtol::rigid::from_euler_angles({0.1, 0.0, 0.0}) * starboard).y() < 0.0);
  // Positive yaw turns the nose to port (z negative).
  CHECK((evtol::rigid::from_euler_angles({0.0, 0.1, 0.0}) * nose).z() < 0.0);
  // Positive pitch raises the nose (y up).
  CHECK((evtol::rigid::from_euler_angles({0.0, 0.0, 0.1}) * nose).y() > 0.0);
}

TEST_CASE("Euler angles at the ends of their ranges", "[rigid][euler]") {
  // ±π map to +π for roll and yaw.
  const evtol::rigid::EulerAngles flipped = evtol::rigid::euler_angles(evtol::rigid::from_euler_angles({pi, 0.0, 0.0}));
  CHECK(flipped.roll == Approx(pi).epsilon(1e-15));
  // Nose straight up: roll and yaw merge; roll is reported as 0 and the rotation is kept.
  const Eigen::Quaterniond up = evtol::rigid::from_euler_angles({0.3, 0.5, pi / 2});
  const evtol::rigid::EulerAngles locked = evtol::rigid::euler_angles(up);
  CAPTURE(locked.roll, locked.yaw, locked.pitch);
  CHECK(locked.pitch == Approx(pi / 2).epsilon(1e-15));
  CHECK(locked.roll == 0.0);
  CHECK(evtol::rigid::from_euler_angles(locked).angularDistance(up) <= 1e-14);
}
