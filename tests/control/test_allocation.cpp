// Allocation of handling values to propeller speeds: exact motor vectors, the priority of
// thrust and roll/pitch over yaw when the limits bind, and monotonic sweeps.
#include <algorithm>
#include <random>

#include <catch2/catch.hpp>

#include "sd03_fixture.hpp"

using namespace evtol::control;

namespace {

using Speeds = std::vector<double>;

const MixingTable& table() {
  static const MixingTable m = mixing_table(sd03::layout());
  return m;
}

// Round numbers, so that every expected speed is exact in floating point.
const SpeedLimits kLimits{60.0, 320.0};

void check_handling(const Handling& actual, const Handling& expected) {
  CHECK(actual.throttle == expected.throttle);
  CHECK(actual.aileron == expected.aileron);
  CHECK(actual.rudder == expected.rudder);
  CHECK(actual.elevator == expected.elevator);
}

}  // namespace

TEST_CASE("allocate: exact motor vectors inside the limits", "[control][allocation]") {
  SECTION("collective") {
    const Allocation a = allocate(table(), {200.0, 0.0, 0.0, 0.0}, kLimits);
    CHECK(a.omega_radps == Speeds{200, 200, 200, 200, 200, 200, 200, 200});
    check_handling(a.unallocated, {0, 0, 0, 0});
  }
  SECTION("roll: port 1,2,5,6 up") {
    const Allocation a = allocate(table(), {200.0, 10.0, 0.0, 0.0}, kLimits);
    CHECK(a.omega_radps == Speeds{210, 210, 190, 190, 210, 210, 190, 190});
    check_handling(a.allocated, {200, 10, 0, 0});
  }
  SECTION("pitch: front 5-8 up") {
    const Allocation a = allocate(table(), {200.0, 0.0, 0.0, 10.0}, kLimits);
    CHECK(a.omega_radps == Speeds{190, 190, 190, 190, 210, 210, 210, 210});
  }
  SECTION("yaw: clockwise 2,3,5,8 up") {
    const Allocation a = allocate(table(), {200.0, 0.0, 10.0, 0.0}, kLimits);
    CHECK(a.omega_radps == Speeds{190, 210, 210, 190, 210, 190, 190, 210});
  }
  SECTION("all four superpose") {
    const Allocation a = allocate(table(), {200.0, 10.0, 20.0, 40.0}, kLimits);
    // w_i = 200 + 10 a_i + 20 r_i + 40 e_i with Table 4's signs.
    CHECK(a.omega_radps == Speeds{150, 190, 170, 130, 270, 230, 210, 250});
    check_handling(a.unallocated, {0, 0, 0, 0});
  }
}

TEST_CASE("allocate: a yaw demand beyond the limits is cut first", "[control][allocation]") {
  SECTION("yaw alone") {
    // Clockwise rotors reach 320 at rudder 120; counter-clockwise would allow 140.
    const Allocation a = allocate(table(), {200.0, 0.0, 150.0, 0.0}, kLimits);
    CHECK(a.omega_radps == Speeds{80, 320, 320, 80, 320, 80, 80, 320});
    check_handling(a.allocated, {200, 0, 120, 0});
    check_handling(a.unallocated, {0, 0, 30, 0});
  }
  SECTION("yaw with roll: roll and thrust kept, the rudder takes what is left") {
    // Port clockwise rotors (2, 5) sit at 220 and bind first at rudder 100.
    const Allocation a = allocate(table(), {200.0, 20.0, 150.0, 0.0}, kLimits);
    CHECK(a.omega_radps == Speeds{120, 320, 280, 80, 320, 120, 80, 280});
    check_handling(a.allocated, {200, 20, 100, 0});
    check_handling(a.unallocated, {0, 0, 50, 0});
  }
  SECTION("negative yaw") {
    const Allocation a = allocate(table(), {100.0, 0.0, -150.0, 0.0}, kLimits);
    // Clockwise rotors reach 60 at rudder -40.
    CHECK(a.omega_radps == Speeds{140, 60, 60, 140, 60, 140, 140, 60});
    check_handling(a.unallocated, {0, 0, -110, 0});
  }
}

TEST_CASE("allocate: roll/pitch keep priority over thrust, thrust over yaw", "[control][allocation]") {
  SECTION("the collective moves to make room for roll") {
    const Allocation a = allocate(table(), {300.0, 50.0, 0.0, 0.0}, kLimits);
    CHECK(a.omega_radps == Speeds{320, 320, 220, 220, 320, 320, 220, 220});
    check_handling(a.allocated, {270, 50, 0, 0});
    check_handling(a.unallocated, {30, 0, 0, 0});
  }
  SECTION("roll and pitch scaled together when their spread exceeds the range") {
    // Spread 2 (100 + 160) = 520 > 260: scale 1/2.
    const Allocation a = allocate(table(), {200.0, 100.0, 30.0, 160.0}, kLimits);
    check_handling(a.allocated, {190, 50, 0, 80});
    check_handling(a.unallocated, {10, 50, 30, 80});
    CHECK(a.omega_radps == Speeds{160, 160, 60, 60, 320, 320, 220, 220});
  }
  SECTION("throttle beyond the limits is clipped") {
    const Allocation a = allocate(table(), {400.0, 0.0, 0.0, 0.0}, kLimits);
    CHECK(a.omega_radps == Speeds{320, 320, 320, 320, 320, 320, 320, 320});
    check_handling(a.unallocated, {80, 0, 0, 0});
  }
}

TEST_CASE("allocate: monotonic sweeps and speeds always within the limits", "[control][allocation]") {
  const MixingTable& m = table();
  // A pure sweep moves each propeller only in its Table 4 direction; a sweep on top of other
  // demands keeps the swept channel's allocated value monotonic (the others may give way).
  for (bool pure : {true, false}) {
    const Handling base = pure ? Handling{200.0, 0.0, 0.0, 0.0} : Handling{200.0, 15.0, -10.0, 5.0};
    for (int c = 0; c < 4; ++c) {
      CAPTURE(pure, c);
      Allocation previous{};
      for (int k = 0; k <= 400; ++k) {
        Eigen::Vector4d h = as_vector(base);
        h(c) = (c == 0 ? 0.0 : -300.0) + 1.5 * k;  // throttle 0..600, others -300..300
        const Allocation a = allocate(m, handling_from_vector(h), kLimits);
        for (int i = 0; i < 8; ++i) {
          const double w = a.omega_radps[static_cast<std::size_t>(i)];
          REQUIRE(w >= kLimits.min_radps);
          REQUIRE(w <= kLimits.max_radps);
          if (pure && k > 0) {
            const double dw = w - previous.omega_radps[static_cast<std::size_t>(i)];
            CAPTURE(k, i, dw);
            CHECK(dw * m(i, c) >= -1e-12);
          }
        }
        if (k > 0) CHECK(as_vector(a.allocated)(c) >= as_vector(previous.allocated)(c) - 1e-12);
        // allocated + unallocated = demand, and the speeds realise the allocated part.
        const Eigen::VectorXd realised = m * as_vector(a.allocated);
        for (int i = 0; i < 8; ++i)
          CHECK(realised(i) == Approx(a.omega_radps[static_cast<std::size_t>(i)]).margin(1e-9));
        CHECK((as_vector(a.allocated) + as_vector(a.unallocated) - h).norm() <= 1e-12);
        previous = a;
      }
    }
  }
}

TEST_CASE("allocate: random demands stay within limits and realise the allocated part",
          "[control][allocation]") {
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> throttle(-50.0, 450.0), diff(-250.0, 250.0);
  for (int n = 0; n < 2000; ++n) {
    const Handling h{throttle(rng), diff(rng), diff(rng), diff(rng)};
    const Allocation a = allocate(table(), h, kLimits);
    const Eigen::VectorXd realised = table() * as_vector(a.allocated);
    for (int i = 0; i < 8; ++i) {
      const double w = a.omega_radps[static_cast<std::size_t>(i)];
      REQUIRE(w >= kLimits.min_radps);
      REQUIRE(w <= kLimits.max_radps);
      REQUIRE(realised(i) == Approx(w).margin(1e-9));
    }
    // Yaw is only ever reduced in magnitude, never reversed.
    REQUIRE(a.allocated.rudder * h.rudder >= 0.0);
    REQUIRE(std::abs(a.allocated.rudder) <= std::abs(h.rudder));
  }
}

TEST_CASE("handling_range and default limits at hover", "[control][allocation]") {
  const double w0 = sd03::hover_omega();
  const SpeedLimits lim = default_speed_limits(w0);
  CHECK(lim.min_radps == Approx(0.3 * w0).epsilon(1e-15));
  CHECK(lim.max_radps == Approx(1.6 * w0).epsilon(1e-15));
  const HandlingRange throttle = handling_range(Channel::throttle, w0, lim);
  CHECK(throttle.min == Approx(-0.7 * w0).epsilon(1e-14));
  CHECK(throttle.max == Approx(0.6 * w0).epsilon(1e-14));
  for (Channel c : {Channel::aileron, Channel::rudder, Channel::elevator}) {
    const HandlingRange r = handling_range(c, w0, lim);
    CHECK(r.max == Approx(0.6 * w0).epsilon(1e-14));
    CHECK(r.min == -r.max);
    // At the range's end the channel alone, at hover throttle, just touches the upper limit.
    Eigen::Vector4d h(w0, 0.0, 0.0, 0.0);
    const int ci = static_cast<int>(channel_index(c));
    h(ci) = r.max;
    const Allocation a = allocate(table(), handling_from_vector(h), lim);
    CHECK(as_vector(a.unallocated).norm() == 0.0);
    CHECK(*std::max_element(a.omega_radps.begin(), a.omega_radps.end()) ==
          Approx(lim.max_radps).epsilon(1e-14));
  }
  // The rudder cannot move the collective, so its range is all it gets at hover throttle.
  const Allocation yaw = allocate(table(), {w0, 0.0, 2.0 * w0, 0.0}, lim);
  CHECK(yaw.allocated.rudder == Approx(handling_range(Channel::rudder, w0, lim).max).epsilon(1e-14));
  CHECK(yaw.allocated.throttle == w0);
  CHECK_THROWS_AS(handling_range(Channel::rudder, 2.0 * w0, lim), std::invalid_argument);
  CHECK_THROWS_AS(allocate(table(), {200, 0, 0, 0}, SpeedLimits{300.0, 100.0}), std::invalid_argument);
}
