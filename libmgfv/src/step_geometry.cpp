#include "mgfv/step_geometry.hpp"

#include "mgfv/space_time.hpp"

namespace evtol::mgfv {
namespace {

// Volume of every cell at one level, by the divergence theorem over the face triangles, each
// cell measured from its own reference node so that round-off scales with the cell, not with
// the distance of the grid from the origin.
std::vector<double> cell_volumes(const SolverTopology& t, const NodePositions& x) {
  std::vector<double> v(static_cast<std::size_t>(t.cells), 0.0);
  for (std::int32_t f = 0; f < t.faces(); ++f) {
    const std::int32_t o = t.owner[f], nb = t.neighbour[f];
    const Eigen::Vector3d ro = x.col(t.cell_reference_node[o]);
    for (std::int32_t k = t.tri_offset[f]; k < t.tri_offset[f + 1]; ++k) {
      const auto& tri = t.tris[k];
      const Eigen::Vector3d a = x.col(tri[0]), b = x.col(tri[1]), c = x.col(tri[2]);
      v[o] += (a - ro).dot((b - ro).cross(c - ro)) / 6.0;
      if (nb >= 0) {
        const Eigen::Vector3d rn = x.col(t.cell_reference_node[nb]);
        v[nb] -= (a - rn).dot((b - rn).cross(c - rn)) / 6.0;
      }
    }
  }
  return v;
}

// The area-weighted centroid of face f's triangles at one level.
Eigen::Vector3d face_centroid(const SolverTopology& t, std::int32_t f, const NodePositions& x) {
  double area_sum = 0.0;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (std::int32_t k = t.tri_offset[f]; k < t.tri_offset[f + 1]; ++k) {
    const auto& tri = t.tris[k];
    const double a = triangle_area_vector(x.col(tri[0]), x.col(tri[1]), x.col(tri[2])).norm();
    centre += a * (x.col(tri[0]) + x.col(tri[1]) + x.col(tri[2])) / 3.0;
    area_sum += a;
  }
  return centre / area_sum;
}

}  // namespace

Eigen::Matrix3Xd face_velocities(const SolverTopology& t, const NodePositions& x0, const NodePositions& x1,
                                 double dt) {
  Eigen::Matrix3Xd v(3, t.faces());
#pragma omp parallel for schedule(static)
  for (std::int32_t f = 0; f < t.faces(); ++f) v.col(f) = (face_centroid(t, f, x1) - face_centroid(t, f, x0)) / dt;
  return v;
}

StepGeometry step_geometry(const SolverTopology& t, const NodePositions& x0, const NodePositions& x1) {
  StepGeometry g;
  const auto nf = static_cast<Eigen::Index>(t.faces());
  g.mean_area.setZero(3, nf);
  g.swept.assign(static_cast<std::size_t>(nf), 0.0);
  g.face_centre.setZero(3, nf);
  const NodePositions xh = 0.5 * (x0 + x1);
  for (std::int32_t f = 0; f < t.faces(); ++f) {
    for (std::int32_t k = t.tri_offset[f]; k < t.tri_offset[f + 1]; ++k) {
      const auto& tri = t.tris[k];
      const SpaceTimeArea st = space_time_triangle(x0.col(tri[0]), x0.col(tri[1]), x0.col(tri[2]), x1.col(tri[0]),
                                                   x1.col(tri[1]), x1.col(tri[2]));
      g.mean_area.col(f) += st.mean_area;
      g.swept[f] += st.swept_volume;
    }
    g.face_centre.col(f) = face_centroid(t, f, xh);
  }
  g.volume_old = cell_volumes(t, x0);
  g.volume_new = cell_volumes(t, x1);

  // Cell centroids at the half level: volume-weighted centroids of the tetrahedra the face
  // triangles make with the cell's reference node.
  const std::vector<double> vh = cell_volumes(t, xh);
  g.cell_centre.setZero(3, t.cells);
  for (std::int32_t f = 0; f < t.faces(); ++f) {
    for (const std::int32_t c : {t.owner[f], t.neighbour[f]}) {
      if (c < 0) continue;
      const double sign = c == t.owner[f] ? 1.0 : -1.0;
      const Eigen::Vector3d r = xh.col(t.cell_reference_node[c]);
      for (std::int32_t k = t.tri_offset[f]; k < t.tri_offset[f + 1]; ++k) {
        const auto& tri = t.tris[k];
        const Eigen::Vector3d a = xh.col(tri[0]), b = xh.col(tri[1]), cc = xh.col(tri[2]);
        const double v = sign * (a - r).dot((b - r).cross(cc - r)) / 6.0;
        g.cell_centre.col(c) += v * (r + a + b + cc) / 4.0;
      }
    }
  }
  for (std::int32_t c = 0; c < t.cells; ++c) g.cell_centre.col(c) /= vh[c];
  g.volume_half = vh;
  return g;
}

}  // namespace evtol::mgfv
