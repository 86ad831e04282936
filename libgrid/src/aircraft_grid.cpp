#include "grid/aircraft_grid.hpp"
#include "flight/message_text.hpp"
#include "io/gmsh_session.hpp"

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
#include "grid/gmsh_cad.hpp"
#include "grid/mesh_size.hpp"
#include "common/clock.hpp"

namespace evtol::grid {
namespace {

namespace occ = gmsh::model::occ;
using cad::DimTags;
using cad::gmsh_step;
using cad::on_cylinder;

using flight::text;

int add_sphere(const SphereShape& s) {
  const int tag = occ::addSphere(s.centre.x(), s.centre.y(), s.centre.z(), s.radius);
  occ::rotate({{3, tag}}, s.centre.x(), s.centre.y(), s.centre.z(), 1.0, 0.0, 0.0, -0.5 * std::numbers::pi);
  return tag;
}

// ---- Which surface a boundary face lies on: the analytic shape its interior point fits.

double on_sphere(const SphereShape& s, const Eigen::Vector3d& p) { return std::abs((p - s.centre).norm() - s.radius); }

class FaceClassifier {
 public:
  FaceClassifier(const GridLayout& g, AeroMode mode) : g_(g), mode_(mode) {
    const flight::AircraftGeometry& a = g.geometry;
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
    const CylinderShape hub = pair_hub(g_, k);
    return on_cylinder(hub.centre, hub.axis, hub.radius, hub.height, p, kTol, with_ends);
  }
  bool in_rotor(int k, const Eigen::Vector3d& p) const {
    const Eigen::Vector3d d = p - g_.props[static_cast<std::size_t>(k)].centre;
    const double rho = std::hypot(d.x(), d.z());
    return rho < g_.geometry.rotor.radius_m + kTol && std::abs(d.y()) < flight::blade_half_height_m(g_.geometry.rotor) + kTol;
  }

  const GridLayout& g_;
  AeroMode mode_;
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> arms_;
  Eigen::Vector3d fuselage_centre_;
};

}  // namespace

GridBuild build_grid(const GridLayout& g, const MeshSizes& sizes, AeroMode mode, const std::filesystem::path& dir,
                     const GridBuildOptions& options) {
  const auto say = [&](const std::string& line) {
    if (options.progress) options.progress(line);
  };
  std::filesystem::create_directories(dir);
  io::GmshSession session(options.gmsh_messages);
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
    const int outer = cad::the_volume(out, "outer sphere cut by the ground");
    const int middle = cad::add_cylinder(g.middle);
    const int body = add_sphere(g.body);
    body_sphere_volume = 4.0 / 3.0 * std::numbers::pi * std::pow(g.body.radius, 3);
    std::array<int, 8> props{};
    for (int k = 0; k < 8; ++k) props[static_cast<std::size_t>(k)] = cad::add_cylinder(g.props[static_cast<std::size_t>(k)]);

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
    std::map<int, int> hub_of_pair;  // pair index (k / 2) -> hub volume
    for (int k = 0; k < 8; k += 2) {
      const Eigen::Vector3d& c = g.props[static_cast<std::size_t>(k)].centre;
      const Eigen::Vector3d mirror(c.x() > 0.0 ? 1.0 : -1.0, 1.0, c.z() > 0.0 ? 1.0 : -1.0);
      const Eigen::Vector3d wall = mirror.cwiseProduct(arm.wall_point_m) + g.geometry_to_world;
      const Eigen::Vector3d hub = mirror.cwiseProduct(arm.hub_point_m) + g.geometry_to_world;
      const Eigen::Vector3d u = (hub - wall).normalized();
      solids.push_back({3, cad::add_cylinder(wall - 3.0 * a.arms.radius_m * u, hub, a.arms.radius_m)});
      const int hub_volume = cad::add_cylinder(pair_hub(g, k));
      hub_of_pair[k / 2] = hub_volume;
      solids.push_back({3, hub_volume});
    }

    occ::cut({{3, outer}}, {{3, middle}}, out, map, -1, true, false);
    fluid[kOuter] = cad::the_volume(out, "outer fluid");
    occ::cut({{3, middle}}, {{3, body}}, out, map, -1, true, false);
    fluid[kMiddle] = cad::the_volume(out, "middle fluid");
    DimTags body_tools = solids;
    for (const int p : props) body_tools.push_back({3, p});
    occ::cut({{3, body}}, body_tools, out, map, -1, true, false);
    fluid[kBody] = cad::the_volume(out, "body fluid");
    for (int k = 0; k < 8; ++k) {
      DimTags tools{{3, hub_of_pair[k / 2]}};
      if (mode == AeroMode::blades) {
        for (const Blade& b : rotor_blades(a.rotor, k + 1, g.props[static_cast<std::size_t>(k)].centre)) {
          tools.push_back({3, cad::add_blade(b)});
        }
      }
      occ::cut({{3, props[static_cast<std::size_t>(k)]}}, tools, out, map, -1, true, false);
      fluid[static_cast<std::size_t>(kFirstProp + k)] = cad::the_volume(out, "fluid of " + domain_name(kFirstProp + k));
      tools.erase(tools.begin());  // the hub serves the pair's other cylinder too
      occ::remove(tools, true);
    }
    occ::remove(solids, true);

    DimTags others;
    for (int d = kMiddle; d < kDomainCount; ++d) others.push_back({3, fluid[static_cast<std::size_t>(d)]});
    occ::fragment({{3, fluid[kOuter]}}, others, out, map);
    for (int d = 0; d < kDomainCount; ++d) fluid[static_cast<std::size_t>(d)] = cad::the_volume(map[static_cast<std::size_t>(d)], "fragment of " + domain_name(d));
    occ::synchronize();
  });

  // ---- Tags: every boundary surface of every domain, by the shape it lies on.
  const FaceClassifier classifier(g, mode);
  std::array<cad::DomainModel, kDomainCount> models;
  cad::BoundingDomains domains_of;  // (dim, tag) -> domains it bounds
  gmsh_step("tagging the boundaries", [&] {
    for (int d = 0; d < kDomainCount; ++d) {
      cad::DomainModel& m = models[static_cast<std::size_t>(d)];
      m.volume = fluid[static_cast<std::size_t>(d)];
      for (const int tag : cad::add_bounds(domains_of, d, m.volume)) {
        const Eigen::Vector3d inside = cad::interior_point(tag);
        const std::string name = classifier.classify(d, inside);
        m.faces_by_tag[name].push_back(tag);
        if (options.gmsh_messages) {
          std::string type;
          gmsh::model::getType(2, tag, type);
          say(text(domain_name(d), ": surface ", tag, " (", type, ") through (", inside.x(), ", ", inside.y(), ", ",
                   inside.z(), ") is ", name));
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
    cad::generate_mesh(
        domains_of, [&](const std::vector<int>& domains, const Eigen::Vector3d& p) { return field.size(domains, p); },
        sizes.outer_max, options.threads, sizes.optimize_passes, say);
  });
  build.mesh_seconds = seconds_since(t0);

  // ---- Write each domain as its own file.
  t0 = Clock::now();
  gmsh_step("writing the domain meshes", [&] {
    const cad::NodeCoordinates coords = cad::node_coordinates();
    for (int d = 0; d < kDomainCount; ++d) {
      DomainFile& f = build.domains[static_cast<std::size_t>(d)];
      const double volume = f.fluid_volume_m3;
      f = cad::write_domain_file(domain_name(d), models[static_cast<std::size_t>(d)], dir, coords, "evtol_grid");
      f.fluid_volume_m3 = volume;
      say(text(f.name, ": ", f.cells, " cells -> ", f.file.filename().string()));
    }
  });
  build.write_seconds = seconds_since(t0);
  return build;
}

}  // namespace evtol::grid
