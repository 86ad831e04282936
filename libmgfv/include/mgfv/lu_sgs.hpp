#pragma once
// An implicit pseudo-time update for the inner iterations: matrix-free LU-SGS (lower-upper
// symmetric Gauss–Seidel, Jameson & Yoon; in the matrix-free form for unstructured grids of
// Luo, Baum & Löhner, J. Comput. Phys. 146, 1998). Each inner iteration solves, approximately,
//   (Δt/Δτ + ∂R/∂q) Δq = -R(q)
// with the Jacobian of a first-order Rusanov flux at the flux level (the residual itself stays
// Roe + MUSCL: the update only has to converge, not be accurate). With the fluxes at
// q^θ = q^n + θ (q - q^n) (θ = OperatorSettings::flux_level, 1/2 by default) a face f between
// cells i and j contributes to row i
//   (θ Δt |S̄_f| / 2 V_i) [(A_i + λ_f) Δq_i + (A_j - λ_f) Δq_j],   λ_f = |u·n - v_gn| + c,
// the A_i terms of a closed cell are dropped (Σ_f A_i S̄_f ≈ 0), and θ A_j Δq_j is evaluated
// without a matrix as F_n(q_j^θ + θ Δq_j) - F_n(q_j^θ). The diagonal is then a scalar per cell,
//   D_i = 1 + (Δt / V_i) Σ_f λ_f |S̄_f| (1/cfl + θ/2),
// and one forward and one backward sweep over the cells give Δq. Boundary faces enter the
// diagonal only. Because the diagonal grows with the pseudo Courant number's inverse and the
// physical term 1 stays, the update is stable for any cfl (cfl → ∞ is an approximate Newton
// step), unlike the two-stage Runge–Kutta march.
//
// Threads: the cells are cut into a fixed number of contiguous ranges (blocks) that sweep in
// parallel, each ignoring its neighbours in other blocks (block Jacobi between blocks,
// Gauss–Seidel inside). The blocks depend on the cell count and the setting only, so the
// result is the same bit for bit on any number of threads. What a block learns reaches its
// neighbours only at the next update, so the blocks need a cell order that keeps neighbours
// close in index (reverse Cuthill–McKee, renumbering.hpp): on a flight grid in gmsh's order,
// 45 updates in 16 blocks dropped a step's residual 3.4-fold (median), in one block 24-fold;
// renumbered, 16 blocks drop it 20-fold.
#include <cstddef>
#include <vector>

#include "mgfv/euler_operator.hpp"

namespace evtol::mgfv {

class LuSgs {
 public:
  /// `blocks` contiguous ranges of cells (at least 1; fewer when there are fewer cells).
  explicit LuSgs(int blocks = 16);

  /// Δq = -M^{-1} r for the state q of the step that op.begin_step prepared, whose residual is r
  /// (op.residual(q, r)); cfl > 0 is the pseudo Courant number. prepare() and apply() in one.
  void update(const EulerOperator& op, const States& q, const States& r, double cfl, States& dq);

  /// Builds the approximate factorisation M = (D + L) D^{-1} (D + U) of Δt/Δτ + ∂R/∂q at q.
  void prepare(const EulerOperator& op, const States& q, double cfl);
  /// out = M^{-1} rhs (one forward and one backward sweep), for the q of the last prepare().
  void apply(const States& rhs, States& out) const;
  /// Per cell, the pseudo-time term Δt/Δτ = (Δt / V) Σ_f λ_f |S̄_f| / cfl of the last prepare().
  [[nodiscard]] const std::vector<double>& pseudo_term() const { return pseudo_; }
  /// Bytes held for the last prepare(): per face the wave speed, per cell the diagonal, the
  /// pseudo term and the state at the flux level with its velocity and pressure.
  [[nodiscard]] std::size_t bytes() const;

 private:
  int blocks_;
  const EulerOperator* op_ = nullptr;
  std::vector<double> speed_, diagonal_, pseudo_;
  States level_;  // q^n + θ (q - q^n)
  Eigen::Matrix<double, 4, Eigen::Dynamic> level_velocity_pressure_;  // its u and p, once per cell
};

}  // namespace evtol::mgfv
