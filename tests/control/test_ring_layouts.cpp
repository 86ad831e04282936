// A quadrotor and a hexacopter as layouts: their mixing by the geometry (exact signs, the arms'
// ratios), each channel driving its own rate only, and the allocation's exact motor outputs.
#include <cmath>
#include <stdexcept>

#include <catch2/catch.hpp>

#include "control/allocation.hpp"
#include "control/mixing.hpp"
#include "control/propeller_wrench.hpp"
#include "sd03_fixture.hpp"

using namespace evtol::control;

namespace {

const Layout kQuadX = ring_layout({4, 1.0, 0.2, 45.0});
const Layout kHexaPlus = ring_layout({6, 1.4, 0.2, 0.0});

// Columns: throttle, aileron, rudder, elevator.
void check_table(const MixingTable& m, const std::vector<Eigen::Vector4d>& expected) {
  REQUIRE(m.rows() == static_cast<Eigen::Index>(expected.size()));
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    for (int c = 0; c < 4; ++c) {
      CAPTURE(i, c);
      const double e = expected[static_cast<std::size_t>(i)](c);
      // +-1 and 0 exactly (mixing.hpp snaps them); the hexacopter's half arms to round-off.
      if (e == 0.0 || std::abs(e) == 1.0)
        CHECK(m(i, c) == e);
      else
        CHECK(m(i, c) == Approx(e).margin(1e-14));
    }
  }
}

}  // namespace

TEST_CASE("ring_layout places the rotors on the circle with alternating spins", "[control][layout]") {
  REQUIRE(kHexaPlus.count() == 6);
  for (int k = 0; k < 6; ++k) {
    const Propeller& p = kHexaPlus.propellers[static_cast<std::size_t>(k)];
    CHECK(std::hypot(p.position_m.x(), p.position_m.z()) == Approx(1.4).epsilon(1e-15));
    CHECK(p.position_m.y() == 0.2);
    CHECK(p.spin == (k % 2 == 0 ? Spin::clockwise : Spin::counter_clockwise));
  }
  CHECK(kHexaPlus.propellers[0].position_m.x() == 1.4);  // the first straight ahead
  CHECK_THROWS_WITH(ring_layout({5, 1.0, 0.0, 0.0}), Catch::Contains("even number"));
  CHECK_THROWS_WITH(ring_layout({2, 1.0, 0.0, 0.0}), Catch::Contains("at least 4"));
  CHECK_THROWS_WITH(ring_layout({4, -1.0, 0.0, 0.0}), Catch::Contains("radius_m"));
}

TEST_CASE("the quadrotor in X mixes every rotor +-1 on every channel", "[control][mixing]") {
  // Rotor 1 front-starboard clockwise, 2 rear-starboard, 3 rear-port, 4 front-port.
  check_table(mixing_table(kQuadX), {{1, -1, 1, 1}, {1, -1, -1, -1}, {1, 1, 1, -1}, {1, 1, -1, 1}});
}

TEST_CASE("the hexacopter mixes by its arms: 0 on an axis, 1/2 at cos 60 deg", "[control][mixing]") {
  check_table(mixing_table(kHexaPlus), {{1, 0, 1, 1},
                                        {1, -1, -1, 0.5},
                                        {1, -1, 1, -0.5},
                                        {1, 0, -1, -1},
                                        {1, 1, 1, -0.5},
                                        {1, 1, -1, 0.5}});
}

TEST_CASE("on a quadrotor and a hexacopter each channel drives its own rate only", "[control][mixing]") {
  const Layout layout = GENERATE(kQuadX, kHexaPlus);
  CAPTURE(layout.count());
  const PropellerLaw law = sd03::law();
  const double w0 = hover_speed(law, sd03::kMass_kg, sd03::kG, layout.count());
  const PropellerSpeeds hover(static_cast<std::size_t>(layout.count()), w0);
  // The rotors together carry the weight at w0.
  CHECK(propeller_wrench(layout, law, hover).force_N.y() == Approx(sd03::kMass_kg * sd03::kG).epsilon(1e-12));
  const Eigen::Matrix4d per_channel = wrench_effectiveness(layout, law, hover) * mixing_table(layout);
  for (int r = 0; r < 4; ++r) {
    CHECK(per_channel(r, r) > 0.0);
    for (int c = 0; c < 4; ++c) {
      CAPTURE(r, c);
      if (r != c) CHECK(per_channel(r, c) == Approx(0.0).margin(1e-9 * per_channel(r, r)));
    }
  }
}

TEST_CASE("the allocation gives a quadrotor's and a hexacopter's exact motor outputs", "[control][allocation]") {
  const SpeedLimits limits{100.0, 300.0};
  // The quadrotor: aileron 10 rolls positive by speeding up the port rotors 3 and 4.
  const Allocation quad = allocate(mixing_table(kQuadX), Handling{200.0, 10.0, 0.0, 0.0}, limits);
  CHECK(quad.omega_radps == std::vector<double>{190, 190, 210, 210});
  const Allocation yaw = allocate(mixing_table(kQuadX), Handling{200.0, 0.0, 20.0, 0.0}, limits);
  CHECK(yaw.omega_radps == std::vector<double>{220, 180, 220, 180});
  // The hexacopter: elevator 20 moves the front and rear rotors by 20, the others by 10.
  const Allocation hexa = allocate(mixing_table(kHexaPlus), Handling{200.0, 0.0, 0.0, 20.0}, limits);
  const std::vector<double> expected{220, 210, 190, 180, 190, 210};
  for (std::size_t i = 0; i < expected.size(); ++i) CHECK(hexa.omega_radps[i] == Approx(expected[i]).margin(1e-12));
  // A speed per rotor or nothing: the wrench refuses a count that is not the layout's.
  CHECK_THROWS_WITH(propeller_wrench(kHexaPlus, sd03::law(), PropellerSpeeds(8, 200.0)),
                    Catch::Contains("8 speeds for 6 propellers"));
}
