#pragma once
// The geometry of one physical step t^n -> t^{n+1} of a moving grid: for every face its
// time-averaged area vector and swept volume (space_time.hpp), its centroid at t^{n+1/2}; for
// every cell its volumes at both levels and its centroid at t^{n+1/2}. All from the node
// positions at the two levels, through the faces' shared triangles, so that the swept volumes of
// each cell sum to V^{n+1} - V^n to round-off (the geometric conservation law).
#include <vector>

#include <Eigen/Core>

#include "mgfv/topology.hpp"

namespace evtol::mgfv {

using NodePositions = Eigen::Matrix3Xd;  // one column per node

struct StepGeometry {
  Eigen::Matrix3Xd mean_area;    // per face, S̄ (out of the owner)
  std::vector<double> swept;     // per face, volume swept along S̄ over the step
  Eigen::Matrix3Xd face_centre;  // per face, at t^{n+1/2}
  std::vector<double> volume_old, volume_new, volume_half;  // per cell
  Eigen::Matrix3Xd cell_centre;  // per cell, at t^{n+1/2}
};

/// Geometry of a step; a fixed grid is the case old = new (swept volumes exactly 0).
[[nodiscard]] StepGeometry step_geometry(const SolverTopology& topo, const NodePositions& old_nodes,
                                         const NodePositions& new_nodes);

/// Per face, the grid velocity over the step: the displacement of its area-weighted centroid
/// from t^n to t^{n+1} over dt (the velocity of the face's own frame; for a rigid motion, the
/// motion of the face's centre). The low-Mach fix measures the flow's Mach number against it.
[[nodiscard]] Eigen::Matrix3Xd face_velocities(const SolverTopology& topo, const NodePositions& old_nodes,
                                               const NodePositions& new_nodes, double dt);

}  // namespace evtol::mgfv
