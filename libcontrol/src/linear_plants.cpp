#include "control/linear_plants.hpp"

#include <cmath>
#include <stdexcept>

#include "control/mixing.hpp"
#include "control/propeller_wrench.hpp"

namespace evtol::control {

ChannelPlants linear_plants(const Layout& layout, const PropellerLaw& law,
                            const AirframeLinearisation& airframe) {
  if (!(airframe.inertia_diag_kgm2.array() > 0.0).all() || !airframe.inertia_diag_kgm2.allFinite())
    throw std::invalid_argument("linear_plants: inertia must be positive");
  if (!(airframe.rotor_inertia_kgm2 >= 0.0))
    throw std::invalid_argument("linear_plants: rotor inertia must be non-negative");
  const int n = static_cast<int>(layout.propellers.size());
  const double omega0 = hover_speed(law, airframe.mass_kg, airframe.g, n);

  const PropellerSpeeds hover(static_cast<std::size_t>(n), omega0);
  const Effectiveness e = wrench_effectiveness(layout, law, hover);
  const MixingTable m = mixing_table(layout);
  // Channel c's generalised force per rad/s of handling.
  const Eigen::Matrix4d per_channel = e * m;

  const auto at = [&](WrenchRow row, Channel c) {
    return per_channel(static_cast<int>(row), static_cast<int>(channel_index(c)));
  };
  const Eigen::Vector3d& inertia = airframe.inertia_diag_kgm2;
  ChannelPlants plants{};
  plants.climb.gain = at(WrenchRow::thrust, Channel::throttle) / airframe.mass_kg;
  plants.roll.gain = at(WrenchRow::roll, Channel::aileron) / inertia(kRollAxis);
  plants.yaw.gain = at(WrenchRow::yaw, Channel::rudder) / inertia(kYawAxis);
  plants.pitch.gain = at(WrenchRow::pitch, Channel::elevator) / inertia(kPitchAxis);
  // A rudder rate du/dt spins each rotor up at du/dt times its mixing entry; the reaction of
  // that spin-up (n J du/dt for Table 4's mixing) acts on yaw at once.
  PropellerSpeeds rudder_rate(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i)
    rudder_rate[static_cast<std::size_t>(i)] = m(i, static_cast<int>(channel_index(Channel::rudder)));
  plants.yaw.feedthrough =
      rotor_acceleration_torque(layout, airframe.rotor_inertia_kgm2, rudder_rate)(kYawAxis) /
      inertia(kYawAxis);
  return plants;
}

}  // namespace evtol::control
