#pragma once
// One sliding interface of a domain tree: the child's outer surface (side a) against the hole
// in its parent (side b), both in the composite grid. Every physical step, couple() intersects
// the two sides at t^{n+1/2} (star_intersection.hpp), estimates each sub-face's 4-D normal
// from the overlap's share of either face's own (mean area vector, swept volume), merges the
// overlaps of one face pair into one sub-face, and corrects the normals so that they close
// exactly on both sides (interface_closure.hpp). The sub-faces become coupling faces of the
// flow operator: each carries one flux, shared by the child's cell and the parent's cell, so
// the interface is conservative, and every cell's 4-D normals still close, so uniform flow
// stays uniform to round-off.
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "mgfv/euler_operator.hpp"
#include "sliding/composite_grid.hpp"
#include "sliding/interface_closure.hpp"

namespace evtol::sliding {

/// A side whose faces find no partner on the other side; the message lists them.
class InterfaceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct InterfaceReport {
  std::int32_t sub_faces = 0;
  std::int32_t bridges = 0;  // of them, sub-faces that join groups of faces that only touch
  std::int32_t one_sided = 0;  // of them, walls of one side where the other does not cover it
  std::int32_t merged_slivers = 0;  // face pairs left without a sub-face of their own (InterfaceSettings)
  ClosureError before_a, before_b;  // of the geometric estimate
  ClosureError after_a, after_b;    // after the correction
  double area_a = 0.0, area_b = 0.0;  // total mean areas of the two sides
};

/// How couple() builds the sub-faces.
struct InterfaceSettings {
  // Face pairs that overlap in less than this fraction of the smaller face's area (a corner of
  // one face over a corner of the other: most of the pairs of two unrelated triangulations, a
  // small part of the area) get no sub-face of their own: the closure puts their share on the
  // pairs next to them, so both sides still close exactly, and every residual has fewer faces.
  // Pairs are kept wherever dropping them would leave a face without a sub-face or split the
  // overlap graph. 0 (the default here): every pair is a sub-face. Uniform flow, the closed
  // box's conservation and Sod's problem across a turning cylinder are tested with 0.03 as with
  // 0 (sliding_validation); the coupled flight uses 0.03 (evtol::fsi::CfdSettings). How many
  // sub-faces each fraction leaves on the aircraft grid: docs/results.md.
  double sliver_fraction = 0.0;
};

class SlidingInterface {
 public:
  /// The interface of `child` (not the root). Throws TreeError for a root.
  SlidingInterface(const DomainTree& tree, const CompositeGrid& grid, int child, InterfaceSettings settings = {});

  /// Appends this step's sub-faces to `out`. The geometry is the operator's of this step
  /// (before coupling faces are set); x_old, x_new the composite node positions; the centre is
  /// the child's at t^{n+1/2}. Throws InterfaceError listing (up to 10) faces of either side
  /// that overlap nothing on the other. Touches nothing but `out`, so different interfaces
  /// may couple at once (TreeFlow couples them in parallel).
  InterfaceReport couple(const evtol::mgfv::SolverTopology& topology, const evtol::mgfv::StepGeometry& geometry,
                         const Eigen::Matrix3Xd& x_old, const Eigen::Matrix3Xd& x_new, const Eigen::Vector3d& centre,
                         evtol::mgfv::CouplingFaces& out) const;

  [[nodiscard]] int child() const { return child_; }
  [[nodiscard]] const std::vector<std::int32_t>& faces_a() const { return faces_a_; }
  [[nodiscard]] const std::vector<std::int32_t>& faces_b() const { return faces_b_; }

 private:
  int child_ = 0;
  InterfaceSettings settings_;
  std::string name_;
  std::vector<std::int32_t> faces_a_, faces_b_;  // composite face indices of either side
};

}  // namespace evtol::sliding
