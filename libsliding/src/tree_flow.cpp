#include "sliding/tree_flow.hpp"

#include <chrono>
#include <exception>

#include <fmt/format.h>
#include "common/clock.hpp"

namespace evtol::sliding {
namespace {

std::vector<evtol::mgfv::BoundaryCondition> composite_conditions(const DomainTree& tree, const CompositeGrid& grid,
                                                          const TreeConditions& conditions) {
  if (static_cast<int>(conditions.size()) != tree.size()) {
    throw TreeError(fmt::format("{} sets of boundary conditions for a tree of {} domains", conditions.size(), tree.size()));
  }
  std::vector<evtol::mgfv::BoundaryCondition> out(grid.tag_names.size());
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
        out[g].kind = evtol::mgfv::BoundaryKind::interface;
      } else if (!given.contains(tag)) {
        throw TreeError(fmt::format("domain '{}': its tag '{}' has no boundary condition", d.name, tag));
      }
    }
  }
  return out;
}

// The interfaces' coupling faces one after the other, in one allocation.
evtol::mgfv::CouplingFaces joined(const std::vector<evtol::mgfv::CouplingFaces>& parts) {
  Eigen::Index total = 0;
  for (const evtol::mgfv::CouplingFaces& p : parts) total += p.size();
  evtol::mgfv::CouplingFaces all;
  all.cell_a.reserve(static_cast<std::size_t>(total));
  all.cell_b.reserve(static_cast<std::size_t>(total));
  all.swept.reserve(static_cast<std::size_t>(total));
  all.mean_area.resize(3, total);
  all.centre.resize(3, total);
  Eigen::Index at = 0;
  for (const evtol::mgfv::CouplingFaces& p : parts) {
    all.cell_a.insert(all.cell_a.end(), p.cell_a.begin(), p.cell_a.end());
    all.cell_b.insert(all.cell_b.end(), p.cell_b.begin(), p.cell_b.end());
    all.swept.insert(all.swept.end(), p.swept.begin(), p.swept.end());
    all.mean_area.middleCols(at, p.size()) = p.mean_area;
    all.centre.middleCols(at, p.size()) = p.centre;
    at += p.size();
  }
  return all;
}

}  // namespace

TreeFlow::TreeFlow(DomainTree tree, const TreeConditions& conditions, evtol::mgfv::OperatorSettings settings,
                   InterfaceSettings interfaces)
    : tree_(std::move(tree)),
      grid_(composite_grid(tree_)),
      op_(grid_.topology, composite_conditions(tree_, grid_, conditions), settings) {
  for (int k = 1; k < tree_.size(); ++k) interfaces_.emplace_back(tree_, grid_, k, interfaces);
}

Eigen::Matrix3Xd TreeFlow::nodes(const RelativeMotions& motions) const {
  return composite_nodes(tree_, grid_, world_poses(tree_, motions));
}

void TreeFlow::begin_step(const RelativeMotions& old_motions, const RelativeMotions& new_motions, double dt,
                          const evtol::mgfv::States& q_old) {
  auto start = std::chrono::steady_clock::now();
  const std::vector<RigidMotion> p0 = world_poses(tree_, old_motions), p1 = world_poses(tree_, new_motions);
  const Eigen::Matrix3Xd x0 = composite_nodes(tree_, grid_, p0), x1 = composite_nodes(tree_, grid_, p1);
  times_.grid_motion = seconds_since(start);
  start = std::chrono::steady_clock::now();
  op_.begin_step(x0, x1, dt, q_old);
  times_.geometry = seconds_since(start);
  start = std::chrono::steady_clock::now();
  // The interfaces are independent: each couples into its own faces, on as many threads as
  // there are, and they are joined in interface order afterwards, so the result does not depend
  // on the thread count. The first interface (in that order) that fails is reported, as a loop
  // in order would report it.
  const auto n = static_cast<std::int32_t>(interfaces_.size());
  std::vector<evtol::mgfv::CouplingFaces> faces(interfaces_.size());
  std::vector<InterfaceReport> reports(interfaces_.size());
  std::vector<std::exception_ptr> failed(interfaces_.size());
#pragma omp parallel for schedule(dynamic, 1)
  for (std::int32_t i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(interfaces_[i].child());
    const Eigen::Vector3d& c = tree_.domain(static_cast<int>(k)).centre;
    const Eigen::Vector3d centre = 0.5 * (p0[k].apply(c) + p1[k].apply(c));
    try {
      reports[i] = interfaces_[i].couple(op_.topology(), op_.geometry(), x0, x1, centre, faces[i]);
    } catch (...) {
      failed[i] = std::current_exception();
    }
  }
  reports_.clear();
  for (std::size_t i = 0; i < failed.size(); ++i) {
    if (failed[i]) std::rethrow_exception(failed[i]);
    reports_.push_back(reports[i]);
  }
  const evtol::mgfv::CouplingFaces coupling = joined(faces);
  op_.set_coupling_faces(coupling);
  times_.interfaces = seconds_since(start);
}

}  // namespace evtol::sliding
