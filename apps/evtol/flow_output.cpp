#include "flow_output.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <limits>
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

#include "json_writer.hpp"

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

Totals totals(const std::vector<double>& volumes, const evtol::mgfv::States& q) {
  Totals t;
  for (Eigen::Index c = 0; c < q.cols(); ++c) {
    const double v = volumes[static_cast<std::size_t>(c)];
    t.mass += v * q(0, c);
    t.momentum += v * q.block<3, 1>(1, c);
    t.energy += v * q(4, c);
  }
  return t;
}

void InnerStatistics::add(const evtol::mgfv::InnerReport& r) {
  ++steps;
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

void write_totals(JsonWriter& j, const Totals& t) {
  j.begin_object();
  j.key("mass").value(t.mass);
  j.key("momentum").array({t.momentum.x(), t.momentum.y(), t.momentum.z()});
  j.key("energy").value(t.energy);
  j.end_object();
}

void write_closure(JsonWriter& j, const char* key, const ClosureWorst& c) {
  j.key(key).begin_object();
  j.key("area").value(c.area).key("swept").value(c.swept);
  j.end_object();
}

// A tree's domains and its interfaces (one per child): the interface closure errors are the
// largest over the run of max_f |sum of face f's sub-face normals - its own| / |its area|
// (the swept part relative to |area|^{3/2}), on the child's side and the parent's.
void write_tree(JsonWriter& j, const FlowSummary& s) {
  j.key("domains").begin_array();
  for (const DomainRecord& d : s.domains) {
    j.begin_object();
    j.key("name").value(d.name).key("parent");
    if (d.parent.empty()) {
      j.null();
    } else {
      j.value(d.parent);
    }
    j.key("shape").value(d.shape).key("mesh").value(d.mesh).key("cells").value(d.cells);
    j.end_object();
  }
  j.end_array();
  j.key("interfaces").begin_array();
  for (const InterfaceRecord& i : s.interfaces) {
    j.begin_object();
    j.key("child").value(i.child).key("parent").value(i.parent).key("steps").value(i.steps);
    write_closure(j, "closure_error_child_side", i.after_child);
    write_closure(j, "closure_error_parent_side", i.after_parent);
    write_closure(j, "closure_error_before_correction_child_side", i.before_child);
    write_closure(j, "closure_error_before_correction_parent_side", i.before_parent);
    j.key("sub_faces_min").value(i.sub_faces_min).key("sub_faces_max").value(i.sub_faces_max);
    j.key("area_child_side").value(i.area_child).key("area_parent_side").value(i.area_parent);
    j.end_object();
  }
  j.end_array();
}

}  // namespace

void write_summary(const FlowSummary& s, const std::filesystem::path& path) {
  JsonWriter j;
  j.begin_object();
  j.key("case").value(s.case_name).key("source").value(s.source);
  j.key("status").value(s.status);
  if (!s.message.empty()) j.key("message").value(s.message);
  if (s.failed_step) j.key("failed_step").value(*s.failed_step);

  const MeshInfo& m = s.mesh;
  j.key("mesh").begin_object();
  j.key("generator").value(m.generator);
  j.key("cells").value(m.cells).key("nodes").value(m.nodes).key("faces").value(m.faces);
  j.key("boundary_faces").value(m.boundary_faces);
  j.key("cells_by_type").begin_object();
  j.key("tetra").value(m.cells_by_type[0]).key("pyramid").value(m.cells_by_type[1]);
  j.key("prism").value(m.cells_by_type[2]).key("hexa").value(m.cells_by_type[3]);
  j.end_object();
  j.key("volume_start").value(m.volume_start).key("volume_end").value(m.volume_end);
  j.key("renumbered").value(m.renumbered);
  j.key("bandwidth_before").value(m.bandwidth_before).key("bandwidth_after").value(m.bandwidth_after);
  j.end_object();

  j.key("cells").value(m.cells);
  j.key("motion").value(s.motion).key("order").value(s.order).key("limiter").value(s.limiter);
  j.key("steps").value(s.steps).key("steps_planned").value(s.steps_planned);
  j.key("dt").value(s.dt).key("end_time").value(s.end_time).key("final_time").value(s.final_time);

  j.key("totals").begin_object();
  j.key("start");
  write_totals(j, s.start);
  j.key("end");
  write_totals(j, s.end);
  j.key("relative_change").begin_object();
  j.key("mass").value(relative_change(s.start.mass, s.end.mass));
  // Momentum: the change of each component over |momentum at the start| (null when that is 0).
  const double p0 = s.start.momentum.norm();
  const Eigen::Vector3d dp = s.end.momentum - s.start.momentum;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  j.key("momentum")
      .array(p0 > 0.0 ? std::vector<double>{dp.x() / p0, dp.y() / p0, dp.z() / p0}
                      : std::vector<double>{nan, nan, nan});
  j.key("energy").value(relative_change(s.start.energy, s.end.energy));
  j.end_object();
  j.key("momentum_change").array({dp.x(), dp.y(), dp.z()});
  j.end_object();

  // The figures a run is judged by, at the top level: a uniform flow's worst deviation over
  // the steps (null unless [exact] kind = "free_stream"), and the totals' change.
  j.key("max_freestream_deviation");
  if (s.max_freestream_deviation) {
    j.value(*s.max_freestream_deviation);
  } else {
    j.null();
  }
  j.key("mass_relative_change").value(relative_change(s.start.mass, s.end.mass));
  j.key("energy_relative_change").value(relative_change(s.start.energy, s.end.energy));

  const InnerStatistics& in = s.inner;
  j.key("inner_iterations").begin_object();
  j.key("mean").value(in.mean_iterations()).key("max").value(in.max_iterations);
  j.key("total").value(in.iterations);
  j.key("worst_final_residual").value(in.worst_final_residual);
  j.key("worst_residual_drop").value(in.worst_residual_drop);
  j.key("stops").begin_object();
  j.key("relative_drop").value(in.stops[static_cast<std::size_t>(evtol::mgfv::InnerStop::relative_drop)]);
  j.key("absolute_floor").value(in.stops[static_cast<std::size_t>(evtol::mgfv::InnerStop::absolute_floor)]);
  j.key("iteration_cap").value(in.stops[static_cast<std::size_t>(evtol::mgfv::InnerStop::iteration_cap)]);
  j.end_object();
  j.end_object();

  j.key("error");
  if (s.error) {
    j.begin_object();
    j.key("kind").value(s.error->kind).key("time").value(s.error->time);
    for (const auto& [name, v] : s.error->values) j.key(name).value(v);
    j.end_object();
  } else {
    j.null();
  }

  // The walls: the work they did on the gas (the energy change a moving closed box sees beyond
  // the inner residual) and the force on them at the end.
  j.key("walls").begin_object();
  for (const WallRecord& w : s.walls) {
    j.key(w.tag).begin_object();
    j.key("kind").value(w.kind).key("work").value(w.work);
    j.key("force_end").array({w.force_end.x(), w.force_end.y(), w.force_end.z()});
    j.end_object();
  }
  j.end_object();

  if (!s.domains.empty()) write_tree(j, s);

  j.key("outputs").begin_object();
  j.key("flow_files").value(s.flow_files).key("last_saved_step").value(s.last_saved_step);
  j.key("cells_csv").value(s.cells_csv);
  j.end_object();
  j.key("wall_time_s").value(s.wall_time_s);
  j.end_object();
  write_text(path, j.str());
}

}  // namespace evtol::app::flow
