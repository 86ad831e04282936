// The mixing derived from the layout reproduces the paper's Table 4, and a positive value on
// each channel raises its own rate under the propeller law.
#include <cmath>

#include <catch2/catch.hpp>

#include "sd03_fixture.hpp"

using namespace evtol::control;

namespace {

// Table 4 of the paper, literally: propellers whose speed a positive value increases.
struct Table4Row {
  Channel channel;
  std::array<int, 4> increase;  // 0 = none listed
  std::array<int, 4> decrease;
};
const std::array<Table4Row, 4> kTable4{{
    {Channel::throttle, {0, 0, 0, 0}, {0, 0, 0, 0}},  // "1-8" / "-": handled below
    {Channel::aileron, {1, 2, 5, 6}, {3, 4, 7, 8}},
    {Channel::rudder, {2, 3, 5, 8}, {1, 4, 6, 7}},
    {Channel::elevator, {5, 6, 7, 8}, {1, 2, 3, 4}},
}};

bool contains(const std::array<int, 4>& list, int n) {
  for (int v : list)
    if (v == n) return true;
  return false;
}

// Body angular acceleration (roll, yaw, pitch) and vertical acceleration at zero rates.
Eigen::Vector4d rate_derivatives(const Wrench& w) {
  const Eigen::Vector3d inertia = sd03::box_inertia();
  return Eigen::Vector4d(w.force_N.y() / sd03::kMass_kg - sd03::kG,
                         w.torque_Nm.x() / inertia.x(), w.torque_Nm.y() / inertia.y(),
                         w.torque_Nm.z() / inertia.z());
}

}  // namespace

TEST_CASE("mixing_table reproduces Table 4's signs for every channel and propeller",
          "[control][mixing]") {
  const MixingTable m = mixing_table(sd03::layout());
  for (int n = 1; n <= 8; ++n) {
    CAPTURE(n);
    CHECK(m(n - 1, static_cast<int>(channel_index(Channel::throttle))) == 1.0);
    for (const Table4Row& row : kTable4) {
      if (row.channel == Channel::throttle) continue;
      CAPTURE(channel_index(row.channel));
      REQUIRE(contains(row.increase, n) != contains(row.decrease, n));
      const double expected = contains(row.increase, n) ? 1.0 : -1.0;
      CHECK(m(n - 1, static_cast<int>(channel_index(row.channel))) == expected);
    }
  }
}

TEST_CASE("a positive value on each channel raises its own rate and drives no other",
          "[control][mixing]") {
  const Layout l = sd03::layout();
  const PropellerLaw law = sd03::law();
  const MixingTable m = mixing_table(l);
  const double w0 = sd03::hover_omega();
  const double delta = 5.0;  // rad/s

  for (int c = 0; c < 4; ++c) {
    CAPTURE(c);
    PropellerSpeeds up(8), down(8);
    for (int i = 0; i < 8; ++i) {
      up[static_cast<std::size_t>(i)] = w0 + delta * m(i, c);
      down[static_cast<std::size_t>(i)] = w0 - delta * m(i, c);
    }
    // Central difference: exact for the quadratic law, so it is the first-order effect.
    const Eigen::Vector4d slope =
        (rate_derivatives(propeller_wrench(l, law, up)) -
         rate_derivatives(propeller_wrench(l, law, down))) / (2.0 * delta);
    CAPTURE(slope.transpose());
    CHECK(slope(c) > 0.0);  // right-hand rule, conventions.hpp
    for (int other = 0; other < 4; ++other) {
      if (other == c) continue;
      CHECK(std::abs(slope(other)) <= 1e-12 * std::abs(slope(c)));
    }
    // The same through the linearised effectiveness at hover.
    const Eigen::Vector4d generalised =
        wrench_effectiveness(l, law, sd03::uniform_speeds(w0)) * m.col(c);
    const Eigen::Vector3d inertia = sd03::box_inertia();
    const Eigen::Vector4d from_effectiveness(generalised(0) / sd03::kMass_kg,
                                             generalised(1) / inertia.x(),
                                             generalised(2) / inertia.y(),
                                             generalised(3) / inertia.z());
    CHECK((slope - from_effectiveness).norm() <= 1e-12 * slope.norm());
  }
}

TEST_CASE("effectiveness times mixing is diagonal at hover", "[control][mixing]") {
  const Layout l = sd03::layout();
  const Eigen::Matrix4d em =
      wrench_effectiveness(l, sd03::law(), sd03::uniform_speeds(sd03::hover_omega())) *
      mixing_table(l);
  CAPTURE(em);
  const double scale = em.diagonal().cwiseAbs().maxCoeff();
  for (int r = 0; r < 4; ++r) {
    CHECK(em(r, r) > 0.0);
    for (int c = 0; c < 4; ++c)
      if (r != c) CHECK(std::abs(em(r, c)) <= 1e-14 * scale);
  }
}

TEST_CASE("pure throttle changes only thrust and pure rudder only yaw torque to first order",
          "[control][mixing]") {
  const Layout l = sd03::layout();
  const PropellerLaw law = sd03::law();
  const MixingTable m = mixing_table(l);
  const double w0 = sd03::hover_omega();
  const Wrench hover = propeller_wrench(l, law, sd03::uniform_speeds(w0));
  const double delta = 7.0;

  SECTION("throttle") {
    // All eight speeds equal: the symmetric layout cancels every torque, even nonlinearly.
    const Wrench w = propeller_wrench(l, law, sd03::uniform_speeds(w0 + delta));
    CHECK(w.force_N.y() - hover.force_N.y() ==
          Approx(8.0 * law.thrust_coeff * (2.0 * w0 * delta + delta * delta)).epsilon(1e-12));
    CHECK(w.force_N.x() == 0.0);
    CHECK(w.force_N.z() == 0.0);
    CHECK(std::abs(w.torque_Nm.x()) <= 1e-12 * hover.force_N.y());
    CHECK(std::abs(w.torque_Nm.y()) <= 1e-12 * hover.force_N.y());
    CHECK(std::abs(w.torque_Nm.z()) <= 1e-12 * hover.force_N.y());
  }

  SECTION("rudder") {
    PropellerSpeeds w_plus(8);
    for (int i = 0; i < 8; ++i) w_plus[static_cast<std::size_t>(i)] = w0 + delta * m(i, 2);
    const Wrench w = propeller_wrench(l, law, w_plus);
    // Linear part: the yaw torque 8 K_A delta. The quadratic law also adds
    // A (w0 + s delta)^2 summed = 8 A (w0^2 + delta^2): an O(delta^2) thrust of 8 A delta^2
    // that is the only other effect (roll and pitch cancel pair by pair).
    CHECK(w.torque_Nm.y() == Approx(8.0 * torque_slope(law, w0) * delta).epsilon(1e-12));
    CHECK(w.force_N.y() - hover.force_N.y() ==
          Approx(8.0 * law.thrust_coeff * delta * delta).epsilon(1e-9));
    CHECK(std::abs(w.torque_Nm.x()) <= 1e-12 * hover.force_N.y());
    CHECK(std::abs(w.torque_Nm.z()) <= 1e-12 * hover.force_N.y());
  }
}
