#pragma once
// The propeller law of the paper (Eqs. 15-16): thrust F = A w^2, drag torque T = B w^2, with
// w the propeller speed magnitude in rad/s (speeds are non-negative; the turning sense is the
// layout's Spin). libcontrol works in SI; the paper's coefficients are nondimensional with
// length L, speed U and density rho, so F = A* rho U^2 L^2 (w L/U)^2 = (A* rho L^4) w^2 and
// likewise T = (B* rho L^5) w^2.

namespace evtol::control {

// The paper's reference scales and nondimensional coefficients (Sec. 3.4, Table 3).
inline constexpr double kPaperLength_m = 4.0;
inline constexpr double kPaperSpeed_mps = 340.0;
inline constexpr double kPaperDensity_kgpm3 = 1.25;
inline constexpr double kPaperThrustCoeffNondim = 4.26e-5;  // A*
inline constexpr double kPaperTorqueCoeffNondim = 1.89e-6;  // B*

// The same coefficients in SI: A = A* rho L^4 = 0.013632 N s^2, B = B* rho L^5 = 2.4192e-3 N m s^2.
inline constexpr double kDefaultThrustCoeff_Ns2 =
    kPaperThrustCoeffNondim * kPaperDensity_kgpm3 * kPaperLength_m * kPaperLength_m *
    kPaperLength_m * kPaperLength_m;
inline constexpr double kDefaultTorqueCoeff_Nms2 =
    kPaperTorqueCoeffNondim * kPaperDensity_kgpm3 * kPaperLength_m * kPaperLength_m *
    kPaperLength_m * kPaperLength_m * kPaperLength_m;

struct PropellerLaw {
  double thrust_coeff;  // A: F = A w^2 [N]
  double torque_coeff;  // B: T = B w^2 [N m]
};

// The SI law with the paper's coefficients.
constexpr PropellerLaw default_propeller_law() {
  return PropellerLaw{kDefaultThrustCoeff_Ns2, kDefaultTorqueCoeff_Nms2};
}

inline double thrust(const PropellerLaw& law, double omega) {
  return law.thrust_coeff * omega * omega;
}
inline double drag_torque(const PropellerLaw& law, double omega) {
  return law.torque_coeff * omega * omega;
}

// Speed at which n_props equal propellers carry the weight: sqrt(m g / (n A)).
// Works in any consistent unit system (SI here; the paper's nondimensional one in a test).
// Throws std::invalid_argument for non-positive inputs.
double hover_speed(const PropellerLaw& law, double mass_kg, double g, int n_props = 8);

// Linearisation slopes of one propeller about the speed w0: dF/dw = K_T = 2 A w0 and
// dT/dw = K_A = 2 B w0 (the paper's K_T, K_A).
inline double thrust_slope(const PropellerLaw& law, double omega0) {
  return 2.0 * law.thrust_coeff * omega0;
}
inline double torque_slope(const PropellerLaw& law, double omega0) {
  return 2.0 * law.torque_coeff * omega0;
}

// The paper's own forms of those slopes at the eight-propeller hover: Eq. 13
// K_T = sqrt(A m g / 2) and Eq. 14 K_A = sqrt(B^2 m g / (2 A)). They equal thrust_slope and
// torque_slope at w0 = sqrt(m g / (8 A)); kept separately so that a test can check that.
double paper_eq13_thrust_slope(const PropellerLaw& law, double mass_kg, double g);
double paper_eq14_torque_slope(const PropellerLaw& law, double mass_kg, double g);

}  // namespace evtol::control
