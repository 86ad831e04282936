#pragma once
// The tree layout of an `evtol flow` case: several sliding domains, each with its own mesh and
// motion, nested as libsliding's DomainTree (domain_tree.hpp). A case with [domain.<name>]
// tables is a tree case; it has no [mesh] and no [motion] (each domain carries its own), and
// its boundary conditions are [boundary.<domain>.<tag>]. Everything else ([initial], [time],
// [solver], [output], [exact]) is as in a single-domain case (flow_case.hpp).
//
//   [domain.<name>]  the root (no `parent`): [velocity = [0, 0, 0]], its translation speed.
//                    a child: parent = "<name>"; shape = "sphere" | "cylinder"; centre = [..];
//                    axis = [..] (the rotation axis; a cylinder's own axis); [rate = 0] (rad per
//                    unit time, right-handed about axis, relative to the parent);
//                    tag_in_self (its outer surface's tag), tag_in_parent (the hole's tag in the
//                    parent's mesh). Centre and axis are in the parent's reference frame.
//   [domain.<name>.mesh]  file = "..." (Gmsh .msh or VTK .vtu, relative to the case), or
//                    generator = "star_ball" | "star_shell" (mgfv/star_meshes.hpp) with
//                    cells = [a, b, c], [layers = 4], [growth = 1], [equal_angle_spacing = true];
//                    star_ball: shape = {..}, surface_tag; star_shell: inner = {..}, outer = {..},
//                    inner_tag, and outer_tag (all six cube faces) or outer_tags = {xmin, xmax,
//                    ymin, ymax, zmin, zmax} (per face of the grid frame's cube).
//                    A shape: kind = "box" (centre, half_extents; axis-aligned) | "sphere"
//                    (centre, radius) | "cylinder" (centre, axis, radius, half_height).
//   [boundary.<domain>.<tag>]  as [boundary.<tag>] of a single-domain case, for every tag of
//                    every domain except the interface tags, which the tree couples itself.
//
// Checked while reading (each error names the file, the key and the reason): one root, known
// parents and no loops; a generated child's outer shape is the domain's shape, centre and
// axis; a generated parent's hole is the same surface as its child's outer surface; the tags
// exist; conditions exactly for the non-interface tags.
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "case_file.hpp"
#include "flow_case.hpp"
#include "sliding/domain_tree.hpp"

namespace evtol::app::flow {

struct TreeDomainInfo {
  std::string name;
  std::string parent;       // empty for the root
  std::string mesh_source;  // "star_ball", "star_shell" or the file
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  // the root's translation speed
  double rate = 0.0;                                   // a child's rotation rate about its axis
};

struct TreeCase {
  evtol::sliding::DomainTree tree;             // meshes with faces, nodes at the reference pose
  std::vector<TreeDomainInfo> domains;  // in the tree's order (parents before children)
  std::vector<std::vector<Boundary>> boundaries;  // per domain, its non-interface tags'
  Eigen::Vector3d box_min = Eigen::Vector3d::Zero(), box_max = Eigen::Vector3d::Zero();  // all nodes
};

/// Reads the [domain.*] tables, generating or reading every mesh (so that the bounding box is
/// known to [exact] and the regions). CaseErrors name the file and key.
[[nodiscard]] std::shared_ptr<TreeCase> read_tree_domains(CaseFile& c);

/// Reads the [boundary.<domain>.<tag>] tables into tree.boundaries; `far` is the default
/// far-field state.
void read_tree_boundaries(CaseFile& c, TreeCase& tree, const evtol::mgfv::Primitive& far);

/// The motions relative to the parents at time t: the root translated by velocity t, every
/// child turned by rate t about its centre and axis.
[[nodiscard]] evtol::sliding::RelativeMotions tree_motions(const TreeCase& tree, double t);

}  // namespace evtol::app::flow
