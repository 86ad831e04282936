#include "sliding/tree_flow.hpp"

#include <chrono>

#include <fmt/format.h>

namespace sliding {
namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

std::vector<mgfv::BoundaryCondition> composite_conditions(const DomainTree& tree, const CompositeGrid& grid,
                                                          const TreeConditions& conditions) {
  if (static_cast<int>(conditions.size()) != tree.size()) {
    throw TreeError(fmt::format("{} sets of boundary conditions for a tree of {} domains", conditions.size(), tree.size()));
  }
  std::vector<mgfv::BoundaryCondition> out(grid.tag_names.size());
  std::vector<char> is_interface(grid.tag_names.size(), 0);
  for (int k = 0; k < tree.size(); ++k) {
    const Domain& d = tree.domain(k);
    if (d.parent >= 0) {
      is_interface[grid.global_tag(k, d.interface_tag_in_self)] = 1;
      is_interface[grid.global_tag(d.parent, d.interface_tag_in_parent)] = 1;
    }
  }
  for (int k = 0; k < tree.size(); ++k) {
    const Domain& d = tree.domain(k);
    const auto& given = conditions[static_cast<std::size_t>(k)];
    for (const auto& [tag, bc] : given) {
      const std::int32_t g = grid.global_tag(k, tag);
      if (g < 0) throw TreeError(fmt::format("domain '{}': a boundary condition for '{}', which is not one of its tags", d.name, tag));
      if (is_interface[g]) {
        throw TreeError(fmt::format("domain '{}': '{}' is an interface; it takes no boundary condition", d.name, tag));
      }
      out[g] = bc;
    }
    for (const std::int32_t g : grid.tag_of[static_cast<std::size_t>(k)]) {
      const std::string& tag = grid.tag_local_names[g];
      if (is_interface[g]) {
        out[g].kind = mgfv::BoundaryKind::interface;
      } else if (!given.contains(tag)) {
        throw TreeError(fmt::format("domain '{}': its tag '{}' has no boundary condition", d.name, tag));
      }
    }
  }
  return out;
}

}  // namespace

TreeFlow::TreeFlow(DomainTree tree, const TreeConditions& conditions, mgfv::OperatorSettings settings)
    : tree_(std::move(tree)),
      grid_(composite_grid(tree_)),
      op_(grid_.topology, composite_conditions(tree_, grid_, conditions), settings) {
  for (int k = 1; k < tree_.size(); ++k) interfaces_.emplace_back(tree_, grid_, k);
}

Eigen::Matrix3Xd TreeFlow::nodes(const RelativeMotions& motions) const {
  return composite_nodes(tree_, grid_, world_poses(tree_, motions));
}

void TreeFlow::begin_step(const RelativeMotions& old_motions, const RelativeMotions& new_motions, double dt,
                          const mgfv::States& q_old) {
  auto start = std::chrono::steady_clock::now();
  const std::vector<RigidMotion> p0 = world_poses(tree_, old_motions), p1 = world_poses(tree_, new_motions);
  const Eigen::Matrix3Xd x0 = composite_nodes(tree_, grid_, p0), x1 = composite_nodes(tree_, grid_, p1);
  times_.grid_motion = seconds_since(start);
  start = std::chrono::steady_clock::now();
  op_.begin_step(x0, x1, dt, q_old);
  times_.geometry = seconds_since(start);
  start = std::chrono::steady_clock::now();
  mgfv::CouplingFaces coupling;
  reports_.clear();
  for (const SlidingInterface& i : interfaces_) {
    const int k = i.child();
    const Eigen::Vector3d& c = tree_.domain(k).centre;
    const Eigen::Vector3d centre = 0.5 * (p0[static_cast<std::size_t>(k)].apply(c) + p1[static_cast<std::size_t>(k)].apply(c));
    reports_.push_back(i.couple(op_.topology(), op_.geometry(), x0, x1, centre, coupling));
  }
  op_.set_coupling_faces(coupling);
  times_.interfaces = seconds_since(start);
}

}  // namespace sliding
