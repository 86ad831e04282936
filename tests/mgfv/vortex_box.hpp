#pragma once
// The box of the vortex validations: [-w, w]^2 in n x n columns, two cells thick in z (two
// layers, so that jitter moves the middle nodes), of hexahedra or of tetrahedra split from them,
// optionally jittered (0.2 of the shortest edge, seed 11).
#include "mgfv/mesh_generators.hpp"

namespace evtol::mgfv::testing {

enum class VortexCells { hexahedra, tetrahedra, jittered_tetrahedra };

inline Mesh vortex_box(VortexCells cells, int n, double half_width) {
  const double h = 2.0 * half_width / n;
  const Eigen::Vector3d lengths(2.0 * half_width, 2.0 * half_width, 2.0 * h);
  const Eigen::Vector3d origin(-half_width, -half_width, 0.0);
  Mesh mesh = cells == VortexCells::hexahedra ? box_hexahedra(n, n, 2, lengths, origin)
                                              : box_tetrahedra(n, n, 2, lengths, origin);
  if (cells == VortexCells::jittered_tetrahedra) jitter(mesh, 0.2, 11);
  return mesh;
}

}  // namespace evtol::mgfv::testing
