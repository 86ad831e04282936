// evtol mesh: the paper's eleven-domain grid of the aircraft (Sec. 3.1, Table 2, Fig. 3) built
// with gmsh from the case's aircraft and [grid] table. Writes grid/<domain>.msh, mesh_report.json
// (cells, smallest cell, worst quality, both sides' areas of each interface, the domains and the
// middle domain's placement) and aircraft_surface.png; refuses a geometry that does not fit.
#include <chrono>
#include <cmath>
#include <fstream>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "case_file.hpp"
#include "case_layout.hpp"
#include "common/clock.hpp"
#include "commands.hpp"
#include "display_check.hpp"
#include "embedded_cases.hpp"
#include "flight_case_reader.hpp"
#include "grid/aircraft_grid.hpp"
#include "grid/blade_geometry.hpp"
#include "grid/grid_layout.hpp"
#include "grid/grid_metrics.hpp"
#include "grid/grid_presets.hpp"
#include "io/gmsh_mesh_reader.hpp"
#include "json_file.hpp"
#include "output_dir.hpp"
#include "surface_picture.hpp"

namespace evtol::app {
namespace {

struct DomainResult {
  grid::DomainFile file;
  grid::MeshMetrics metrics;
};

bool is_wall(const std::string& tag) {
  return tag == "ground" || tag == "fuselage" || tag == "arms" || tag == "hubs" || tag == "hub" || tag == "blades";
}

std::string interface_tag_in_parent(int domain) { return "interface_" + grid::domain_name(domain); }

// The domain's shape: the outer domain's ground plane, the body's sphere, a cylinder otherwise.
void add_shape(ordered_json& j, int d, const grid::GridLayout& g) {
  if (d == grid::kOuter) {
    j["shape"] = "outer";
    j["centre_m"] = xyz(g.outer.centre);
    j["axis"] = nullptr;
    j["radius_m"] = g.outer.radius;
    j["height_m"] = nullptr;
    j["ground_y_m"] = 0.0;
  } else if (d == grid::kBody) {
    j["shape"] = "sphere";
    j["centre_m"] = xyz(g.body.centre);
    j["axis"] = xyz(Eigen::Vector3d::UnitY());  // yaw, the rotation the flight turns it by most
    j["radius_m"] = g.body.radius;
    j["height_m"] = nullptr;
  } else {
    const grid::CylinderShape& c = d == grid::kMiddle ? g.middle : g.props[static_cast<std::size_t>(d - grid::kFirstProp)];
    j["shape"] = "cylinder";
    j["centre_m"] = xyz(c.centre);
    // The middle domain turns about +z to lift the body; a rotor about its spin axis.
    j["axis"] = xyz(d == grid::kMiddle ? c.axis : grid::spin_axis(d - grid::kFirstProp + 1));
    j["radius_m"] = c.radius;
    j["height_m"] = c.height;
  }
}

ordered_json domain_json(int d, const grid::GridLayout& g, const DomainResult& r, const std::filesystem::path& dir) {
  ordered_json j;
  j["name"] = r.file.name;
  j["file"] = std::filesystem::relative(r.file.file, dir).generic_string();
  const int parent = grid::parent_of(d);
  const bool root = parent < 0;
  j["parent"] = root ? ordered_json(nullptr) : ordered_json(grid::domain_name(parent));
  add_shape(j, d, g);
  j["cells"] = r.file.cells;
  j["nodes"] = r.file.nodes;
  j["interface_tag_in_parent"] = root ? ordered_json(nullptr) : ordered_json(interface_tag_in_parent(d));
  j["interface_tag_in_self"] = root ? ordered_json(nullptr) : ordered_json("interface_parent");
  ordered_json walls = ordered_json::array();
  for (const std::string& t : r.file.tags) {
    if (is_wall(t)) walls.push_back(t);
  }
  j["walls"] = std::move(walls);
  j["tags"] = r.file.tags;
  ordered_json areas = ordered_json::object();
  for (const auto& [t, a] : r.metrics.tag_area_m2) areas[t] = a;
  j["tag_area_m2"] = std::move(areas);
  j["smallest_cell_m"] = r.metrics.smallest_cell_m;
  j["shortest_edge_m"] = r.metrics.shortest_edge_m;
  j["min_volume_m3"] = r.metrics.check.min_volume;
  j["worst_quality"] = r.metrics.worst_quality;
  j["mesh_volume_m3"] = r.metrics.check.total_volume;
  j["cad_volume_m3"] = r.file.fluid_volume_m3;
  return j;
}

constexpr double kDeg = 180.0 / 3.14159265358979323846;

ordered_json placement_json(const grid::GridLayout& g) {
  const grid::Placement& p = g.placement;
  ordered_json j;
  j["middle_axis_height_m"] = p.middle_axis_height_m;
  j["middle_axis_point_m"] = xyz(g.middle.centre);
  j["middle_axis"] = xyz(g.middle.axis);
  j["body_offset_from_axis_m"] = p.offset_m;
  j["start_angle_deg"] = p.start_angle_rad * kDeg;
  j["start_ground_clearance_m"] = p.start_clearance_m;
  j["body_centre_m"] = xyz(g.body.centre);
  j["centre_of_mass_m"] = xyz(g.centre_of_mass);
  j["body_centre_above_centre_of_mass_m"] = p.body_centre_above_com_m;
  j["achievable_climb_m"] = p.max_climb_m;
  j["required_climb_m"] = p.required_climb_m;
  j["angle_at_required_climb_deg"] = p.angle_at_required_climb_rad * kDeg;
  j["horizontal_shift_at_required_climb_m"] = p.horizontal_shift_at_required_climb_m;
  j["sink_margin_m"] = p.sink_margin_m;
  j["max_turn_rate_from_rest_radps"] = p.max_turn_rate_radps;
  j["turn_rate_at_start_at_full_climb_speed_radps"] = p.turn_rate_at_start_full_speed_radps;
  j["ground_gap_m"] = p.ground_gap_m;
  j["body_to_middle_gap_m"] = p.body_to_middle_gap_m;
  j["aircraft_to_body_gap_m"] = p.aircraft_to_body_gap_m;
  j["middle_to_outer_gap_m"] = p.middle_to_outer_gap_m;
  j["lift"] =
      "turning the middle domain by dphi about +z lifts the body by r (cos phi0 - cos(phi0 + dphi)) "
      "and moves it by r (sin(phi0 + dphi) - sin phi0) along +x, which a shift of the whole grid "
      "along -x takes back";
  return j;
}

// Each interface's two sides, which must have the same area for the fluxes to close.
ordered_json interfaces_json(const std::array<DomainResult, grid::kDomainCount>& results) {
  ordered_json interfaces = ordered_json::array();
  for (int d = grid::kMiddle; d < grid::kDomainCount; ++d) {
    const auto& child = results[static_cast<std::size_t>(d)];
    const auto& parent = results[static_cast<std::size_t>(grid::parent_of(d))];
    const std::string tag = interface_tag_in_parent(d);
    const auto pa = parent.metrics.tag_area_m2.find(tag);
    const auto ca = child.metrics.tag_area_m2.find("interface_parent");
    const double a_parent = pa == parent.metrics.tag_area_m2.end() ? 0.0 : pa->second;
    const double a_child = ca == child.metrics.tag_area_m2.end() ? 0.0 : ca->second;
    ordered_json j;
    j["parent"] = parent.file.name;
    j["child"] = child.file.name;
    j["tag_in_parent"] = tag;
    j["tag_in_child"] = "interface_parent";
    j["area_parent_side_m2"] = a_parent;
    j["area_child_side_m2"] = a_child;
    j["relative_difference"] = std::abs(a_parent - a_child) / std::max(a_parent, a_child);
    interfaces.push_back(std::move(j));
  }
  return interfaces;
}

}  // namespace

namespace {

// Every domain's file read back and checked as libmgfv will see it; the walls for the picture.
struct ReadBack {
  std::array<DomainResult, grid::kDomainCount> results;
  std::vector<grid::TaggedTriangles> walls;
};

ReadBack read_back(const grid::GridBuild& build) {
  ReadBack rb;
  auto& results = rb.results;
  auto& walls = rb.walls;
  for (int d = 0; d < grid::kDomainCount; ++d) {
    DomainResult& r = results[static_cast<std::size_t>(d)];
    r.file = build.domains[static_cast<std::size_t>(d)];
    const evtol::mgfv::Mesh mesh = io::read_gmsh_mesh(r.file.file);
    try {
      r.metrics = grid::measure_mesh(mesh);
    } catch (const evtol::mgfv::MeshError& e) {
      throw std::runtime_error(fmt::format("{}: the mesh fails libmgfv's checks: {}", r.file.name, e.what()));
    }
    for (evtol::mgfv::Index t = 0; t < mesh.num_tags(); ++t) {
      const std::string& tag = mesh.tag_names()[static_cast<std::size_t>(t)];
      if (!is_wall(tag) || tag == "ground") continue;
      grid::TaggedTriangles w{tag, {}};
      for (evtol::mgfv::Index f = mesh.tag_faces_begin(t); f < mesh.tag_faces_end(t); ++f) {
        for (const evtol::mgfv::Triangle& tri : mesh.face_triangles(f)) {
          w.triangles.push_back({mesh.nodes()[tri[0]], mesh.nodes()[tri[1]], mesh.nodes()[tri[2]]});
        }
      }
      walls.push_back(std::move(w));
    }
  }
  return rb;
}

struct Seconds {
  double check = 0.0, total = 0.0;
};

// mesh_report.json; returns the total cell count.
long long write_report(const CaseFile& c, const MeshOptions& options, const grid::GridLayout& layout,
                       const grid::GridBuild& build, const ReadBack& rb, const Seconds& seconds, const OutputDir& out) {
  const auto& results = rb.results;
  long long total = 0;
  int smallest = 0, worst = 0;
  for (int d = 0; d < grid::kDomainCount; ++d) {
    const auto& r = results[static_cast<std::size_t>(d)];
    total += r.file.cells;
    if (r.metrics.smallest_cell_m < results[static_cast<std::size_t>(smallest)].metrics.smallest_cell_m) smallest = d;
    if (r.metrics.worst_quality < results[static_cast<std::size_t>(worst)].metrics.worst_quality) worst = d;
  }

  ordered_json j;
  j["case"] = c.source();
  j["preset"] = options.preset;
  j["aero"] = options.aero;
  j["length_scale_m"] = layout.length_scale_m;
  ordered_json cells;
  for (const auto& r : results) cells[r.file.name] = r.file.cells;
  cells["total"] = total;
  j["cells"] = std::move(cells);
  const DomainResult& small = results[static_cast<std::size_t>(smallest)];
  const DomainResult& poor = results[static_cast<std::size_t>(worst)];
  j["smallest_cell_m"] = small.metrics.smallest_cell_m;
  j["smallest_cell_L"] = small.metrics.smallest_cell_m / layout.length_scale_m;
  j["smallest_cell_domain"] = small.file.name;
  j["smallest_cell_definition"] = "the smallest mean edge length of a cell";
  j["worst_quality"] = poor.metrics.worst_quality;
  j["worst_quality_domain"] = poor.file.name;
  j["worst_quality_definition"] = "mean ratio 12 (3 V)^(2/3) / sum of squared edges: 1 regular, 0 flat";
  j["interfaces"] = interfaces_json(results);
  ordered_json domains = ordered_json::array();
  const std::filesystem::path report = out.file("mesh_report.json");
  const std::filesystem::path root = report.parent_path();  // files are named relative to it
  for (int d = 0; d < grid::kDomainCount; ++d) {
    domains.push_back(domain_json(d, layout, results[static_cast<std::size_t>(d)], root));
  }
  j["domains"] = std::move(domains);
  j["placement"] = placement_json(layout);
  j["aircraft"] = {{"solid_volume_m3", build.aircraft_volume_m3},
                   {"geometry_to_world_m", xyz(layout.geometry_to_world)}};
  j["table2_cells"] = {{"outer", grid::Table2::outer},
                       {"middle", grid::Table2::middle},
                       {"body", grid::Table2::body},
                       {"each_propeller", grid::Table2::propeller}};
  j["seconds"] = {{"geometry", build.geometry_seconds},
                  {"mesh", build.mesh_seconds},
                  {"write", build.write_seconds},
                  {"read_and_check", seconds.check},
                  {"total", seconds.total}};
  write_json(report, j);

  return total;
}

}  // namespace

int run_mesh(const MeshOptions& options) {
  const auto start = Clock::now();
  CaseFile c = options.case_path ? CaseFile::from_file(*options.case_path)
                                 : CaseFile::from_string(default_flight_case, "embedded default case alt12.toml");
  c.apply_overrides(options.overrides);
  const MeshCase m = read_mesh_case(c);
  const FigureDisplay display = open_figure_display("mesh", options.figures);
  const auto preset = grid::parse_preset(options.preset);
  const auto mode = grid::parse_aero_mode(options.aero);
  if (!preset) throw CaseError(fmt::format("--preset {}: expected tiny, coarse or paper", options.preset));
  if (!mode) throw CaseError(fmt::format("--aero {}: expected blades or disk", options.aero));
  const grid::GridLayout layout = case_layout(m, c.source());
  const grid::Placement& p = layout.placement;
  spdlog::info("case: {}; preset {}, aero {}", c.source(), options.preset, options.aero);
  spdlog::info("placement: middle axis at {:.3f} m, body centre {:.3f} m from it at {:.2f} deg from the lowest point; "
               "start clearance {:.3f} m; climb up to {:.2f} m (required {:.1f} m at {:.1f} deg)",
               p.middle_axis_height_m, p.offset_m, p.start_angle_rad * kDeg, p.start_clearance_m, p.max_climb_m,
               p.required_climb_m, p.angle_at_required_climb_rad * kDeg);

  OutputDir out(options.out_dir);
  const std::filesystem::path grid_dir = out.file("grid/outer.msh").parent_path();
  grid::GridBuildOptions build_options;
  build_options.gmsh_messages = options.gmsh_messages;
  build_options.progress = [](const std::string& line) { spdlog::info("{}", line); };
  const grid::GridBuild build = grid::build_grid(layout, grid::preset_sizes(*preset), *mode, grid_dir, build_options);

  Seconds seconds;
  const auto check_start = Clock::now();
  const ReadBack rb = read_back(build);
  seconds.check = seconds_since(check_start);
  seconds.total = seconds_since(start);
  const long long total = write_report(c, options, layout, build, rb, seconds, out);

  grid::PictureView view;
  view.aircraft_centre = layout.centre_of_mass;
  view.aircraft_size_m = layout.geometry.envelope_m.maxCoeff();
  view.rotor_centre = layout.props[4].centre;  // propeller 5, front port upper
  view.rotor_radius_m = layout.geometry.rotor.radius_m;
  if (display.drawing()) grid::write_surface_png(rb.walls, view, out.file("aircraft_surface.png"));
  out.commit();

  spdlog::info("{:>8} {:>10}  {}", "domain", "cells", "smallest cell / worst quality");
  for (const auto& r : rb.results) {
    spdlog::info("{:>8} {:>10}  {:.4g} m / {:.3f}", r.file.name, r.file.cells, r.metrics.smallest_cell_m,
                 r.metrics.worst_quality);
  }
  spdlog::info("{:>8} {:>10}  in {:.1f} s -> {}", "total", total, seconds.total, out.final_path().string());
  return ok;
}

}  // namespace evtol::app
