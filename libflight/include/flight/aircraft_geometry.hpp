#pragma once
// The SD-03-like aircraft as solid geometry (paper Sec. 3.1, Table 1): a closed surface model of
// fuselage, arms and hubs, the mass properties at constant density that librigid computes from
// it, and the propeller layout relative to the centre of mass.
//
// Geometry coordinates (docs/design.md "Units and frames"): x forward, y up, z to starboard, metres.
// Propeller k = 1..8 sits at (±pair_half_x, pair_mid_y ± coaxial_spacing/2, ±pair_half_z) with the
// signs of evtol::control::kPropellerTable (front x > 0, port z < 0, upper = odd = +spacing/2).
//
// The surface is a union of separately closed parts (evtol::rigid::merged): one ellipsoid, four hubs
// (vertical cylinders, bodies of revolution about the rotor axes) and four horizontal arms. The
// divergence theorem counts a region twice where parts overlap, so each arm ends flat just inside
// the fuselage wall and, at the hub, on the hub's wall itself; the volume that can still be
// counted twice is bounded from above (AircraftMassModel::overlap_volume_bound_m3). The blades
// are not part of the surface (they are rotor parameters, for the grid and the rotor inertia).
//
// The front-starboard arm and hub are built once and mirrored onto the other three corners, so
// the surface is mirror-symmetric about x = 0 and z = 0 exactly: the products of inertia I_xy,
// I_yz, I_xz and the x, z of the centre of mass vanish to round-off.

#include <stdexcept>

#include <Eigen/Core>

#include "control/layout.hpp"
#include "rigid/model.hpp"
#include "rigid/surface.hpp"

namespace evtol::flight {

// A smooth closed ellipsoid centred at (0, centre_y, 0), semi-axes along x, y, z.
struct FuselageParams {
  Eigen::Vector3d semi_axes_m{1.5, 0.7, 0.5};
  double centre_y_m = 0.0;
};

// Four horizontal round arms, from the fuselage wall to the hub of each coaxial pair; their axes
// lie at height centre_y, between the two propeller cylinders of each pair.
struct ArmParams {
  double radius_m = 0.05;
  double centre_y_m = 0.25;
};

// One rotor. The blade shape (chord, linear twist from root to tip, thickness) is checked against
// the propeller cylinder here and used by the grid; the surface model has no blades.
struct RotorParams {
  int blades = 3;
  double radius_m = 0.7;  // tip radius
  double chord_m = 0.12;
  double root_twist_deg = 20.0;  // blade pitch at the hub
  double tip_twist_deg = 8.0;
  double thickness_ratio = 0.12;  // section thickness / chord
  double hub_radius_m = 0.1;
  double blade_mass_kg = 1.0;  // for the rotor's own inertia only (the aircraft mass is given whole)
};

struct AircraftGeometry {
  FuselageParams fuselage;
  ArmParams arms;
  RotorParams rotor;
  double pair_half_x_m = 1.2;                 // coaxial pairs at x = +-pair_half_x (front/rear) ...
  double pair_half_z_m = 1.2;                 // ... and z = -+pair_half_z (port/starboard)
  double pair_mid_y_m = 0.25;                 // height of the middle between the two rotor planes of a pair
  double coaxial_spacing_m = 0.5;             // distance between the upper and lower rotor planes
  double propeller_cylinder_radius_m = 0.8;   // the 0.2L sliding cylinder of each rotor (L = 4 m)
  double propeller_cylinder_height_m = 0.3;   // each rotor's own cylinder, centred on its rotor plane
  Eigen::Vector3d envelope_m{4.0, 2.0, 4.0};  // Table 1 sizes (x, y, z)
  int resolution = 3;  // tessellation level 0..6: icosphere subdivisions, 8 * 2^level segments per circle
};

class GeometryError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// Throws GeometryError naming the parameter(s) and the reason when:
//   - a size is not finite and positive, a height not finite, the blade mass negative, blades < 2,
//     a twist outside [-60, 60] deg, a thickness ratio outside [0.01, 0.4], resolution outside 0..6;
//   - a rotor does not fit its propeller cylinder: tip radius, hub radius, the twisted blade's
//     height, or the hub (coaxial_spacing + 2 hub_radius tall) not ending inside the cylinders;
//   - the two cylinders of a pair overlap or touch (coaxial_spacing <= cylinder height), or
//     neighbouring pairs' cylinders do;
//   - the fuselage reaches into a propeller cylinder or a hub;
//   - an arm does not pass between its pair's cylinders, is not thinner than the hub, misses the
//     fuselage, has no length or would meet its mirror image;
//   - the aircraft with its rotor disks (blade height included) exceeds the envelope.
void validate(const AircraftGeometry& geometry);

// The closed, outward surface model: fuselage, arms, hubs (no blades). Validates first.
evtol::rigid::Surface aircraft_surface(const AircraftGeometry& geometry);

// The fuselage part alone (the scaled icosphere), e.g. to compare with the smooth ellipsoid.
// Validates first.
evtol::rigid::Surface fuselage_surface(const AircraftGeometry& geometry);

// Centre of propeller `number` (1..8, kPropellerTable numbering) in geometry coordinates.
// Throws std::invalid_argument for a number outside 1..8.
Eigen::Vector3d propeller_centre_m(const AircraftGeometry& geometry, int number);

// ---- Shared with the grid generator (apps/evtol/grid), so that the surface model, the mass model
// and the grid are built from one description. None of these validates.

// Half the vertical extent of a blade section (chord c, thickness t c) pitched by the larger twist:
// c (sin θ + t cos θ) / 2.
double blade_half_height_m(const RotorParams& rotor);

// Half the height of a coaxial pair's hub: it reaches hub_radius beyond each rotor plane.
double hub_half_height_m(const AircraftGeometry& geometry);

// The front-starboard arm's axis: from the point where it meets the fuselage wall (at arm height,
// the wall point closest to the hub axis) to the hub axis. The other three are its mirror images
// in x = 0 and z = 0.
struct ArmAxis {
  Eigen::Vector3d wall_point_m;
  Eigen::Vector3d hub_point_m;
};
ArmAxis front_starboard_arm_axis(const AircraftGeometry& geometry);

// The height of the aircraft's lowest point: the smooth fuselage, the hubs and the blades (pitched
// sections of the lower rotors), in geometry coordinates.
double lowest_point_y_m(const AircraftGeometry& geometry);

struct AircraftMassModel {
  // Mass and full inertia tensor about the centre of mass; body axes = geometry axes.
  evtol::rigid::Model model;
  Eigen::Vector3d centre_of_mass_m;  // in geometry coordinates
  // The 8 rotor centres relative to the centre of mass; kPropellerTable numbering and spins.
  evtol::control::Layout layout;
  // One rotor about its axis, blades as uniform slender rods from the axis to the tip:
  // blades * blade_mass * radius^2 / 3. The blade mass is not added to the aircraft's: mass_kg is
  // the whole aircraft, spread at constant density over the surface model.
  double rotor_inertia_kgm2;
  double volume_m3;                // of the surface model
  double overlap_volume_bound_m3;  // upper bound of the volume the union of parts counts twice
  // From the centre of mass down to the surface's lowest point (the ground clearance reference).
  double bottom_below_centre_of_mass_m;
  // Bounding box of the surface and the rotor disks (blade height included), geometry coordinates.
  Eigen::Vector3d extent_min_m, extent_max_m;
};

// Validates, builds the surface and computes its mass properties at constant density scaled to
// mass_kg (std::invalid_argument unless finite and positive).
AircraftMassModel mass_model(const AircraftGeometry& geometry, double mass_kg);

}  // namespace evtol::flight
