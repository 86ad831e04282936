#pragma once
// The grid of the standalone propeller test (`evtol propcal`, the paper's Eqs. 15-16): the
// aircraft grid's first propeller domain, prop1, made as in the eleven-domain grid (the same
// cylinder, blades, hub of its pair and mesh sizes, in the same place), inside a far-field
// cylinder about its rotor axis that is large enough for the wake. Two MSH 4.1 files, metres,
// world frame of the layout:
//   DIR/farfield.msh   far_field, interface_prop, hub (the part of the pair's hub outside prop1)
//   DIR/prop.msh       interface_parent, hub, blades
#include <filesystem>

#include "grid/aircraft_grid.hpp"
#include "grid/grid_layout.hpp"
#include "grid/grid_params.hpp"

namespace evtol::grid {

// The far-field cylinder in rotor radii R: its radius, and how far its ends lie above and below
// the rotor plane (the wake goes down).
struct FarFieldShape {
  double radius_R = 5.0;
  double above_R = 3.0;
  double below_R = 8.0;
};

// The far-field cylinder about propeller 1's axis; throws GridError when it does not hold the
// propeller cylinder and its pair's hub with `min_gap_m` to spare.
[[nodiscard]] CylinderShape far_field_cylinder(const GridLayout& layout, const FarFieldShape& shape, double min_gap_m);

struct PropellerGridBuild {
  CylinderShape far_field, prop;
  DomainFile far_field_file, prop_file;  // names "farfield" and "prop"
  double geometry_seconds = 0.0, mesh_seconds = 0.0, write_seconds = 0.0;
};

// Builds, meshes and writes the two domains into `dir` (created if missing). Throws GridError.
PropellerGridBuild build_propeller_grid(const GridLayout& layout, const MeshSizes& sizes, const FarFieldShape& shape,
                                        double min_gap_m, const std::filesystem::path& dir,
                                        const GridBuildOptions& options = {});

}  // namespace evtol::grid
