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
#include "output_dir.hpp"

class vtkUnstructuredGrid;

namespace evtol::app::flow {

/// The cells of a mesh as a VTK unstructured grid per saved step: the node positions at that
/// time and the cell data rho, velocity (3 components), p, Mach and cell_type (0 tetra,
/// 1 pyramid, 2 prism, 3 hexa, as mgfv::CellType). Prisms are written as VTK_WEDGE through
/// mgfv::vtk_wedge_to_prism.
///
/// One mesh is written as flow/step_NNNNNN.vtu. The domains of a tree (several meshes with
/// their names) are written as a multiblock file, flow/step_NNNNNN.vtm, with one named block
/// per domain in flow/step_NNNNNN/ (ParaView shows and hides them by name), each with a cell
/// array `domain` (the mesh's index). The nodes and states passed in are those of all meshes
/// side by side, in the order given.
class VtkSeries {
 public:
  explicit VtkSeries(const mgfv::Mesh& mesh);
  VtkSeries(const std::vector<const mgfv::Mesh*>& meshes, std::vector<std::string> names);
  ~VtkSeries();
  VtkSeries(const VtkSeries&) = delete;
  VtkSeries& operator=(const VtkSeries&) = delete;

  /// Writes flow/step_<step>.vtu or .vtm (six digits) into `out`.
  void write(const OutputDir& out, int step, double t, const Eigen::Matrix3Xd& nodes, const mgfv::States& q,
             const mgfv::IdealGas& gas);
  /// Sets the grids' nodes and cell data without writing (for pictures of them).
  void update(double t, const Eigen::Matrix3Xd& nodes, const mgfv::States& q, const mgfv::IdealGas& gas);
  /// All cells as last updated or written, in one grid (the domains appended in order, with
  /// their `domain` array): nodes and the cell arrays rho, velocity, p, Mach.
  [[nodiscard]] vtkUnstructuredGrid* grid();
  /// Writes the index of the files written so far, flow.pvd.
  void write_index(const OutputDir& out) const;

  [[nodiscard]] bool multiblock() const { return !names_.empty(); }
  [[nodiscard]] int files() const { return static_cast<int>(written_.size()); }
  /// The step of the last file written, -1 before the first.
  [[nodiscard]] int last_step() const { return written_.empty() ? -1 : written_.back().first; }
  /// The file of a step, relative to the output folder.
  [[nodiscard]] std::string step_file(int step) const;

 private:
  struct Block;
  std::vector<std::unique_ptr<Block>> blocks_;
  std::vector<std::string> names_;  // empty: one mesh, .vtu
  struct Appended;
  std::unique_ptr<Appended> all_;  // the blocks in one grid, made on the first call of grid()
  std::vector<std::pair<int, double>> written_;  // (step, t)
};

/// cells.csv: x, y, z (cell centroid), rho, u, v, w, p per cell.
void write_cells_csv(const std::filesystem::path& path, const Eigen::Matrix3Xd& centres, const mgfv::States& q,
                     const mgfv::IdealGas& gas);

/// Volume integrals of the conserved variables.
struct Totals {
  double mass = 0.0;
  Eigen::Vector3d momentum = Eigen::Vector3d::Zero();
  double energy = 0.0;
};
[[nodiscard]] Totals totals(const std::vector<double>& volumes, const mgfv::States& q);

/// The inner (pseudo-time) iterations over the run.
struct InnerStatistics {
  int steps = 0;
  long long iterations = 0;
  int max_iterations = 0;
  double worst_final_residual = 0.0;  // largest final RMS residual of a step
  double worst_residual_drop = 0.0;   // largest final / first residual of a step
  std::array<int, 3> stops{};         // by mgfv::InnerStop
  void add(const mgfv::InnerReport& r);
  [[nodiscard]] double mean_iterations() const { return steps > 0 ? static_cast<double>(iterations) / steps : 0.0; }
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
  std::array<int, mgfv::num_cell_types> cells_by_type{};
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
};

void write_summary(const FlowSummary& s, const std::filesystem::path& path);

}  // namespace evtol::app::flow
