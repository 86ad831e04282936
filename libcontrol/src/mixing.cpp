#include "control/mixing.hpp"

#include <algorithm>
#include <cmath>

namespace evtol::control {

namespace {

// The arm over the largest, with arms near the largest or near zero snapped (mixing.hpp).
double arm_ratio(double arm, double largest) {
  const double r = arm / largest;
  if (std::abs(r) < kEqualArmTolerance) return 0.0;
  if (std::abs(std::abs(r) - 1.0) < kEqualArmTolerance) return r > 0.0 ? 1.0 : -1.0;
  return r;
}

}  // namespace

MixingTable mixing_table(const Layout& layout) {
  validate_layout(layout);
  double largest_roll = 0.0, largest_pitch = 0.0;
  for (const Propeller& p : layout.propellers) {
    // Thrust f along +y at r gives the torque r x (0, f, 0) = (-z f, 0, x f).
    largest_roll = std::max(largest_roll, std::abs(p.position_m.z()));
    largest_pitch = std::max(largest_pitch, std::abs(p.position_m.x()));
  }
  MixingTable m(layout.count(), 4);
  for (int i = 0; i < layout.count(); ++i) {
    const Propeller& p = layout.propellers[static_cast<std::size_t>(i)];
    m(i, static_cast<int>(channel_index(Channel::throttle))) = 1.0;
    m(i, static_cast<int>(channel_index(Channel::aileron))) = arm_ratio(-p.position_m.z(), largest_roll);
    m(i, static_cast<int>(channel_index(Channel::rudder))) = yaw_reaction_sign(p.spin);
    m(i, static_cast<int>(channel_index(Channel::elevator))) = arm_ratio(p.position_m.x(), largest_pitch);
  }
  return m;
}

}  // namespace evtol::control
