// The propeller law, the hover point and the paper's K_T, K_A (Eqs. 13-16).
#include <cmath>

#include <catch2/catch.hpp>

#include "sd03_fixture.hpp"

using namespace evtol::control;

TEST_CASE("SI propeller coefficients are the paper's A, B scaled by rho L^4, rho L^5",
          "[control][propeller]") {
  CHECK(kDefaultThrustCoeff_Ns2 == Approx(4.26e-5 * 1.25 * 256.0).epsilon(1e-15));
  CHECK(kDefaultTorqueCoeff_Nms2 == Approx(1.89e-6 * 1.25 * 1024.0).epsilon(1e-15));
  CHECK(kDefaultThrustCoeff_Ns2 == Approx(0.01363).epsilon(1e-3));
  CHECK(kDefaultTorqueCoeff_Nms2 == Approx(2.42e-3).epsilon(1e-3));
}

TEST_CASE("hover thrust equals weight and w0 matches the paper's numbers", "[control][propeller]") {
  const PropellerLaw law = sd03::law();
  const double w0 = sd03::hover_omega();
  const double weight = sd03::kMass_kg * sd03::kG;
  CHECK(8.0 * thrust(law, w0) == Approx(weight).epsilon(1e-14));
  const Wrench w = propeller_wrench(sd03::layout(), law, sd03::uniform_speeds(w0));
  CHECK(w.force_N.y() == Approx(weight).epsilon(1e-14));

  CAPTURE(w0);
  CHECK(w0 == Approx(189.7).epsilon(5e-4));                    // method-notes §7
  CHECK(thrust(law, w0) == Approx(490.5).epsilon(5e-4));       // per propeller [N]
  CHECK(drag_torque(law, w0) == Approx(87.0).epsilon(5e-4));   // per propeller [N m]

  // The paper's nondimensional system: m* = 5.0, g* = 3.394e-4, A* = 4.26e-5 -> 2.2316.
  const PropellerLaw nondim{kPaperThrustCoeffNondim, kPaperTorqueCoeffNondim};
  const double w0_nondim = hover_speed(nondim, 5.0, 3.394e-4);
  CAPTURE(w0_nondim);
  CHECK(w0_nondim == Approx(2.2316).epsilon(1e-4));  // 2.23147: the paper rounds
  // ... and it is the SI hover speed scaled by L/U (g* = g L / U^2).
  const double g_nondim = sd03::kG * kPaperLength_m / (kPaperSpeed_mps * kPaperSpeed_mps);
  CHECK(hover_speed(nondim, 5.0, g_nondim) == Approx(w0 * kPaperLength_m / kPaperSpeed_mps).epsilon(1e-12));

  CHECK_THROWS_AS(hover_speed(law, 0.0, sd03::kG), std::invalid_argument);
  CHECK_THROWS_AS(hover_speed(law, 400.0, sd03::kG, 0), std::invalid_argument);
}

TEST_CASE("Eqs. 13-14 equal 2 A w0 and 2 B w0 at the eight-propeller hover", "[control][propeller]") {
  SECTION("SI") {
    const PropellerLaw law = sd03::law();
    const double w0 = sd03::hover_omega();
    CHECK(paper_eq13_thrust_slope(law, sd03::kMass_kg, sd03::kG) ==
          Approx(thrust_slope(law, w0)).epsilon(1e-14));
    CHECK(paper_eq14_torque_slope(law, sd03::kMass_kg, sd03::kG) ==
          Approx(torque_slope(law, w0)).epsilon(1e-14));
    CHECK(thrust_slope(law, w0) == Approx(2.0 * law.thrust_coeff * w0).epsilon(1e-15));
  }
  SECTION("nondimensional, against method-notes §7") {
    const PropellerLaw nondim{kPaperThrustCoeffNondim, kPaperTorqueCoeffNondim};
    const double w0 = hover_speed(nondim, 5.0, 3.394e-4);
    CHECK(paper_eq13_thrust_slope(nondim, 5.0, 3.394e-4) ==
          Approx(thrust_slope(nondim, w0)).epsilon(1e-14));
    CHECK(paper_eq14_torque_slope(nondim, 5.0, 3.394e-4) ==
          Approx(torque_slope(nondim, w0)).epsilon(1e-14));
    CHECK(thrust_slope(nondim, w0) == Approx(1.901e-4).epsilon(5e-4));
    CHECK(torque_slope(nondim, w0) == Approx(8.44e-6).epsilon(1e-3));
  }
}
