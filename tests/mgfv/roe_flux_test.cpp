// Roe's flux on moving faces against analytic properties: consistency, antisymmetry,
// upwinding, the Roe property (checked against an explicit Jacobian and its eigenvectors),
// exact contacts and slip surfaces, an exact Rankine-Hugoniot shock, and Harten's entropy fix.
#include <algorithm>
#include <array>
#include <cmath>

#include <Eigen/Dense>
#include <catch2/catch.hpp>

#include "mgfv/roe_flux.hpp"

namespace {

using evtol::mgfv::Conserved;
using evtol::mgfv::Primitive;
using Vec3 = Eigen::Vector3d;
using Mat5 = Eigen::Matrix<double, 5, 5>;

const evtol::mgfv::IdealGas gas{};
const double gamma_ = gas.gamma;

/// Largest component difference relative to the size of the reference (at least 1).
double rel_diff(const Conserved& a, const Conserved& b) {
  return (a - b).cwiseAbs().maxCoeff() / std::max(1.0, b.cwiseAbs().maxCoeff());
}

Vec3 unit(double x, double y, double z) { return Vec3(x, y, z).normalized(); }

/// Two unit tangents completing n to an orthonormal basis.
std::array<Vec3, 2> tangents(const Vec3& n) {
  const Vec3 seed = std::abs(n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  const Vec3 t1 = (seed - seed.dot(n) * n).normalized();
  return {t1, n.cross(t1)};
}

Conserved physical(const Primitive& w, const Vec3& n, double vgn) { return gas.moving_normal_flux(w, n, vgn); }

const std::array<Vec3, 4> normals = {Vec3::UnitX(), unit(0.48, -0.6, 0.64), unit(-0.3, 0.1, -0.9),
                                     unit(0.0, -1.0, 0.2)};

/// Exact normal-shock relations at Mach 2 (gamma = 1.4), in the shock frame along +n:
/// upstream rho = 1, c = 1, speed 2; downstream rho = 8/3, speed 3/4, p/p1 = 4.5.
struct ShockStates {
  double rho1 = 1.0, theta1 = 2.0, p1 = 1.0 / 1.4;
  double rho2 = 8.0 / 3.0, theta2 = 0.75, p2 = 4.5 / 1.4;
};

/// Flux Jacobian dF_n/dq of the fixed-grid Euler flux, in conserved variables.
Mat5 normal_jacobian(const Vec3& u, double H, const Vec3& n) {
  const double g1 = gamma_ - 1.0;
  const double phi = 0.5 * g1 * u.squaredNorm();
  const double un = u.dot(n);
  Mat5 a = Mat5::Zero();
  a.block<1, 3>(0, 1) = n.transpose();
  a.block<3, 1>(1, 0) = phi * n - un * u;
  a.block<3, 3>(1, 1) = u * n.transpose() - g1 * n * u.transpose() + un * Eigen::Matrix3d::Identity();
  a.block<3, 1>(1, 4) = g1 * n;
  a(4, 0) = un * (phi - H);
  a.block<1, 3>(4, 1) = H * n.transpose() - g1 * un * u.transpose();
  a(4, 4) = gamma_ * un;
  return a;
}

/// Right eigenvectors at a Roe state: columns u-c, u (entropy), u+c, two shear waves.
Mat5 eigenvectors(const evtol::mgfv::RoeAverage& a, const Vec3& n) {
  const double un = a.u.dot(n);
  const auto t = tangents(n);
  Mat5 r;
  r.col(0) << 1.0, a.u - a.c * n, a.H - a.c * un;
  r.col(1) << 1.0, a.u, 0.5 * a.u.squaredNorm();
  r.col(2) << 1.0, a.u + a.c * n, a.H + a.c * un;
  r.col(3) << 0.0, t[0], a.u.dot(t[0]);
  r.col(4) << 0.0, t[1], a.u.dot(t[1]);
  return r;
}

// A generic subsonic pair: every variable jumps.
const Primitive sub_left{1.1, Vec3(0.3, -0.2, 0.1), 0.8};
const Primitive sub_right{0.6, Vec3(-0.1, 0.25, 0.4), 0.45};

}  // namespace

TEST_CASE("Roe flux is consistent: equal states give the physical moving-face flux", "[mgfv][roe]") {
  const std::array<Primitive, 4> states = {
      evtol::mgfv::still_air(gas),
      Primitive{1.3, Vec3(0.2, -0.4, 0.7), 0.9},                 // subsonic
      Primitive{0.8, Vec3(2.1, -1.2, 0.9), 0.5},                 // supersonic (|u| ~ 2.6, c ~ 0.94)
      Primitive{2.0, Vec3(-0.01, 0.02, 0.005), 1.0 / 1.4 * 2}};  // low Mach
  for (const auto& w : states) {
    for (const auto& n : normals) {
      for (const double vgn : {0.0, 0.37, -1.9}) {
        CHECK(rel_diff(evtol::mgfv::roe_flux(gas, w, w, n, vgn), physical(w, n, vgn)) <= 1e-14);
      }
    }
  }
}

TEST_CASE("Roe flux is antisymmetric: F(L, R; n, v) = -F(R, L; -n, -v)", "[mgfv][roe]") {
  const std::array<std::array<Primitive, 2>, 3> pairs = {{
      {sub_left, sub_right},
      {Primitive{1.0, Vec3(3.0, 0.5, -0.2), 0.7}, Primitive{0.4, Vec3(-0.5, 1.5, 0.3), 0.2}},
      {Primitive{1.0, Vec3::Zero(), 1.0}, Primitive{0.125, Vec3::Zero(), 0.1}},  // Sod
  }};
  for (const auto& pair : pairs) {
    for (const auto& n : normals) {
      for (const double vgn : {0.0, 0.6, -0.25}) {
        for (const double fix : {0.0, 0.1, 0.3}) {
          const evtol::mgfv::RoeSettings s{fix};
          const Conserved f = evtol::mgfv::roe_flux(gas, pair[0], pair[1], n, vgn, s);
          const Conserved g = evtol::mgfv::roe_flux(gas, pair[1], pair[0], -n, -vgn, s);
          CHECK((f + g).cwiseAbs().maxCoeff() <= 1e-15 * std::max(1.0, f.cwiseAbs().maxCoeff()));
        }
      }
    }
  }
}

TEST_CASE("Roe flux upwinds flow that is supersonic relative to the face", "[mgfv][roe]") {
  for (const auto& n : normals) {
    const auto t = tangents(n);
    for (const double vgn : {0.0, 0.5}) {
      for (const double sign : {1.0, -1.0}) {
        // Relative normal Mach numbers about 3 on both sides, same sign; tangential jumps too.
        const Primitive l{1.0, (sign * 3.2 + vgn) * n + 0.4 * t[0], 0.7};
        const Primitive r{1.3, (sign * 2.9 + vgn) * n - 0.3 * t[1], 0.9};
        const evtol::mgfv::RoeAverage a = evtol::mgfv::roe_average(gas, l, r);
        const double theta = a.u.dot(n) - vgn;
        const double delta = evtol::mgfv::RoeSettings{}.entropy_fix * (std::abs(theta) + a.c);
        REQUIRE(std::abs(theta) - a.c > delta);  // no wave in the entropy-fix band
        const Conserved upwind = sign > 0 ? physical(l, n, vgn) : physical(r, n, vgn);
        CHECK(rel_diff(evtol::mgfv::roe_flux(gas, l, r, n, vgn), upwind) <= 1e-14);
      }
    }
  }
}

TEST_CASE("Roe average satisfies the Roe property A~ (qR - qL) = F_n(qR) - F_n(qL)", "[mgfv][roe]") {
  for (const auto& n : normals) {
    const evtol::mgfv::RoeAverage a = evtol::mgfv::roe_average(gas, sub_left, sub_right);
    CHECK(a.c2 == Approx((gamma_ - 1.0) * (a.H - 0.5 * a.u.squaredNorm())).epsilon(1e-14));
    const Conserved dq = gas.conserved(sub_right) - gas.conserved(sub_left);
    const Conserved df = physical(sub_right, n, 0.0) - physical(sub_left, n, 0.0);
    const Conserved adq = normal_jacobian(a.u, a.H, n) * dq;
    CHECK(rel_diff(adq, df) <= 1e-14);
  }
}

TEST_CASE("Roe dissipation equals |A~ - v I| dq from the explicit eigen-decomposition", "[mgfv][roe]") {
  for (const auto& n : normals) {
    for (const double vgn : {0.0, 0.21, -0.7}) {
      const evtol::mgfv::RoeAverage a = evtol::mgfv::roe_average(gas, sub_left, sub_right);
      const double un = a.u.dot(n);
      const Mat5 jac = normal_jacobian(a.u, a.H, n);
      const Mat5 r = eigenvectors(a, n);
      Eigen::Matrix<double, 5, 1> lambda;
      lambda << un - a.c, un, un + a.c, un, un;
      // The eigenvectors are right: A R = R Lambda (fixed grid); the grid speed only shifts Lambda.
      CHECK((jac * r - r * lambda.asDiagonal()).cwiseAbs().maxCoeff() <= 1e-14);
      const Eigen::Matrix<double, 5, 1> shifted_abs = (lambda.array() - vgn).abs().matrix();
      const Mat5 abs_a = r * shifted_abs.asDiagonal() * r.inverse();
      const Conserved dq = gas.conserved(sub_right) - gas.conserved(sub_left);
      const Conserved expected =
          0.5 * (physical(sub_left, n, vgn) + physical(sub_right, n, vgn)) - 0.5 * abs_a * dq;
      CHECK(rel_diff(evtol::mgfv::roe_flux(gas, sub_left, sub_right, n, vgn, {0.0}), expected) <= 1e-13);
      // Where no acoustic wave sits within the default fix band, the default flux is the same.
      const double theta = un - vgn;
      const double delta = evtol::mgfv::RoeSettings{}.entropy_fix * (std::abs(theta) + a.c);
      if (std::abs(theta - a.c) >= delta && std::abs(theta + a.c) >= delta) {
        CHECK(rel_diff(evtol::mgfv::roe_flux(gas, sub_left, sub_right, n, vgn), expected) <= 1e-13);
      }
    }
  }
}

TEST_CASE("A face outrunning every wave sees the upwind flux for any pair of states", "[mgfv][roe]") {
  // F = F(qL) when every shifted eigenvalue is positive is the Roe property in its moving form:
  // sum_k (lambda_k - v) alpha_k r_k = F(qR) - F(qL) - v (qR - qL).
  for (const auto& n : normals) {
    const evtol::mgfv::RoeAverage a = evtol::mgfv::roe_average(gas, sub_left, sub_right);
    const double un = a.u.dot(n);
    const double back = un - 4.0 * a.c;   // the face recedes: all lambda - v >= 3 c~ > 0
    const double ahead = un + 4.0 * a.c;  // the face advances: all lambda - v <= -3 c~ < 0
    CHECK(rel_diff(evtol::mgfv::roe_flux(gas, sub_left, sub_right, n, back), physical(sub_left, n, back)) <= 1e-14);
    CHECK(rel_diff(evtol::mgfv::roe_flux(gas, sub_left, sub_right, n, ahead), physical(sub_right, n, ahead)) <= 1e-14);
  }
}

TEST_CASE("A slip surface moving with the face carries only pressure and its work", "[mgfv][roe]") {
  for (const auto& n : normals) {
    const auto t = tangents(n);
    for (const double vgn : {0.0, 0.45, -1.3}) {
      const double p = 0.8;
      const Primitive l{1.2, vgn * n + 0.3 * t[0] - 0.1 * t[1], p};
      const Primitive r{0.7, vgn * n - 0.2 * t[0] + 0.5 * t[1], p};
      Conserved expected;
      expected << 0.0, p * n, p * vgn;
      CHECK(rel_diff(evtol::mgfv::roe_flux(gas, l, r, n, vgn), expected) <= 1e-15);
    }
  }
}

TEST_CASE("A mirrored ghost state (moving slip wall) gives a pressure-only flux", "[mgfv][roe]") {
  for (const auto& n : normals) {
    for (const double vw : {0.0, 0.3}) {
      const Primitive in{1.1, Vec3(0.35, -0.2, 0.15), 0.75};
      const Vec3 ug = in.u - 2.0 * (in.u - vw * n).dot(n) * n;
      const Primitive ghost{in.rho, ug, in.p};
      const Conserved f = evtol::mgfv::roe_flux(gas, in, ghost, n, vw);
      const double wall_pressure = f.segment<3>(1).dot(n);
      CHECK(std::abs(f[0]) <= 1e-15);
      CHECK((f.segment<3>(1) - wall_pressure * n).norm() <= 1e-15);
      CHECK(f[4] == Approx(wall_pressure * vw).margin(1e-15));
      // Gas running into the wall (relative normal speed > 0) raises the wall pressure.
      CHECK((in.u.dot(n) - vw > 0.0) == (wall_pressure > in.p));
    }
  }
}

TEST_CASE("Roe resolves a contact discontinuity exactly", "[mgfv][roe]") {
  const double p = 0.7;
  for (const auto& n : normals) {
    // At rest on a fixed face: no mass or energy crosses, momentum is pure pressure.
    const Primitive l{1.0, Vec3::Zero(), p};
    const Primitive r{0.125, Vec3::Zero(), p};
    const Conserved f = evtol::mgfv::roe_flux(gas, l, r, n, 0.0);
    CHECK(f[0] == 0.0);
    CHECK(f[4] == 0.0);
    CHECK((f.segment<3>(1) - p * n).norm() <= 1e-15);
    // Convected through a fixed face (with a shear jump as well): the upwind flux.
    const auto t = tangents(n);
    for (const double un : {0.3, -0.3}) {
      const Primitive lc{1.0, un * n + 0.2 * t[0], p};
      const Primitive rc{0.125, un * n - 0.4 * t[1], p};
      const Conserved upwind = un > 0.0 ? physical(lc, n, 0.0) : physical(rc, n, 0.0);
      CHECK(rel_diff(evtol::mgfv::roe_flux(gas, lc, rc, n, 0.0), upwind) <= 1e-15);
    }
  }
}

TEST_CASE("An exact Rankine-Hugoniot shock is carried by one wave", "[mgfv][roe]") {
  const ShockStates s;
  const evtol::mgfv::RoeSettings no_fix{0.0};
  SECTION("stationary Mach 2 normal shock on a fixed face") {
    const Vec3 n = Vec3::UnitX();
    const Primitive l{s.rho1, s.theta1 * n, s.p1};
    const Primitive r{s.rho2, s.theta2 * n, s.p2};
    REQUIRE(rel_diff(physical(l, n, 0.0), physical(r, n, 0.0)) <= 1e-15);  // test data: RH holds
    const Conserved f = evtol::mgfv::roe_flux(gas, l, r, n, 0.0, no_fix);
    CHECK(rel_diff(f, physical(l, n, 0.0)) <= 1e-14);
    CHECK(rel_diff(f, physical(r, n, 0.0)) <= 1e-14);
  }
  SECTION("the same shock moving at speed s with the face, tangential flow added") {
    for (const auto& n : normals) {
      const auto t = tangents(n);
      const double speed = 0.37;
      const Vec3 ut = 0.6 * t[0] - 0.25 * t[1];
      const Primitive l{s.rho1, (s.theta1 + speed) * n + ut, s.p1};
      const Primitive r{s.rho2, (s.theta2 + speed) * n + ut, s.p2};
      REQUIRE(rel_diff(physical(l, n, speed), physical(r, n, speed)) <= 1e-14);
      // The shock is the theta - c wave and it is at rest relative to the face.
      const evtol::mgfv::RoeAverage a = evtol::mgfv::roe_average(gas, l, r);
      CHECK(std::abs(a.u.dot(n) - speed - a.c) <= 1e-14);
      const Conserved f = evtol::mgfv::roe_flux(gas, l, r, n, speed, no_fix);
      CHECK(rel_diff(f, physical(l, n, speed)) <= 1e-14);
      CHECK(rel_diff(f, physical(r, n, speed)) <= 1e-14);
    }
  }
}

TEST_CASE("Harten's smoothed |lambda|", "[mgfv][roe][entropy]") {
  const double delta = 0.3;
  CHECK(evtol::mgfv::harten_abs(0.0, delta) == Approx(delta / 2).epsilon(1e-15));
  CHECK(evtol::mgfv::harten_abs(-0.1, delta) == Approx((0.01 + 0.09) / 0.6).epsilon(1e-15));
  CHECK(evtol::mgfv::harten_abs(0.1, delta) == evtol::mgfv::harten_abs(-0.1, delta));
  CHECK(evtol::mgfv::harten_abs(delta, delta) == delta);          // continuous at the band edge
  CHECK(evtol::mgfv::harten_abs(-0.5, delta) == 0.5);             // outside the band: |lambda|
  CHECK(evtol::mgfv::harten_abs(-0.2, 0.0) == 0.2);               // delta = 0: no fix
  for (double lam = -0.5; lam <= 0.5; lam += 0.01) {
    CHECK(evtol::mgfv::harten_abs(lam, delta) >= std::abs(lam));  // the fix only adds dissipation
  }
}

TEST_CASE("The entropy fix dissipates a transonic expansion, scaling with delta", "[mgfv][roe][entropy]") {
  // The Mach 2 shock reversed: a stationary expansion shock from the dense, slow state to the
  // thin, fast one. theta - c goes from < 0 (left) to > 0 (right) and is exactly 0 at the Roe
  // state, so plain Roe keeps the entropy-violating jump as a steady solution.
  const ShockStates s;
  const Vec3 n = Vec3::UnitX();
  const Primitive l{s.rho2, s.theta2 * n, s.p2};
  const Primitive r{s.rho1, s.theta1 * n, s.p1};
  REQUIRE(l.u.dot(n) - gas.sound_speed(l) < 0.0);
  REQUIRE(r.u.dot(n) - gas.sound_speed(r) > 0.0);
  const evtol::mgfv::RoeAverage a = evtol::mgfv::roe_average(gas, l, r);
  const double theta = a.u.dot(n);
  REQUIRE(std::abs(theta - a.c) <= 1e-14);

  const Conserved plain = evtol::mgfv::roe_flux(gas, l, r, n, 0.0, {0.0});
  CHECK(rel_diff(plain, physical(l, n, 0.0)) <= 1e-14);  // no dissipation without the fix

  // With the fix, wave 1 gets the coefficient delta/2 > 0 and nothing else changes:
  // F_fix - F_plain = -(delta/4) alpha_1 r_1, alpha_1 = (dp - rho~ c~ du_n)/(2 c~^2) < 0.
  const double alpha1 = ((r.p - l.p) - a.rho * a.c * (r.u - l.u).dot(n)) / (2.0 * a.c2);
  REQUIRE(alpha1 < 0.0);
  Conserved r1;
  r1 << 1.0, a.u - a.c * n, a.H - a.c * theta;
  for (const double fix : {0.05, 0.1, 0.2}) {
    const double delta = fix * (std::abs(theta) + a.c);
    const Conserved fixed = evtol::mgfv::roe_flux(gas, l, r, n, 0.0, {fix});
    const Conserved expected_change = -0.25 * delta * alpha1 * r1;
    CHECK((fixed - plain - expected_change).cwiseAbs().maxCoeff() <= 1e-13 * expected_change.cwiseAbs().maxCoeff());
    CHECK(fixed[0] > plain[0]);  // more mass is drawn out of the dense side: the jump spreads
  }
  // Linear in delta0 at the sonic point.
  const Conserved d1 = evtol::mgfv::roe_flux(gas, l, r, n, 0.0, {0.1}) - plain;
  const Conserved d2 = evtol::mgfv::roe_flux(gas, l, r, n, 0.0, {0.2}) - plain;
  CHECK((d2 - 2.0 * d1).cwiseAbs().maxCoeff() <= 1e-12 * d1.cwiseAbs().maxCoeff());
}

TEST_CASE("Inside the fix band the smoothed |lambda| is used for the acoustic wave only", "[mgfv][roe][entropy]") {
  // Put the face speed where lambda_1 = theta~ - c~ = eta = delta/2: the smoothed value is
  // (eta^2 + delta^2)/(2 delta) = 5 eta/4, so the flux changes by -(eta/8) alpha_1 r_1.
  const double fix = 0.1;
  for (const auto& n : normals) {
    const evtol::mgfv::RoeAverage a = evtol::mgfv::roe_average(gas, sub_left, sub_right);
    const double un = a.u.dot(n);
    const double eta = fix * a.c / (1.0 - 0.5 * fix);  // solves eta = fix (|c~ + eta| + c~)/2
    const double vgn = un - a.c - eta;
    const double alpha1 =
        ((sub_right.p - sub_left.p) - a.rho * a.c * (sub_right.u - sub_left.u).dot(n)) / (2.0 * a.c2);
    Conserved r1;
    r1 << 1.0, a.u - a.c * n, a.H - a.c * un;
    const Conserved change = evtol::mgfv::roe_flux(gas, sub_left, sub_right, n, vgn, {fix}) -
                             evtol::mgfv::roe_flux(gas, sub_left, sub_right, n, vgn, {0.0});
    const Conserved expected = -(eta / 8.0) * alpha1 * r1;
    CHECK((change - expected).cwiseAbs().maxCoeff() <= 1e-12 * expected.cwiseAbs().maxCoeff());
  }
}

TEST_CASE("The entropy fix leaves low-Mach subsonic faces alone", "[mgfv][roe][entropy]") {
  // Hover air: |theta| << c, the acoustic |lambda| ~ c~ is far outside the band, and the
  // contact/shear waves are never fixed.
  const Primitive l{1.0, Vec3(0.02, -0.01, 0.03), 1.0 / 1.4};
  const Primitive r{0.98, Vec3(-0.01, 0.015, 0.0), 0.99 / 1.4};
  for (const auto& n : normals) {
    for (const double vgn : {0.0, 0.01}) {
      CHECK(rel_diff(evtol::mgfv::roe_flux(gas, l, r, n, vgn, {0.2}), evtol::mgfv::roe_flux(gas, l, r, n, vgn, {0.0})) == 0.0);
    }
  }
}

TEST_CASE("max_wave_speed bounds |u.n - v| + c of both sides and of the Roe state", "[mgfv][roe]") {
  for (const auto& n : normals) {
    for (const double vgn : {0.0, 0.8, -0.4}) {
      const Primitive w{1.3, Vec3(0.2, -0.4, 0.7), 0.9};
      CHECK(evtol::mgfv::max_wave_speed(gas, w, w, n, vgn) ==
            Approx(std::abs(w.u.dot(n) - vgn) + gas.sound_speed(w)).epsilon(1e-14));
      const evtol::mgfv::RoeAverage a = evtol::mgfv::roe_average(gas, sub_left, sub_right);
      const double roe = std::abs(a.u.dot(n) - vgn) + a.c;
      const double left = std::abs(sub_left.u.dot(n) - vgn) + gas.sound_speed(sub_left);
      const double right = std::abs(sub_right.u.dot(n) - vgn) + gas.sound_speed(sub_right);
      CHECK(evtol::mgfv::max_wave_speed(gas, sub_left, sub_right, n, vgn) == std::max({roe, left, right}));
    }
  }
}
