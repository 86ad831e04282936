#pragma once
// Roe's flux-difference splitting through a face that moves with the grid (docs/method-notes.md §3).
//
// The face term of the MGFV update, divided by the face area and the time step, is
// F_n(q) - v_gn q. Its Jacobian is A_n - v_gn I: the eigenvectors are the fixed-grid ones and
// only the eigenvalues shift, lambda = theta - c, theta, theta, theta, theta + c with the
// relative normal speed theta = u.n - v_gn. The numerical flux is
//
//   H = [F(qL) + F(qR)] / 2 - sum_k |lambda_k| alpha_k r_k / 2,   F(q) = F_n(q) - v_gn q,
//
// evaluated at the Roe average, so that sum_k lambda_k alpha_k r_k = F(qR) - F(qL) exactly.
// Harten's entropy fix smooths |lambda| near zero for the two acoustic (genuinely nonlinear)
// waves only; the contact and shear waves keep |theta|, so that contacts and slip surfaces
// moving with the face stay exact (a fix on them would smear every contact at low Mach).
//
// Two options (RoeSettings, docs/method-notes.md §3):
// - Rieper's low-Mach fix (LMRoe, J. Comput. Phys. 230, 2011): the normal-velocity jump in the
//   two acoustic wave strengths is scaled by z = min(1, max(z_min, M_L, M_R)), so that the
//   dissipation on it scales with the flow speed instead of the speed of sound as M -> 0
//   (plain Roe's pressure field then holds fluctuations of order M instead of M^2). M is the
//   Mach number of the flow relative to the face, |u - v_g| / c with v_g the face's grid
//   velocity, so that the scheme is the same in any frame the grid translates in.
// - Einfeldt's positivity (J. Comput. Phys. 92, 1991): Roe's linearisation can put a negative
//   density or pressure in its intermediate states (a strong expansion); face_flux() checks them
//   and takes the HLLE flux with Einfeldt's wave speeds there, which is positively conservative.
//
// Header-only and inline: fixed-size Eigen objects, no heap, three square roots per call.
#include <algorithm>
#include <cmath>
#include <cstdint>

#include <Eigen/Core>

#include "mgfv/ideal_gas.hpp"

namespace evtol::mgfv {

/// The low-Mach treatment of Roe's dissipation.
enum class LowMach : std::uint8_t {
  none,   // plain Roe
  lmroe,  // Rieper's fix: the acoustic waves' normal-velocity jump scaled by z (file comment)
};

struct RoeSettings {
  /// Harten's delta0: |lambda| -> (lambda^2 + delta^2) / (2 delta) where |lambda| < delta,
  /// delta = entropy_fix * (|theta~| + c~), applied to the acoustic waves. 0 turns it off.
  double entropy_fix = 0.1;
  LowMach low_mach = LowMach::none;
  /// z_min, the lower cut-off of Rieper's z: the fix acts fully down to this Mach number and
  /// holds z there below it (z = 0 would leave a still gas's normal-velocity jumps undamped).
  /// 0.01 keeps it working in a rotor's wake at M 0.03 (SU2's default is 0.05).
  double low_mach_cutoff = 0.01;
  /// The HLLE flux where Roe's intermediate states leave the physical set (file comment).
  bool positivity_fallback = true;
};

/// Rieper's z of two states relative to a face moving with grid velocity v_g (file comment).
[[nodiscard]] inline double low_mach_scale(const IdealGas& gas, const Primitive& left, const Primitive& right,
                                           const Eigen::Vector3d& grid_velocity, double cutoff) {
  const double ml = (left.u - grid_velocity).norm() / gas.sound_speed(left);
  const double mr = (right.u - grid_velocity).norm() / gas.sound_speed(right);
  return std::min(1.0, std::max(cutoff, std::max(ml, mr)));
}

/// Roe-averaged state of two primitive states.
struct RoeAverage {
  double rho = 0.0;                              ///< sqrt(rhoL rhoR)
  Eigen::Vector3d u = Eigen::Vector3d::Zero();  ///< sqrt(rho)-weighted velocity
  double H = 0.0;                                ///< sqrt(rho)-weighted total enthalpy
  double c2 = 0.0;                               ///< (gamma - 1)(H - |u|^2 / 2)
  double c = 0.0;                                ///< sqrt(c2)
};

/// Roe averages. c~^2 is evaluated in the algebraically identical form
///   c~^2 = (sL cL^2 + sR cR^2)/(sL + sR) + (gamma - 1)/2 sL sR |uR - uL|^2/(sL + sR)^2,
/// s = sqrt(rho), which is a sum of positive terms (no cancellation at high Mach), and
/// H~ = c~^2/(gamma - 1) + |u~|^2/2. The result is exactly symmetric in (left, right).
[[nodiscard]] inline RoeAverage roe_average(const IdealGas& gas, const Primitive& left,
                                            const Primitive& right) {
  const double sl = std::sqrt(left.rho);
  const double sr = std::sqrt(right.rho);
  const double inv = 1.0 / (sl + sr);
  const double wl = sl * inv;
  const double wr = sr * inv;
  RoeAverage a;
  a.rho = sl * sr;
  a.u = wl * left.u + wr * right.u;
  // s c^2 = s gamma p / rho = gamma p / s.
  a.c2 = gas.gamma * (left.p / sl + right.p / sr) * inv +
         0.5 * (gas.gamma - 1.0) * wl * wr * (right.u - left.u).squaredNorm();
  a.c = std::sqrt(a.c2);
  a.H = a.c2 / (gas.gamma - 1.0) + 0.5 * a.u.squaredNorm();
  return a;
}

/// Harten's entropy fix of |lambda|: (lambda^2 + delta^2)/(2 delta) where |lambda| < delta,
/// |lambda| otherwise (continuous, with continuous slope, at |lambda| = delta; >= delta/2).
[[nodiscard]] inline double harten_abs(double lambda, double delta) {
  const double a = std::abs(lambda);
  return a < delta ? 0.5 * (lambda * lambda + delta * delta) / delta : a;
}

/// Numerical flux per unit area through a face of unit normal n (pointing from left, the owner,
/// to right) moving with normal speed grid_normal_speed and grid velocity grid_velocity (used by
/// the low-Mach fix only; its normal part is grid_normal_speed): an approximation of
/// F_n - v_gn q. Multiply by the face area and the time step outside. With `star_physical`,
/// also says whether Roe's two intermediate states q_L + alpha_1 r_1 and q_R - alpha_5 r_5 (of the
/// unscaled wave strengths) have a positive density and pressure.
[[nodiscard]] inline Conserved roe_flux(const IdealGas& gas, const Primitive& left, const Primitive& right,
                                        const Eigen::Vector3d& n, double grid_normal_speed,
                                        const Eigen::Vector3d& grid_velocity, const RoeSettings& settings,
                                        bool* star_physical = nullptr) {
  const RoeAverage a = roe_average(gas, left, right);
  const double un = a.u.dot(n);
  const double theta = un - grid_normal_speed;
  const double delta = settings.entropy_fix * (std::abs(theta) + a.c);
  const double abs1 = harten_abs(theta - a.c, delta);
  const double abs5 = harten_abs(theta + a.c, delta);
  const double abs2 = std::abs(theta);

  const double drho = right.rho - left.rho;
  const double dp = right.p - left.p;
  const Eigen::Vector3d du = right.u - left.u;
  const double dun = du.dot(n);
  const Eigen::Vector3d dut = du - dun * n;  // tangential velocity jump (shear waves)
  const double inv_c2 = 1.0 / a.c2;
  const double rcdun = a.rho * a.c * dun;
  const double z = settings.low_mach == LowMach::lmroe
                       ? low_mach_scale(gas, left, right, grid_velocity, settings.low_mach_cutoff)
                       : 1.0;

  if (star_physical != nullptr) {
    // The star states of the linearised Riemann problem: [1, u~ -+ c~ n, H~ -+ c~ u~n] alpha.
    const auto physical = [&gas](const Conserved& q) {
      return q[0] > 0.0 && (gas.gamma - 1.0) * (q[4] - 0.5 * q.segment<3>(1).squaredNorm() / q[0]) > 0.0;
    };
    const auto wave = [&a, un, &n](double alpha, double sign) {
      Conserved r;
      r << 1.0, a.u + sign * a.c * n, a.H + sign * a.c * un;
      return Conserved(alpha * r);
    };
    const double alpha1 = 0.5 * (dp - rcdun) * inv_c2;
    const double alpha5 = 0.5 * (dp + rcdun) * inv_c2;
    *star_physical = physical(gas.conserved(left) + wave(alpha1, -1.0)) &&
                     physical(gas.conserved(right) - wave(alpha5, 1.0));
  }

  // |lambda_k| alpha_k for the acoustic waves (the normal-velocity jump scaled by z), the
  // entropy wave and the shear pair.
  const double w1 = abs1 * 0.5 * (dp - z * rcdun) * inv_c2;
  const double w5 = abs5 * 0.5 * (dp + z * rcdun) * inv_c2;
  const double w2 = abs2 * (drho - dp * inv_c2);
  const double ws = abs2 * a.rho;

  // sum_k |lambda_k| alpha_k r_k with r_{1,5} = [1, u~ -+ c~ n, H~ -+ c~ u~n],
  // r_2 = [1, u~, |u~|^2/2], shear rho~ [0, du_t, u~.du_t].
  const double sum = w1 + w5 + w2;
  const double acoustic = a.c * (w5 - w1);
  Conserved d;
  d[0] = sum;
  d.segment<3>(1) = sum * a.u + acoustic * n + ws * dut;
  d[4] = (w1 + w5) * a.H + un * acoustic + 0.5 * w2 * a.u.squaredNorm() + ws * a.u.dot(dut);

  return 0.5 * (gas.moving_normal_flux(left, n, grid_normal_speed) +
                gas.moving_normal_flux(right, n, grid_normal_speed) - d);
}

/// Roe's flux on a face whose grid velocity is its normal motion alone, v_g = v_gn n.
[[nodiscard]] inline Conserved roe_flux(const IdealGas& gas, const Primitive& left, const Primitive& right,
                                        const Eigen::Vector3d& n, double grid_normal_speed,
                                        const RoeSettings& settings = {}) {
  return roe_flux(gas, left, right, n, grid_normal_speed, grid_normal_speed * n, settings);
}

/// The HLLE flux (Harten, Lax and van Leer with Einfeldt's wave speeds) through a moving face:
/// S_L = min(theta_L - c_L, theta~ - c~), S_R = max(theta_R + c_R, theta~ + c~) relative to
/// the face, F = (S_R+ F_L - S_L- F_R + S_R+ S_L- (q_R - q_L)) / (S_R+ - S_L-) with
/// S_L- = min(S_L, 0), S_R+ = max(S_R, 0) and F = F_n - v_gn q. Positively conservative.
[[nodiscard]] inline Conserved hlle_flux(const IdealGas& gas, const Primitive& left, const Primitive& right,
                                         const Eigen::Vector3d& n, double grid_normal_speed) {
  const RoeAverage a = roe_average(gas, left, right);
  const double theta = a.u.dot(n) - grid_normal_speed;
  const double sl = std::min(left.u.dot(n) - grid_normal_speed - gas.sound_speed(left), theta - a.c);
  const double sr = std::max(right.u.dot(n) - grid_normal_speed + gas.sound_speed(right), theta + a.c);
  const double bl = std::min(sl, 0.0), br = std::max(sr, 0.0);
  const Conserved fl = gas.moving_normal_flux(left, n, grid_normal_speed);
  const Conserved fr = gas.moving_normal_flux(right, n, grid_normal_speed);
  if (br - bl <= 0.0) return 0.5 * (fl + fr);  // both speeds zero: no wave, equal states
  return (br * fl - bl * fr + br * bl * (gas.conserved(right) - gas.conserved(left))) / (br - bl);
}

/// Which flux a face takes.
enum class FaceFlux : std::uint8_t { roe, hlle };

/// The flux of a face by Roe's scheme or, where `choice` is hlle, by HLLE. With `decide`, the
/// choice is made first: hlle where settings.positivity_fallback is set and Roe's intermediate
/// states are not physical, roe otherwise. Without it, the choice given is kept (the switch
/// held, as the limiters are, while an inner loop converges).
[[nodiscard]] inline Conserved face_flux(const IdealGas& gas, const Primitive& left, const Primitive& right,
                                         const Eigen::Vector3d& n, double grid_normal_speed,
                                         const Eigen::Vector3d& grid_velocity, const RoeSettings& settings,
                                         FaceFlux& choice, bool decide) {
  if (decide) {
    if (!settings.positivity_fallback) {
      choice = FaceFlux::roe;
    } else {
      bool physical = true;
      const Conserved roe = roe_flux(gas, left, right, n, grid_normal_speed, grid_velocity, settings, &physical);
      choice = physical ? FaceFlux::roe : FaceFlux::hlle;
      if (physical) return roe;
    }
  }
  return choice == FaceFlux::hlle ? hlle_flux(gas, left, right, n, grid_normal_speed)
                                  : roe_flux(gas, left, right, n, grid_normal_speed, grid_velocity, settings);
}

/// What max_wave_speed needs of one side, computed once per cell where many faces share it:
/// the primitives, sqrt(rho), p / sqrt(rho) and the speed of sound (the same operations as
/// roe_average and IdealGas::sound_speed, so the speeds are the same to the bit).
struct WaveState {
  Primitive w;
  double s = 0.0;
  double p_over_s = 0.0;
  double c = 0.0;
};

[[nodiscard]] inline WaveState wave_state(const IdealGas& gas, const Primitive& w) {
  const double s = std::sqrt(w.rho);
  return WaveState{w, s, w.p / s, gas.sound_speed(w)};
}

/// Largest |eigenvalue| |u.n - v_gn| + c of the Roe-averaged state and of either side
/// (for local pseudo time steps and the implicit inner iterations).
[[nodiscard]] inline double max_wave_speed(const IdealGas& gas, const WaveState& left, const WaveState& right,
                                           const Eigen::Vector3d& n, double grid_normal_speed) {
  // roe_average's u~ and c~ from the cached parts.
  const double inv = 1.0 / (left.s + right.s);
  const double wl = left.s * inv;
  const double wr = right.s * inv;
  const Eigen::Vector3d u = wl * left.w.u + wr * right.w.u;
  const double c2 = gas.gamma * (left.p_over_s + right.p_over_s) * inv +
                    0.5 * (gas.gamma - 1.0) * wl * wr * (right.w.u - left.w.u).squaredNorm();
  const double roe = std::abs(u.dot(n) - grid_normal_speed) + std::sqrt(c2);
  const double l = std::abs(left.w.u.dot(n) - grid_normal_speed) + left.c;
  const double r = std::abs(right.w.u.dot(n) - grid_normal_speed) + right.c;
  return std::max(roe, std::max(l, r));
}

[[nodiscard]] inline double max_wave_speed(const IdealGas& gas, const Primitive& left, const Primitive& right,
                                           const Eigen::Vector3d& n, double grid_normal_speed) {
  return max_wave_speed(gas, wave_state(gas, left), wave_state(gas, right), n, grid_normal_speed);
}

}  // namespace evtol::mgfv
