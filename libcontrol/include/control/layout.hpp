#pragma once
// Where the propellers sit and how they turn, in the body frame (conventions.hpp): the paper's
// eight in four coaxial pairs, or any flat ring of an even number of rotors (a quadrotor, a
// hexacopter).

#include <vector>

#include <Eigen/Core>

#include "control/conventions.hpp"

namespace evtol::control {

struct Propeller {
  Eigen::Vector3d position_m;  // body frame, from the centre of mass
  Spin spin;                   // seen from above
};

struct Layout {
  std::vector<Propeller> propellers;  // index 0 = propeller 1
  [[nodiscard]] int count() const { return static_cast<int>(propellers.size()); }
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

// A flat multirotor: `rotors` rotors evenly spaced on a circle of radius_m about the vertical
// axis through the centre of mass, height_m above it, the first at first_azimuth_deg from +x
// towards +z, spins alternating from a clockwise first (so neighbours counter-rotate). A
// quadrotor in X is {4, r, h, 45}; a hexacopter with a rotor straight ahead is {6, r, h, 0}.
struct RingLayoutParams {
  int rotors = 4;
  double radius_m = 1.0;
  double height_m = 0.0;
  double first_azimuth_deg = 45.0;
};

// Throws std::invalid_argument for fewer than four or an odd number of rotors, a radius that
// is not positive and finite, or a non-finite height or azimuth.
Layout ring_layout(const RingLayoutParams& params);

// Checks that a layout can be mixed (mixing.hpp): at least four propellers at finite positions,
// rotors on both sides of the roll axis (z < 0 and z > 0) and of the pitch axis (x > 0 and
// x < 0), and as many clockwise as counter-clockwise rotors. Throws std::invalid_argument naming
// the offending propeller where there is one.
void validate_layout(const Layout& layout);

}  // namespace evtol::control
