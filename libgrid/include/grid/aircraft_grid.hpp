#pragma once
// Builds the eleven-domain grid with gmsh (C++ API, OpenCASCADE kernel, tetrahedra) and writes
// one MSH 4.1 file per domain: DIR/outer.msh, middle.msh, body.msh, prop1.msh .. prop8.msh, in
// metres, world frame at the start pose (grid_layout.hpp).
//
// The fluid of each domain is its shape minus what it holds (the child domains, the aircraft's
// solid parts); the eleven fluids are then fragmented together, so that both sides of every
// interface are the same surface and are meshed once: the two sides' triangles coincide at
// generation (the files are separate volume meshes all the same, with their own copy of the
// interface's nodes). Every boundary surface is tagged (2-D physical groups) by where it lies:
//   outer   ground, far_field, interface_middle
//   middle  interface_parent, interface_body
//   body    interface_parent, interface_prop1 .. interface_prop8, fuselage, arms, hubs
//   propK   interface_parent, hub, blades (blades mode)
// Each hub crosses one end cap of each of its pair's cylinders as a body of revolution about the
// rotor axis: the interface there is the cap minus the hub's section, which the rotor's rotation
// maps onto itself. Disk mode keeps the hubs (so the interfaces are the same in both forms) and
// leaves out the blades.
//
// The library prints nothing: progress goes to the caller's callback, gmsh's own messages only
// when asked for.
#include <array>
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "grid/grid_layout.hpp"
#include "grid/grid_params.hpp"

namespace evtol::grid {

// gmsh failed (a boolean operation, a mesh) or a surface could not be told apart.
class GridError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct GridBuildOptions {
  int threads = 1;                                     // gmsh's General.NumThreads
  bool gmsh_messages = false;                          // gmsh's own terminal output
  std::function<void(const std::string&)> progress;    // one line per step, may be empty
};

struct DomainFile {
  std::string name;
  std::filesystem::path file;     // as written
  std::vector<std::string> tags;  // the boundary tags it holds
  long long cells = 0;            // tetrahedra
  long long nodes = 0;
  double fluid_volume_m3 = 0.0;   // of the CAD volume
};

struct GridBuild {
  std::array<DomainFile, kDomainCount> domains;
  // The aircraft's solid volume (fuselage, arms, hubs and, in blades mode, blades) by the CAD
  // model: the body sphere less its fluid and less the eight propeller domains' fluids.
  double aircraft_volume_m3 = 0.0;
  double geometry_seconds = 0.0, mesh_seconds = 0.0, write_seconds = 0.0;
};

// Builds, meshes and writes the domains into `dir` (created if missing). Throws GridError.
GridBuild build_grid(const GridLayout& layout, const MeshSizes& sizes, AeroMode mode, const std::filesystem::path& dir,
                     const GridBuildOptions& options = {});

}  // namespace evtol::grid
