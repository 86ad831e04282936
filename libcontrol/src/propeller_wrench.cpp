#include "control/propeller_wrench.hpp"

#include <stdexcept>
#include <string>

#include <Eigen/Geometry>

namespace evtol::control {

namespace {

void require_one_per_rotor(const char* where, const Layout& layout, const PropellerSpeeds& speeds) {
  if (speeds.size() != layout.propellers.size())
    throw std::invalid_argument(std::string(where) + ": " + std::to_string(speeds.size()) + " speeds for " +
                                std::to_string(layout.propellers.size()) + " propellers");
}

}  // namespace

Wrench propeller_wrench(const Layout& layout, const PropellerLaw& law,
                        const PropellerSpeeds& omega_radps) {
  require_one_per_rotor("propeller_wrench", layout, omega_radps);
  Wrench w;
  const Eigen::Vector3d up = Eigen::Vector3d::Unit(kYawAxis);
  for (std::size_t i = 0; i < layout.propellers.size(); ++i) {
    const Propeller& p = layout.propellers[i];
    const Eigen::Vector3d f = thrust(law, omega_radps[i]) * up;
    w.force_N += f;
    w.torque_Nm += p.position_m.cross(f);
    w.torque_Nm += yaw_reaction_sign(p.spin) * drag_torque(law, omega_radps[i]) * up;
  }
  return w;
}

Eigen::Vector3d rotor_acceleration_torque(const Layout& layout, double rotor_inertia_kgm2,
                                          const PropellerSpeeds& omega_dot_radps2) {
  require_one_per_rotor("rotor_acceleration_torque", layout, omega_dot_radps2);
  double yaw = 0.0;
  for (std::size_t i = 0; i < layout.propellers.size(); ++i)
    yaw += yaw_reaction_sign(layout.propellers[i].spin) * rotor_inertia_kgm2 * omega_dot_radps2[i];
  return yaw * Eigen::Vector3d::Unit(kYawAxis);
}

Effectiveness wrench_effectiveness(const Layout& layout, const PropellerLaw& law, const PropellerSpeeds& omega_radps) {
  require_one_per_rotor("wrench_effectiveness", layout, omega_radps);
  Effectiveness e(4, layout.count());
  for (int i = 0; i < layout.count(); ++i) {
    const Propeller& p = layout.propellers[static_cast<std::size_t>(i)];
    const double w = omega_radps[static_cast<std::size_t>(i)];
    const double kt = thrust_slope(law, w);
    const double ka = torque_slope(law, w);
    e(static_cast<int>(WrenchRow::thrust), i) = kt;
    e(static_cast<int>(WrenchRow::roll), i) = -p.position_m.z() * kt;
    e(static_cast<int>(WrenchRow::yaw), i) = yaw_reaction_sign(p.spin) * ka;
    e(static_cast<int>(WrenchRow::pitch), i) = p.position_m.x() * kt;
  }
  return e;
}

}  // namespace evtol::control
