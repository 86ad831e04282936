#include "control/propeller_law.hpp"

#include <cmath>
#include <stdexcept>
#include "common/checks.hpp"

namespace evtol::control {

namespace {

}  // namespace

double hover_speed(const PropellerLaw& law, double mass_kg, double g, int n_props) {
  evtol::require_positive(law.thrust_coeff, "hover_speed: thrust_coeff");
  evtol::require_positive(mass_kg, "hover_speed: mass_kg");
  evtol::require_positive(g, "hover_speed: g");
  if (n_props <= 0) throw std::invalid_argument("hover_speed: n_props must be positive");
  return std::sqrt(mass_kg * g / (n_props * law.thrust_coeff));
}

double paper_eq13_thrust_slope(const PropellerLaw& law, double mass_kg, double g) {
  return std::sqrt(law.thrust_coeff * mass_kg * g / 2.0);
}

double paper_eq14_torque_slope(const PropellerLaw& law, double mass_kg, double g) {
  return std::sqrt(law.torque_coeff * law.torque_coeff * mass_kg * g / (2.0 * law.thrust_coeff));
}

}  // namespace evtol::control
