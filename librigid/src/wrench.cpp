#include "rigid/wrench.hpp"

#include <stdexcept>

namespace evtol::rigid {

Wrench Wrench::in_world(const Eigen::Vector3d& force, const Eigen::Vector3d& torque) {
  return Wrench{force, torque, Frame::world};
}

Wrench Wrench::in_body(const Eigen::Vector3d& force, const Eigen::Vector3d& torque) {
  return Wrench{force, torque, Frame::body};
}

Wrench Wrench::zero(Frame frame) { return Wrench{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), frame}; }

Wrench Wrench::force_at(const Eigen::Vector3d& force, const Eigen::Vector3d& point, Frame frame) {
  return Wrench{force, point.cross(force), frame};
}

Wrench expressed_in(const Wrench& wrench, Frame target, const Eigen::Quaterniond& body_to_world) {
  if (wrench.frame == target) return wrench;
  // Both vectors are free vectors about the same point (the centre of mass): rotate components.
  const Eigen::Matrix3d r = body_to_world.toRotationMatrix();
  if (target == Frame::world) return Wrench{r * wrench.force, r * wrench.torque, Frame::world};
  return Wrench{r.transpose() * wrench.force, r.transpose() * wrench.torque, Frame::body};
}

Wrench to_world(const Wrench& wrench, const Eigen::Quaterniond& body_to_world) {
  return expressed_in(wrench, Frame::world, body_to_world);
}

Wrench to_body(const Wrench& wrench, const Eigen::Quaterniond& body_to_world) {
  return expressed_in(wrench, Frame::body, body_to_world);
}

Wrench operator+(const Wrench& a, const Wrench& b) {
  if (a.frame != b.frame) {
    throw std::invalid_argument(
        "evtol::rigid::Wrench: cannot add a world-frame and a body-frame wrench without an "
        "orientation (use evtol::rigid::add)");
  }
  return Wrench{a.force + b.force, a.torque + b.torque, a.frame};
}

Wrench add(const Wrench& a, const Wrench& b, const Eigen::Quaterniond& body_to_world) {
  return a + expressed_in(b, a.frame, body_to_world);
}

Wrench gravity(double mass, double g) {
  return Wrench{Eigen::Vector3d(0.0, -mass * g, 0.0), Eigen::Vector3d::Zero(), Frame::world};
}

}  // namespace evtol::rigid
