// The aircraft's surface and mass model against identities: closed outward surface, mirror
// symmetry, the requested mass, the smooth ellipsoid's inertia in the limit, the propeller table,
// the rotor inertia formula, the overlap bound, the envelope; and each refusal of validate().
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "control/conventions.hpp"
#include "flight/aircraft_geometry.hpp"
#include "rigid/mass_properties.hpp"
#include "rigid/surface_check.hpp"

using Catch::Matchers::Contains;
using evtol::flight::AircraftGeometry;
using evtol::flight::GeometryError;

namespace {

constexpr double kMass = 400.0;  // Table 1

// The message of the GeometryError that validate() throws for g (fails the test if none).
std::string refusal(const AircraftGeometry& g) {
  try {
    evtol::flight::validate(g);
  } catch (const GeometryError& e) {
    return e.what();
  }
  FAIL("validate accepted the geometry");
  return {};
}

AircraftGeometry with(const std::function<void(AircraftGeometry&)>& change) {
  AircraftGeometry g;
  change(g);
  return g;
}

}  // namespace

TEST_CASE("the default aircraft validates and its surface is closed and outward", "[flight][geometry]") {
  const AircraftGeometry g;
  REQUIRE_NOTHROW(evtol::flight::validate(g));
  const evtol::rigid::Surface surface = evtol::flight::aircraft_surface(g);
  const double volume = evtol::rigid::check_closed_surface(surface);  // throws unless closed and outward
  CHECK(volume > 0.0);
  CHECK(evtol::flight::mass_model(g, kMass).volume_m3 == Approx(volume).epsilon(1e-12));
}

TEST_CASE("the mirror-symmetric aircraft has no products of inertia and its CoM on the vertical axis",
          "[flight][geometry]") {
  const auto m = evtol::flight::mass_model(AircraftGeometry{}, kMass);
  const Eigen::Matrix3d& inertia = m.model.inertia();
  const double trace = inertia.trace();
  CHECK(std::abs(inertia(0, 1)) <= 1e-12 * trace);
  CHECK(std::abs(inertia(1, 2)) <= 1e-12 * trace);
  CHECK(std::abs(inertia(0, 2)) <= 1e-12 * trace);
  CHECK(std::abs(m.centre_of_mass_m.x()) <= 1e-12);
  CHECK(std::abs(m.centre_of_mass_m.z()) <= 1e-12);
}

TEST_CASE("the model carries the requested mass", "[flight][geometry]") {
  for (const double mass : {kMass, 1.0, 1234.5}) {
    CHECK(evtol::flight::mass_model(AircraftGeometry{}, mass).model.mass() == Approx(mass).epsilon(1e-14));
  }
  CHECK_THROWS_AS(evtol::flight::mass_model(AircraftGeometry{}, 0.0), std::invalid_argument);
  CHECK_THROWS_AS(evtol::flight::mass_model(AircraftGeometry{}, std::nan("")), std::invalid_argument);
}

TEST_CASE("the fuselage converges to the smooth ellipsoid's inertia at second order", "[flight][geometry]") {
  // Solid ellipsoid of semi-axes (a, b, c): I_xx = m (b^2 + c^2) / 5 and cyclically. The inscribed
  // icosphere misses a layer of thickness O(h^2) and each level halves the edge length h.
  AircraftGeometry g;
  const Eigen::Vector3d s = g.fuselage.semi_axes_m;
  const Eigen::Vector3d exact =
      kMass / 5.0 *
      Eigen::Vector3d(s.y() * s.y() + s.z() * s.z(), s.x() * s.x() + s.z() * s.z(), s.x() * s.x() + s.y() * s.y());
  std::vector<double> error;
  for (int level = 2; level <= 5; ++level) {
    g.resolution = level;
    const evtol::rigid::MassProperties p = evtol::rigid::mass_properties(evtol::flight::fuselage_surface(g), kMass);
    error.push_back((p.inertia.diagonal() - exact).cwiseQuotient(exact).cwiseAbs().maxCoeff());
    const Eigen::Matrix3d off_diagonal = p.inertia - Eigen::Matrix3d(p.inertia.diagonal().asDiagonal());
    CHECK(off_diagonal.cwiseAbs().maxCoeff() <= 1e-12 * p.inertia.trace());
  }
  for (std::size_t i = 0; i + 1 < error.size(); ++i) {
    const double order = std::log2(error[i] / error[i + 1]);
    CHECK(order == Approx(2.0).margin(0.1));
  }
  CHECK(error.back() < 1e-3);
}

TEST_CASE("the layout is the propeller table relative to the centre of mass", "[flight][geometry]") {
  const AircraftGeometry g;
  const auto m = evtol::flight::mass_model(g, kMass);
  for (std::size_t i = 0; i < evtol::control::kPropellerTable.size(); ++i) {
    const evtol::control::PropellerPlace& place = evtol::control::kPropellerTable[i];
    const evtol::control::Propeller& p = m.layout.propellers[i];
    const int number = static_cast<int>(i) + 1;
    CHECK(p.spin == place.spin);
    CHECK((p.position_m.x() > 0.0) == (place.fore_aft == evtol::control::ForeAft::front));
    CHECK((p.position_m.z() < 0.0) == (place.side == evtol::control::Side::port));
    CHECK(std::abs(p.position_m.x()) == Approx(g.pair_half_x_m).epsilon(1e-12));
    CHECK(std::abs(p.position_m.z()) == Approx(g.pair_half_z_m).epsilon(1e-12));
    const double half_gap = 0.5 * g.coaxial_spacing_m * (place.level == evtol::control::Level::upper ? 1.0 : -1.0);
    CHECK(p.position_m.y() + m.centre_of_mass_m.y() == Approx(g.pair_mid_y_m + half_gap).margin(1e-14));
    CHECK((p.position_m + m.centre_of_mass_m - evtol::flight::propeller_centre_m(g, number)).norm() <= 1e-15);
  }
  // The upper rotor of each coaxial pair (odd number) is above the lower.
  for (std::size_t i = 0; i < 8; i += 2) {
    CHECK(m.layout.propellers[i].position_m.y() - m.layout.propellers[i + 1].position_m.y() ==
          Approx(g.coaxial_spacing_m).epsilon(1e-14));
  }
  CHECK_THROWS_AS(evtol::flight::propeller_centre_m(g, 0), std::invalid_argument);
  CHECK_THROWS_AS(evtol::flight::propeller_centre_m(g, 9), std::invalid_argument);
}

TEST_CASE("the rotor inertia is that of slender rods from the axis", "[flight][geometry]") {
  AircraftGeometry g;
  g.rotor.blades = 4;
  g.rotor.blade_mass_kg = 2.5;
  g.rotor.radius_m = 0.6;
  // Each rod of mass m and length R about its end: integral of (m/R) r^2 dr over [0, R] = m R^2 / 3.
  CHECK(evtol::flight::mass_model(g, kMass).rotor_inertia_kgm2 == Approx(4 * 2.5 * 0.36 / 3.0).epsilon(1e-15));
}

TEST_CASE("the parts overlap by a tiny bounded volume", "[flight][geometry]") {
  const auto m = evtol::flight::mass_model(AircraftGeometry{}, kMass);
  CHECK(m.overlap_volume_bound_m3 > 0.0);
  CHECK(m.overlap_volume_bound_m3 < 1e-4 * m.volume_m3);
}

TEST_CASE("the aircraft with its rotor disks fits the Table 1 envelope", "[flight][geometry]") {
  const AircraftGeometry g;
  const auto m = evtol::flight::mass_model(g, kMass);
  const Eigen::Vector3d size = m.extent_max_m - m.extent_min_m;
  for (int axis = 0; axis < 3; ++axis) CHECK(size[axis] <= g.envelope_m[axis]);
  // The rotor tips bound x and z.
  CHECK(m.extent_max_m.x() == Approx(g.pair_half_x_m + g.rotor.radius_m).epsilon(1e-15));
  CHECK(m.extent_min_m.z() == Approx(-g.pair_half_z_m - g.rotor.radius_m).epsilon(1e-15));
  // The lowest point of the surface model is the fuselage's bottom (the icosphere has a vertex at the pole).
  const evtol::rigid::Surface surface = evtol::flight::aircraft_surface(g);
  CHECK(m.bottom_below_centre_of_mass_m == Approx(m.centre_of_mass_m.y() - surface.vertices.col(1).minCoeff()));
  CHECK(m.bottom_below_centre_of_mass_m ==
        Approx(m.centre_of_mass_m.y() - g.fuselage.centre_y_m + g.fuselage.semi_axes_m.y()).epsilon(1e-14));
}

TEST_CASE("validate refuses a broken geometry and names the parameter", "[flight][geometry]") {
  SECTION("a rotor disk crossing its propeller cylinder") {
    CHECK_THAT(refusal(with([](auto& g) { g.rotor.radius_m = g.propeller_cylinder_radius_m; })),
               Contains("rotor.radius_m") && Contains("propeller_cylinder_radius_m"));
  }
  SECTION("a hub or blade that does not fit") {
    CHECK_THAT(refusal(with([](auto& g) { g.rotor.hub_radius_m = g.rotor.radius_m; })), Contains("rotor.hub_radius_m"));
    CHECK_THAT(refusal(with([](auto& g) { g.rotor.chord_m = 1.0; })),
               Contains("rotor.chord_m") && Contains("propeller_cylinder_height_m"));
    CHECK_THAT(refusal(with([](auto& g) { g.rotor.hub_radius_m = 0.5 * g.propeller_cylinder_height_m; })),
               Contains("rotor.hub_radius_m") && Contains("propeller_cylinder_height_m"));
  }
  SECTION("the two cylinders of a coaxial pair overlapping or touching") {
    CHECK_THAT(refusal(with([](auto& g) { g.coaxial_spacing_m = g.propeller_cylinder_height_m; })),
               Contains("coaxial_spacing_m"));
  }
  SECTION("neighbouring propeller cylinders overlapping") {
    CHECK_THAT(refusal(with([](auto& g) { g.pair_half_x_m = 0.75; })), Contains("pair_half_x_m"));
    CHECK_THAT(refusal(with([](auto& g) { g.pair_half_z_m = g.propeller_cylinder_radius_m; })),
               Contains("pair_half_z_m"));
  }
  SECTION("the fuselage reaching into a propeller cylinder or a hub") {
    CHECK_THAT(refusal(with([](auto& g) { g.fuselage.semi_axes_m.z() = 0.8; })),
               Contains("fuselage.semi_axes_m") && Contains("propeller cylinders"));
    // A flat fuselage between the cylinders' heights that reaches only the hubs.
    CHECK_THAT(refusal(with([](auto& g) {
                 g.fuselage.semi_axes_m = Eigen::Vector3d(1.6, 0.06, 1.6);
                 g.fuselage.centre_y_m = g.pair_mid_y_m;
               })),
               Contains("rotor.hub_radius_m") && Contains("hubs"));
  }
  SECTION("an arm that misses the gap between the cylinders, is too thick or misses the fuselage") {
    CHECK_THAT(refusal(with([](auto& g) { g.arms.centre_y_m = 0.4; })), Contains("arms.centre_y_m"));
    CHECK_THAT(refusal(with([](auto& g) { g.rotor.hub_radius_m = 0.04; })),
               Contains("arms.radius_m") && Contains("rotor.hub_radius_m"));
    CHECK_THAT(refusal(with([](auto& g) { g.fuselage.semi_axes_m.y() = 0.25; })),
               Contains("arms.centre_y_m") && Contains("fuselage.semi_axes_m"));
  }
  SECTION("the aircraft outside the envelope, rotor tips included") {
    // The fuselage stays inside; the tips at 1.4 + 0.7 m make it 4.2 m long.
    CHECK_THAT(refusal(with([](auto& g) { g.pair_half_x_m = 1.4; })), Contains("envelope_m") && Contains("along x"));
    CHECK_THAT(refusal(with([](auto& g) { g.envelope_m.y() = 1.3; })), Contains("envelope_m") && Contains("along y"));
  }
  SECTION("non-positive or non-finite sizes") {
    CHECK_THAT(refusal(with([](auto& g) { g.fuselage.semi_axes_m.y() = 0.0; })), Contains("fuselage.semi_axes_m.y"));
    CHECK_THAT(refusal(with([](auto& g) { g.arms.radius_m = -0.01; })), Contains("arms.radius_m"));
    CHECK_THAT(refusal(with([](auto& g) { g.rotor.chord_m = 0.0; })), Contains("rotor.chord_m"));
    CHECK_THAT(refusal(with([](auto& g) { g.rotor.blade_mass_kg = -1.0; })), Contains("rotor.blade_mass_kg"));
    CHECK_NOTHROW(evtol::flight::validate(with([](auto& g) { g.rotor.blade_mass_kg = 0.0; })));
    CHECK_THAT(refusal(with([](auto& g) { g.rotor.radius_m = std::nan(""); })), Contains("rotor.radius_m"));
    CHECK_THAT(refusal(with([](auto& g) { g.coaxial_spacing_m = -0.5; })), Contains("coaxial_spacing_m"));
    CHECK_THAT(refusal(with([](auto& g) { g.propeller_cylinder_height_m = 0.0; })),
               Contains("propeller_cylinder_height_m"));
    CHECK_THAT(refusal(with([](auto& g) { g.envelope_m.z() = 0.0; })), Contains("envelope_m.z"));
    CHECK_THAT(refusal(with([](auto& g) { g.pair_mid_y_m = std::numeric_limits<double>::infinity(); })),
               Contains("pair_mid_y_m"));
    CHECK_THAT(refusal(with([](auto& g) { g.resolution = 7; })), Contains("resolution"));
  }
  SECTION("fewer than two blades, twist or thickness out of range") {
    CHECK_THAT(refusal(with([](auto& g) { g.rotor.blades = 1; })), Contains("rotor.blades"));
    CHECK_THAT(refusal(with([](auto& g) { g.rotor.root_twist_deg = 75.0; })), Contains("rotor.root_twist_deg"));
    CHECK_THAT(refusal(with([](auto& g) { g.rotor.tip_twist_deg = -61.0; })), Contains("rotor.tip_twist_deg"));
    CHECK_THAT(refusal(with([](auto& g) { g.rotor.thickness_ratio = 0.5; })), Contains("rotor.thickness_ratio"));
    CHECK_THAT(refusal(with([](auto& g) { g.rotor.thickness_ratio = 0.0; })), Contains("rotor.thickness_ratio"));
  }
  SECTION("the surface and the mass model validate first") {
    const AircraftGeometry broken = with([](auto& g) { g.rotor.blades = 1; });
    CHECK_THROWS_AS(evtol::flight::aircraft_surface(broken), GeometryError);
    CHECK_THROWS_AS(evtol::flight::mass_model(broken, kMass), GeometryError);
  }
}
