#pragma once
// All domains of a tree as one grid for the flow operator: the cells, nodes and faces of every
// domain side by side (domain k's cells are [cell_begin[k], cell_begin[k+1]), and likewise for
// nodes and faces), with one list of boundary tags named "<domain>/<tag>". The interfaces join
// the domains through coupling faces, set per step (sliding_interface.hpp); everything else in
// the grid is the domains' own, so a tree of one domain is exactly that domain's grid.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "mgfv/topology.hpp"
#include "sliding/domain_tree.hpp"

namespace evtol::sliding {

struct CompositeGrid {
  evtol::mgfv::SolverTopology topology;
  std::vector<std::int32_t> cell_begin, node_begin, face_begin;  // per domain + 1
  std::vector<std::string> tag_names;                            // global tag index -> "<domain>/<tag>"
  std::vector<int> tag_domain;                                   // global tag index -> domain
  std::vector<std::string> tag_local_names;                      // global tag index -> "<tag>"
  std::vector<std::vector<std::int32_t>> tag_of;                 // [domain][local tag] -> global tag

  /// The global tag of `tag` in domain k, or -1.
  [[nodiscard]] std::int32_t global_tag(int domain, const std::string& tag) const;
  /// The domain a cell of the composite grid belongs to.
  [[nodiscard]] int domain_of_cell(std::int32_t cell) const;
};

[[nodiscard]] CompositeGrid composite_grid(const DomainTree& tree);

/// The node positions of all domains at the given world poses (one per domain).
[[nodiscard]] Eigen::Matrix3Xd composite_nodes(const DomainTree& tree, const CompositeGrid& grid,
                                               const std::vector<RigidMotion>& poses);

}  // namespace evtol::sliding
