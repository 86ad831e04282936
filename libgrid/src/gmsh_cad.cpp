#include "grid/gmsh_cad.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>

#include "flight/message_text.hpp"
#include "common/clock.hpp"

namespace evtol::grid::cad {

namespace occ = gmsh::model::occ;
using flight::text;

std::string gmsh_last_error() {
  std::string error;
  try {
    gmsh::logger::getLastError(error);
  } catch (...) {
  }
  return error.empty() ? "no message" : error;
}

int add_cylinder(const Eigen::Vector3d& base, const Eigen::Vector3d& top, double radius) {
  const Eigen::Vector3d d = top - base;
  return occ::addCylinder(base.x(), base.y(), base.z(), d.x(), d.y(), d.z(), radius);
}

int add_cylinder(const CylinderShape& c) {
  return add_cylinder(c.centre - 0.5 * c.height * c.axis, c.centre + 0.5 * c.height * c.axis, c.radius);
}

int the_volume(const DimTags& out, const std::string& what) {
  int tag = -1, count = 0;
  for (const auto& [dim, t] : out) {
    if (dim == 3) {
      tag = t;
      ++count;
    }
  }
  if (count != 1) throw GridError(text(what, ": the CAD operation gave ", count, " volumes, expected one"));
  return tag;
}

// A blade: its sections placed by the section frames and lofted into a solid. Each section is a
// rounded flat plate (a stadium: flat sides, semicircular leading and trailing edges of radius
// t c / 2), drawn in the section's own plane (x along the chord, y across it) and moved into place.
// An elliptical section's edge radius would be t^2 c / 2 (0.9 mm here): gmsh 4.8 meshes the loft of
// such a section only with edge cells near that size, far too many for the tiny and coarse grids.
int add_section_wire(const BladeSection& s) {
  const double a = s.semi_chord_m, b = s.semi_thickness_m, x0 = a - b;
  const int upper_le = occ::addPoint(x0, b, 0.0), upper_te = occ::addPoint(-x0, b, 0.0);
  const int lower_te = occ::addPoint(-x0, -b, 0.0), lower_le = occ::addPoint(x0, -b, 0.0);
  const int te = occ::addPoint(-a, 0.0, 0.0), le = occ::addPoint(a, 0.0, 0.0);
  const int centre_le = occ::addPoint(x0, 0.0, 0.0), centre_te = occ::addPoint(-x0, 0.0, 0.0);
  // Each semicircle as two quarter arcs: an arc through its centre's diameter is not defined.
  const std::vector<int> curves{occ::addLine(upper_le, upper_te),        occ::addCircleArc(upper_te, centre_te, te),
                                occ::addCircleArc(te, centre_te, lower_te), occ::addLine(lower_te, lower_le),
                                occ::addCircleArc(lower_le, centre_le, le), occ::addCircleArc(le, centre_le, upper_le)};
  occ::remove({{0, centre_le}, {0, centre_te}});
  DimTags dim_tags;
  for (const int c : curves) dim_tags.push_back({1, c});
  // Local x (the chord) to the chord direction, y to the normal, z to the span, then to the centre.
  occ::affineTransform(dim_tags, {s.chord_dir.x(), s.normal.x(), s.span_dir.x(), s.centre.x(),  //
                                  s.chord_dir.y(), s.normal.y(), s.span_dir.y(), s.centre.y(),  //
                                  s.chord_dir.z(), s.normal.z(), s.span_dir.z(), s.centre.z()});
  return occ::addWire(curves);
}

int add_blade(const Blade& blade) {
  std::vector<int> wires;
  for (const BladeSection& s : blade.sections) wires.push_back(add_section_wire(s));
  DimTags out;
  occ::addThruSections(wires, out, -1, true, false);
  return the_volume(out, "blade loft");
}

// Distance of p from the side or an end cap of a finite cylinder (infinite where it is off both).
double on_cylinder(const Eigen::Vector3d& centre, const Eigen::Vector3d& axis, double radius, double height,
                   const Eigen::Vector3d& p, double tol, bool with_caps) {
  const Eigen::Vector3d d = p - centre;
  const double zeta = d.dot(axis), rho = (d - zeta * axis).norm();
  double best = std::numeric_limits<double>::infinity();
  if (std::abs(zeta) <= 0.5 * height + tol) best = std::abs(rho - radius);
  if (with_caps && rho <= radius + tol) best = std::min(best, std::abs(std::abs(zeta) - 0.5 * height));
  return best;
}

double on_cylinder(const CylinderShape& c, const Eigen::Vector3d& p, double tol) {
  return on_cylinder(c.centre, c.axis, c.radius, c.height, p, tol);
}

// A point inside face `tag`: the parametric grid point nearest the middle of its bounds that the
// face's trimming keeps.
Eigen::Vector3d interior_point(int tag) {
  std::vector<double> lo, hi;
  gmsh::model::getParametrizationBounds(2, tag, lo, hi);
  for (const int n : {1, 3, 7, 15, 31}) {
    std::vector<std::pair<double, std::array<double, 2>>> uv;
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        const double fu = (i + 0.5) / n, fv = (j + 0.5) / n;
        uv.push_back({std::hypot(fu - 0.5, fv - 0.5), {lo[0] + fu * (hi[0] - lo[0]), lo[1] + fv * (hi[1] - lo[1])}});
      }
    }
    std::sort(uv.begin(), uv.end());
    for (const auto& [dist, q] : uv) {
      const std::vector<double> param{q[0], q[1]};
      if (gmsh::model::isInside(2, tag, param) > 0) {
        std::vector<double> xyz;
        gmsh::model::getValue(2, tag, param, xyz);
        return {xyz[0], xyz[1], xyz[2]};
      }
    }
  }
  throw GridError(text("surface ", tag, ": found no point inside it to tell which boundary it is"));
}

std::vector<int> add_bounds(BoundingDomains& map, int domain, int volume) {
  const auto bound = [&](int dim, int entity) {
    auto& list = map[{dim, entity}];
    if (std::find(list.begin(), list.end(), domain) == list.end()) list.push_back(domain);
  };
  bound(3, volume);
  DimTags faces;
  gmsh::model::getBoundary({{3, volume}}, faces, false, false, false);
  std::vector<int> surfaces;
  for (const auto& [dim, f] : faces) {
    const int tag = std::abs(f);
    surfaces.push_back(tag);
    bound(2, tag);
    // Its curves and their end points bound the domain too (getBoundary's recursive form would
    // give the points only).
    DimTags curves;
    gmsh::model::getBoundary({{2, tag}}, curves, false, false, false);
    for (const auto& [cd, c] : curves) {
      bound(1, std::abs(c));
      DimTags points;
      gmsh::model::getBoundary({{1, std::abs(c)}}, points, false, false, false);
      for (const auto& [pd, pt] : points) bound(0, std::abs(pt));
    }
  }
  return surfaces;
}

void generate_mesh(const BoundingDomains& domains_of, const DomainSize& size, double fallback, int threads,
                   int optimize_passes, const std::function<void(const std::string&)>& say) {
  const auto t0 = std::chrono::steady_clock::now();
  gmsh::option::setNumber("General.NumThreads", std::max(1, threads));
  gmsh::option::setNumber("Mesh.MeshSizeExtendFromBoundary", 0);
  gmsh::option::setNumber("Mesh.MeshSizeFromPoints", 0);
  gmsh::option::setNumber("Mesh.MeshSizeFromCurvature", 0);
  gmsh::option::setNumber("Mesh.Algorithm", 6);    // Frontal-Delaunay surfaces
  gmsh::option::setNumber("Mesh.Algorithm3D", 1);  // Delaunay volumes
  gmsh::option::setNumber("Mesh.Optimize", optimize_passes > 0 ? 1 : 0);
  gmsh::option::setNumber("Mesh.ElementOrder", 1);
  // The curves' point spacing integrates 1 / size along them; the size field is piecewise
  // smooth, and gmsh's default precision (1e-9) would evaluate it tens of millions of times.
  gmsh::option::setNumber("Mesh.LcIntegrationPrecision", 1e-3);
  gmsh::model::mesh::setSizeCallback([&](int dim, int tag, double x, double y, double z) {
    const auto it = domains_of.find({dim, tag});
    return it == domains_of.end() ? fallback : size(it->second, Eigen::Vector3d(x, y, z));
  });
  say("meshing the surfaces");
  gmsh::model::mesh::generate(2);
  say(text("meshing the volumes (surfaces took ", seconds_since(t0), " s)"));
  gmsh::model::mesh::generate(3);
}

NodeCoordinates node_coordinates() {
  std::vector<std::size_t> node_tags;
  std::vector<double> xyz, param;
  gmsh::model::mesh::getNodes(node_tags, xyz, param, -1, -1, false, false);
  NodeCoordinates coords;
  coords.reserve(node_tags.size());
  for (std::size_t i = 0; i < node_tags.size(); ++i) coords[node_tags[i]] = {xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]};
  return coords;
}

Written write_domain(const std::string& name, const DomainModel& d, const std::filesystem::path& file,
                       const NodeCoordinates& coords) {
  std::vector<std::size_t> tet_tags, tet_nodes;
  gmsh::model::mesh::getElementsByType(4, tet_tags, tet_nodes, d.volume);
  std::vector<int> types;
  std::vector<std::vector<std::size_t>> etags, enodes;
  gmsh::model::mesh::getElements(types, etags, enodes, 3, d.volume);
  for (const int type : types) {
    if (type != 4) throw GridError(text(name, ": gmsh made volume elements of type ", type, ", not only tetrahedra"));
  }
  if (tet_tags.empty()) throw GridError(name + ": gmsh made no tetrahedra");
  std::map<std::string, std::vector<std::size_t>> triangles;
  for (const auto& [tag, faces] : d.faces_by_tag) {
    for (const int f : faces) {
      std::vector<std::size_t> tt, tn;
      gmsh::model::mesh::getElementsByType(2, tt, tn, f);
      if (tt.empty()) throw GridError(text(name, ": surface ", f, " (", tag, ") has no triangles"));
      triangles[tag].insert(triangles[tag].end(), tn.begin(), tn.end());
    }
  }
  std::vector<std::size_t> used(tet_nodes);
  std::sort(used.begin(), used.end());
  used.erase(std::unique(used.begin(), used.end()), used.end());
  std::vector<double> xyz;
  xyz.reserve(3 * used.size());
  for (const std::size_t n : used) {
    const auto& c = coords.at(n);
    xyz.insert(xyz.end(), c.begin(), c.end());
  }

  gmsh::model::add(name);
  gmsh::model::addDiscreteEntity(3, 1);
  gmsh::model::mesh::addNodes(3, 1, used, xyz);
  gmsh::model::mesh::addElementsByType(1, 4, {}, tet_nodes);
  gmsh::model::addPhysicalGroup(3, {1}, 1);
  gmsh::model::setPhysicalName(3, 1, name);
  int surface = 0;
  for (const auto& [tag, nodes] : triangles) {
    ++surface;
    gmsh::model::addDiscreteEntity(2, surface);
    gmsh::model::mesh::addElementsByType(surface, 2, {}, nodes);
    gmsh::model::addPhysicalGroup(2, {surface}, surface);
    gmsh::model::setPhysicalName(2, surface, tag);
  }
  gmsh::option::setNumber("Mesh.MshFileVersion", 4.1);
  gmsh::option::setNumber("Mesh.Binary", 1);
  gmsh::option::setNumber("Mesh.SaveAll", 0);
  gmsh::write(file.string());
  gmsh::model::remove();
  return {static_cast<long long>(tet_tags.size()), static_cast<long long>(used.size())};
}

DomainFile write_domain_file(const std::string& name, const DomainModel& d, const std::filesystem::path& dir,
                             const NodeCoordinates& coords, const std::string& model) {
  DomainFile f;
  f.name = name;
  f.file = dir / (name + ".msh");
  for (const auto& [tag, faces] : d.faces_by_tag) f.tags.push_back(tag);
  const Written w = write_domain(name, d, f.file, coords);
  f.cells = w.cells;
  f.nodes = w.nodes;
  gmsh::model::setCurrent(model);
  return f;
}

}  // namespace evtol::grid::cad
