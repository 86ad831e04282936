#pragma once
// What the run loop of `evtol flow` (flow_command.cpp) needs of its grid, whether that is one
// moving mesh or a tree of sliding domains: the flow operator prepared per physical step, the
// node positions and cell centroids at a time (for the initial state, the outputs and the
// error norms), and the grid's own records for the summary. The single-mesh grid lives in
// flow_command.cpp; the tree's (libsliding's TreeFlow) here.
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "case_file.hpp"
#include "flow_case.hpp"
#include "flow_output.hpp"
#include "mgfv/euler_operator.hpp"

namespace evtol::app::flow {

struct CellsAt {
  std::vector<double> volume;
  Eigen::Matrix3Xd centre;
};

/// A wall tag whose loads the summary reports: its name, its kind, its tag in op().
struct WallTag {
  std::string name, kind;
  int tag = -1;
};

class FlowGrid {
 public:
  virtual ~FlowGrid() = default;

  [[nodiscard]] virtual evtol::mgfv::Index cells() const = 0;
  [[nodiscard]] virtual Eigen::Matrix3Xd nodes(double t) const = 0;
  [[nodiscard]] virtual CellsAt cells_at(double t) const = 0;
  /// Prepares op() for the step from t_old to t_new from the state q (throws what the motion
  /// or the interfaces refuse).
  virtual void begin_step(double t_old, double t_new, const evtol::mgfv::States& q) = 0;
  [[nodiscard]] virtual evtol::mgfv::EulerOperator& op() = 0;
  /// Where a cell of op() lies, for messages: "" for one mesh, " (cell 12 of domain 'sphere')".
  [[nodiscard]] virtual std::string where_is(evtol::mgfv::Index cell) const = 0;
  /// After a step was accepted: the grid records its own figures (the interfaces).
  virtual void step_accepted() {}
  /// The VTK series of this grid's cells.
  [[nodiscard]] virtual std::unique_ptr<VtkSeries> vtk_series() const = 0;
  /// Adds the grid's records (domains, interfaces) to the summary.
  virtual void add_to(FlowSummary& summary) const { (void)summary; }
  /// A line for the log describing the grid and its motion.
  [[nodiscard]] virtual std::string describe() const = 0;

  [[nodiscard]] const MeshInfo& mesh_info() const { return info_; }
  [[nodiscard]] const std::vector<WallTag>& walls() const { return walls_; }

 protected:
  MeshInfo info_;
  std::vector<WallTag> walls_;
};

/// The tree of the case (f.tree): its meshes checked, its conditions matched, its interfaces
/// coupled once for the first step so that a tree whose sides do not meet is refused before
/// anything is written. CaseErrors name the file and the domain.
[[nodiscard]] std::unique_ptr<FlowGrid> make_tree_grid(const FlowCase& f);

}  // namespace evtol::app::flow
