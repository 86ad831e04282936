#include "sliding/domain_tree.hpp"

#include <cmath>

#include <Eigen/LU>
#include <fmt/format.h>

namespace evtol::sliding {
namespace {

double size_of(const evtol::mgfv::Mesh& mesh) {
  if (mesh.num_nodes() == 0) return 1.0;
  Eigen::Vector3d lo = mesh.nodes()[0], hi = lo;
  for (evtol::mgfv::Index n = 1; n < mesh.num_nodes(); ++n) {
    lo = lo.cwiseMin(mesh.nodes()[n]);
    hi = hi.cwiseMax(mesh.nodes()[n]);
  }
  return std::max((hi - lo).norm(), 1e-300);
}

void require_tag(const Domain& d, const std::string& tag, const std::string& role) {
  const evtol::mgfv::Index t = d.mesh.find_tag(tag);
  if (tag.empty() || t == evtol::mgfv::no_tag) {
    throw TreeError(fmt::format("domain '{}': the {} tag '{}' is not a tag of its mesh", d.name, role, tag));
  }
  if (d.mesh.tag_faces_end(t) == d.mesh.tag_faces_begin(t)) {
    throw TreeError(fmt::format("domain '{}': the {} tag '{}' has no faces", d.name, role, tag));
  }
}

}  // namespace

const char* to_string(DomainShape shape) {
  switch (shape) {
    case DomainShape::root: return "root";
    case DomainShape::sphere: return "sphere";
    case DomainShape::cylinder: return "cylinder";
  }
  return "?";
}

int DomainTree::find(const std::string& name) const {
  for (int k = 0; k < size(); ++k) {
    if (domains_[static_cast<std::size_t>(k)].name == name) return k;
  }
  return -1;
}

int DomainTree::add_root(std::string name, evtol::mgfv::Mesh mesh) {
  if (!domains_.empty()) throw TreeError(fmt::format("domain '{}': the tree has a root already", name));
  if (name.empty()) throw TreeError("the root domain needs a name");
  if (!mesh.faces_built()) mesh.build_faces();
  Domain d;
  d.name = std::move(name);
  d.mesh = std::move(mesh);
  domains_.push_back(std::move(d));
  return 0;
}

int DomainTree::add_child(std::string name, evtol::mgfv::Mesh mesh, int parent, DomainShape shape,
                          const Eigen::Vector3d& centre, const Eigen::Vector3d& axis, std::string tag_in_self,
                          std::string tag_in_parent) {
  if (name.empty()) throw TreeError("a child domain needs a name");
  if (find(name) >= 0) throw TreeError(fmt::format("domain '{}': the name is used already", name));
  if (parent < 0 || parent >= size()) {
    throw TreeError(fmt::format("domain '{}': parent {} is not a domain of the tree ({} domains)", name, parent, size()));
  }
  if (shape == DomainShape::root) throw TreeError(fmt::format("domain '{}': a child is a sphere or a cylinder", name));
  const double a = axis.norm();
  if (!(a > 0.0) || !std::isfinite(a) || !centre.allFinite()) {
    throw TreeError(fmt::format("domain '{}': the centre and axis must be finite, the axis nonzero", name));
  }
  if (!mesh.faces_built()) mesh.build_faces();
  Domain d;
  d.name = std::move(name);
  d.mesh = std::move(mesh);
  d.parent = parent;
  d.shape = shape;
  d.centre = centre;
  d.axis = axis / a;
  d.interface_tag_in_self = std::move(tag_in_self);
  d.interface_tag_in_parent = std::move(tag_in_parent);
  require_tag(d, d.interface_tag_in_self, "interface");
  const Domain& p = domains_[static_cast<std::size_t>(parent)];
  const evtol::mgfv::Index t = p.mesh.find_tag(d.interface_tag_in_parent);
  if (d.interface_tag_in_parent.empty() || t == evtol::mgfv::no_tag || p.mesh.tag_faces_end(t) == p.mesh.tag_faces_begin(t)) {
    throw TreeError(fmt::format("domain '{}': its parent '{}' has no faces tagged '{}' for the interface", d.name,
                                p.name, d.interface_tag_in_parent));
  }
  for (const Domain& other : domains_) {
    if (other.parent == parent && other.interface_tag_in_parent == d.interface_tag_in_parent) {
      throw TreeError(fmt::format("domain '{}': the parent's tag '{}' is the interface of '{}' already", d.name,
                                  d.interface_tag_in_parent, other.name));
    }
  }
  domains_.push_back(std::move(d));
  return size() - 1;
}

RelativeMotions reference_motions(const DomainTree& tree) { return RelativeMotions(static_cast<std::size_t>(tree.size())); }

void check_motions(const DomainTree& tree, const RelativeMotions& motions, double tolerance) {
  if (static_cast<int>(motions.size()) != tree.size()) {
    throw TreeError(fmt::format("{} motions for a tree of {} domains", motions.size(), tree.size()));
  }
  for (int k = 0; k < tree.size(); ++k) {
    const Domain& d = tree.domain(k);
    const RigidMotion& m = motions[static_cast<std::size_t>(k)];
    if (!m.rotation.allFinite() || !m.translation.allFinite()) {
      throw TreeError(fmt::format("domain '{}': its motion is not finite", d.name));
    }
    const double orthogonality = (m.rotation.transpose() * m.rotation - Eigen::Matrix3d::Identity()).norm();
    if (orthogonality > 1e-9 || m.rotation.determinant() < 0.0) {
      throw TreeError(fmt::format("domain '{}': its motion is not a proper rotation (|R^T R - I| = {:.3g})", d.name,
                                  orthogonality));
    }
    const double size = size_of(d.mesh);
    if (d.shape == DomainShape::root) {
      const double turn = (m.rotation - Eigen::Matrix3d::Identity()).norm();
      if (turn > tolerance) {
        throw TreeError(fmt::format("domain '{}': the root may only translate, but its motion turns it (|R - I| = {:.3g})",
                                    d.name, turn));
      }
      continue;
    }
    const double shift = (m.apply(d.centre) - d.centre).norm() / size;
    if (shift > tolerance) {
      throw TreeError(fmt::format("domain '{}': its motion moves its centre off itself by {:.3g} of its size, which "
                                  "would open a gap or an overlap at its interface",
                                  d.name, shift));
    }
    if (d.shape == DomainShape::cylinder) {
      const double tilt = (m.rotation * d.axis - d.axis).norm();
      if (tilt > tolerance) {
        throw TreeError(fmt::format("domain '{}': a cylinder may only turn about its own axis, but its motion tilts the "
                                    "axis by {:.3g} rad, which would open a gap or an overlap at its interface",
                                    d.name, 2.0 * std::asin(std::min(1.0, tilt / 2.0))));
      }
    }
  }
}

std::vector<RigidMotion> world_poses(const DomainTree& tree, const RelativeMotions& motions) {
  check_motions(tree, motions);
  std::vector<RigidMotion> poses(motions.size());
  for (int k = 0; k < tree.size(); ++k) {
    const int p = tree.domain(k).parent;
    // Parents come before their children (add_child needs an existing parent).
    poses[static_cast<std::size_t>(k)] =
        p < 0 ? motions[0] : poses[static_cast<std::size_t>(p)] * motions[static_cast<std::size_t>(k)];
  }
  return poses;
}

}  // namespace evtol::sliding
