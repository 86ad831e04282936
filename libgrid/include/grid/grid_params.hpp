#pragma once
// What the eleven-domain grid of the paper (Sec. 3.1, Table 2, Fig. 3) is made of: the domain
// sizes (multiples of L), the placement of the middle domain that moves the aircraft vertically,
// and the mesh sizes of a resolution preset. Plain data; grid_layout.hpp turns it into shapes.
#include <string>

namespace evtol::grid {

// Propeller domains with resolved blades (and hub), or empty air for actuator disks (the hub kept,
// so that the interfaces are the same in both forms).
enum class AeroMode { blades, disk };

enum class Preset { tiny, coarse, paper };

[[nodiscard]] std::string to_string(AeroMode mode);
[[nodiscard]] std::string to_string(Preset preset);

// The case's [grid] table. Radii and lengths of the domains in units of L (paper: L = 4 m); the
// propeller cylinders' size is the aircraft's (aircraft.layout.propeller_cylinder_*).
struct GridParams {
  double length_scale_m = 4.0;   // L
  double outer_radius_L = 15.0;  // Table 2: sphere 15 L, cut by the ground
  double middle_radius_L = 5.0;  // Table 2: cylinder 5 L, horizontal axis (world z)
  double middle_length_L = 2.5;  // along its axis; holds the body sphere with room on both sides
  double body_radius_L = 1.0;    // Table 2: sphere L

  // The middle domain's placement (world frame, ground y = 0, aircraft above x = z = 0): its axis
  // height, the distance r of the body sphere's centre from the axis and the start angle phi0 of
  // that centre measured from the lowest point of its circle, towards +x. Turning the middle domain
  // by dphi lifts the body by r (cos phi0 - cos(phi0 + dphi)).
  double middle_axis_height_m = 21.0;
  double middle_offset_m = 15.5;
  double start_angle_deg = 10.0;

  double required_climb_m = 18.0;  // the climb the middle domain must provide (paper: up to 18 m)
  // Smallest distance kept between a domain and what it holds or what holds it, and between the
  // aircraft (its propeller cylinders) and the body sphere: room for a few cells of the mesh.
  double min_gap_m = 0.5;
  // Smallest distance between the middle domain and the ground: outer cells must fit under it.
  double min_ground_gap_m = 1.0;
};

// Mesh sizes of one preset, in metres. Each feature (a surface, a line, the blade edges) asks for
// its own size at the feature, growing by `growth` times the distance from it (the growth of the
// domain the feature belongs to); each domain caps the size at its `max`. Across the narrow gaps
// (middle domain to ground, body sphere to middle wall) the size is at most gap / cells_across_gap.
struct MeshSizes {
  // outer domain
  double outer_max = 0.0, ground = 0.0, outer_growth = 0.0;
  // middle domain; its outer surface (the interface with the outer domain)
  double middle_max = 0.0, middle_interface = 0.0, middle_growth = 0.0;
  // body domain; its sphere (the interface with the middle domain) and the aircraft's walls
  double body_max = 0.0, body_interface = 0.0, fuselage = 0.0, arms = 0.0, hubs = 0.0, body_growth = 0.0;
  // propeller domains: their cylinders (the interface with the body), blade surfaces and edges
  double prop_max = 0.0, prop_interface = 0.0, blade = 0.0, blade_edge = 0.0, prop_growth = 0.0;
  int cells_across_gap = 3;
  int optimize_passes = 1;  // gmsh's tetrahedral optimisation (Mesh.Optimize)
};

}  // namespace evtol::grid
