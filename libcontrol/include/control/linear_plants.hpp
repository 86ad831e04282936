#pragma once
// The linear SISO models of the paper's Eqs. 9-14, linearised at hover: after the mixing each
// channel is an integrator from its handling value to its rate,
//   dy/dt = gain * u + feedthrough * du/dt.
// The feedthrough carries the rotors' inertia on yaw: speeding rotors up reacts on the body at
// once (rotor_acceleration_torque); the other channels have none.

#include <Eigen/Core>

#include "control/handling.hpp"
#include "control/layout.hpp"
#include "control/propeller_law.hpp"

namespace evtol::control {

struct SisoPlant {
  double gain;                // [rate unit / s] per rad/s of handling
  double feedthrough = 0.0;   // [rate unit] per rad/s of handling
};

// Channel order: climb (throttle), roll (aileron), yaw (rudder), pitch (elevator).
struct ChannelPlants {
  SisoPlant climb, roll, yaw, pitch;
};

// The plant a handling channel drives: throttle -> climb, aileron -> roll, rudder -> yaw,
// elevator -> pitch.
inline const SisoPlant& plant_of(const ChannelPlants& p, Channel ch) {
  switch (ch) {
    case Channel::throttle: return p.climb;
    case Channel::aileron: return p.roll;
    case Channel::rudder: return p.yaw;
    case Channel::elevator: return p.pitch;
  }
  return p.climb;
}

struct AirframeLinearisation {
  double mass_kg;
  Eigen::Vector3d inertia_diag_kgm2;  // Ixx (roll), Iyy (yaw), Izz (pitch)
  double g;
  double rotor_inertia_kgm2 = 0.0;    // per rotor, about its own axis
};

// At the hover of n propellers w0 = sqrt(m g / (n A)), with K_T = 2 A w0, K_A = 2 B w0 and the
// mixing entries m_i of mixing.hpp (+-1 for the paper's eight):
//   climb  gain n K_T / m          (the throttle moves all rotors),
//   roll   gain sum(-z_i m_i) K_T / Ixx, pitch gain sum(x_i m_i) K_T / Izz (the moment arms),
//   yaw    gain n K_A / Iyy, feedthrough n J / Iyy.
// Computed as (effectiveness at hover) x (mixing column) / inertia, so the numbers follow the
// layout rather than a formula. Throws std::invalid_argument for non-positive mass/inertia/g.
ChannelPlants linear_plants(const Layout& layout, const PropellerLaw& law,
                            const AirframeLinearisation& airframe);

}  // namespace evtol::control
