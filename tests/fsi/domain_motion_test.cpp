// The domains' motions for a pose of the aircraft, by identities: composed through the tree,
// every point fixed to the aircraft lands where the aircraft's own rigid motion puts it; the
// root only translates, horizontally; the middle domain turns about its axis; the start pose
// moves nothing.
#include <catch2/catch.hpp>

#include <numbers>

#include "fsi/domain_motion.hpp"
#include "flight/aircraft_geometry.hpp"
#include "grid/grid_layout.hpp"

namespace {

evtol::grid::GridLayout layout() {
  const evtol::flight::AircraftGeometry geometry;
  const auto mass = evtol::flight::mass_model(geometry, 400.0);
  return evtol::grid::make_grid_layout(geometry, mass.centre_of_mass_m.y(), 2.8, evtol::grid::GridParams{});
}

// The tree's order of parents (outer <- middle <- body <- props).
std::vector<evtol::sliding::RigidMotion> world(const evtol::sliding::RelativeMotions& m) {
  std::vector<evtol::sliding::RigidMotion> p(m.size());
  p[0] = m[0];
  p[1] = p[0] * m[1];
  p[2] = p[1] * m[2];
  for (std::size_t k = 3; k < m.size(); ++k) p[k] = p[2] * m[k];
  return p;
}

}  // namespace

TEST_CASE("the start pose moves no domain", "[cfd][motion]") {
  const auto l = layout();
  const auto m = evtol::fsi::domain_motions(l, evtol::fsi::start_pose(l));
  for (const auto& motion : m) {
    CHECK((motion.rotation - Eigen::Matrix3d::Identity()).norm() < 1e-12);
    CHECK(motion.translation.norm() < 1e-12);
  }
}

TEST_CASE("composed through the tree, the body domain carries the aircraft's pose", "[cfd][motion]") {
  const auto l = layout();
  const double length = l.length_scale_m;
  evtol::fsi::AircraftPose pose = evtol::fsi::start_pose(l);
  pose.centre_of_mass_m += Eigen::Vector3d(0.7, 12.0, -0.4);  // climbed 12 m, drifted a little
  pose.attitude = Eigen::AngleAxisd(1.3, Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitX()) *
                  Eigen::AngleAxisd(-0.03, Eigen::Vector3d::UnitZ());
  pose.rotor_angle_rad = {0.1, -0.2, 0.3, 0.4, -0.5, 0.6, 0.7, -0.8};
  const auto m = evtol::fsi::domain_motions(l, pose);
  const auto p = world(m);
  // The root translates only, and not vertically.
  CHECK((m[0].rotation - Eigen::Matrix3d::Identity()).norm() < 1e-12);
  CHECK(std::abs(m[0].translation.y()) < 1e-12);
  // The middle domain turns about its own axis (world z through its centre).
  CHECK((m[1].apply(l.middle.centre / length) - l.middle.centre / length).norm() < 1e-12);
  CHECK((m[1].rotation * Eigen::Vector3d::UnitZ() - Eigen::Vector3d::UnitZ()).norm() < 1e-12);
  // A point of the aircraft (a rotor centre, the nose) goes where the aircraft takes it.
  const Eigen::Matrix3d att = pose.attitude.toRotationMatrix();
  for (const Eigen::Vector3d& x : {l.props[4].centre, Eigen::Vector3d(l.centre_of_mass + Eigen::Vector3d(1.5, 0.0, 0.0))}) {
    const Eigen::Vector3d expected = pose.centre_of_mass_m + att * (x - l.centre_of_mass);
    CHECK((p[2].apply(x / length) * length - expected).norm() < 1e-10);
  }
  // Each rotor domain turns about its own axis, by its own angle, relative to the body.
  for (int k = 0; k < 8; ++k) {
    const auto& c = l.props[static_cast<std::size_t>(k)];
    const Eigen::Matrix3d expected = Eigen::AngleAxisd(pose.rotor_angle_rad[k], c.axis).toRotationMatrix();
    CHECK((m[3 + k].rotation - expected).norm() < 1e-12);
    CHECK((m[3 + k].apply(c.centre / length) - c.centre / length).norm() < 1e-12);
  }
  // The body sphere turns about its own centre relative to the middle domain.
  CHECK((m[2].apply(l.body.centre / length) - l.body.centre / length).norm() < 1e-12);
}

TEST_CASE("a pose out of the middle domain's reach is refused", "[cfd][motion]") {
  const auto l = layout();
  evtol::fsi::AircraftPose pose = evtol::fsi::start_pose(l);
  pose.centre_of_mass_m.y() += 2.0 * l.placement.offset_m + 1.0;
  CHECK_THROWS_WITH(evtol::fsi::domain_motions(l, pose), Catch::Contains("reach"));
}
