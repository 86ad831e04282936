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
using MixingTable = Eigen::Matrix<double, 8, 4>;

// throttle: +1 everywhere; aileron: +1 where thrust rolls positive (port, z < 0);
// rudder: +1 where the reaction torque yaws positive (clockwise); elevator: +1 where thrust
// pitches positive (front, x > 0). Validates the layout (validate_layout).
MixingTable mixing_table(const Layout& layout);

}  // namespace evtol::control
