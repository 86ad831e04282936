#pragma once
// The four handling values (operation variables) of the paper's Sec. 3.4, in rad/s:
// throttle is the collective propeller speed (absolute), aileron, rudder and elevator are
// speed increments added to the propellers with Table 4's signs.

#include <cstddef>

#include <Eigen/Core>

namespace evtol::control {

// Order shared by Handling, MixingTable columns, ChannelPlants and ChannelGains.
enum class Channel { throttle, aileron, rudder, elevator };

inline constexpr std::size_t channel_index(Channel c) { return static_cast<std::size_t>(c); }

struct Handling {
  double throttle;  // collective speed [rad/s]
  double aileron;   // roll increment [rad/s]
  double rudder;    // yaw increment [rad/s]
  double elevator;  // pitch increment [rad/s]
};

// Handling as a vector in Channel order, and back.
inline Eigen::Vector4d as_vector(const Handling& h) {
  return Eigen::Vector4d(h.throttle, h.aileron, h.rudder, h.elevator);
}
inline Handling handling_from_vector(const Eigen::Vector4d& v) {
  return Handling{v(0), v(1), v(2), v(3)};
}

}  // namespace evtol::control
