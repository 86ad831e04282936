#pragma once
// Time stepping of the Newton–Euler equations.
//
// Scheme: Runge–Kutta–Munthe-Kaas of order 4 (RKMK4) on R^3 x R^3 x SO(3) x R^3:
// classical RK4 for position, velocity and body angular velocity; for the orientation the
// same tableau in the Lie algebra, q_stage = q0 ⊗ exp(u_stage), with the body-frame rates
// mapped through dexp^{-1} truncated after its second-order term (enough for order 4), and
// q1 = q0 ⊗ exp(h/6 (θ1 + 2θ2 + 2θ3 + θ4)). The orientation therefore stays on the unit sphere
// by construction; a renormalisation per step only removes the round-off. Fourth order in dt
// for a smooth wrench; constant accelerations (constant world force) are integrated exactly.

#include <functional>

#include "rigid/model.hpp"
#include "rigid/state.hpp"
#include "rigid/wrench.hpp"

namespace evtol::rigid {

// The wrench acting at time t [s] on the body in state s. Called four times per step, at the
// stage times t, t + dt/2 (twice) and t + dt with the stage states; it may return either frame.
using WrenchFunction = std::function<Wrench(double t, const State& s)>;

// One step of length dt [s] from `state` at time t. Throws std::invalid_argument if dt or t is
// not finite.
State step(const Model& model, const State& state, double t, double dt, const WrenchFunction& wrench);

// One step with a wrench held constant over the step in its own frame: a world wrench keeps
// its world components, a body wrench turns with the body (it is re-expressed at each stage).
State step(const Model& model, const State& state, double dt, const Wrench& wrench);

}  // namespace evtol::rigid
