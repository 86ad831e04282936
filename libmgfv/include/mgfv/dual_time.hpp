#pragma once
// Dual time stepping (the integrator): the implicit MGFV equation R(q^{n+1}) = 0 of one
// physical step is solved by marching dq/dτ = -R(q)/Δt to a pseudo-steady state with a
// two-stage Runge–Kutta scheme (Heun) and a local pseudo time step. Because R holds q itself
// (the V^{n+1} q term), each stage is divided by (1 + Δτ/Δt), its point-implicit treatment, so
// the march stays stable when Δτ approaches Δt. The loop stops on a relative residual drop, an
// absolute residual floor (a uniform flow starts at round-off) or an iteration cap.
#include <string>

#include "mgfv/euler_operator.hpp"

namespace mgfv {

struct DualTimeSettings {
  double cfl = 2.0;               // pseudo-time Courant number
  int max_iterations = 50;        // cap per physical step
  double relative_drop = 1e-3;    // stop once |R| <= relative_drop * |R| of the first iteration
  double absolute_floor = 1e-13;  // or |R| <= this
};

enum class InnerStop { relative_drop, absolute_floor, iteration_cap };

struct InnerReport {
  int iterations = 0;
  double first_residual = 0.0;  // RMS over cells and components of R at the start
  double final_residual = 0.0;  // ... after the last iteration
  InnerStop stop = InnerStop::iteration_cap;
};

[[nodiscard]] const char* to_string(InnerStop stop);

/// RMS of R over cells and components.
[[nodiscard]] double residual_norm(const States& r);

/// Solves the step that `op.begin_step` prepared, starting from q (usually q^n), in place.
InnerReport solve_step(EulerOperator& op, States& q, const DualTimeSettings& settings);

}  // namespace mgfv
