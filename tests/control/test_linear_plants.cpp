// The linear SISO plants of Eqs. 9-14 at hover.
#include <catch2/catch.hpp>

#include "sd03_fixture.hpp"

using namespace evtol::control;

TEST_CASE("linear_plants: 8 K_T/m, sum|z| K_T/Ixx, 8 K_A/Iyy, sum|x| K_T/Izz", "[control][plants]") {
  const double rotor_inertia = 0.6;
  const ChannelPlants p = linear_plants(sd03::layout(), sd03::law(), sd03::airframe(rotor_inertia));
  const double w0 = sd03::hover_omega();
  const double kt = thrust_slope(sd03::law(), w0);
  const double ka = torque_slope(sd03::law(), w0);
  const Eigen::Vector3d inertia = sd03::box_inertia();
  const double arms = 8.0 * sd03::kHalfArm_m;  // every rotor 1.4 m off both axes

  CAPTURE(p.climb.gain, p.roll.gain, p.yaw.gain, p.pitch.gain, p.yaw.feedthrough);
  CHECK(p.climb.gain == Approx(8.0 * kt / sd03::kMass_kg).epsilon(1e-14));
  CHECK(p.roll.gain == Approx(arms * kt / inertia.x()).epsilon(1e-14));
  CHECK(p.yaw.gain == Approx(8.0 * ka / inertia.y()).epsilon(1e-14));
  CHECK(p.pitch.gain == Approx(arms * kt / inertia.z()).epsilon(1e-14));
  CHECK(p.yaw.feedthrough == Approx(8.0 * rotor_inertia / inertia.y()).epsilon(1e-14));
  CHECK(p.climb.feedthrough == 0.0);
  CHECK(p.roll.feedthrough == 0.0);
  CHECK(p.pitch.feedthrough == 0.0);
  // The yaw channel is slow: about 0.007 (rad/s^2) per rad/s of rudder.
  CHECK(p.yaw.gain == Approx(0.00689).epsilon(2e-3));
}

TEST_CASE("the climb plant follows from the nonlinear law at hover", "[control][plants]") {
  // d(vertical acceleration)/d(throttle) by central differences of the exact law.
  const double w0 = sd03::hover_omega();
  const double d = 3.0;
  const Layout l = sd03::layout();
  const double f_up = propeller_wrench(l, sd03::law(), sd03::uniform_speeds(w0 + d)).force_N.y();
  const double f_dn = propeller_wrench(l, sd03::law(), sd03::uniform_speeds(w0 - d)).force_N.y();
  const ChannelPlants p = linear_plants(l, sd03::law(), sd03::airframe());
  CHECK((f_up - f_dn) / (2.0 * d) / sd03::kMass_kg == Approx(p.climb.gain).epsilon(1e-12));
}

TEST_CASE("yaw feedthrough is the reaction of spinning the rotors up", "[control][plants]") {
  const double rotor_inertia = 0.6;
  const Layout l = sd03::layout();
  const MixingTable m = mixing_table(l);
  PropellerSpeeds spin_up(8);
  for (int i = 0; i < 8; ++i) spin_up[static_cast<std::size_t>(i)] = m(i, 2) * 10.0;  // rudder 10 rad/s^2
  const Eigen::Vector3d torque = rotor_acceleration_torque(l, rotor_inertia, spin_up);
  CHECK(torque.x() == 0.0);
  CHECK(torque.z() == 0.0);
  CHECK(torque.y() == Approx(8.0 * rotor_inertia * 10.0).epsilon(1e-15));  // same sense as rudder
  const ChannelPlants p = linear_plants(l, sd03::law(), sd03::airframe(rotor_inertia));
  CHECK(p.yaw.feedthrough * 10.0 == Approx(torque.y() / sd03::box_inertia().y()).epsilon(1e-15));
}
