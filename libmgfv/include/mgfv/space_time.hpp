#pragma once
// The space-time (4-D) normal of a face that moves between t^n and t^{n+1} (docs/method-notes.md §1).
// The MGFV control volume of a cell is the 4-D region its faces sweep; each side face
// contributes (Δt S̄, −V_swept): the time-averaged area vector and the volume the face sweeps.
// Both are computed per triangle of the face's one shared triangulation, for nodes that move
// linearly in time, by formulas exact in that case:
//   S(t) of a triangle is quadratic in t, so Simpson's rule S̄ = (S^n + 4 S^{n+1/2} + S^{n+1})/6
//   is its exact mean; the normal velocity is linear over the triangle, so the swept volume is
//   exactly d̄ · S̄ with d̄ the mean displacement of its three nodes.
// Summed over a closed cell, the swept volumes equal V^{n+1} − V^n to round-off (the cell
// volume is a cubic in t whose derivative is the flux of the node velocity through its faces):
// the geometric conservation law holds for any node motion, rigid or deforming.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "mgfv/mesh_geometry.hpp"

namespace evtol::mgfv {

struct SpaceTimeArea {
  Eigen::Vector3d mean_area = Eigen::Vector3d::Zero();  // S̄ over the step
  double swept_volume = 0.0;                            // volume swept, positive along S̄
};

/// One triangle moving linearly from (a0, b0, c0) to (a1, b1, c1) over the step.
[[nodiscard]] inline SpaceTimeArea space_time_triangle(const Eigen::Vector3d& a0, const Eigen::Vector3d& b0,
                                                       const Eigen::Vector3d& c0, const Eigen::Vector3d& a1,
                                                       const Eigen::Vector3d& b1, const Eigen::Vector3d& c1) {
  const Eigen::Vector3d s0 = triangle_area_vector(a0, b0, c0);
  const Eigen::Vector3d s1 = triangle_area_vector(a1, b1, c1);
  const Eigen::Vector3d sh = triangle_area_vector(0.5 * (a0 + a1), 0.5 * (b0 + b1), 0.5 * (c0 + c1));
  SpaceTimeArea st;
  st.mean_area = (s0 + 4.0 * sh + s1) / 6.0;
  st.swept_volume = st.mean_area.dot(((a1 - a0) + (b1 - b0) + (c1 - c0)) / 3.0);
  return st;
}

}  // namespace evtol::mgfv
