#pragma once
// Dual time stepping (the integrator): the implicit MGFV equation R(q^{n+1}) = 0 of one
// physical step is solved by marching dq/dτ = -R(q)/Δt to a pseudo-steady state with a local
// pseudo time step, by one of two schemes:
// - runge_kutta (the paper's): a two-stage Runge–Kutta scheme (Heun). Because R holds q itself
//   (the V^{n+1} q term), each stage is divided by (1 + Δτ/Δt), its point-implicit treatment,
//   so the march stays stable when Δτ approaches Δt; the pseudo Courant number stays below ~3.
// - lu_sgs: one implicit LU-SGS update per iteration (lu_sgs.hpp), stable at any pseudo Courant
//   number; an iteration costs one residual instead of two, plus two sweeps.
// - newton_krylov: one inexact Newton update per iteration, GMRES preconditioned by LU-SGS
//   (newton_krylov.hpp); an iteration costs one residual per Krylov product, and converges
//   where the acoustic Courant number of the physical step is large.
// All solve the same equation R = 0, so a converged step is the same whichever ran. The loop
// stops on a relative residual drop, an absolute residual floor (a uniform flow starts at
// round-off; after `min_iterations`, if set) or an iteration cap. After `freeze_limiter_after`
// iterations, if set, it holds the limiters for the rest of the step (at their smallest over the
// last `freeze_limiter_span` iterations). The implicit schemes' updates are scaled back in a cell
// where they would take away more than 90 % of its density or pressure (InnerReport::scaled_updates).
#include <string>

#include "mgfv/euler_operator.hpp"

namespace evtol::mgfv {

enum class InnerScheme { runge_kutta, lu_sgs, newton_krylov };

struct DualTimeSettings {
  double cfl = 2.0;               // pseudo-time Courant number
  int max_iterations = 50;        // cap per physical step
  double relative_drop = 1e-3;    // stop once |R| <= relative_drop * |R| of the first iteration
  double absolute_floor = 1e-13;  // or |R| <= this
  InnerScheme scheme = InnerScheme::runge_kutta;
  int sweep_blocks = 16;          // lu_sgs, newton_krylov: contiguous cell ranges that sweep in parallel
  int krylov_dimension = 20;      // newton_krylov: the most Jacobian products per iteration
  double krylov_tolerance = 0.1;  // newton_krylov: the linear residual's drop that ends them
  // Iterations before the floor may end the loop. A step whose own forcing (a source that grows
  // from zero, say) leaves its first residual below the floor would otherwise keep q^n, and
  // a run of such steps would lose that forcing for good; one iteration applies it.
  int min_iterations = 0;
  // Iterations after which the limiters are held for the rest of the step
  // (EulerOperator::freeze_limiter): from there on R is smooth in q, so the iterations cannot
  // cycle on the limiters' switching. 0 (the default): never. A step that stops before it is
  // the same as without.
  int freeze_limiter_after = 0;
  // The held values are the cell-wise smallest of the limiters of the last `freeze_limiter_span`
  // iterations' residuals, the hold's own included (EulerOperator::track_limiter_minimum, which
  // says why; with runge_kutta and newton_krylov their stages' and Jacobian products' residuals
  // as well); 1: that residual's own.
  int freeze_limiter_span = 1;
};

enum class InnerStop { relative_drop, absolute_floor, iteration_cap };

struct InnerReport {
  int iterations = 0;
  double first_residual = 0.0;  // RMS over cells and components of R at the start
  double final_residual = 0.0;  // ... after the last iteration
  int residual_evaluations = 0; // the cost: Runge-Kutta 2 per iteration, LU-SGS 1, Newton-Krylov 1 + products
  InnerStop stop = InnerStop::iteration_cap;
  // lu_sgs, newton_krylov: cell updates scaled down to keep the density and pressure positive
  // (over all iterations; 0 in a flow where no iteration overshoots).
  int scaled_updates = 0;
};

[[nodiscard]] const char* to_string(InnerStop stop);
[[nodiscard]] const char* to_string(InnerScheme scheme);  // "runge-kutta", "lu-sgs", "newton-krylov"

/// RMS of R over cells and components.
[[nodiscard]] double residual_norm(const States& r);

/// Solves the step that `op.begin_step` prepared, starting from q (usually q^n), in place.
InnerReport solve_step(EulerOperator& op, States& q, const DualTimeSettings& settings);

}  // namespace evtol::mgfv
