#pragma once
// A 400 kg SD-03-like aircraft for the control tests: the paper's mass and propeller law, a
// uniform 4 x 2 x 4 m box for the inertia, coaxial pairs at x = +-1.4 m, z = +-1.4 m.

#include <control/control.hpp>

namespace sd03 {

inline constexpr double kMass_kg = 400.0;
inline constexpr double kG = 9.80665;
inline constexpr double kHalfArm_m = 1.4;

inline evtol::control::Layout layout() {
  return evtol::control::coaxial_quad_layout(evtol::control::CoaxialLayoutParams{kHalfArm_m, kHalfArm_m, 0.5, 0.4});
}

inline evtol::control::PropellerLaw law() { return evtol::control::default_propeller_law(); }

// Uniform box: I = m (a^2 + b^2) / 12 over the two other side lengths (x 4 m, y 2 m, z 4 m).
inline Eigen::Vector3d box_inertia() {
  const double lx = 4.0, ly = 2.0, lz = 4.0;
  return Eigen::Vector3d(kMass_kg * (ly * ly + lz * lz) / 12.0,
                         kMass_kg * (lx * lx + lz * lz) / 12.0,
                         kMass_kg * (lx * lx + ly * ly) / 12.0);
}

inline evtol::control::AirframeLinearisation airframe(double rotor_inertia_kgm2 = 0.0) {
  return evtol::control::AirframeLinearisation{kMass_kg, box_inertia(), kG, rotor_inertia_kgm2};
}

inline double hover_omega() { return evtol::control::hover_speed(law(), kMass_kg, kG); }

inline evtol::control::PropellerSpeeds uniform_speeds(double omega) {
  return evtol::control::PropellerSpeeds(8, omega);
}

}  // namespace sd03
