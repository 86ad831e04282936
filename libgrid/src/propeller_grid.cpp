#include "grid/propeller_grid.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "flight/message_text.hpp"
#include "io/gmsh_session.hpp"
#include "grid/blade_geometry.hpp"
#include "grid/gmsh_cad.hpp"
#include "grid/mesh_size.hpp"
#include "common/clock.hpp"

namespace evtol::grid {
namespace {

namespace occ = gmsh::model::occ;
using cad::DimTags;
using cad::gmsh_step;
using flight::text;

constexpr int kFar = 0, kProp = 1;

// Distance from p to a solid cylinder (0 inside).
double to_cylinder(const CylinderShape& c, const Eigen::Vector3d& p) {
  const Eigen::Vector3d d = p - c.centre;
  const double zeta = d.dot(c.axis), rho = (d - zeta * c.axis).norm();
  return std::hypot(std::max(0.0, rho - c.radius), std::max(0.0, std::abs(zeta) - 0.5 * c.height));
}

// The far field's size: the propeller interface's and the hub's sizes, growing at the body
// domain's rate (the far field stands where the aircraft grid's body domain would), capped at the
// body domain's largest.
double far_field_size(const MeshSizes& s, const CylinderShape& prop, const CylinderShape& hub, const Eigen::Vector3d& p) {
  return std::min({s.body_max, s.prop_interface + s.body_growth * to_cylinder(prop, p),
                   s.hubs + s.body_growth * to_cylinder(hub, p)});
}

}  // namespace

CylinderShape far_field_cylinder(const GridLayout& layout, const FarFieldShape& shape, double min_gap_m) {
  const double r = layout.geometry.rotor.radius_m;
  const CylinderShape& prop = layout.props[0];
  const CylinderShape hub = pair_hub(layout, 0);
  CylinderShape f;
  f.axis = Eigen::Vector3d::UnitY();
  const double top = prop.centre.y() + shape.above_R * r, bottom = prop.centre.y() - shape.below_R * r;
  f.centre = Eigen::Vector3d(prop.centre.x(), 0.5 * (top + bottom), prop.centre.z());
  f.height = top - bottom;
  f.radius = shape.radius_R * r;
  const double hub_top = hub.centre.y() + 0.5 * hub.height, hub_bottom = hub.centre.y() - 0.5 * hub.height;
  const double prop_top = prop.centre.y() + 0.5 * prop.height, prop_bottom = prop.centre.y() - 0.5 * prop.height;
  const double gap = std::min({f.radius - prop.radius, top - std::max(hub_top, prop_top),
                               std::min(hub_bottom, prop_bottom) - bottom});
  if (!(gap >= min_gap_m)) {
    throw GridError(text("the far-field cylinder (radius ", shape.radius_R, " R, ", shape.above_R, " R above and ",
                         shape.below_R, " R below the rotor) leaves ", gap, " m around the propeller cylinder and hub; ",
                         min_gap_m, " m needed"));
  }
  return f;
}

PropellerGridBuild build_propeller_grid(const GridLayout& g, const MeshSizes& sizes, const FarFieldShape& shape,
                                        double min_gap_m, const std::filesystem::path& dir,
                                        const GridBuildOptions& options) {
  const auto say = [&](const std::string& line) {
    if (options.progress) options.progress(line);
  };
  PropellerGridBuild build;
  build.prop = g.props[0];
  build.far_field = far_field_cylinder(g, shape, min_gap_m);
  const CylinderShape hub = pair_hub(g, 0);
  std::filesystem::create_directories(dir);
  io::GmshSession session(options.gmsh_messages);
  gmsh::model::add("evtol_propeller");
  const SizeField field(g, sizes, AeroMode::blades);

  auto t0 = Clock::now();
  std::array<int, 2> fluid{};
  gmsh_step("building the CAD model", [&] {
    const int far = cad::add_cylinder(build.far_field);
    const int prop = cad::add_cylinder(build.prop);
    const int hub_far = cad::add_cylinder(hub);
    DimTags out;
    std::vector<DimTags> map;
    occ::cut({{3, far}}, {{3, prop}, {3, hub_far}}, out, map, -1, true, false);
    fluid[kFar] = cad::the_volume(out, "far-field fluid");
    DimTags tools{{3, hub_far}};
    for (const Blade& b : rotor_blades(g.geometry.rotor, 1, build.prop.centre)) tools.push_back({3, cad::add_blade(b)});
    occ::cut({{3, prop}}, tools, out, map, -1, true, true);
    fluid[kProp] = cad::the_volume(out, "propeller fluid");
    occ::fragment({{3, fluid[kFar]}}, {{3, fluid[kProp]}}, out, map);
    fluid[kFar] = cad::the_volume(map[0], "fragment of the far field");
    fluid[kProp] = cad::the_volume(map[1], "fragment of the propeller domain");
    occ::synchronize();
  });

  // Tags by the shape each surface lies on.
  constexpr double tol = 1e-6;
  const double blade_half = flight::blade_half_height_m(g.geometry.rotor);
  const auto classify = [&](int domain, const Eigen::Vector3d& p) -> std::string {
    std::vector<std::pair<double, std::string>> c;
    if (domain == kFar) {
      c = {{cad::on_cylinder(build.far_field, p, tol), "far_field"},
           {cad::on_cylinder(build.prop, p, tol), "interface_prop"},
           {cad::on_cylinder(hub, p, tol), "hub"}};
    } else {
      c = {{cad::on_cylinder(build.prop, p, tol), "interface_parent"}, {cad::on_cylinder(hub, p, tol), "hub"}};
    }
    const auto best = std::min_element(c.begin(), c.end());
    if (best->first <= tol) return best->second;
    const Eigen::Vector3d d = p - build.prop.centre;
    if (domain == kProp && std::hypot(d.x(), d.z()) < g.geometry.rotor.radius_m + tol && std::abs(d.y()) < blade_half + tol) {
      return "blades";
    }
    throw GridError(text(domain == kFar ? "farfield" : "prop", ": a boundary surface through (", p.x(), ", ", p.y(),
                         ", ", p.z(), ") lies on none of the domain's surfaces (nearest: ", best->second, ", ",
                         best->first, " m off)"));
  };
  std::array<cad::DomainModel, 2> models;
  cad::BoundingDomains domains_of;
  gmsh_step("tagging the boundaries", [&] {
    for (int d = 0; d < 2; ++d) {
      cad::DomainModel& m = models[static_cast<std::size_t>(d)];
      m.volume = fluid[static_cast<std::size_t>(d)];
      for (const int tag : cad::add_bounds(domains_of, d, m.volume)) {
        m.faces_by_tag[classify(d, cad::interior_point(tag))].push_back(tag);
      }
    }
  });
  build.geometry_seconds = seconds_since(t0);
  say(text("CAD model: 2 domains, ", domains_of.size(), " entities, in ", build.geometry_seconds, " s"));

  t0 = Clock::now();
  gmsh_step("meshing", [&] {
    const auto size = [&](const std::vector<int>& domains, const Eigen::Vector3d& p) {
      double h = sizes.body_max;
      for (const int d : domains) {
        h = std::min(h, d == kProp ? field.size(kFirstProp, p) : far_field_size(sizes, build.prop, hub, p));
      }
      return h;
    };
    cad::generate_mesh(domains_of, size, sizes.body_max, options.threads, sizes.optimize_passes, say);
  });
  build.mesh_seconds = seconds_since(t0);

  t0 = Clock::now();
  gmsh_step("writing the domain meshes", [&] {
    const cad::NodeCoordinates coords = cad::node_coordinates();
    for (int d = 0; d < 2; ++d) {
      DomainFile& f = d == kFar ? build.far_field_file : build.prop_file;
      f = cad::write_domain_file(d == kFar ? "farfield" : "prop", models[static_cast<std::size_t>(d)], dir, coords,
                                 "evtol_propeller");
      occ::getMass(3, models[static_cast<std::size_t>(d)].volume, f.fluid_volume_m3);
      say(text(f.name, ": ", f.cells, " cells -> ", f.file.filename().string()));
    }
  });
  build.write_seconds = seconds_since(t0);
  return build;
}

}  // namespace evtol::grid
