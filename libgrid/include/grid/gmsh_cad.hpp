#pragma once
// The gmsh pieces that the grids share (the aircraft's eleven domains, the propeller test's two):
// OpenCASCADE shapes and blade lofts, a point inside a CAD surface, the entities that bound a
// volume, the mesher's options and one domain written as its own MSH 4.1 file. Every call runs
// inside an io::GmshSession; gmsh's own exceptions become GridErrors that say which step failed.
#include <gmsh.h>

#include <array>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "grid/aircraft_grid.hpp"
#include "grid/blade_geometry.hpp"
#include "grid/grid_layout.hpp"

namespace evtol::grid::cad {

using DimTags = gmsh::vectorpair;

[[nodiscard]] std::string gmsh_last_error();

// Runs a gmsh step, turning whatever gmsh throws into a GridError that says which step failed.
template <typename F>
auto gmsh_step(const std::string& what, F&& f) {
  try {
    return f();
  } catch (const GridError&) {
    throw;
  } catch (const std::exception& e) {
    throw GridError(what + ": " + e.what());
  } catch (...) {
    throw GridError(what + ": gmsh: " + gmsh_last_error());
  }
}

[[nodiscard]] int add_cylinder(const Eigen::Vector3d& base, const Eigen::Vector3d& top, double radius);
[[nodiscard]] int add_cylinder(const CylinderShape& c);
// The one volume among a boolean operation's results; GridError naming `what` otherwise.
[[nodiscard]] int the_volume(const DimTags& out, const std::string& what);
// A blade lofted through its sections (rounded flat plates), as one solid.
[[nodiscard]] int add_blade(const Blade& blade);

// Distance of p from the side or an end cap of a finite cylinder (infinite where it is off both).
[[nodiscard]] double on_cylinder(const Eigen::Vector3d& centre, const Eigen::Vector3d& axis, double radius,
                                 double height, const Eigen::Vector3d& p, double tol, bool with_caps = true);
[[nodiscard]] double on_cylinder(const CylinderShape& c, const Eigen::Vector3d& p, double tol);

// A point inside CAD surface `tag`.
[[nodiscard]] Eigen::Vector3d interior_point(int tag);

// The (dim, tag) entities that bound the domains: each volume, its surfaces, their curves and
// points, with the domains each one bounds (a surface between two domains bounds both).
using BoundingDomains = std::map<std::pair<int, int>, std::vector<int>>;
// Adds domain `domain` with CAD volume `volume` and returns its boundary surfaces.
std::vector<int> add_bounds(BoundingDomains& map, int domain, int volume);

// Meshes the surfaces and volumes (Frontal-Delaunay surfaces, Delaunay volumes) with the sizes
// that `size` gives at a point of an entity for the domains the entity bounds; `fallback` for an
// entity that bounds none (every one gmsh meshes should: the coarsest size keeps a mistake from
// hiding behind a fine one). `say` gets a line per stage.
using DomainSize = std::function<double(const std::vector<int>& domains, const Eigen::Vector3d& x)>;
void generate_mesh(const BoundingDomains& domains_of, const DomainSize& size, double fallback, int threads,
                   int optimize_passes, const std::function<void(const std::string&)>& say);

// A domain for writing: its volume and its tagged boundary surfaces.
struct DomainModel {
  int volume = -1;
  std::map<std::string, std::vector<int>> faces_by_tag;  // tag name -> CAD surfaces
};
struct Written {
  long long cells = 0, nodes = 0;
};
using NodeCoordinates = std::unordered_map<std::size_t, std::array<double, 3>>;
// All nodes of the current model's mesh by their tags.
[[nodiscard]] NodeCoordinates node_coordinates();
// Writes one domain as its own discrete gmsh model: its tetrahedra, the triangles of its tagged
// surfaces and the nodes they use, with the tags as 2-D physical groups. The current model is
// left as the discrete one's parent was: call gmsh::model::setCurrent after.
Written write_domain(const std::string& name, const DomainModel& d, const std::filesystem::path& file,
                     const NodeCoordinates& coords);
// Writes domain `name` as DIR/<name>.msh (write_domain), then makes `model` current again.
[[nodiscard]] DomainFile write_domain_file(const std::string& name, const DomainModel& d, const std::filesystem::path& dir,
                                           const NodeCoordinates& coords, const std::string& model);

}  // namespace evtol::grid::cad
