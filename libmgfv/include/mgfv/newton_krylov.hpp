#pragma once
// An inexact Newton update for the inner iterations: the linear system of one pseudo-time step,
//   (Δt/Δτ + ∂R/∂q) Δq = -R(q),
// solved by GMRES (Saad & Schultz) with the LU-SGS factorisation (lu_sgs.hpp) as its right
// preconditioner, the Jacobian applied without a matrix as a directional difference of the
// residual itself,
//   (∂R/∂q) z ≈ (R(q + ε z) - R(q)) / ε,   ε = 1e-7 (1 + |q|) / |z|  (RMS norms),
// so that the update sees the operator as it is (Roe, MUSCL, the interfaces' coupling faces),
// where LU-SGS alone sees a first-order Rusanov linearisation and converges slowly on the long,
// smooth acoustic waves of a large physical step (its rate per sweep falls like 1 - 1/σ with
// the acoustic Courant number σ; GMRES needs of the order of sqrt(σ) products). Each Krylov
// product costs one residual evaluation; the limiters make R only piecewise smooth, which the
// loose linear tolerance (a forcing term of 0.1 by default) tolerates.
#include "mgfv/euler_operator.hpp"
#include "mgfv/lu_sgs.hpp"

namespace evtol::mgfv {

struct KrylovReport {
  int products = 0;                // Jacobian products, each one residual evaluation
  double relative_residual = 1.0;  // |A Δq + R| / |R| of the linear system at the end
};

/// Δq for the state q of the step that op.begin_step prepared, whose residual is r; the
/// preconditioner is prepared here at q. At most `dimension` products (no restart); stops once
/// the linear residual is `tolerance` times the first. op's last residual is left at a
/// perturbed state: evaluate op.residual(q + Δq, ...) next, as the inner loop does.
KrylovReport newton_krylov_update(EulerOperator& op, const States& q, const States& r, double cfl, int dimension,
                                  double tolerance, LuSgs& preconditioner, States& dq);

}  // namespace evtol::mgfv
