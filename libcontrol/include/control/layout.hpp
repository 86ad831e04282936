#pragma once
// Where the eight propellers sit and how they turn, in the body frame (conventions.hpp).

#include <array>

#include <Eigen/Core>

#include "control/conventions.hpp"

namespace evtol::control {

struct Propeller {
  Eigen::Vector3d position_m;  // body frame, from the centre of mass
  Spin spin;                   // seen from above
};

struct Layout {
  std::array<Propeller, 8> propellers;  // index 0 = propeller 1
};

// The SD-03-like arrangement: four coaxial pairs on the corners of a rectangle.
struct CoaxialLayoutParams {
  double half_length_x_m;    // front rotors at +x, rear at -x
  double half_width_z_m;     // starboard rotors at +z, port at -z
  double mid_height_y_m;     // height of the pair's midpoint above the centre of mass
  double coaxial_spacing_m;  // vertical distance between the upper and lower rotor of a pair
};

// Builds the layout from kPropellerTable (the docs/design.md numbering) and validates it.
// Throws std::invalid_argument for non-positive or non-finite dimensions.
Layout coaxial_quad_layout(const CoaxialLayoutParams& params);

// Checks that a layout can be mixed with Table 4's scheme: every propeller off the roll and
// pitch axes (so its front/rear and side are defined) and as many clockwise as
// counter-clockwise rotors. Throws std::invalid_argument naming the offending propeller.
void validate_layout(const Layout& layout);

}  // namespace evtol::control
