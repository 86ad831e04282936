// The grid's geometry without meshing: the placement of the nested domains (start clearance,
// gaps, climb, turn rate), each refusal with its reason, the blades' pitch against the spin sense,
// the size field at its features, and the closed aircraft surface the mass model uses.
#include <cmath>
#include <functional>
#include <numbers>
#include <string>

#include <Eigen/Geometry>
#include <catch2/catch.hpp>

#include "flight/aircraft_geometry.hpp"
#include "grid/blade_geometry.hpp"
#include "grid/grid_layout.hpp"
#include "grid/grid_presets.hpp"
#include "grid/mesh_size.hpp"
#include "rigid/surface_check.hpp"

using Catch::Matchers::Contains;
using namespace evtol;

namespace {

constexpr double kClearance = 2.8;  // the paper's start clearance, the default case's

double com_y(const flight::AircraftGeometry& g) { return flight::mass_model(g, 400.0).centre_of_mass_m.y(); }

grid::GridLayout layout(const grid::GridParams& p = {}, const flight::AircraftGeometry& g = {}) {
  return grid::make_grid_layout(g, com_y(g), kClearance, p);
}

std::string refusal(const std::function<void(grid::GridParams&)>& change, double clearance = kClearance) {
  grid::GridParams p;
  change(p);
  const flight::AircraftGeometry g;
  try {
    (void)grid::make_grid_layout(g, com_y(g), clearance, p);
  } catch (const flight::GeometryError& e) {
    return e.what();
  }
  FAIL("make_grid_layout accepted the grid");
  return {};
}

}  // namespace

TEST_CASE("the default grid starts at the paper's clearance with room between all domains") {
  const grid::GridLayout g = layout();
  const grid::Placement& p = g.placement;
  const flight::AircraftGeometry& a = g.geometry;
  // The aircraft's lowest point (the fuselage's bottom) stands 2.8 m above the ground.
  CHECK(flight::lowest_point_y_m(a) + g.geometry_to_world.y() == Approx(kClearance));
  CHECK(g.geometry_to_world.y() - a.fuselage.semi_axes_m.y() == Approx(kClearance));
  // The body sphere hangs r from the middle axis at phi0 from the lowest point of its circle.
  const Eigen::Vector3d rel = g.body.centre - g.middle.centre;
  CHECK(rel.norm() == Approx(15.5));
  CHECK(std::atan2(rel.x(), -rel.y()) == Approx(10.0 * std::numbers::pi / 180.0));
  CHECK(g.body.centre.x() == 0.0);
  CHECK(g.body.centre.z() == 0.0);
  CHECK(g.body.centre.y() - g.centre_of_mass.y() == Approx(p.body_centre_above_com_m));
  // Every gap at least the configured room, the ground under the middle domain at least 1 m.
  CHECK(p.ground_gap_m == Approx(1.0));
  CHECK(p.body_to_middle_gap_m >= 0.5 - 1e-12);
  CHECK(p.aircraft_to_body_gap_m >= 0.5);
  CHECK(p.middle_to_outer_gap_m >= 0.5);
  CHECK(g.body.centre.y() - g.body.radius > 0.0);
  // The climb: at least 18 m, reached at phi1 with cos phi1 = cos phi0 - 18 / r.
  CHECK(p.max_climb_m == Approx(15.5 * (1.0 + std::cos(10.0 * std::numbers::pi / 180.0))));
  CHECK(p.max_climb_m >= 18.0);
  CHECK(15.5 * (std::cos(p.start_angle_rad) - std::cos(p.angle_at_required_climb_rad)) == Approx(18.0));
  CHECK(p.horizontal_shift_at_required_climb_m ==
        Approx(15.5 * (std::sin(p.angle_at_required_climb_rad) - std::sin(p.start_angle_rad))));
  // Climbing from rest the turn rate stays below the bound sqrt(a / r) / cos(phi / 2) of a start at
  // the lowest point, and below the rate a full-speed start at phi0 would need.
  const double a_max = grid::ClimbLimits{}.max_accel_mps2;
  CHECK(p.max_turn_rate_radps < std::sqrt(a_max / 15.5) / std::cos(0.5 * p.angle_at_required_climb_rad));
  CHECK(p.max_turn_rate_radps < p.turn_rate_at_start_full_speed_radps);
  // The propeller cylinders are the aircraft's, at the rotor centres.
  for (int k = 1; k <= 8; ++k) {
    const grid::CylinderShape& c = g.props[static_cast<std::size_t>(k - 1)];
    CHECK((c.centre - flight::propeller_centre_m(a, k) - g.geometry_to_world).norm() == 0.0);
    CHECK(c.radius == a.propeller_cylinder_radius_m);
    CHECK(c.radius == Approx(0.2 * g.length_scale_m));
  }
  CHECK(g.outer.radius == Approx(60.0));
  CHECK(g.middle.radius == Approx(20.0));
  CHECK(g.body.radius == Approx(4.0));
}

TEST_CASE("the domains nest: each child inside its parent, siblings apart") {
  const grid::GridLayout g = layout();
  // Body sphere inside the middle cylinder (radially and along the axis).
  const Eigen::Vector3d b = g.body.centre - g.middle.centre;
  CHECK(std::hypot(b.x(), b.y()) + g.body.radius < g.middle.radius);
  CHECK(std::abs(b.z()) + g.body.radius < 0.5 * g.middle.height);
  // Middle cylinder's rim inside the outer sphere and above the ground.
  CHECK(std::hypot(g.middle.radius, 0.5 * g.middle.height) < g.outer.radius);
  CHECK(g.middle.centre.y() - g.middle.radius > 0.0);
  // Propeller cylinders inside the body sphere and apart from each other (coaxial pairs too).
  for (std::size_t i = 0; i < 8; ++i) {
    const grid::CylinderShape& c = g.props[i];
    const Eigen::Vector3d d = c.centre - g.body.centre;
    const double rim = std::hypot(std::hypot(d.x(), d.z()) + c.radius, std::abs(d.y()) + 0.5 * c.height);
    CHECK(rim < g.body.radius);
    for (std::size_t j = i + 1; j < 8; ++j) {
      const grid::CylinderShape& o = g.props[j];
      const bool stacked = std::hypot(c.centre.x() - o.centre.x(), c.centre.z() - o.centre.z()) < c.radius + o.radius;
      if (stacked) CHECK(std::abs(c.centre.y() - o.centre.y()) > 0.5 * (c.height + o.height));
    }
  }
}

TEST_CASE("grids that do not fit are refused with the reason") {
  CHECK_THAT(refusal([](grid::GridParams& p) { p.middle_axis_height_m = 15.0; }),
             Contains("body sphere reaches below the ground"));
  CHECK_THAT(refusal([](grid::GridParams& p) { p.middle_axis_height_m = 20.5; }),
             Contains("middle domain comes to 0.5 m above the ground"));
  CHECK_THAT(refusal([](grid::GridParams& p) { p.middle_offset_m = 15.8; }),
             Contains("the body sphere comes to 0.2 m of the middle cylinder"));
  CHECK_THAT(refusal([](grid::GridParams& p) { p.middle_length_L = 2.1; }),
             Contains("middle cylinder's wall or ends"));
  // The body sphere's centre is placed from the start clearance: a low start puts the aircraft's
  // propeller cylinders through the bottom of the sphere.
  CHECK_THAT(refusal([](grid::GridParams&) {}, 1.5), Contains("aircraft.start_clearance_m"));
  CHECK_THAT(refusal([](grid::GridParams&) {}, 1.5), Contains("inside the body sphere"));
  CHECK_THAT(refusal([](grid::GridParams& p) { p.outer_radius_L = 5.2; }), Contains("outer sphere"));
  // A middle domain of radius 3 L, placed to fit, lifts by 7.5 (1 + cos 10 deg) = 14.9 m only.
  CHECK_THAT(refusal([](grid::GridParams& p) {
               p.middle_radius_L = 3.0;
               p.middle_offset_m = 7.5;
               p.middle_axis_height_m = 13.12;
             }),
             Contains("lifts the body by at most r (1 + cos phi0) = 14.89 m, less than the required climb of 18 m"));
  CHECK_THAT(refusal([](grid::GridParams& p) { p.start_angle_deg = 0.0; }), Contains("grid.start_angle_deg"));
  CHECK_THAT(refusal([](grid::GridParams& p) { p.body_radius_L = -1.0; }), Contains("grid.body_radius_L"));
  // A rotor crossing its cylinder is the aircraft's own refusal, made first.
  flight::AircraftGeometry big_rotor;
  big_rotor.rotor.radius_m = 0.85;
  CHECK_THROWS_WITH(grid::make_grid_layout(big_rotor, 0.0, kClearance, {}), Contains("blade tips"));
}

TEST_CASE("every blade is pitched so that its rotor's spin pushes the air down") {
  const grid::GridLayout g = layout();
  const flight::RotorParams& r = g.geometry.rotor;
  for (int k = 1; k <= 8; ++k) {
    const Eigen::Vector3d omega = grid::spin_axis(k);
    const auto blades = grid::rotor_blades(r, k, g.props[static_cast<std::size_t>(k - 1)].centre);
    REQUIRE(static_cast<int>(blades.size()) == r.blades);
    for (const grid::Blade& b : blades) {
      for (const grid::BladeSection& s : b.sections) {
        // The section moves along omega x (span); its leading edge leads and is higher: the air
        // meets it at the pitch angle from below, the lift points up (thrust +y).
        const Eigen::Vector3d motion = omega.cross(s.span_dir);
        const double pitch = std::atan2(s.chord_dir.y(), s.chord_dir.dot(motion));
        CHECK(s.chord_dir.dot(motion) > 0.0);
        CHECK(pitch == Approx(grid::twist_rad(r, s.span_m)));
        CHECK(pitch > 0.0);
        CHECK(s.chord_dir.cross(s.normal).dot(s.span_dir) == Approx(1.0));
        // Inside the cylinder: radius, and (outside the hub) the height the aircraft's checks allow:
        // the rounded edge's top, (c/2 - t c/2) sin theta + t c/2 above the rotor plane.
        const Eigen::Vector3d d = s.leading_edge() - g.props[static_cast<std::size_t>(k - 1)].centre;
        CHECK(std::hypot(d.x(), d.z()) < g.props[static_cast<std::size_t>(k - 1)].radius);
        const double top = (s.semi_chord_m - s.semi_thickness_m) * s.chord_dir.y() + s.semi_thickness_m;
        if (s.span_m >= r.hub_radius_m) CHECK(top <= flight::blade_half_height_m(r));
      }
      CHECK(b.sections.front().span_m < r.hub_radius_m);  // the root is buried in the hub
      CHECK(b.sections.back().span_m == Approx(r.radius_m));
    }
  }
  // Clockwise rotors (2, 3, 5, 8) spin about -y, the others about +y (evtol::control::kPropellerTable).
  for (const int k : {2, 3, 5, 8}) CHECK(grid::spin_axis(k).y() == -1.0);
  for (const int k : {1, 4, 6, 7}) CHECK(grid::spin_axis(k).y() == 1.0);
}

TEST_CASE("the size field asks for each feature's size at the feature and grows away from it") {
  const grid::GridLayout g = layout();
  const grid::MeshSizes s = grid::preset_sizes(grid::Preset::paper);
  const grid::SizeField f(g, s, grid::AeroMode::blades);
  const auto blades = grid::rotor_blades(g.geometry.rotor, 5, g.props[4].centre, 17);
  const grid::BladeSection& mid = blades[0].sections[10];
  CHECK(f.size(grid::kFirstProp + 4, mid.leading_edge()) == Approx(s.blade_edge));
  CHECK(f.smallest() == Approx(0.001 * g.length_scale_m));  // the paper's 0.001 L
  const Eigen::Vector3d on_body = g.body.centre + g.body.radius * Eigen::Vector3d(0.0, 1.0, 0.0);
  CHECK(f.size(grid::kBody, on_body) <= s.body_interface);
  const Eigen::Vector3d far_up = g.outer.centre + Eigen::Vector3d(0.0, 0.9 * g.outer.radius, 0.0);
  CHECK(f.size(grid::kOuter, far_up) == Approx(s.outer_max));
  // Grows with the distance from a feature at the rate of the domain the point lies in: 1 m
  // above the body sphere, in the middle domain, nothing else is near.
  CHECK(f.size(grid::kMiddle, on_body + Eigen::Vector3d(0.0, 1.0, 0.0)) == Approx(s.body_interface + s.middle_growth));
  CHECK(f.size(grid::kBody, on_body - Eigen::Vector3d(0.0, 0.2, 0.0)) <= s.body_interface + 0.2 * s.body_growth);
  // Disk mode has no blade features.
  const grid::SizeField disk(g, s, grid::AeroMode::disk);
  CHECK(disk.size(grid::kFirstProp + 4, mid.leading_edge()) > s.blade);
}

TEST_CASE("the aircraft's surface model behind the mass properties is closed and outward") {
  // The same AircraftGeometry gives the grid's walls and librigid's surface.
  const evtol::rigid::Surface surface = flight::aircraft_surface(flight::AircraftGeometry{});
  const double volume = evtol::rigid::check_closed_surface(surface);
  CHECK(volume > 0.0);
}
