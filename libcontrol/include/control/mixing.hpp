#pragma once
// The mixing of Table 4: which propellers a positive handling value speeds up (+1) or slows
// down (-1). Derived from a layout's geometry and spins, so that a positive value on each
// channel raises its own rate in the conventions of conventions.hpp.

#include <Eigen/Core>

#include "control/handling.hpp"
#include "control/layout.hpp"

namespace evtol::control {

// Row i = propeller i+1, columns in Channel order; omega = M * (throttle, aileron, rudder,
// elevator).
using MixingTable = Eigen::Matrix<double, Eigen::Dynamic, 4>;

// throttle: +1 everywhere; rudder: +1 where the reaction torque yaws positive (clockwise), -1
// otherwise; aileron and elevator: the rotor's roll arm (-z) and pitch arm (x) over the largest
// of the layout, so that a positive value rolls and pitches positive and the rotors farthest
// out get +-1. Arms within kEqualArmTolerance of the largest count as equal to it and those
// within it of zero as zero: a symmetric layout, the paper's eight included, gets Table 4's
// exact +-1 (and a hexacopter's rotors on an axis a 0) whatever the round-off of its centre of
// mass. Validates the layout (validate_layout).
inline constexpr double kEqualArmTolerance = 1e-9;  // relative to the largest arm

MixingTable mixing_table(const Layout& layout);

}  // namespace evtol::control
