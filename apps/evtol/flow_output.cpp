#include "flow_output.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <limits>
#include <optional>
#include <span>
#include <stdexcept>

#include <fmt/format.h>
#include <vtkAppendFilter.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkCompositeDataSet.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkIntArray.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLMultiBlockDataWriter.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include "json_file.hpp"

namespace evtol::app::flow {

using io::write_text;

void write_cells_csv(const std::filesystem::path& path, const Eigen::Matrix3Xd& centres, const evtol::mgfv::States& q,
                     const evtol::mgfv::IdealGas& gas) {
  fmt::memory_buffer b;
  fmt::format_to(std::back_inserter(b), "x,y,z,rho,u,v,w,p\n");
  for (Eigen::Index c = 0; c < q.cols(); ++c) {
    const evtol::mgfv::Primitive w = gas.primitive(q.col(c));
    fmt::format_to(std::back_inserter(b), "{:.10g},{:.10g},{:.10g},{:.15g},{:.15g},{:.15g},{:.15g},{:.15g}\n",
                   centres(0, c), centres(1, c), centres(2, c), w.rho, w.u.x(), w.u.y(), w.u.z(), w.p);
  }
  write_text(path, std::string_view(b.data(), b.size()));
}

Totals totals(const std::vector<double>& volumes, const evtol::mgfv::States& q, const Eigen::Vector3d& u_inf) {
  Totals t;
  for (Eigen::Index c = 0; c < q.cols(); ++c) {
    const double v = volumes[static_cast<std::size_t>(c)];
    t.mass += v * q(0, c);
    t.momentum += v * q.block<3, 1>(1, c);
    t.energy += v * q(4, c);
    // rho |u - u_inf|^2 / 2 = |m - rho u_inf|^2 / (2 rho)
    t.kinetic_energy += v * 0.5 * (q.block<3, 1>(1, c) - q(0, c) * u_inf).squaredNorm() / q(0, c);
  }
  return t;
}

void InnerStatistics::add(const evtol::mgfv::InnerReport& r, int hlle_faces_of_step) {
  ++steps;
  hlle_faces += hlle_faces_of_step;
  max_hlle_faces = std::max(max_hlle_faces, hlle_faces_of_step);
  iterations += r.iterations;
  max_iterations = std::max(max_iterations, r.iterations);
  worst_final_residual = std::max(worst_final_residual, r.final_residual);
  if (r.first_residual > 0.0) worst_residual_drop = std::max(worst_residual_drop, r.final_residual / r.first_residual);
  ++stops[static_cast<std::size_t>(r.stop)];
}

namespace {

double relative_change(double start, double end) {
  return start != 0.0 ? (end - start) / std::abs(start) : std::numeric_limits<double>::quiet_NaN();
}

ordered_json totals_json(const Totals& t) {
  ordered_json j;
  j["mass"] = t.mass;
  j["momentum"] = xyz(t.momentum);
  j["energy"] = t.energy;
  j["kinetic_energy"] = t.kinetic_energy;
  return j;
}

ordered_json closure_json(const ClosureWorst& c) { return {{"area", c.area}, {"swept", c.swept}}; }

// A tree's domains and its interfaces (one per child): the interface closure errors are the
// largest over the run of max_f |sum of face f's sub-face normals - its own| / |its area|
// (the swept part relative to |area|^{3/2}), on the child's side and the parent's.
void add_tree(ordered_json& j, const FlowSummary& s) {
  ordered_json domains = ordered_json::array();
  for (const DomainRecord& d : s.domains) {
    ordered_json o;
    o["name"] = d.name;
    o["parent"] = d.parent.empty() ? ordered_json(nullptr) : ordered_json(d.parent);
    o["shape"] = d.shape;
    o["mesh"] = d.mesh;
    o["cells"] = d.cells;
    domains.push_back(std::move(o));
  }
  j["domains"] = std::move(domains);
  ordered_json interfaces = ordered_json::array();
  for (const InterfaceRecord& i : s.interfaces) {
    ordered_json o;
    o["child"] = i.child;
    o["parent"] = i.parent;
    o["steps"] = i.steps;
    o["closure_error_child_side"] = closure_json(i.after_child);
    o["closure_error_parent_side"] = closure_json(i.after_parent);
    o["closure_error_before_correction_child_side"] = closure_json(i.before_child);
    o["closure_error_before_correction_parent_side"] = closure_json(i.before_parent);
    o["sub_faces_min"] = i.sub_faces_min;
    o["sub_faces_max"] = i.sub_faces_max;
    o["area_child_side"] = i.area_child;
    o["area_parent_side"] = i.area_parent;
    interfaces.push_back(std::move(o));
  }
  j["interfaces"] = std::move(interfaces);
}

ordered_json mesh_json(const MeshInfo& m) {
  ordered_json j;
  j["generator"] = m.generator;
  j["cells"] = m.cells;
  j["nodes"] = m.nodes;
  j["faces"] = m.faces;
  j["boundary_faces"] = m.boundary_faces;
  j["cells_by_type"] = {{"tetra", m.cells_by_type[0]},
                        {"pyramid", m.cells_by_type[1]},
                        {"prism", m.cells_by_type[2]},
                        {"hexa", m.cells_by_type[3]}};
  j["volume_start"] = m.volume_start;
  j["volume_end"] = m.volume_end;
  j["renumbered"] = m.renumbered;
  j["bandwidth_before"] = m.bandwidth_before;
  j["bandwidth_after"] = m.bandwidth_after;
  return j;
}

ordered_json totals_change_json(const FlowSummary& s) {
  ordered_json j;
  j["start"] = totals_json(s.start);
  j["end"] = totals_json(s.end);
  ordered_json change;
  change["mass"] = relative_change(s.start.mass, s.end.mass);
  // Momentum: the change of each component over |momentum at the start| (null when that is 0).
  const double p0 = s.start.momentum.norm();
  const Eigen::Vector3d dp = s.end.momentum - s.start.momentum;
  change["momentum"] =
      xyz(p0 > 0.0 ? Eigen::Vector3d(dp / p0) : Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN()));
  change["energy"] = relative_change(s.start.energy, s.end.energy);
  j["relative_change"] = std::move(change);
  j["momentum_change"] = xyz(dp);
  return j;
}

ordered_json inner_json(const InnerStatistics& in) {
  using evtol::mgfv::InnerStop;
  const auto stops = [&](InnerStop stop) { return in.stops[static_cast<std::size_t>(stop)]; };
  ordered_json j;
  j["mean"] = in.mean_iterations();
  j["max"] = in.max_iterations;
  j["total"] = in.iterations;
  j["worst_final_residual"] = in.worst_final_residual;
  j["worst_residual_drop"] = in.worst_residual_drop;
  j["stops"] = {{"relative_drop", stops(InnerStop::relative_drop)},
                {"absolute_floor", stops(InnerStop::absolute_floor)},
                {"iteration_cap", stops(InnerStop::iteration_cap)}};
  return j;
}

ordered_json error_json(const std::optional<ErrorNorms>& e) {
  if (!e) return nullptr;
  ordered_json j;
  j["kind"] = e->kind;
  j["time"] = e->time;
  for (const auto& [name, v] : e->values) j[name] = v;
  return j;
}

// The walls: the work they did on the gas (the energy change a moving closed box sees beyond
// the inner residual) and the force on them at the end.
ordered_json walls_json(const std::vector<WallRecord>& walls) {
  ordered_json j = ordered_json::object();
  for (const WallRecord& w : walls) j[w.tag] = {{"kind", w.kind}, {"work", w.work}, {"force_end", xyz(w.force_end)}};
  return j;
}

}  // namespace

void write_summary(const FlowSummary& s, const std::filesystem::path& path) {
  ordered_json j;
  j["case"] = s.case_name;
  j["source"] = s.source;
  j["status"] = s.status;
  if (!s.message.empty()) j["message"] = s.message;
  if (s.failed_step) j["failed_step"] = *s.failed_step;
  j["mesh"] = mesh_json(s.mesh);
  j["cells"] = s.mesh.cells;
  j["motion"] = s.motion;
  j["order"] = s.order;
  j["limiter"] = s.limiter;
  j["steps"] = s.steps;
  j["steps_planned"] = s.steps_planned;
  j["dt"] = s.dt;
  j["end_time"] = s.end_time;
  j["final_time"] = s.final_time;
  j["totals"] = totals_change_json(s);
  // The figures a run is judged by, at the top level: a uniform flow's worst deviation over
  // the steps (null unless [exact] kind = "free_stream"), and the totals' change.
  j["max_freestream_deviation"] = or_null(s.max_freestream_deviation);
  j["mass_relative_change"] = relative_change(s.start.mass, s.end.mass);
  j["energy_relative_change"] = relative_change(s.start.energy, s.end.energy);
  // The kinetic energy relative to the default velocity, end over start (null when the start
  // has none): 1 for a scheme that keeps a steady vortex.
  j["kinetic_energy_ratio"] = or_null(s.kinetic_energy_ratio());
  // A run that did not converge says so: a step that ended at the cap left its residual above
  // what was asked.
  j["inner_converged"] = s.inner.capped() == 0;
  j["inner_capped_fraction"] = s.inner.capped_fraction();
  j["hlle_faces"] = {{"total", s.inner.hlle_faces}, {"max_per_step", s.inner.max_hlle_faces}};
  j["inner_iterations"] = inner_json(s.inner);
  j["error"] = error_json(s.error);
  j["walls"] = walls_json(s.walls);
  if (!s.domains.empty()) add_tree(j, s);
  j["outputs"] = {{"flow_files", s.flow_files}, {"last_saved_step", s.last_saved_step}, {"cells_csv", s.cells_csv}};
  j["wall_time_s"] = s.wall_time_s;
  write_json(path, j);
}

}  // namespace evtol::app::flow
