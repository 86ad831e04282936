#include "control/mixing.hpp"

namespace evtol::control {

namespace {

double sign_of(double v) { return v > 0.0 ? 1.0 : -1.0; }

}  // namespace

MixingTable mixing_table(const Layout& layout) {
  validate_layout(layout);
  MixingTable m;
  for (int i = 0; i < 8; ++i) {
    const Propeller& p = layout.propellers[static_cast<std::size_t>(i)];
    // Thrust f along +y at r gives the torque r x (0, f, 0) = (-z f, 0, x f).
    const double roll_arm = -p.position_m.z();
    const double pitch_arm = p.position_m.x();
    m(i, static_cast<int>(channel_index(Channel::throttle))) = 1.0;
    m(i, static_cast<int>(channel_index(Channel::aileron))) = sign_of(roll_arm);
    m(i, static_cast<int>(channel_index(Channel::rudder))) = yaw_reaction_sign(p.spin);
    m(i, static_cast<int>(channel_index(Channel::elevator))) = sign_of(pitch_arm);
  }
  return m;
}

}  // namespace evtol::control
