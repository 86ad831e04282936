#pragma once
// Force and torque acting on a rigid body, tagged with the frame their components are given in.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace evtol::rigid {

enum class Frame { world, body };

// A force [N] and a torque about the centre of mass [N m], both with components in `frame`.
// Aggregate: Wrench{force, torque, Frame::body}; or the named constructors below.
struct Wrench {
  Eigen::Vector3d force{Eigen::Vector3d::Zero()};
  Eigen::Vector3d torque{Eigen::Vector3d::Zero()};
  Frame frame{Frame::world};

  static Wrench in_world(const Eigen::Vector3d& force, const Eigen::Vector3d& torque = Eigen::Vector3d::Zero());
  static Wrench in_body(const Eigen::Vector3d& force, const Eigen::Vector3d& torque = Eigen::Vector3d::Zero());
  static Wrench zero(Frame frame = Frame::world);
  // A force applied at `point`, given relative to the centre of mass in the same frame as the
  // force: the torque about the centre of mass is point x force.
  static Wrench force_at(const Eigen::Vector3d& force, const Eigen::Vector3d& point, Frame frame);
};

// The same physical wrench with components in `target`. `body_to_world` is the body's orientation
// (evtol::rigid::State::orientation); the torque stays about the centre of mass (a pure rotation of
// components, no change of reference point).
Wrench expressed_in(const Wrench& wrench, Frame target, const Eigen::Quaterniond& body_to_world);
Wrench to_world(const Wrench& wrench, const Eigen::Quaterniond& body_to_world);
Wrench to_body(const Wrench& wrench, const Eigen::Quaterniond& body_to_world);

// Sum of two wrenches in a common frame; throws std::invalid_argument if the frames differ
// (use add() or convert first).
Wrench operator+(const Wrench& a, const Wrench& b);
// Sum of two wrenches in any frames, returned in a's frame.
Wrench add(const Wrench& a, const Wrench& b, const Eigen::Quaterniond& body_to_world);

// The weight m g, in the world frame, pointing down (-y: the world's y axis is up), applied at
// the centre of mass (no torque). g in m/s^2.
inline constexpr double standard_gravity = 9.80665;
Wrench gravity(double mass, double g = standard_gravity);

}  // namespace evtol::rigid
