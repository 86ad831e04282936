// The options of the face flux (roe_flux.hpp) against analytic properties: Rieper's low-Mach fix
// scales exactly the dissipation of the normal-velocity jump by z, is plain Roe where z = 1, and
// is the same in every frame the grid translates in (its Mach number is the flow's relative to
// the face); the HLLE flux is consistent, antisymmetric, upwind and closes a slip wall; the
// positivity switch takes HLLE exactly where Roe's star states are unphysical.
#include <algorithm>
#include <cmath>

#include <catch2/catch.hpp>

#include "mgfv/roe_flux.hpp"

namespace {

using evtol::mgfv::Conserved;
using evtol::mgfv::FaceFlux;
using evtol::mgfv::LowMach;
using evtol::mgfv::Primitive;
using evtol::mgfv::RoeSettings;
using Vec3 = Eigen::Vector3d;

const evtol::mgfv::IdealGas gas{};

double rel_diff(const Conserved& a, const Conserved& b) {
  return (a - b).cwiseAbs().maxCoeff() / std::max(1.0, b.cwiseAbs().maxCoeff());
}

RoeSettings lmroe(double cutoff = 0.01) {
  RoeSettings s;
  s.low_mach = LowMach::lmroe;
  s.low_mach_cutoff = cutoff;
  return s;
}

// The flux F' of the states seen from a frame moving at V, taken back to the grid's frame:
// mass F'_0, momentum F'_m + V F'_0, energy F'_E + V.F'_m + |V|^2/2 F'_0 (Galilean transform of a
// flux through a face that moves with the frame's normal speed).
Conserved from_moving_frame(const Conserved& f, const Vec3& v) {
  Conserved g = f;
  g.segment<3>(1) += v * f[0];
  g[4] += v.dot(f.segment<3>(1)) + 0.5 * v.squaredNorm() * f[0];
  return g;
}

Primitive shifted(Primitive w, const Vec3& v) {
  w.u -= v;
  return w;
}

}  // namespace

TEST_CASE("LMRoe scales the dissipation of a normal-velocity jump by z exactly", "[mgfv][roe][low_mach]") {
  const Vec3 n = Vec3(0.48, -0.6, 0.64).normalized();
  const double eps = GENERATE(1e-4, 1e-3, 0.02, 0.3);
  CAPTURE(eps);
  // Equal density and pressure, the normal velocity jumping from -eps to +eps: u~ = 0, and the
  // only dissipation is that of the two acoustic waves on the jump (Harten's band is below c~).
  const Primitive left{1.0, -eps * n, 1.0 / 1.4}, right{1.0, eps * n, 1.0 / 1.4};
  const Conserved central = 0.5 * (gas.moving_normal_flux(left, n, 0.0) + gas.moving_normal_flux(right, n, 0.0));
  const Conserved plain = evtol::mgfv::roe_flux(gas, left, right, n, 0.0) - central;
  const RoeSettings s = lmroe();
  const Conserved fixed = evtol::mgfv::roe_flux(gas, left, right, n, 0.0, Vec3::Zero(), s) - central;
  const double z = std::max(s.low_mach_cutoff, eps / gas.sound_speed(left));
  // Round-off of the fluxes themselves (about p = 0.71) in the differences from the central flux.
  CHECK(std::abs(fixed.segment<3>(1).dot(n) - z * plain.segment<3>(1).dot(n)) <= 1e-15);
  CHECK(std::abs(plain.segment<3>(1).dot(n)) >= gas.sound_speed(left) * eps);  // rho c |du_n| / 2 at least
  CHECK(std::abs(fixed[0]) <= 1e-15);
  CHECK(std::abs(plain[0]) <= 1e-15);
}

TEST_CASE("LMRoe is plain Roe where the flow relative to the face is sonic or faster", "[mgfv][roe][low_mach]") {
  const Vec3 n = Vec3(-0.3, 0.1, -0.9).normalized();
  const Primitive left{1.2, Vec3(0.9, -0.8, 0.4), 0.8}, right{0.7, Vec3(1.3, 0.2, -0.5), 0.5};
  const double vgn = 0.2;
  const Vec3 vg = vgn * n;
  REQUIRE(evtol::mgfv::low_mach_scale(gas, left, right, vg, 0.01) == 1.0);
  CHECK(rel_diff(evtol::mgfv::roe_flux(gas, left, right, n, vgn, vg, lmroe()), evtol::mgfv::roe_flux(gas, left, right, n, vgn)) ==
        0.0);
}

TEST_CASE("LMRoe is the same flux in every frame the grid translates in", "[mgfv][roe][low_mach]") {
  const Vec3 n = Vec3(0.2, 0.9, -0.4).normalized();
  // A low-Mach pair, and a grid that moves at 0.3 c along a direction mostly tangential to the face.
  const Primitive left{1.0, Vec3(0.01, -0.02, 0.015), 0.714}, right{1.03, Vec3(-0.005, 0.01, 0.02), 0.70};
  const Vec3 v = 0.3 * Vec3(0.9, -0.1, 0.5).normalized();
  const double vgn = v.dot(n);
  const RoeSettings s = lmroe();
  const Conserved in_grid_frame = evtol::mgfv::roe_flux(gas, left, right, n, vgn, v, s);
  const Conserved at_rest =
      evtol::mgfv::roe_flux(gas, shifted(left, v), shifted(right, v), n, 0.0, Vec3::Zero(), s);
  CHECK(rel_diff(in_grid_frame, from_moving_frame(at_rest, v)) <= 1e-13);
  // The fix's Mach number is the flow's relative to the face: measured against the normal motion
  // alone (v_g = v_gn n), the flux differs from the translated one.
  const Conserved normal_only = evtol::mgfv::roe_flux(gas, left, right, n, vgn, vgn * n, s);
  CHECK(rel_diff(normal_only, from_moving_frame(at_rest, v)) > 1e-6);
}

TEST_CASE("HLLE is consistent, antisymmetric and upwind on moving faces", "[mgfv][hlle]") {
  const Vec3 n = Vec3(0.48, -0.6, 0.64).normalized();
  const Primitive a{1.1, Vec3(0.3, -0.2, 0.5), 0.9}, b{0.4, Vec3(-0.6, 0.1, 0.2), 0.2};
  const double vgn = GENERATE(0.0, 0.35, -1.2);
  CAPTURE(vgn);
  CHECK(rel_diff(evtol::mgfv::hlle_flux(gas, a, a, n, vgn), gas.moving_normal_flux(a, n, vgn)) <= 1e-15);
  CHECK(rel_diff(evtol::mgfv::hlle_flux(gas, a, b, n, vgn), -evtol::mgfv::hlle_flux(gas, b, a, -n, -vgn)) <= 1e-14);
  // A face that outruns every wave sees the state it moves into.
  const double fast = 6.0;
  CHECK(rel_diff(evtol::mgfv::hlle_flux(gas, a, b, n, fast), gas.moving_normal_flux(b, n, fast)) <= 1e-14);
  CHECK(rel_diff(evtol::mgfv::hlle_flux(gas, a, b, n, -fast), gas.moving_normal_flux(a, n, -fast)) <= 1e-14);
}

TEST_CASE("HLLE against a mirrored ghost carries no mass through a moving slip wall", "[mgfv][hlle]") {
  const Vec3 n = Vec3(-0.3, 0.1, -0.9).normalized();
  const double vgn = 0.25;
  const Primitive in{0.9, Vec3(-0.4, 0.7, 0.3), 0.6};
  Primitive ghost = in;
  ghost.u = in.u - 2.0 * (in.u.dot(n) - vgn) * n;
  const Conserved f = evtol::mgfv::hlle_flux(gas, in, ghost, n, vgn);
  CHECK(std::abs(f[0]) <= 1e-15);
  // No tangential force either: the wave speeds are symmetric about the wall's motion.
  const Vec3 tangential = f.segment<3>(1) - f.segment<3>(1).dot(n) * n;
  CHECK(tangential.norm() <= 1e-14);
}

TEST_CASE("The positivity switch takes HLLE where Roe's star states are unphysical, and only there",
          "[mgfv][hlle][positivity]") {
  const Vec3 n = Vec3::UnitX();
  RoeSettings s;
  FaceFlux choice = FaceFlux::roe;
  // Toro's test 2: the linearised star state of two gases leaving at Mach 2.4 has p < 0.
  const Primitive out_left{1.0, Vec3(-2.0, 0.0, 0.0), 0.4}, out_right{1.0, Vec3(2.0, 0.0, 0.0), 0.4};
  bool physical = true;
  (void)evtol::mgfv::roe_flux(gas, out_left, out_right, n, 0.0, Vec3::Zero(), s, &physical);
  CHECK_FALSE(physical);
  const Conserved f = evtol::mgfv::face_flux(gas, out_left, out_right, n, 0.0, Vec3::Zero(), s, choice, true);
  CHECK(choice == FaceFlux::hlle);
  CHECK(rel_diff(f, evtol::mgfv::hlle_flux(gas, out_left, out_right, n, 0.0)) == 0.0);
  // Held: the same choice without deciding, whatever the states.
  const Primitive sod_left{1.0, Vec3::Zero(), 1.0}, sod_right{0.125, Vec3::Zero(), 0.1};
  const Conserved held = evtol::mgfv::face_flux(gas, sod_left, sod_right, n, 0.0, Vec3::Zero(), s, choice, false);
  CHECK(rel_diff(held, evtol::mgfv::hlle_flux(gas, sod_left, sod_right, n, 0.0)) == 0.0);
  // Sod's states keep Roe, and so does everything with the fallback off.
  (void)evtol::mgfv::face_flux(gas, sod_left, sod_right, n, 0.0, Vec3::Zero(), s, choice, true);
  CHECK(choice == FaceFlux::roe);
  s.positivity_fallback = false;
  const Conserved roe = evtol::mgfv::face_flux(gas, out_left, out_right, n, 0.0, Vec3::Zero(), s, choice, true);
  CHECK(choice == FaceFlux::roe);
  CHECK(rel_diff(roe, evtol::mgfv::roe_flux(gas, out_left, out_right, n, 0.0, s)) == 0.0);
}
