// Held limiters (EulerOperator::freeze_limiter, DualTimeSettings::freeze_limiter_after): while
// frozen, the residual takes the limiter values of the state it froze at, so it is the same
// function of q as a residual whose limiters are those numbers; a new step ends the freeze; a
// step that stops before the freeze is the same bit for bit; the held step still conserves
// mass in a closed box, since the faces' fluxes stay shared by the two cells they join; and a
// hold over several iterations (freeze_limiter_span) holds the cell-wise minimum of their values.
#include <catch2/catch.hpp>

#include <cmath>
#include <stdexcept>

#include <Eigen/Geometry>

#include "mgfv/dual_time.hpp"
#include "mgfv/euler_operator.hpp"
#include "mgfv/mesh_generators.hpp"

namespace {

using evtol::mgfv::States;

// A closed, jittered mixed-element box that turns about a tilted axis, with Sod's two states
// on either side of the plane x = 0.45: the limiters act along the whole discontinuity.
struct ShockBox {
  evtol::mgfv::IdealGas gas{};
  evtol::mgfv::Mesh mesh = evtol::mgfv::box_mixed(6, 5, 4);
  Eigen::Matrix3Xd x0;

  ShockBox() {
    evtol::mgfv::jitter(mesh, 0.2, 23);
    x0 = evtol::mgfv::node_positions(mesh.nodes());
  }

  [[nodiscard]] evtol::mgfv::EulerOperator op(evtol::mgfv::Limiter limiter = evtol::mgfv::Limiter::van_leer_recast) const {
    std::vector<evtol::mgfv::BoundaryCondition> walls(6, evtol::mgfv::BoundaryCondition{evtol::mgfv::BoundaryKind::slip_wall, {}});
    evtol::mgfv::OperatorSettings settings;
    settings.limiter = limiter;
    return evtol::mgfv::EulerOperator(evtol::mgfv::solver_topology(mesh), walls, settings);
  }

  [[nodiscard]] Eigen::Matrix3Xd nodes(double t) const {
    const Eigen::Vector3d centre(0.5, 0.5, 0.5);
    const Eigen::Matrix3d rot = Eigen::AngleAxisd(0.2 * t, Eigen::Vector3d(1.0, -1.0, 2.0).normalized()).toRotationMatrix();
    return (rot * (x0.colwise() - centre)).colwise() + centre;
  }

  // Prepares the step from t = 0 to dt and returns q^n.
  States begin(evtol::mgfv::EulerOperator& op, double dt) const {
    op.begin_step(x0, x0, dt, States::Zero(5, mesh.num_cells()));
    States q(5, mesh.num_cells());
    for (Eigen::Index c = 0; c < q.cols(); ++c) {
      const bool left = op.geometry().cell_centre(0, c) < 0.45;
      q.col(c) = gas.conserved({left ? 1.0 : 0.125, Eigen::Vector3d::Zero(), left ? 1.0 : 0.1});
    }
    op.begin_step(nodes(0.0), nodes(dt), dt, q);
    return q;
  }
};

// A smooth change of every conserved component: a state the limiters see differently.
States perturbed(const States& q, const evtol::mgfv::StepGeometry& g) {
  States p = q;
  for (Eigen::Index c = 0; c < q.cols(); ++c) {
    const Eigen::Vector3d x = g.cell_centre.col(c);
    p.col(c) *= 1.0 + 0.05 * std::sin(3.0 * x.x() + 2.0 * x.y() - x.z());
    p(1, c) += 0.02 * std::cos(2.0 * x.y());
  }
  return p;
}

// The mass of a state on the cells' volumes at one level.
double mass(const States& q, const std::vector<double>& volume) {
  double m = 0.0;
  for (Eigen::Index c = 0; c < q.cols(); ++c) m += volume[static_cast<std::size_t>(c)] * q(0, c);
  return m;
}

}  // namespace

TEST_CASE("a frozen limiter holds the values of the residual it froze at", "[mgfv][limiter]") {
  const ShockBox box;
  evtol::mgfv::EulerOperator op = box.op();
  const States q0 = box.begin(op, 0.05);
  const States q1 = perturbed(q0, op.geometry());

  States r0, r1_live, r, r1_held;
  op.residual(q1, r1_live);
  op.residual(q0, r0);
  op.freeze_limiter(true);
  REQUIRE(op.limiter_frozen());
  op.residual(q1, r1_held);
  op.residual(q0, r);
  CHECK((r.array() == r0.array()).all());  // the values it froze at are q0's own

  // The limiters act on this flow, so holding them changes the residual of another state...
  const double held_change = (r1_held - r1_live).cwiseAbs().maxCoeff();
  CAPTURE(held_change, r1_live.cwiseAbs().maxCoeff());
  CHECK(held_change > 1e-6 * r1_live.cwiseAbs().maxCoeff());

  // ... and thawing gives the live residual back, bit for bit.
  op.freeze_limiter(false);
  op.residual(q1, r);
  CHECK((r.array() == r1_live.array()).all());

  // Without a limiter there is nothing to hold.
  evtol::mgfv::EulerOperator plain = box.op(evtol::mgfv::Limiter::none);
  (void)box.begin(plain, 0.05);
  plain.residual(q1, r1_live);
  plain.residual(q0, r0);
  plain.freeze_limiter(true);
  plain.residual(q1, r1_held);
  CHECK((r1_held.array() == r1_live.array()).all());
}

TEST_CASE("the limiters can only be frozen after a residual of the step, and a new step thaws them", "[mgfv][limiter]") {
  const ShockBox box;
  evtol::mgfv::EulerOperator op = box.op();
  const States q0 = box.begin(op, 0.05);
  CHECK_THROWS_AS(op.freeze_limiter(true), std::logic_error);
  CHECK_NOTHROW(op.freeze_limiter(false));
  States r;
  op.residual(q0, r);
  op.freeze_limiter(true);
  CHECK(op.limiter_frozen());
  op.begin_step(box.nodes(0.05), box.nodes(0.1), 0.05, q0);
  CHECK_FALSE(op.limiter_frozen());
  CHECK_THROWS_AS(op.freeze_limiter(true), std::logic_error);
}

TEST_CASE("solve_step holds the limiters after the set iterations only, and the held step conserves mass",
          "[mgfv][limiter][implicit]") {
  const ShockBox box;
  const double dt = 0.05;  // an acoustic Courant number of about 2 on the cells
  const auto solve = [&](const evtol::mgfv::DualTimeSettings& inner) {
    evtol::mgfv::EulerOperator op = box.op();
    States q = box.begin(op, dt);
    const evtol::mgfv::InnerReport report = evtol::mgfv::solve_step(op, q, inner);
    CHECK_FALSE(op.limiter_frozen());  // the operator leaves live however the loop ended
    return std::tuple{q, report, mass(q, op.geometry().volume_new)};
  };
  evtol::mgfv::DualTimeSettings inner{.cfl = 1000.0, .max_iterations = 6, .relative_drop = 0.0, .absolute_floor = 0.0,
                               .scheme = evtol::mgfv::InnerScheme::lu_sgs};
  const auto [q_live, live, m_live] = solve(inner);
  inner.freeze_limiter_after = 6;  // the six iterations end the step before it would freeze
  const auto [q_late, late, m_late] = solve(inner);
  CHECK((q_late.array() == q_live.array()).all());
  CHECK(late.final_residual == live.final_residual);
  inner.freeze_limiter_after = 2;
  const auto [q_held, held, m_held] = solve(inner);
  CHECK_FALSE((q_held.array() == q_live.array()).all());

  // Driven to convergence with the limiters held after two iterations: the mass in the closed,
  // turning box is that of q^n (V^n = V^{n+1} for a rigid turn).
  inner.max_iterations = 400;
  inner.relative_drop = 1e-11;
  const auto [q_conv, conv, m_conv] = solve(inner);
  REQUIRE(conv.stop == evtol::mgfv::InnerStop::relative_drop);
  evtol::mgfv::EulerOperator op = box.op();
  const States q0 = box.begin(op, dt);
  const double m0 = mass(q0, op.geometry().volume_old);
  CAPTURE(m0, m_conv, conv.iterations);
  CHECK(std::abs(m_conv - m0) <= 1e-12 * m0);

  // Held at the smallest of the last three iterations' limiters: another step, as conservative.
  inner.freeze_limiter_span = 3;
  const auto [q_span, span, m_span] = solve(inner);
  REQUIRE(span.stop == evtol::mgfv::InnerStop::relative_drop);
  CHECK_FALSE((q_span.array() == q_conv.array()).all());
  CAPTURE(m_span, span.iterations);
  CHECK(std::abs(m_span - m0) <= 1e-12 * m0);
  // A span alone, with no hold, changes nothing.
  inner.freeze_limiter_after = 0;
  inner.max_iterations = 6;
  inner.relative_drop = 0.0;
  const auto [q_no_hold, no_hold, m_no_hold] = solve(inner);
  CHECK((q_no_hold.array() == q_live.array()).all());

  inner.freeze_limiter_span = 0;
  CHECK_THROWS_AS(solve(inner), std::invalid_argument);
  inner.freeze_limiter_span = 1;
  inner.freeze_limiter_after = -1;
  CHECK_THROWS_AS(solve(inner), std::invalid_argument);
}

TEST_CASE("a tracked limiter minimum holds the cell-wise smallest values of the residuals since it began",
          "[mgfv][limiter]") {
  const ShockBox box;
  evtol::mgfv::EulerOperator op = box.op();
  const States q0 = box.begin(op, 0.05);
  const States q1 = perturbed(q0, op.geometry());
  const States q2 = perturbed(q1, op.geometry());
  using Psi = Eigen::Matrix<double, 5, Eigen::Dynamic>;
  States r;
  op.residual(q0, r);
  const Psi psi0 = op.limiter_values();  // before the tracking: not part of the minimum
  op.track_limiter_minimum();
  op.residual(q1, r);
  const Psi psi1 = op.limiter_values();
  op.residual(q2, r);
  const Psi psi2 = op.limiter_values();
  const Psi lowest = psi1.cwiseMin(psi2);
  // The three states limit differently, so the minimum is neither one's values, and q0's would
  // lower it further: what is held can only be the minimum of the two tracked residuals.
  REQUIRE_FALSE((lowest.array() == psi1.array()).all());
  REQUIRE_FALSE((lowest.array() == psi2.array()).all());
  REQUIRE_FALSE((lowest.cwiseMin(psi0).array() == lowest.array()).all());
  op.freeze_limiter(true);
  CHECK((op.limiter_values().array() == lowest.array()).all());
  CHECK(((lowest.array() >= 0.0) && (lowest.array() <= 1.0)).all());

  // Held, the residual of q2 is that of the minimum: below q2's live limiters somewhere, so
  // it differs from q2's live residual.
  op.residual(q2, r);
  evtol::mgfv::EulerOperator live = box.op();
  (void)box.begin(live, 0.05);
  States r_live;
  live.residual(q2, r_live);
  CHECK_FALSE((r.array() == r_live.array()).all());

  // A new step ends the tracking: held after one residual, the values are that residual's.
  (void)box.begin(op, 0.05);
  op.residual(q1, r);
  op.freeze_limiter(true);
  CHECK((op.limiter_values().array() == psi1.array()).all());
}
