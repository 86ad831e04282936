#pragma once
// Force and torque that the propellers put on the body (body frame, about the centre of
// mass) under the propeller law: thrust A w^2 along +y at each rotor, its moment r x F, and
// each rotor's reaction torque about y with the sign of its spin (conventions.hpp). Used by
// the tests to check the mixing signs, and by the app's propeller-law aerodynamic model.

#include <vector>

#include <Eigen/Core>

#include "control/layout.hpp"
#include "control/propeller_law.hpp"

namespace evtol::control {

using PropellerSpeeds = std::vector<double>;  // rad/s, one per propeller, index 0 = propeller 1

struct Wrench {
  Eigen::Vector3d force_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d torque_Nm = Eigen::Vector3d::Zero();
};

// Steady wrench of the propeller law at the given speeds (w >= 0). The functions here throw
// std::invalid_argument unless there is one speed per propeller.
Wrench propeller_wrench(const Layout& layout, const PropellerLaw& law,
                        const PropellerSpeeds& omega_radps);

// Yaw torque on the body from accelerating rotors of inertia J (each about its own axis):
// the motor torque that spins a rotor up reacts on the body in the same sense as the rotor's
// drag-torque reaction, i.e. sign(spin) * J * dw/dt about +y.
Eigen::Vector3d rotor_acceleration_torque(const Layout& layout, double rotor_inertia_kgm2,
                                          const PropellerSpeeds& omega_dot_radps2);

// Rows of the linearised effectiveness, in Channel order.
enum class WrenchRow { thrust = 0, roll = 1, yaw = 2, pitch = 3 };

// d(thrust_y, torque_x, torque_y, torque_z)/d(w_i) at the speeds w: the Jacobian of
// propeller_wrench's lifting components. Column i = propeller i+1.
using Effectiveness = Eigen::Matrix<double, 4, Eigen::Dynamic>;
Effectiveness wrench_effectiveness(const Layout& layout, const PropellerLaw& law, const PropellerSpeeds& omega_radps);

}  // namespace evtol::control
