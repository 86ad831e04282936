#pragma once
// The domain tree of a multi-axis sliding mesh (docs/design.md, libsliding): each domain has a mesh,
// a parent and a rigid motion relative to it. The root (the outer domain) only translates: the
// moving computational domain that follows the aircraft. A sphere child may rotate about any
// axis through its centre, a cylinder child about its own axis only; either motion maps the
// child's outer surface onto itself, so the interface with the parent never opens a gap.
//
// Poses compose world <- parent <- child. A domain's mesh holds its nodes at the reference
// pose (every relative motion the identity); its relative motion R_k is a rigid motion of that
// reference space which must fix its centre (and, for a cylinder, its axis). The world pose of
// domain k is P_k = P_parent R_k, with P_root a translation. The model (this tree) is fixed;
// the motions are the changing state, passed in per time level.
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "mgfv/mesh.hpp"
#include "sliding/rigid_motion.hpp"

namespace evtol::sliding {

enum class DomainShape { root, sphere, cylinder };

[[nodiscard]] const char* to_string(DomainShape shape);

struct Domain {
  std::string name;
  evtol::mgfv::Mesh mesh;  // faces built, nodes at the reference pose
  int parent = -1;  // -1 for the root
  DomainShape shape = DomainShape::root;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // reference pose (sphere, cylinder)
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();   // unit; the cylinder's axis
  // The interface with the parent: the child's own outer surface and the hole in the parent.
  std::string interface_tag_in_self;
  std::string interface_tag_in_parent;
};

/// A bad tree or a motion that would open a gap or an overlap; the message names the domain.
class TreeError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

class DomainTree {
 public:
  /// The root: translation only. Builds the mesh's faces if needed. Throws TreeError if the
  /// tree has a root already or the name is empty.
  int add_root(std::string name, evtol::mgfv::Mesh mesh);
  /// A child of `parent` that rotates about `centre` (sphere: any axis) or about the line
  /// through `centre` along `axis` (cylinder). The interface is the child's faces tagged
  /// `tag_in_self` against the parent's faces tagged `tag_in_parent`. Throws TreeError for an
  /// unknown parent, a repeated name, a root shape, a zero axis, or a tag missing or without
  /// faces on either side (naming the domain and the tag).
  int add_child(std::string name, evtol::mgfv::Mesh mesh, int parent, DomainShape shape, const Eigen::Vector3d& centre,
                const Eigen::Vector3d& axis, std::string tag_in_self, std::string tag_in_parent);

  [[nodiscard]] const std::vector<Domain>& domains() const { return domains_; }
  [[nodiscard]] const Domain& domain(int k) const { return domains_.at(static_cast<std::size_t>(k)); }
  [[nodiscard]] int size() const { return static_cast<int>(domains_.size()); }
  /// The index of the domain called `name`, or -1.
  [[nodiscard]] int find(const std::string& name) const;

 private:
  std::vector<Domain> domains_;
};

/// Motions relative to the parents, one per domain (the root's relative to the world).
using RelativeMotions = std::vector<RigidMotion>;

/// The identity for every domain: the reference pose.
[[nodiscard]] RelativeMotions reference_motions(const DomainTree& tree);

/// Throws TreeError, naming the domain and by how much, unless the root's motion is a pure
/// translation, every sphere child's motion fixes its centre and every cylinder child's fixes
/// its centre and its axis, to `tolerance` relative to the domain's size (its mesh's bounding
/// box diagonal); also for a count that is not one motion per domain.
void check_motions(const DomainTree& tree, const RelativeMotions& motions, double tolerance = 1e-10);

/// World poses P_k = P_parent R_k (after check_motions).
[[nodiscard]] std::vector<RigidMotion> world_poses(const DomainTree& tree, const RelativeMotions& motions);

}  // namespace evtol::sliding
