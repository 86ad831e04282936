// The fit of Eqs. 15-16 to the propeller test's runs: exact for runs that follow w^2, least
// squares through the origin otherwise, in the paper's nondimensional form too.
#include <catch2/catch.hpp>

#include <cmath>

#include "fsi/propeller_test.hpp"

namespace {

evtol::fsi::SpeedResult run(double omega, double thrust, double torque) {
  evtol::fsi::SpeedResult r;
  r.omega_radps = omega;
  r.thrust_N = thrust;
  r.torque_Nm = torque;
  return r;
}

}  // namespace

TEST_CASE("runs that follow w^2 give back their A and B, in SI and as the paper's", "[cfd][propcal]") {
  const double a = 0.013632, b = 2.4192e-3;
  std::vector<evtol::fsi::SpeedResult> runs;
  for (const double w : {150.0, 190.0, 230.0}) runs.push_back(run(w, a * w * w, b * w * w));
  const evtol::fsi::FlowUnits units;  // L = 4 m, rho = 1.25 kg/m^3
  const evtol::fsi::PropellerLawFit f = evtol::fsi::fit_propeller_law(runs, units);
  CHECK(f.thrust_coeff_Ns2 == Approx(a).epsilon(1e-14));
  CHECK(f.torque_coeff_Nms2 == Approx(b).epsilon(1e-14));
  // The case's SI law is the paper's A = 4.26e-5, B = 1.89e-6 times rho L^4 and rho L^5.
  CHECK(f.thrust_coeff == Approx(4.26e-5).epsilon(1e-12));
  CHECK(f.torque_coeff == Approx(1.89e-6).epsilon(1e-12));
  CHECK(f.thrust_worst_deviation < 1e-14);
  CHECK(f.torque_worst_deviation < 1e-14);
}

TEST_CASE("the fit is least squares through the origin in w^2", "[cfd][propcal]") {
  // T = 1 at w = 1 and T = 8 at w = 2: A = sum(T w^2) / sum(w^4) = (1 + 32) / 17.
  const std::vector<evtol::fsi::SpeedResult> runs{run(1.0, 1.0, 0.5), run(2.0, 8.0, 2.0)};
  const evtol::fsi::PropellerLawFit f = evtol::fsi::fit_propeller_law(runs, {});
  const double a = 33.0 / 17.0;
  CHECK(f.thrust_coeff_Ns2 == Approx(a).epsilon(1e-15));
  CHECK(f.torque_coeff_Nms2 == Approx(8.5 / 17.0).epsilon(1e-15));
  CHECK(f.thrust_worst_deviation == Approx(std::max(std::abs(1.0 / a - 1.0), std::abs(8.0 / (4.0 * a) - 1.0))));
}

TEST_CASE("a fit without runs or with a run that has no thrust is refused", "[cfd][propcal]") {
  CHECK_THROWS_WITH(evtol::fsi::fit_propeller_law({}, {}), Catch::Contains("at least one run"));
  CHECK_THROWS_WITH(evtol::fsi::fit_propeller_law({run(100.0, -3.0, 1.0)}, {}), Catch::Contains("no thrust"));
}
