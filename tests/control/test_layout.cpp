// The propeller numbering of docs/design.md as coaxial_quad_layout builds it.
#include <cmath>
#include <stdexcept>

#include <catch2/catch.hpp>

#include "sd03_fixture.hpp"

using namespace evtol::control;

TEST_CASE("coaxial_quad_layout places propellers 1-8 as docs/design.md numbers them", "[control][layout]") {
  const CoaxialLayoutParams params{1.4, 1.2, 0.5, 0.4};
  const Layout l = coaxial_quad_layout(params);
  for (int n = 1; n <= 8; ++n) {
    CAPTURE(n);
    const Propeller& p = l.propellers[static_cast<std::size_t>(n - 1)];
    const bool front = n >= 5;
    const bool port = n == 1 || n == 2 || n == 5 || n == 6;
    const bool clockwise = n == 2 || n == 3 || n == 5 || n == 8;
    const bool upper = n % 2 == 1;
    CHECK(p.position_m.x() == (front ? 1.4 : -1.4));
    CHECK(p.position_m.z() == (port ? -1.2 : 1.2));
    CHECK(p.position_m.y() == (upper ? 0.7 : 0.3));
    CHECK((p.spin == Spin::clockwise) == clockwise);
  }
  // Coaxial pairs (1,2), (3,4), (5,6), (7,8): same x and z, opposite spins.
  for (int i = 0; i < 8; i += 2) {
    CAPTURE(i + 1);
    const Propeller& a = l.propellers[static_cast<std::size_t>(i)];
    const Propeller& b = l.propellers[static_cast<std::size_t>(i + 1)];
    CHECK(a.position_m.x() == b.position_m.x());
    CHECK(a.position_m.z() == b.position_m.z());
    CHECK(a.spin != b.spin);
  }
}

TEST_CASE("coaxial_quad_layout and validate_layout refuse degenerate input", "[control][layout]") {
  CHECK_THROWS_AS(coaxial_quad_layout({0.0, 1.0, 0.0, 0.3}), std::invalid_argument);
  CHECK_THROWS_AS(coaxial_quad_layout({1.0, -1.0, 0.0, 0.3}), std::invalid_argument);
  CHECK_THROWS_AS(coaxial_quad_layout({1.0, 1.0, 0.0, 0.0}), std::invalid_argument);

  // Rotors on one side of the roll axis only: no roll to the other side.
  Layout one_side = sd03::layout();
  for (Propeller& p : one_side.propellers) p.position_m.z() = std::abs(p.position_m.z());
  CHECK_THROWS_WITH(validate_layout(one_side), Catch::Contains("roll axis"));
  CHECK_THROWS_AS(mixing_table(one_side), std::invalid_argument);
  Layout no_front = sd03::layout();
  for (Propeller& p : no_front.propellers) p.position_m.x() = -std::abs(p.position_m.x());
  CHECK_THROWS_WITH(validate_layout(no_front), Catch::Contains("pitch axis"));

  Layout nan_at = sd03::layout();
  nan_at.propellers[2].position_m.z() = std::nan("");
  CHECK_THROWS_WITH(validate_layout(nan_at), Catch::Contains("propeller 3"));

  Layout two = sd03::layout();
  two.propellers.resize(2);
  CHECK_THROWS_WITH(validate_layout(two), Catch::Contains("at least 4"));

  Layout unbalanced = sd03::layout();
  unbalanced.propellers[0].spin = Spin::clockwise;
  CHECK_THROWS_AS(validate_layout(unbalanced), std::invalid_argument);
}
