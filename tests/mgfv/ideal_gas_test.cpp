// The perfect gas against Eqs. 2–3 written out component by component.
#include <catch2/catch.hpp>

#include "mgfv/ideal_gas.hpp"

namespace {

const evtol::mgfv::IdealGas gas{};
const evtol::mgfv::Primitive sample{1.3, Eigen::Vector3d(0.2, -0.4, 0.7), 0.9};

}  // namespace

TEST_CASE("primitive and conserved variables round-trip", "[mgfv][gas]") {
  const evtol::mgfv::Conserved q = gas.conserved(sample);
  const evtol::mgfv::Primitive back = gas.primitive(q);
  CHECK(back.rho == Approx(sample.rho).epsilon(1e-15));
  CHECK((back.u - sample.u).norm() <= 1e-15);
  CHECK(back.p == Approx(sample.p).epsilon(1e-14));
}

TEST_CASE("pressure follows Eq. 3", "[mgfv][gas]") {
  evtol::mgfv::Conserved q;
  q << 2.0, 0.6, -0.2, 1.0, 3.0;
  const double expected = 0.4 * (3.0 - 0.5 * (0.36 + 0.04 + 1.0) / 2.0);
  CHECK(gas.pressure(q) == Approx(expected).epsilon(1e-15));
}

TEST_CASE("still air of Table 3 has unit sound speed", "[mgfv][gas]") {
  const evtol::mgfv::Primitive w = evtol::mgfv::still_air(gas);
  CHECK(gas.sound_speed(w) == Approx(1.0).epsilon(1e-15));
}

TEST_CASE("the normal flux on a fixed face is E nx + F ny + G nz", "[mgfv][gas]") {
  const double rho = sample.rho, u = sample.u.x(), v = sample.u.y(), w = sample.u.z();
  const double p = sample.p;
  const double e = gas.conserved(sample)[4];
  evtol::mgfv::Conserved E, F, G;
  E << rho * u, rho * u * u + p, rho * u * v, rho * u * w, u * (e + p);
  F << rho * v, rho * u * v, rho * v * v + p, rho * v * w, v * (e + p);
  G << rho * w, rho * u * w, rho * v * w, rho * w * w + p, w * (e + p);
  const Eigen::Vector3d n = Eigen::Vector3d(0.3, -0.5, 0.8).normalized();
  const evtol::mgfv::Conserved expected = E * n.x() + F * n.y() + G * n.z();
  CHECK((gas.moving_normal_flux(sample, n, 0.0) - expected).norm() <= 1e-14);
}

TEST_CASE("a face moving with the gas carries only pressure and its work", "[mgfv][gas]") {
  const Eigen::Vector3d n = Eigen::Vector3d(-0.1, 0.9, 0.4).normalized();
  const double un = sample.u.dot(n);
  const evtol::mgfv::Conserved f = gas.moving_normal_flux(sample, n, un);
  CHECK(std::abs(f[0]) <= 1e-16);
  CHECK((f.segment<3>(1) - sample.p * n).norm() <= 1e-15);
  CHECK(f[4] == Approx(sample.p * un).epsilon(1e-14));
}

TEST_CASE("the grid-speed term is minus v_gn q", "[mgfv][gas]") {
  const Eigen::Vector3d n = Eigen::Vector3d(1.0, 2.0, -2.0).normalized();
  const double vgn = 0.37;
  const evtol::mgfv::Conserved diff = gas.moving_normal_flux(sample, n, vgn) - gas.moving_normal_flux(sample, n, 0.0);
  CHECK((diff + vgn * gas.conserved(sample)).norm() <= 1e-15);
}
