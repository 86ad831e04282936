#pragma once
// The flow operator of libmgfv on a domain tree: the composite grid of all domains, its
// interfaces, and per physical step the node positions from the domains' motions and the
// interfaces' coupling faces. The inner iterations are libmgfv's own (evtol::mgfv::solve_step on
// op()); since the coupling faces are faces of the operator, the fluxes across every
// interface are exchanged at every residual evaluation, i.e. at every inner stage.
#include <map>
#include <string>
#include <vector>

#include "mgfv/euler_operator.hpp"
#include "sliding/composite_grid.hpp"
#include "sliding/domain_tree.hpp"
#include "sliding/sliding_interface.hpp"

namespace evtol::sliding {

/// Per domain, the boundary condition of each of its tags except the interface tags (which
/// are set by the tree: the child's own and the parent's hole).
using TreeConditions = std::vector<std::map<std::string, evtol::mgfv::BoundaryCondition>>;

class TreeFlow {
 public:
  /// Throws TreeError naming the domain and tag for a tag without a condition, a condition for
  /// a tag that the domain's mesh does not have, or one given for an interface tag.
  TreeFlow(DomainTree tree, const TreeConditions& conditions, evtol::mgfv::OperatorSettings settings,
           InterfaceSettings interfaces = {});

  /// Moves the grids from the motions at t^n to those at t^{n+1} (check_motions on both),
  /// prepares the operator and couples every interface: the interfaces in parallel on the
  /// OpenMP threads, their coupling faces joined in interface order, so that the result is the
  /// same bit for bit on any thread count.
  void begin_step(const RelativeMotions& old_motions, const RelativeMotions& new_motions, double dt,
                  const evtol::mgfv::States& q_old);

  [[nodiscard]] evtol::mgfv::EulerOperator& op() { return op_; }
  [[nodiscard]] const evtol::mgfv::EulerOperator& op() const { return op_; }
  [[nodiscard]] const DomainTree& tree() const { return tree_; }
  [[nodiscard]] const CompositeGrid& grid() const { return grid_; }
  [[nodiscard]] const std::vector<SlidingInterface>& interfaces() const { return interfaces_; }
  /// The interfaces' reports of the last begin_step, in the order of interfaces().
  [[nodiscard]] const std::vector<InterfaceReport>& reports() const { return reports_; }
  /// Wall-clock seconds of the last begin_step's parts: node positions from the motions, the
  /// operator's step geometry, the interfaces (intersection, closure, coupling faces).
  struct StepTimes {
    double grid_motion = 0.0, geometry = 0.0, interfaces = 0.0;
  };
  [[nodiscard]] const StepTimes& last_times() const { return times_; }
  /// The composite node positions at the given motions.
  [[nodiscard]] Eigen::Matrix3Xd nodes(const RelativeMotions& motions) const;

 private:
  DomainTree tree_;
  CompositeGrid grid_;
  evtol::mgfv::EulerOperator op_;
  std::vector<SlidingInterface> interfaces_;
  std::vector<InterfaceReport> reports_;
  StepTimes times_;
};

}  // namespace evtol::sliding
