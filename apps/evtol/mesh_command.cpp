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
#include "commands.hpp"
#include "display_check.hpp"
#include "embedded_cases.hpp"
#include "flight_case_reader.hpp"
#include "io/gmsh_mesh_reader.hpp"
#include "grid/aircraft_grid.hpp"
#include "grid/blade_geometry.hpp"
#include "grid/grid_layout.hpp"
#include "grid/grid_metrics.hpp"
#include "grid/grid_presets.hpp"
#include "surface_picture.hpp"
#include "json_writer.hpp"
#include "output_dir.hpp"

namespace evtol::app {
namespace {

using Clock = std::chrono::steady_clock;

struct DomainResult {
  grid::DomainFile file;
  grid::MeshMetrics metrics;
};

bool is_wall(const std::string& tag) {
  return tag == "ground" || tag == "fuselage" || tag == "arms" || tag == "hubs" || tag == "hub" || tag == "blades";
}

std::string interface_tag_in_parent(int domain) { return "interface_" + grid::domain_name(domain); }

void vec(JsonWriter& j, const char* key, const Eigen::Vector3d& v) { j.key(key).array({v.x(), v.y(), v.z()}); }

void write_domain(JsonWriter& j, int d, const grid::GridLayout& g, const DomainResult& r,
                  const std::filesystem::path& dir) {
  j.begin_object();
  j.key("name").value(r.file.name);
  j.key("file").value(std::filesystem::relative(r.file.file, dir).generic_string());
  const int parent = grid::parent_of(d);
  j.key("parent");
  if (parent < 0) j.null();
  else j.value(grid::domain_name(parent));
  if (d == grid::kOuter) {
    j.key("shape").value("outer");
    vec(j, "centre_m", g.outer.centre);
    j.key("axis").null();
    j.key("radius_m").value(g.outer.radius);
    j.key("height_m").null();
    j.key("ground_y_m").value(0.0);
  } else if (d == grid::kBody) {
    j.key("shape").value("sphere");
    vec(j, "centre_m", g.body.centre);
    vec(j, "axis", Eigen::Vector3d::UnitY());  // yaw, the rotation the flight turns it by most
    j.key("radius_m").value(g.body.radius);
    j.key("height_m").null();
  } else {
    const grid::CylinderShape& c = d == grid::kMiddle ? g.middle : g.props[static_cast<std::size_t>(d - grid::kFirstProp)];
    j.key("shape").value("cylinder");
    vec(j, "centre_m", c.centre);
    // The middle domain turns about +z to lift the body; a rotor about its spin axis.
    vec(j, "axis", d == grid::kMiddle ? c.axis : grid::spin_axis(d - grid::kFirstProp + 1));
    j.key("radius_m").value(c.radius);
    j.key("height_m").value(c.height);
  }
  j.key("cells").value(r.file.cells);
  j.key("nodes").value(r.file.nodes);
  j.key("interface_tag_in_parent");
  if (parent < 0) j.null();
  else j.value(interface_tag_in_parent(d));
  j.key("interface_tag_in_self");
  if (parent < 0) j.null();
  else j.value("interface_parent");
  j.key("walls").begin_array();
  for (const std::string& t : r.file.tags) {
    if (is_wall(t)) j.value(t);
  }
  j.end_array();
  j.key("tags").begin_array();
  for (const std::string& t : r.file.tags) j.value(t);
  j.end_array();
  j.key("tag_area_m2").begin_object();
  for (const auto& [t, a] : r.metrics.tag_area_m2) j.key(t).value(a);
  j.end_object();
  j.key("smallest_cell_m").value(r.metrics.smallest_cell_m);
  j.key("shortest_edge_m").value(r.metrics.shortest_edge_m);
  j.key("min_volume_m3").value(r.metrics.check.min_volume);
  j.key("worst_quality").value(r.metrics.worst_quality);
  j.key("mesh_volume_m3").value(r.metrics.check.total_volume);
  j.key("cad_volume_m3").value(r.file.fluid_volume_m3);
  j.end_object();
}

constexpr double kDeg = 180.0 / 3.14159265358979323846;

void write_placement(JsonWriter& j, const grid::GridLayout& g) {
  const grid::Placement& p = g.placement;
  j.key("placement").begin_object();
  j.key("middle_axis_height_m").value(p.middle_axis_height_m);
  vec(j, "middle_axis_point_m", g.middle.centre);
  vec(j, "middle_axis", g.middle.axis);
  j.key("body_offset_from_axis_m").value(p.offset_m);
  j.key("start_angle_deg").value(p.start_angle_rad * kDeg);
  j.key("start_ground_clearance_m").value(p.start_clearance_m);
  vec(j, "body_centre_m", g.body.centre);
  vec(j, "centre_of_mass_m", g.centre_of_mass);
  j.key("body_centre_above_centre_of_mass_m").value(p.body_centre_above_com_m);
  j.key("achievable_climb_m").value(p.max_climb_m);
  j.key("required_climb_m").value(p.required_climb_m);
  j.key("angle_at_required_climb_deg").value(p.angle_at_required_climb_rad * kDeg);
  j.key("horizontal_shift_at_required_climb_m").value(p.horizontal_shift_at_required_climb_m);
  j.key("sink_margin_m").value(p.sink_margin_m);
  j.key("max_turn_rate_from_rest_radps").value(p.max_turn_rate_radps);
  j.key("turn_rate_at_start_at_full_climb_speed_radps").value(p.turn_rate_at_start_full_speed_radps);
  j.key("ground_gap_m").value(p.ground_gap_m);
  j.key("body_to_middle_gap_m").value(p.body_to_middle_gap_m);
  j.key("aircraft_to_body_gap_m").value(p.aircraft_to_body_gap_m);
  j.key("middle_to_outer_gap_m").value(p.middle_to_outer_gap_m);
  j.key("lift").value("turning the middle domain by dphi about +z lifts the body by r (cos phi0 - cos(phi0 + dphi)) "
                      "and moves it by r (sin(phi0 + dphi) - sin phi0) along +x, which a shift of the whole grid "
                      "along -x takes back");
  j.end_object();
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

  // Read every file back and check it as libmgfv will see it.
  const auto check_start = Clock::now();
  std::array<DomainResult, grid::kDomainCount> results;
  std::vector<grid::TaggedTriangles> walls;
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
  const double check_seconds = std::chrono::duration<double>(Clock::now() - check_start).count();

  long long total = 0;
  int smallest = 0, worst = 0;
  for (int d = 0; d < grid::kDomainCount; ++d) {
    const auto& r = results[static_cast<std::size_t>(d)];
    total += r.file.cells;
    if (r.metrics.smallest_cell_m < results[static_cast<std::size_t>(smallest)].metrics.smallest_cell_m) smallest = d;
    if (r.metrics.worst_quality < results[static_cast<std::size_t>(worst)].metrics.worst_quality) worst = d;
  }

  JsonWriter j;
  j.begin_object();
  j.key("case").value(c.source());
  j.key("preset").value(options.preset).key("aero").value(options.aero);
  j.key("length_scale_m").value(layout.length_scale_m);
  j.key("cells").begin_object();
  for (const auto& r : results) j.key(r.file.name).value(r.file.cells);
  j.key("total").value(total);
  j.end_object();
  j.key("smallest_cell_m").value(results[static_cast<std::size_t>(smallest)].metrics.smallest_cell_m);
  j.key("smallest_cell_L").value(results[static_cast<std::size_t>(smallest)].metrics.smallest_cell_m / layout.length_scale_m);
  j.key("smallest_cell_domain").value(results[static_cast<std::size_t>(smallest)].file.name);
  j.key("smallest_cell_definition").value("the smallest mean edge length of a cell");
  j.key("worst_quality").value(results[static_cast<std::size_t>(worst)].metrics.worst_quality);
  j.key("worst_quality_domain").value(results[static_cast<std::size_t>(worst)].file.name);
  j.key("worst_quality_definition").value("mean ratio 12 (3 V)^(2/3) / sum of squared edges: 1 regular, 0 flat");
  j.key("interfaces").begin_array();
  for (int d = grid::kMiddle; d < grid::kDomainCount; ++d) {
    const auto& child = results[static_cast<std::size_t>(d)];
    const auto& parent = results[static_cast<std::size_t>(grid::parent_of(d))];
    const std::string tag = interface_tag_in_parent(d);
    const auto pa = parent.metrics.tag_area_m2.find(tag);
    const auto ca = child.metrics.tag_area_m2.find("interface_parent");
    const double a_parent = pa == parent.metrics.tag_area_m2.end() ? 0.0 : pa->second;
    const double a_child = ca == child.metrics.tag_area_m2.end() ? 0.0 : ca->second;
    j.begin_object();
    j.key("parent").value(parent.file.name).key("child").value(child.file.name);
    j.key("tag_in_parent").value(tag).key("tag_in_child").value("interface_parent");
    j.key("area_parent_side_m2").value(a_parent).key("area_child_side_m2").value(a_child);
    j.key("relative_difference").value(std::abs(a_parent - a_child) / std::max(a_parent, a_child));
    j.end_object();
  }
  j.end_array();
  j.key("domains").begin_array();
  const std::filesystem::path root = out.file("mesh_report.json").parent_path();  // files are named relative to it
  for (int d = 0; d < grid::kDomainCount; ++d) write_domain(j, d, layout, results[static_cast<std::size_t>(d)], root);
  j.end_array();
  write_placement(j, layout);
  j.key("aircraft").begin_object();
  j.key("solid_volume_m3").value(build.aircraft_volume_m3);
  vec(j, "geometry_to_world_m", layout.geometry_to_world);
  j.end_object();
  j.key("table2_cells").begin_object();
  j.key("outer").value(grid::Table2::outer).key("middle").value(grid::Table2::middle);
  j.key("body").value(grid::Table2::body).key("each_propeller").value(grid::Table2::propeller);
  j.end_object();
  const double total_seconds = std::chrono::duration<double>(Clock::now() - start).count();
  j.key("seconds").begin_object();
  j.key("geometry").value(build.geometry_seconds).key("mesh").value(build.mesh_seconds);
  j.key("write").value(build.write_seconds).key("read_and_check").value(check_seconds);
  j.key("total").value(total_seconds);
  j.end_object();
  j.end_object();
  {
    std::ofstream f(out.file("mesh_report.json"));
    f << j.str() << '\n';
    if (!f.flush()) throw std::runtime_error("could not write mesh_report.json");
  }

  grid::PictureView view;
  view.aircraft_centre = layout.centre_of_mass;
  view.aircraft_size_m = layout.geometry.envelope_m.maxCoeff();
  view.rotor_centre = layout.props[4].centre;  // propeller 5, front port upper
  view.rotor_radius_m = layout.geometry.rotor.radius_m;
  if (display.drawing()) grid::write_surface_png(walls, view, out.file("aircraft_surface.png"));
  out.commit();

  spdlog::info("{:>8} {:>10}  {}", "domain", "cells", "smallest cell / worst quality");
  for (const auto& r : results) {
    spdlog::info("{:>8} {:>10}  {:.4g} m / {:.3f}", r.file.name, r.file.cells, r.metrics.smallest_cell_m,
                 r.metrics.worst_quality);
  }
  spdlog::info("{:>8} {:>10}  in {:.1f} s -> {}", "total", total, total_seconds, out.final_path().string());
  return ok;
}

}  // namespace evtol::app
