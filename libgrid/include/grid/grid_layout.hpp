#pragma once
// The eleven domains as shapes in the world frame at the start pose, and the placement of the
// middle domain that the flight uses to move the aircraft vertically (paper Fig. 3). Pure
// geometry (Eigen only): the gmsh model (aircraft_grid.hpp) and the tests are built from it.
//
// World frame: x forward, y up, z to starboard, metres, ground plane y = 0; the aircraft stands
// above x = z = 0 with its lowest point start_clearance above the ground. Geometry coordinates
// (AircraftGeometry) map to the world by a vertical translation (geometry_to_world).
//
//   outer   sphere (radius 15 L) about the middle domain's centre, cut by the ground;
//   middle  cylinder (radius 5 L) with its axis along world z at middle_axis_height;
//   body    sphere (radius L), centred straight above the aircraft's centre of mass, at distance r
//           from the middle axis and angle phi0 from the lowest point of the circle it moves on;
//   prop k  the aircraft's propeller cylinders (radius 0.2 L), about the rotor axes (world y).
//
// Why the body sphere's centre is not the centre of mass: the paper starts at 2.8 m ground
// clearance, and a sphere of radius L = 4 m about the centre of mass (0.7 m above the aircraft's
// lowest point) would reach below the ground. With the centre straight above the centre of mass,
// yaw about the vertical through the centre of mass is a rotation of the sphere about its own
// vertical axis; the small roll and pitch move its centre, which the middle domain's rotation and
// the grid's horizontal shift take up.
#include <array>
#include <string>

#include <Eigen/Core>

#include "flight/aircraft_geometry.hpp"
#include "grid/grid_params.hpp"

namespace evtol::grid {

// The grid has the paper's eight rotors, four coaxial pairs (a layout with another count flies
// in model mode only).
inline constexpr std::size_t kPropellers = 8;

struct SphereShape {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double radius = 0.0;
};

struct CylinderShape {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // mid-point of the axis
  Eigen::Vector3d axis = Eigen::Vector3d::UnitY();   // unit
  double radius = 0.0;
  double height = 0.0;
};

// The middle domain's placement, for the flight (and the report's `placement` object).
struct Placement {
  double middle_axis_height_m = 0.0;
  double offset_m = 0.0;                    // r: body centre to middle axis
  double start_angle_rad = 0.0;             // phi0, from the lowest point of the circle, towards +x
  double start_clearance_m = 0.0;           // ground to the aircraft's lowest point
  double body_centre_above_com_m = 0.0;     // body sphere centre above the centre of mass
  double max_climb_m = 0.0;                 // r (1 + cos phi0): turning to the top of the circle
  double required_climb_m = 0.0;
  double angle_at_required_climb_rad = 0.0;  // phi where the required climb is reached
  double horizontal_shift_at_required_climb_m = 0.0;  // r (sin phi - sin phi0) the whole grid moves back
  double sink_margin_m = 0.0;               // r (1 - cos phi0): how far below its start the body can go
  // Largest turn rate of the middle domain on the way to the required climb, climbing from rest
  // with at most the given acceleration and speed: min(v_max, sqrt(2 a dy)) / (r sin phi). Finite
  // even for phi0 = 0 (then below sqrt(a / r) / cos(phi / 2)); at a constant speed v from phi0 it
  // would be v / (r sin phi0).
  double max_turn_rate_radps = 0.0;
  double turn_rate_at_start_full_speed_radps = 0.0;  // v_max / (r sin phi0)
  double ground_gap_m = 0.0;                // middle domain's lowest point to the ground
  double body_to_middle_gap_m = 0.0;        // body sphere to the middle cylinder's wall or ends
  double aircraft_to_body_gap_m = 0.0;      // propeller cylinders and fuselage to the body sphere
  double middle_to_outer_gap_m = 0.0;       // middle cylinder's rim to the outer sphere
};

// How fast the flight may climb: for the turn-rate bound.
struct ClimbLimits {
  double max_speed_mps = 15.0 / 3.6;  // Eq. 6 cap
  double max_accel_mps2 = 15.0;       // upward, at the propellers' top speed
};

struct GridLayout {
  flight::AircraftGeometry geometry;
  double length_scale_m = 4.0;
  Eigen::Vector3d geometry_to_world = Eigen::Vector3d::Zero();  // world = geometry + this
  Eigen::Vector3d centre_of_mass = Eigen::Vector3d::Zero();     // world
  SphereShape outer;  // cut by the ground y = 0
  CylinderShape middle;
  SphereShape body;
  std::array<CylinderShape, kPropellers> props{};  // index k holds propeller k + 1
  Placement placement;
};

// The eleven domains in a fixed order: outer, middle, body, prop1 .. prop8.
inline constexpr int kDomainCount = 3 + kPropellers;
inline constexpr int kOuter = 0, kMiddle = 1, kBody = 2, kFirstProp = 3;
[[nodiscard]] std::string domain_name(int domain);    // "outer", "middle", "body", "prop1" ...
[[nodiscard]] int parent_of(int domain);              // -1 for the outer domain

// The hub of propeller k + 1's coaxial pair (k = 0 .. 7; both rotors of a pair share it): a
// cylinder about the rotor axis, centred between the pair's rotor planes, crossing an end cap of
// each of the pair's propeller cylinders.
[[nodiscard]] CylinderShape pair_hub(const GridLayout& layout, int k);

// Places the domains. `centre_of_mass_y` is the aircraft's centre of mass height in geometry
// coordinates (from flight::mass_model); start_clearance_m the flight case's. Validates the
// aircraft (flight::validate) and throws flight::GeometryError naming the parameter(s) and the
// reason when a domain does not fit: the body sphere reaching below the ground, the aircraft not
// inside its body sphere with min_gap to spare, the body sphere not inside the middle cylinder,
// the middle cylinder closer than min_ground_gap to the ground or not inside the outer sphere, a
// start angle outside (0, 90) deg, or a middle domain that cannot lift the body by required_climb.
[[nodiscard]] GridLayout make_grid_layout(const flight::AircraftGeometry& geometry, double centre_of_mass_y,
                                          double start_clearance_m, const GridParams& params,
                                          const ClimbLimits& limits = {});

}  // namespace evtol::grid
