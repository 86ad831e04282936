#include "grid/aircraft_grid.hpp"
#include "flight/message_text.hpp"
#include "gmsh_session.hpp"

#include <gmsh.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include <Eigen/Geometry>
#include <limits>
#include <map>
#include <numbers>
#include <unordered_map>

#include "grid/blade_geometry.hpp"
#include "grid/mesh_size.hpp"

namespace evtol::grid {
namespace {

namespace occ = gmsh::model::occ;
using DimTags = gmsh::vectorpair;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

using flight::text;

std::string gmsh_last_error() {
  std::string error;
  try {
    gmsh::logger::getLastError(error);
  } catch (...) {
  }
  return error.empty() ? "no message" : error;
}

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

int add_cylinder(const Eigen::Vector3d& base, const Eigen::Vector3d& top, double radius) {
  const Eigen::Vector3d d = top - base;
  return occ::addCylinder(base.x(), base.y(), base.z(), d.x(), d.y(), d.z(), radius);
}

int add_cylinder(const CylinderShape& c) {
  return add_cylinder(c.centre - 0.5 * c.height * c.axis, c.centre + 0.5 * c.height * c.axis, c.radius);
}

int add_sphere(const SphereShape& s) {
  const int tag = occ::addSphere(s.centre.x(), s.centre.y(), s.centre.z(), s.radius);
  occ::rotate({{3, tag}}, s.centre.x(), s.centre.y(), s.centre.z(), 1.0, 0.0, 0.0, -0.5 * std::numbers::pi);
  return tag;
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

// ---- Which surface a boundary face lies on: the analytic shape its interior point fits.

double on_sphere(const SphereShape& s, const Eigen::Vector3d& p) { return std::abs((p - s.centre).norm() - s.radius); }

// Distance of p from the side or an end cap of a finite cylinder (infinite where it is off both).
double on_cylinder(const Eigen::Vector3d& centre, const Eigen::Vector3d& axis, double radius, double height,
                   const Eigen::Vector3d& p, double tol, bool with_caps = true) {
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

class FaceClassifier {
 public:
  FaceClassifier(const GridLayout& g, AeroMode mode) : g_(g), mode_(mode) {
    const flight::AircraftGeometry& a = g.geometry;
    hub_half_ = flight::hub_half_height_m(a);
    const flight::ArmAxis arm = flight::front_starboard_arm_axis(a);
    for (const double sx : {1.0, -1.0}) {
      for (const double sz : {1.0, -1.0}) {
        const Eigen::Vector3d m(sx, 1.0, sz);
        arms_.push_back({m.cwiseProduct(arm.wall_point_m) + g.geometry_to_world,
                         m.cwiseProduct(arm.hub_point_m) + g.geometry_to_world});
      }
    }
    fuselage_centre_ = Eigen::Vector3d(0.0, a.fuselage.centre_y_m, 0.0) + g.geometry_to_world;
  }

  // The tag of the boundary face of `domain` through p (a point inside the face).
  [[nodiscard]] std::string classify(int domain, const Eigen::Vector3d& p) const {
    std::vector<std::pair<double, std::string>> c;
    const double t = kTol;
    if (domain == kOuter) {
      c = {{std::abs(p.y()), "ground"}, {on_sphere(g_.outer, p), "far_field"},
           {on_cylinder(g_.middle, p, t), "interface_middle"}};
    } else if (domain == kMiddle) {
      c = {{on_cylinder(g_.middle, p, t), "interface_parent"}, {on_sphere(g_.body, p), "interface_body"}};
    } else if (domain == kBody) {
      c = {{on_sphere(g_.body, p), "interface_parent"}, {on_fuselage(p), "fuselage"}};
      for (int k = 0; k < 8; ++k) c.emplace_back(on_cylinder(g_.props[static_cast<std::size_t>(k)], p, t), "interface_prop" + std::to_string(k + 1));
      for (const auto& [a, b] : arms_) c.emplace_back(on_arm(a, b, p), "arms");
      for (int k = 0; k < 8; k += 2) c.emplace_back(on_hub(k, p, false), "hubs");
    } else {
      const int k = domain - kFirstProp;
      c = {{on_cylinder(g_.props[static_cast<std::size_t>(k)], p, t), "interface_parent"}, {on_hub(k, p, true), "hub"}};
    }
    const auto best = std::min_element(c.begin(), c.end());
    if (best->first <= kTol) return best->second;
    if (domain >= kFirstProp && mode_ == AeroMode::blades && in_rotor(domain - kFirstProp, p)) return "blades";
    throw GridError(text("domain ", domain_name(domain), ": a boundary surface through (", p.x(), ", ", p.y(), ", ",
                         p.z(), ") lies on none of the domain's surfaces (nearest: ", best->second, ", ",
                         best->first, " m off)"));
  }

 private:
  // The CAD surfaces are exact (spheres, cylinders, planes, the ellipsoid as a rational spline),
  // so a point inside a face lies on its shape to round-off; distinct shapes lie far further apart.
  static constexpr double kTol = 1e-6;

  double on_fuselage(const Eigen::Vector3d& p) const {
    const Eigen::Vector3d& s = g_.geometry.fuselage.semi_axes_m;
    return std::abs((p - fuselage_centre_).cwiseQuotient(s).norm() - 1.0) * s.minCoeff();
  }
  double on_arm(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& p) const {
    const Eigen::Vector3d u = (b - a).normalized();
    const double s = (p - a).dot(u);
    if (s < -4.0 * g_.geometry.arms.radius_m || s > (b - a).norm() + kTol) return std::numeric_limits<double>::infinity();
    return std::abs((p - a - s * u).norm() - g_.geometry.arms.radius_m);
  }
  // The hub of the pair that propeller k + 1 belongs to: its side, and in a propeller domain its
  // end discs too (they lie inside the cylinders).
  double on_hub(int k, const Eigen::Vector3d& p, bool with_ends) const {
    const flight::AircraftGeometry& a = g_.geometry;
    const Eigen::Vector3d& c = g_.props[static_cast<std::size_t>(k)].centre;
    const Eigen::Vector3d mid(c.x(), a.pair_mid_y_m + g_.geometry_to_world.y(), c.z());
    return on_cylinder(mid, Eigen::Vector3d::UnitY(), a.rotor.hub_radius_m, 2.0 * hub_half_, p, kTol, with_ends);
  }
  bool in_rotor(int k, const Eigen::Vector3d& p) const {
    const Eigen::Vector3d d = p - g_.props[static_cast<std::size_t>(k)].centre;
    const double rho = std::hypot(d.x(), d.z());
    return rho < g_.geometry.rotor.radius_m + kTol && std::abs(d.y()) < flight::blade_half_height_m(g_.geometry.rotor) + kTol;
  }

  const GridLayout& g_;
  AeroMode mode_;
  double hub_half_ = 0.0;
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> arms_;
  Eigen::Vector3d fuselage_centre_;
};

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

struct DomainModel {
  int volume = -1;
  std::map<std::string, std::vector<int>> faces_by_tag;  // tag name -> CAD surfaces
};

// Writes one domain as its own discrete gmsh model: its tetrahedra, the triangles of its tagged
// surfaces and the nodes they use, with the tags as 2-D physical groups.
struct Written {
  long long cells = 0, nodes = 0;
};

Written write_domain(const std::string& name, const DomainModel& d, const std::filesystem::path& file,
                       const std::unordered_map<std::size_t, std::array<double, 3>>& coords) {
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

}  // namespace

GridBuild build_grid(const GridLayout& g, const MeshSizes& sizes, AeroMode mode, const std::filesystem::path& dir,
                     const GridBuildOptions& options) {
  const auto say = [&](const std::string& line) {
    if (options.progress) options.progress(line);
  };
  std::filesystem::create_directories(dir);
  app::GmshSession session(options.gmsh_messages);
  gmsh::model::add("evtol_grid");
  GridBuild build;
  const SizeField field(g, sizes, mode);

  // ---- CAD: the eleven fluids, fragmented into one conformal model.
  auto t0 = Clock::now();
  std::array<int, kDomainCount> fluid{};
  double body_sphere_volume = 0.0;
  gmsh_step("building the CAD model", [&] {
    const double big = 2.0 * g.outer.radius + 10.0;
    // OpenCASCADE's spheres have their poles on z; turned to y, the ground cuts the outer one along
    // a parallel and the body sphere's poles sit on its yaw axis, away from the seams the
    // surface mesher would otherwise have to cross.
    const int sphere = add_sphere(g.outer);
    const int below = occ::addBox(g.outer.centre.x() - big, -big, g.outer.centre.z() - big, 2.0 * big, big, 2.0 * big);
    DimTags out;
    std::vector<DimTags> map;
    occ::cut({{3, sphere}}, {{3, below}}, out, map);
    const int outer = the_volume(out, "outer sphere cut by the ground");
    const int middle = add_cylinder(g.middle);
    const int body = add_sphere(g.body);
    body_sphere_volume = 4.0 / 3.0 * std::numbers::pi * std::pow(g.body.radius, 3);
    std::array<int, 8> props{};
    for (int k = 0; k < 8; ++k) props[static_cast<std::size_t>(k)] = add_cylinder(g.props[static_cast<std::size_t>(k)]);

    // The aircraft's solid parts. Each arm runs from inside the fuselage (3 arm radii in from the
    // wall, along its axis) to the hub axis, so that it joins both solidly.
    const flight::AircraftGeometry& a = g.geometry;
    DimTags solids;
    const Eigen::Vector3d fc = Eigen::Vector3d(0.0, a.fuselage.centre_y_m, 0.0) + g.geometry_to_world;
    const int fuselage = occ::addSphere(fc.x(), fc.y(), fc.z(), 1.0);
    occ::dilate({{3, fuselage}}, fc.x(), fc.y(), fc.z(), a.fuselage.semi_axes_m.x(), a.fuselage.semi_axes_m.y(),
                a.fuselage.semi_axes_m.z());
    solids.push_back({3, fuselage});
    const flight::ArmAxis arm = flight::front_starboard_arm_axis(a);
    const double hub_half = flight::hub_half_height_m(a);
    std::map<int, int> hub_of_pair;  // pair index (k / 2) -> hub volume
    for (int k = 0; k < 8; k += 2) {
      const Eigen::Vector3d& c = g.props[static_cast<std::size_t>(k)].centre;
      const Eigen::Vector3d mirror(c.x() > 0.0 ? 1.0 : -1.0, 1.0, c.z() > 0.0 ? 1.0 : -1.0);
      const Eigen::Vector3d wall = mirror.cwiseProduct(arm.wall_point_m) + g.geometry_to_world;
      const Eigen::Vector3d hub = mirror.cwiseProduct(arm.hub_point_m) + g.geometry_to_world;
      const Eigen::Vector3d u = (hub - wall).normalized();
      solids.push_back({3, add_cylinder(wall - 3.0 * a.arms.radius_m * u, hub, a.arms.radius_m)});
      const Eigen::Vector3d mid(c.x(), a.pair_mid_y_m + g.geometry_to_world.y(), c.z());
      const int hub_volume = add_cylinder(mid - hub_half * Eigen::Vector3d::UnitY(),
                                          mid + hub_half * Eigen::Vector3d::UnitY(), a.rotor.hub_radius_m);
      hub_of_pair[k / 2] = hub_volume;
      solids.push_back({3, hub_volume});
    }

    occ::cut({{3, outer}}, {{3, middle}}, out, map, -1, true, false);
    fluid[kOuter] = the_volume(out, "outer fluid");
    occ::cut({{3, middle}}, {{3, body}}, out, map, -1, true, false);
    fluid[kMiddle] = the_volume(out, "middle fluid");
    DimTags body_tools = solids;
    for (const int p : props) body_tools.push_back({3, p});
    occ::cut({{3, body}}, body_tools, out, map, -1, true, false);
    fluid[kBody] = the_volume(out, "body fluid");
    for (int k = 0; k < 8; ++k) {
      DimTags tools{{3, hub_of_pair[k / 2]}};
      if (mode == AeroMode::blades) {
        for (const Blade& b : rotor_blades(a.rotor, k + 1, g.props[static_cast<std::size_t>(k)].centre)) {
          tools.push_back({3, add_blade(b)});
        }
      }
      occ::cut({{3, props[static_cast<std::size_t>(k)]}}, tools, out, map, -1, true, false);
      fluid[static_cast<std::size_t>(kFirstProp + k)] = the_volume(out, "fluid of " + domain_name(kFirstProp + k));
      tools.erase(tools.begin());  // the hub serves the pair's other cylinder too
      occ::remove(tools, true);
    }
    occ::remove(solids, true);

    DimTags others;
    for (int d = kMiddle; d < kDomainCount; ++d) others.push_back({3, fluid[static_cast<std::size_t>(d)]});
    occ::fragment({{3, fluid[kOuter]}}, others, out, map);
    for (int d = 0; d < kDomainCount; ++d) fluid[static_cast<std::size_t>(d)] = the_volume(map[static_cast<std::size_t>(d)], "fragment of " + domain_name(d));
    occ::synchronize();
  });

  // ---- Tags: every boundary surface of every domain, by the shape it lies on.
  const FaceClassifier classifier(g, mode);
  std::array<DomainModel, kDomainCount> models;
  std::map<std::pair<int, int>, std::vector<int>> domains_of;  // (dim, tag) -> domains it bounds
  gmsh_step("tagging the boundaries", [&] {
    for (int d = 0; d < kDomainCount; ++d) {
      DomainModel& m = models[static_cast<std::size_t>(d)];
      m.volume = fluid[static_cast<std::size_t>(d)];
      domains_of[{3, m.volume}].push_back(d);
      DimTags faces;
      gmsh::model::getBoundary({{3, m.volume}}, faces, false, false, false);
      for (const auto& [dim, f] : faces) {
        const int tag = std::abs(f);
        const Eigen::Vector3d inside = interior_point(tag);
        const std::string name = classifier.classify(d, inside);
        m.faces_by_tag[name].push_back(tag);
        if (options.gmsh_messages) {
          std::string type;
          gmsh::model::getType(2, tag, type);
          say(text(domain_name(d), ": surface ", tag, " (", type, ") through (", inside.x(), ", ", inside.y(), ", ",
                   inside.z(), ") is ", name));
        }
        domains_of[{2, tag}].push_back(d);
        // Its curves and their end points bound the domain too (getBoundary's recursive form
        // would give the points only).
        const auto bound = [&](int dim, int entity) {
          auto& list = domains_of[{dim, entity}];
          if (std::find(list.begin(), list.end(), d) == list.end()) list.push_back(d);
        };
        DimTags curves;
        gmsh::model::getBoundary({{2, tag}}, curves, false, false, false);
        for (const auto& [cd, c] : curves) {
          bound(1, std::abs(c));
          DimTags points;
          gmsh::model::getBoundary({{1, std::abs(c)}}, points, false, false, false);
          for (const auto& [pd, pt] : points) bound(0, std::abs(pt));
        }
      }
      double volume = 0.0;
      occ::getMass(3, m.volume, volume);
      build.domains[static_cast<std::size_t>(d)].fluid_volume_m3 = volume;
    }
  });
  double props_fluid = 0.0;
  for (int k = 0; k < 8; ++k) props_fluid += build.domains[static_cast<std::size_t>(kFirstProp + k)].fluid_volume_m3;
  build.aircraft_volume_m3 = body_sphere_volume - build.domains[kBody].fluid_volume_m3 - props_fluid;
  build.geometry_seconds = seconds_since(t0);
  say(text("CAD model: 11 domains, ", domains_of.size(), " entities, in ", build.geometry_seconds, " s"));

  // ---- Mesh: sizes from the size field of the domains each entity bounds.
  t0 = Clock::now();
  gmsh_step("meshing", [&] {
    gmsh::option::setNumber("General.NumThreads", std::max(1, options.threads));
    gmsh::option::setNumber("Mesh.MeshSizeExtendFromBoundary", 0);
    gmsh::option::setNumber("Mesh.MeshSizeFromPoints", 0);
    gmsh::option::setNumber("Mesh.MeshSizeFromCurvature", 0);
    gmsh::option::setNumber("Mesh.Algorithm", 6);    // Frontal-Delaunay surfaces
    gmsh::option::setNumber("Mesh.Algorithm3D", 1);  // Delaunay volumes
    gmsh::option::setNumber("Mesh.Optimize", sizes.optimize_passes > 0 ? 1 : 0);
    gmsh::option::setNumber("Mesh.ElementOrder", 1);
    // The curves' point spacing integrates 1 / size along them; the size field is piecewise
    // smooth, and gmsh's default precision (1e-9) would evaluate it tens of millions of times.
    gmsh::option::setNumber("Mesh.LcIntegrationPrecision", 1e-3);
    gmsh::model::mesh::setSizeCallback([&](int dim, int tag, double x, double y, double z) {
      const auto it = domains_of.find({dim, tag});
      const Eigen::Vector3d p(x, y, z);
      // Every entity gmsh meshes bounds some domain; should one not, the coarsest size keeps it from
      // refining anything (and from hiding a mistake behind a fine one).
      if (it == domains_of.end()) return sizes.outer_max;
      return field.size(it->second, p);
    });
    say("meshing the surfaces");
    gmsh::model::mesh::generate(2);
    say(text("meshing the volumes (surfaces took ", seconds_since(t0), " s)"));
    gmsh::model::mesh::generate(3);
  });
  build.mesh_seconds = seconds_since(t0);

  // ---- Write each domain as its own file.
  t0 = Clock::now();
  gmsh_step("writing the domain meshes", [&] {
    std::vector<std::size_t> node_tags;
    std::vector<double> xyz, param;
    gmsh::model::mesh::getNodes(node_tags, xyz, param, -1, -1, false, false);
    std::unordered_map<std::size_t, std::array<double, 3>> coords;
    coords.reserve(node_tags.size());
    for (std::size_t i = 0; i < node_tags.size(); ++i) coords[node_tags[i]] = {xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]};
    for (int d = 0; d < kDomainCount; ++d) {
      DomainFile& f = build.domains[static_cast<std::size_t>(d)];
      f.name = domain_name(d);
      f.file = dir / (f.name + ".msh");
      for (const auto& [tag, faces] : models[static_cast<std::size_t>(d)].faces_by_tag) f.tags.push_back(tag);
      const Written w = write_domain(f.name, models[static_cast<std::size_t>(d)], f.file, coords);
      f.cells = w.cells;
      f.nodes = w.nodes;
      gmsh::model::setCurrent("evtol_grid");
      say(text(f.name, ": ", f.cells, " cells -> ", f.file.filename().string()));
    }
  });
  build.write_seconds = seconds_since(t0);
  return build;
}

}  // namespace evtol::grid
