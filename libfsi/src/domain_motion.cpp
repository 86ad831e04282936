#include "fsi/domain_motion.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

namespace evtol::fsi {

evtol::sliding::RigidMotion to_solver(const evtol::sliding::RigidMotion& m, double length_m) {
  return evtol::sliding::RigidMotion{m.rotation, m.translation / length_m};
}

namespace {

// The body centre's world position for the pose: fixed to the aircraft.
Eigen::Vector3d body_centre(const grid::GridLayout& layout, const AircraftPose& pose) {
  return pose.centre_of_mass_m + pose.attitude * (layout.body.centre - layout.centre_of_mass);
}

}  // namespace

AircraftPose start_pose(const grid::GridLayout& layout) {
  AircraftPose p;
  p.centre_of_mass_m = layout.centre_of_mass;
  return p;
}

double middle_angle(const grid::GridLayout& layout, const AircraftPose& pose) {
  const double r = layout.placement.offset_m;
  const double c = (layout.middle.centre.y() - body_centre(layout, pose).y()) / r;
  if (!(std::abs(c) <= 1.0)) {
    throw std::domain_error(fmt::format("the body sphere's centre at height {:.3f} m is out of the middle domain's "
                                        "reach ({:.3f} to {:.3f} m)",
                                        body_centre(layout, pose).y(), layout.middle.centre.y() - r,
                                        layout.middle.centre.y() + r));
  }
  const double phi = std::acos(c);
  if (!(phi > 1e-6 && phi < std::numbers::pi - 1e-6)) {
    throw std::domain_error(fmt::format("the middle domain would turn to {:.4f} rad, the singular end of its arc",
                                        phi));
  }
  return phi;
}

evtol::sliding::RelativeMotions domain_motions(const grid::GridLayout& layout, const AircraftPose& pose) {
  const double length = layout.length_scale_m;
  const Eigen::Vector3d m = layout.middle.centre, z = Eigen::Vector3d::UnitZ();
  const double phi = middle_angle(layout, pose), turn = phi - layout.placement.start_angle_rad;
  const Eigen::Vector3d b0 = layout.body.centre, b = body_centre(layout, pose);
  const Eigen::Matrix3d rz = Eigen::AngleAxisd(turn, z).toRotationMatrix();
  // The grid's translation d: b = d + m + Rz (b0 - m), with d vertical part zero by construction
  // of phi (up to round-off, which the root's check would catch as a rotation, not a shift).
  Eigen::Vector3d d = b - m - rz * (b0 - m);
  d.y() = 0.0;
  const evtol::sliding::RigidMotion root = evtol::sliding::translation(d);
  const evtol::sliding::RigidMotion middle = evtol::sliding::rotation_about(m, z, turn);
  // The aircraft's own motion A(x) = com + R (x - com0) is the body domain's world pose:
  // P_body = root * middle * body, so body = (root * middle)^-1 * A, which fixes b0.
  const Eigen::Matrix3d att = pose.attitude.toRotationMatrix();
  const evtol::sliding::RigidMotion aircraft{att, pose.centre_of_mass_m - att * layout.centre_of_mass};
  evtol::sliding::RigidMotion body = (root * middle).inverse() * aircraft;
  // Remove the round-off in the fixed point: the body turns exactly about its centre.
  body.translation = b0 - body.rotation * b0;
  evtol::sliding::RelativeMotions motions(grid::kDomainCount);
  motions[grid::kOuter] = to_solver(root, length);
  motions[grid::kMiddle] = to_solver(middle, length);
  motions[grid::kBody] = to_solver(body, length);
  for (int k = 0; k < 8; ++k) {
    const grid::CylinderShape& c = layout.props[static_cast<std::size_t>(k)];
    motions[grid::kFirstProp + k] =
        to_solver(evtol::sliding::rotation_about(c.centre, c.axis, pose.rotor_angle_rad[static_cast<std::size_t>(k)]), length);
  }
  return motions;
}

}  // namespace evtol::fsi
