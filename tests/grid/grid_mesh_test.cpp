// The tiny grid, built in both forms (blades, disk) and read back from its files as libmgfv will
// read it: every domain passes libmgfv's checks with every boundary face tagged; the tags are the
// ones the next stage expects; both sides of every interface have the same area; the domains nest
// without overlap or gap (child nodes inside the child's shape and outside its siblings', parent
// nodes outside it, and the volumes add up to the outer region's to round-off); the aircraft's
// walls, welded across the domains, are one closed, outward surface enclosing the CAD volume.
#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <numbers>
#include <set>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <catch2/catch.hpp>

#include "flight/aircraft_geometry.hpp"
#include "io/gmsh_mesh_reader.hpp"
#include "grid/aircraft_grid.hpp"
#include "grid/grid_layout.hpp"
#include "grid/grid_metrics.hpp"
#include "grid/grid_presets.hpp"
#include "rigid/surface_check.hpp"

using namespace evtol;

namespace {

struct BuiltGrid {
  grid::GridLayout layout;
  grid::GridBuild build;
  double seconds = 0.0;
  std::vector<evtol::mgfv::Mesh> meshes;  // read back from the files, domain order
};

BuiltGrid build(grid::AeroMode mode) {
  const flight::AircraftGeometry g;
  BuiltGrid b;
  b.layout = grid::make_grid_layout(g, flight::mass_model(g, 400.0).centre_of_mass_m.y(), 2.8, grid::GridParams{});
  const auto dir = std::filesystem::path(EVTOL_GRID_TEST_DIR) / grid::to_string(mode);
  std::filesystem::remove_all(dir);
  const auto t0 = std::chrono::steady_clock::now();
  b.build = grid::build_grid(b.layout, grid::preset_sizes(grid::Preset::tiny), mode, dir);
  b.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (const grid::DomainFile& f : b.build.domains) b.meshes.push_back(io::read_gmsh_mesh(f.file));
  return b;
}

// Built once per form and process, on first use.
const BuiltGrid& grid_of(grid::AeroMode mode) {
  if (mode == grid::AeroMode::blades) {
    static const BuiltGrid blades = build(grid::AeroMode::blades);
    return blades;
  }
  static const BuiltGrid disk = build(grid::AeroMode::disk);
  return disk;
}

std::set<std::string> tags_of(const evtol::mgfv::Mesh& m) { return {m.tag_names().begin(), m.tag_names().end()}; }

// Signed distance from the shape of domain d (negative inside): sphere, cylinder, or the outer
// domain's sphere cut by the ground.
double signed_distance(const grid::GridLayout& g, int d, const Eigen::Vector3d& x) {
  const auto cylinder = [&](const grid::CylinderShape& c) {
    const Eigen::Vector3d r = x - c.centre;
    const double zeta = r.dot(c.axis), rho = (r - zeta * c.axis).norm();
    const double out_r = rho - c.radius, out_z = std::abs(zeta) - 0.5 * c.height;
    if (out_r <= 0.0 && out_z <= 0.0) return std::max(out_r, out_z);
    return std::hypot(std::max(out_r, 0.0), std::max(out_z, 0.0));
  };
  if (d == grid::kOuter) return std::max((x - g.outer.centre).norm() - g.outer.radius, -x.y());
  if (d == grid::kMiddle) return cylinder(g.middle);
  if (d == grid::kBody) return (x - g.body.centre).norm() - g.body.radius;
  return cylinder(g.props[static_cast<std::size_t>(d - grid::kFirstProp)]);
}

// Volume enclosed by the faces of the given tags, their area vectors pointing out of the fluid.
double enclosed_volume(const evtol::mgfv::Mesh& m, const std::vector<std::string>& tags) {
  double v = 0.0;
  for (const std::string& tag : tags) {
    const evtol::mgfv::Index t = m.find_tag(tag);
    if (t == evtol::mgfv::no_tag) continue;
    for (evtol::mgfv::Index f = m.tag_faces_begin(t); f < m.tag_faces_end(t); ++f) {
      for (const evtol::mgfv::Triangle& tri : m.face_triangles(f)) {
        v += m.nodes()[tri[0]].dot(m.nodes()[tri[1]].cross(m.nodes()[tri[2]])) / 6.0;
      }
    }
  }
  return v;
}

// The aircraft's walls of all domains as one surface, nodes welded by position (the domains were
// meshed together, so both sides of a hub's crossing of a cap share their nodes' coordinates),
// oriented out of the solid (libmgfv's boundary faces point out of the fluid, into the solid).
evtol::rigid::Surface welded_walls(const BuiltGrid& b) {
  std::map<std::array<long long, 3>, int> index;
  std::vector<Eigen::Vector3d> points;
  std::vector<std::array<int, 3>> triangles;
  const auto id = [&](const Eigen::Vector3d& p) {
    const std::array<long long, 3> key{std::llround(p.x() * 1e9), std::llround(p.y() * 1e9), std::llround(p.z() * 1e9)};
    const auto [it, added] = index.emplace(key, static_cast<int>(points.size()));
    if (added) points.push_back(p);
    return it->second;
  };
  for (int d = grid::kBody; d < grid::kDomainCount; ++d) {
    const evtol::mgfv::Mesh& m = b.meshes[static_cast<std::size_t>(d)];
    for (const char* tag : {"fuselage", "arms", "hubs", "hub", "blades"}) {
      const evtol::mgfv::Index t = m.find_tag(tag);
      if (t == evtol::mgfv::no_tag) continue;
      for (evtol::mgfv::Index f = m.tag_faces_begin(t); f < m.tag_faces_end(t); ++f) {
        for (const evtol::mgfv::Triangle& tri : m.face_triangles(f)) {
          triangles.push_back({id(m.nodes()[tri[0]]), id(m.nodes()[tri[2]]), id(m.nodes()[tri[1]])});
        }
      }
    }
  }
  evtol::rigid::Surface s;
  s.vertices.resize(static_cast<Eigen::Index>(points.size()), 3);
  for (std::size_t i = 0; i < points.size(); ++i) s.vertices.row(static_cast<Eigen::Index>(i)) = points[i].transpose();
  s.triangles.resize(static_cast<Eigen::Index>(triangles.size()), 3);
  for (std::size_t i = 0; i < triangles.size(); ++i) {
    for (int c = 0; c < 3; ++c) s.triangles(static_cast<Eigen::Index>(i), c) = triangles[i][static_cast<std::size_t>(c)];
  }
  return s;
}

}  // namespace

namespace {

void small_and_quick(grid::AeroMode mode) {
  {
    const BuiltGrid& b = grid_of(mode);
    long long cells = 0;
    for (const grid::DomainFile& f : b.build.domains) {
      CHECK(f.cells > 500);  // every domain meshed (the empty disk-mode cylinders hold the fewest)
      cells += f.cells;
    }
    INFO(grid::to_string(mode) << ": " << cells << " cells in " << b.seconds << " s");
    CHECK(cells <= 60000);
    CHECK(b.seconds < 60.0);
  }
}

void passes_checks_with_tags(grid::AeroMode mode) {
  {
    const BuiltGrid& b = grid_of(mode);
    for (int d = 0; d < grid::kDomainCount; ++d) {
      const evtol::mgfv::Mesh& m = b.meshes[static_cast<std::size_t>(d)];
      INFO(grid::to_string(mode) << " " << grid::domain_name(d));
      grid::MeshMetrics metrics;
      REQUIRE_NOTHROW(metrics = grid::measure_mesh(m));  // positive volumes, closed cells, all faces tagged
      CHECK(m.num_untagged_boundary_faces() == 0);
      CHECK(metrics.check.cells == b.build.domains[static_cast<std::size_t>(d)].cells);
      CHECK(metrics.worst_quality > 0.0);
      std::set<std::string> expected;
      if (d == grid::kOuter) expected = {"ground", "far_field", "interface_middle"};
      if (d == grid::kMiddle) expected = {"interface_parent", "interface_body"};
      if (d == grid::kBody) {
        expected = {"interface_parent", "fuselage", "arms", "hubs"};
        for (int k = 1; k <= 8; ++k) expected.insert("interface_prop" + std::to_string(k));
      }
      if (d >= grid::kFirstProp) {
        expected = {"interface_parent", "hub"};
        if (mode == grid::AeroMode::blades) expected.insert("blades");
      }
      CHECK(tags_of(m) == expected);
    }
  }
}

void interface_areas_agree(grid::AeroMode mode) {
  {
    const BuiltGrid& b = grid_of(mode);
    for (int d = grid::kMiddle; d < grid::kDomainCount; ++d) {
      const int parent = grid::parent_of(d);
      const double a_parent = grid::tagged_area(b.meshes[static_cast<std::size_t>(parent)], "interface_" + grid::domain_name(d));
      const double a_child = grid::tagged_area(b.meshes[static_cast<std::size_t>(d)], "interface_parent");
      INFO(grid::to_string(mode) << " " << grid::domain_name(parent) << " / " << grid::domain_name(d) << ": " << a_parent
                                 << " vs " << a_child << " m^2");
      CHECK(a_parent > 0.0);
      CHECK(std::abs(a_parent - a_child) <= 1e-3 * a_child);
    }
    // The propeller interfaces are the cylinder less the hub's section on one cap: within the
    // tiny mesh's chord error (about 1 % for 0.25 m cells on a 0.8 m circle) of the exact area.
    const flight::AircraftGeometry& a = b.layout.geometry;
    const double r = a.propeller_cylinder_radius_m, h = a.propeller_cylinder_height_m, rh = a.rotor.hub_radius_m;
    const double exact = 2.0 * std::numbers::pi * r * h + 2.0 * std::numbers::pi * r * r - std::numbers::pi * rh * rh;
    CHECK(grid::tagged_area(b.meshes[grid::kFirstProp], "interface_parent") == Approx(exact).epsilon(0.02));
  }
}

void domains_nest(grid::AeroMode mode) {
  constexpr double tol = 1e-9;  // metres: nodes on an interface lie on its exact shape to round-off
  {
    const BuiltGrid& b = grid_of(mode);
    const grid::GridLayout& g = b.layout;
    for (int d = 0; d < grid::kDomainCount; ++d) {
      INFO(grid::to_string(mode) << " " << grid::domain_name(d));
      const evtol::mgfv::Mesh& m = b.meshes[static_cast<std::size_t>(d)];
      double worst_inside = -1e300, worst_in_child = -1e300;
      for (evtol::mgfv::Index n = 0; n < m.num_nodes(); ++n) {
        const Eigen::Vector3d x = m.nodes()[n];
        worst_inside = std::max(worst_inside, signed_distance(g, d, x));
        // No node of a domain lies strictly inside another domain it does not contain: its
        // children and its siblings (whose parent is this domain's parent).
        for (int o = 0; o < grid::kDomainCount; ++o) {
          const bool child = grid::parent_of(o) == d;
          const bool sibling = o != d && d != grid::kOuter && grid::parent_of(o) == grid::parent_of(d);
          if (child || sibling) worst_in_child = std::max(worst_in_child, -signed_distance(g, o, x));
        }
      }
      CHECK(worst_inside <= tol);
      CHECK(worst_in_child <= tol);
      // The child's interface lies on its shape (a surface its rotation maps onto itself).
      if (d != grid::kOuter) {
        const evtol::mgfv::Index t = m.find_tag("interface_parent");
        double off = 0.0;
        for (evtol::mgfv::Index f = m.tag_faces_begin(t); f < m.tag_faces_end(t); ++f) {
          for (const evtol::mgfv::Index n : m.face_nodes(f)) off = std::max(off, std::abs(signed_distance(g, d, m.nodes()[n])));
        }
        CHECK(off <= tol);
      }
    }
    // The volumes add up: the region inside the ground and far field is the eleven domains and
    // the aircraft's solid, each counted once.
    double fluid = 0.0;
    for (const evtol::mgfv::Mesh& m : b.meshes) fluid += evtol::mgfv::check_mesh(m).total_volume;
    const double region = enclosed_volume(b.meshes[grid::kOuter], {"ground", "far_field"});
    double solid = 0.0;
    for (int d = grid::kBody; d < grid::kDomainCount; ++d) {
      solid -= enclosed_volume(b.meshes[static_cast<std::size_t>(d)], {"fuselage", "arms", "hubs", "hub", "blades"});
    }
    // The wall pieces of the body and the propeller domains close up into the aircraft's surface
    // (the hubs' sections at the caps are no one's boundary), so together they enclose the solid.
    CHECK(fluid + solid == Approx(region).epsilon(1e-9));
    // The same inside the body sphere, where the solid is a larger part of the whole.
    double inside_body = evtol::mgfv::check_mesh(b.meshes[grid::kBody]).total_volume + solid;
    for (int d = grid::kFirstProp; d < grid::kDomainCount; ++d) {
      inside_body += evtol::mgfv::check_mesh(b.meshes[static_cast<std::size_t>(d)]).total_volume;
    }
    CHECK(inside_body == Approx(enclosed_volume(b.meshes[grid::kBody], {"interface_parent"})).epsilon(1e-9));
  }
}

void walls_closed(grid::AeroMode mode) {
  {
    const BuiltGrid& b = grid_of(mode);
    INFO(grid::to_string(mode));
    const evtol::rigid::Surface walls = welded_walls(b);
    double volume = 0.0;
    REQUIRE_NOTHROW(volume = evtol::rigid::check_closed_surface(walls));
    // Flat triangles on curved walls cut a little off the solid: the tiny grid's 0.35 m cells on a
    // fuselage whose radius of curvature falls to 0.17 m at its nose lose about 5 %.
    CHECK(volume == Approx(b.build.aircraft_volume_m3).epsilon(0.08));
    CHECK(volume < b.build.aircraft_volume_m3);
  }
}

}  // namespace

// One test case per form, its checks as sections: the grid is built once per process (about 10 s
// for blades, 2 s for disk) and shared by the sections.
namespace {

void check_tiny_grid(grid::AeroMode mode) {
  SECTION("at most 60k cells, built in under a minute") { small_and_quick(mode); }
  SECTION("every domain passes libmgfv's checks with the expected tags") { passes_checks_with_tags(mode); }
  SECTION("both sides of every interface have the same area") { interface_areas_agree(mode); }
  SECTION("the domains nest without overlap or gap") { domains_nest(mode); }
  SECTION("the aircraft's walls make one closed, outward surface enclosing the CAD volume") { walls_closed(mode); }
}

}  // namespace

TEST_CASE("the tiny grid with resolved blades") { check_tiny_grid(grid::AeroMode::blades); }
TEST_CASE("the tiny grid with empty propeller cylinders (disk)") { check_tiny_grid(grid::AeroMode::disk); }
