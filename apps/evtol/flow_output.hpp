#pragma once
// What `evtol flow` writes: a VTK time series indexed by flow.pvd, readable by ParaView (per
// saved step flow/step_NNNNNN.vtu for one mesh, or flow/step_NNNNNN.vtm, a multiblock file with
// one block per domain, for a tree), cells.csv at the end on request, and summary.json.
#include <algorithm>
#include <array>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "mgfv/dual_time.hpp"
#include "mgfv/euler_operator.hpp"
#include "mgfv/ideal_gas.hpp"
#include "mgfv/mesh.hpp"
#include "io/vtk_series.hpp"
#include "output_dir.hpp"


namespace evtol::app::flow {

using io::VtkSeries;


/// cells.csv: x, y, z (cell centroid), rho, u, v, w, p per cell.
void write_cells_csv(const std::filesystem::path& path, const Eigen::Matrix3Xd& centres, const evtol::mgfv::States& q,
                     const evtol::mgfv::IdealGas& gas);

/// Volume integrals of the conserved variables, and the kinetic energy of the flow relative to
/// a velocity u_inf: sum over the cells of V rho |u - u_inf|^2 / 2.
struct Totals {
  double mass = 0.0;
  Eigen::Vector3d momentum = Eigen::Vector3d::Zero();
  double energy = 0.0;
  double kinetic_energy = 0.0;
};
[[nodiscard]] Totals totals(const std::vector<double>& volumes, const evtol::mgfv::States& q,
                            const Eigen::Vector3d& u_inf);

/// The inner (pseudo-time) iterations over the run.
struct InnerStatistics {
  int steps = 0;
  long long iterations = 0;
  int max_iterations = 0;
  double worst_final_residual = 0.0;  // largest final RMS residual of a step
  double worst_residual_drop = 0.0;   // largest final / first residual of a step
  std::array<int, 3> stops{};         // by evtol::mgfv::InnerStop
  long long hlle_faces = 0;  // faces whose flux came from HLLE, summed over the steps (each step's last residual)
  int max_hlle_faces = 0;    // ... in one step, at most
  void add(const evtol::mgfv::InnerReport& r, int hlle_faces_of_step);
  [[nodiscard]] double mean_iterations() const { return steps > 0 ? static_cast<double>(iterations) / steps : 0.0; }
  [[nodiscard]] int capped() const { return stops[static_cast<std::size_t>(evtol::mgfv::InnerStop::iteration_cap)]; }
  /// The steps that ended at the iteration cap over all steps (0 without a step).
  [[nodiscard]] double capped_fraction() const { return steps > 0 ? static_cast<double>(capped()) / steps : 0.0; }
};

/// Error norms against an exact solution at a time.
struct ErrorNorms {
  std::string kind;
  double time = 0.0;
  std::vector<std::pair<std::string, double>> values;
};

struct MeshInfo {
  std::string generator;
  int cells = 0, nodes = 0, faces = 0, boundary_faces = 0;
  std::array<int, evtol::mgfv::num_cell_types> cells_by_type{};
  double volume_start = 0.0, volume_end = 0.0;
  bool renumbered = false;
  int bandwidth_before = 0, bandwidth_after = 0;
};

/// What the fluid did on a wall tag over the run: the work the moving faces did on it and the
/// force at the end (from the fluxes the update used, EulerOperator::wall_loads).
struct WallRecord {
  std::string tag, kind;
  double work = 0.0;
  Eigen::Vector3d force_end = Eigen::Vector3d::Zero();
};

/// A domain of a tree.
struct DomainRecord {
  std::string name, parent, shape, mesh;  // parent empty for the root; mesh: generator or file
  int cells = 0;
};

/// A sliding interface over the run: the worst closure errors of its sub-faces' 4-D normals
/// on either side, after the correction (what the fluxes use) and before it (the geometric
/// estimate), the sub-face counts and the two sides' areas (of the last step).
struct ClosureWorst {
  double area = 0.0, swept = 0.0;
  void add(double a, double s) {
    area = std::max(area, a);
    swept = std::max(swept, s);
  }
};
struct InterfaceRecord {
  std::string child, parent;
  ClosureWorst after_child, after_parent, before_child, before_parent;
  int sub_faces_min = 0, sub_faces_max = 0;
  double area_child = 0.0, area_parent = 0.0;
  int steps = 0;
};

struct FlowSummary {
  std::string case_name, source;
  std::string status = "completed";  // or "diverged", "failed"
  std::string message;               // what went wrong, when it did
  MeshInfo mesh;
  std::string motion, limiter;
  int order = 2;
  int steps_planned = 0;
  int steps = 0;  // physical steps completed
  double dt = 0.0, end_time = 0.0, final_time = 0.0;
  std::optional<int> failed_step;
  Totals start, end;
  InnerStatistics inner;
  std::optional<ErrorNorms> error;
  std::vector<WallRecord> walls;
  std::optional<double> max_freestream_deviation;  // exact kind free_stream: max |q - q_inf| over the steps
  std::vector<DomainRecord> domains;               // a tree case's
  std::vector<InterfaceRecord> interfaces;         // a tree case's, one per child
  int flow_files = 0;  // .vtu or .vtm
  int last_saved_step = -1;
  bool cells_csv = false;
  double wall_time_s = 0.0;

  /// The kinetic energy relative to the default velocity at the end over that at the start;
  /// none when the start has none.
  [[nodiscard]] std::optional<double> kinetic_energy_ratio() const {
    if (!(start.kinetic_energy > 0.0)) return std::nullopt;
    return end.kinetic_energy / start.kinetic_energy;
  }
};

void write_summary(const FlowSummary& s, const std::filesystem::path& path);

}  // namespace evtol::app::flow
