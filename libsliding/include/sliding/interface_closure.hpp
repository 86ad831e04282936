#pragma once
// The closure of a sliding interface's sub-faces (docs/design.md, libsliding). The sub-faces are
// the edges of a bipartite graph between the faces of side a and of side b; each carries a
// 4-D normal (mean area vector, swept volume), first estimated from the geometric overlap.
// The correction is the smallest change, weighted by 1/w (w the sub-face area, so that slivers
// stay slivers), after which every face's sub-faces add up exactly to a target: its own 4-D
// normal on side a, the negative of its own on side b. With Lagrange multipliers the change of
// sub-face s is w_s (lambda_a(s) - nu_b(s)), where [lambda; nu] solves the weighted graph
// Laplacian  L [lambda; nu] = [target_a - sum_a n0; sum_b n0 - target_b]. L has one constant
// null vector per connected component; the system is consistent when the targets of both
// sides sum to the same total, which closed interface surfaces (summing to zero) make so. One
// node per component is held at zero and the rest is solved by a sparse Cholesky
// factorisation (SuiteSparse CHOLMOD), once for the four components.
// A one-sided sub-face (face -1 on the other side: a part of a face that the other side does
// not cover) has one multiplier only; it grounds its component, which then needs neither the
// consistency nor a held node: the one-sided sub-faces take up what the two sides' totals
// differ by.
#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace evtol::sliding {

using Normals4 = Eigen::Matrix<double, 4, Eigen::Dynamic>;  // rows: area x, y, z, swept volume

struct ClosureGraph {
  std::int32_t faces_a = 0, faces_b = 0;
  std::vector<std::int32_t> face_a, face_b;  // per sub-face: its face on either side, -1 if one-sided
  std::vector<double> weight;                // per sub-face, > 0
};

/// Corrects `normals` (4 x sub-faces) in place so that they close on the targets (4 x faces of
/// each side). Throws std::invalid_argument for inconsistent sizes, a face index out of
/// range or a weight that is not positive, std::runtime_error if the factorisation fails.
void close_sub_faces(const ClosureGraph& graph, const Normals4& target_a, const Normals4& target_b, Normals4& normals);

/// The largest mismatch of a side's sums against its targets, each face's relative to the
/// length of its own target's area part: max_f |sum_s n_s - target_f| / |target_f area|.
/// Returns the area part's and the swept part's (relative to |area|^{3/2}) worst values.
struct ClosureError {
  double area = 0.0;
  double swept = 0.0;
};
[[nodiscard]] ClosureError closure_error(const ClosureGraph& graph, const Normals4& targets, const Normals4& normals,
                                         bool side_a);

}  // namespace evtol::sliding
