#include "grid/grid_layout.hpp"
#include "flight/message_text.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include "common/checks.hpp"

namespace evtol::grid {
namespace {

using flight::GeometryError;

// Parameter values in messages with four significant digits.
template <typename... Parts>
std::string text(const Parts&... parts) {
  return flight::text<4>(parts...);
}

[[noreturn]] void fail(const std::string& parameters, const std::string& reason) {
  throw GeometryError("grid: " + parameters + ": " + reason);
}

// The farthest distance from p of the fuselage ellipsoid (sampled finely: the sample misses the
// true maximum by far less than a millimetre at these sizes) and of the propeller cylinders' rims.
double farthest_aircraft_point(const flight::AircraftGeometry& g, const Eigen::Vector3d& fuselage_centre,
                               const std::array<CylinderShape, 8>& props, const Eigen::Vector3d& p) {
  double far = 0.0;
  constexpr int n = 256;
  for (int i = 0; i <= n; ++i) {
    const double theta = std::numbers::pi * i / n;
    for (int j = 0; j < 2 * n; ++j) {
      const double phi = std::numbers::pi * j / n;
      const Eigen::Vector3d unit(std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi));
      far = std::max(far, (fuselage_centre + g.fuselage.semi_axes_m.cwiseProduct(unit) - p).norm());
    }
  }
  for (const CylinderShape& c : props) {
    for (const double side : {-0.5, 0.5}) {
      for (int j = 0; j < 4 * n; ++j) {
        const double phi = std::numbers::pi * j / (2 * n);
        const Eigen::Vector3d q = c.centre + side * c.height * c.axis +
                                  c.radius * Eigen::Vector3d(std::cos(phi), 0.0, std::sin(phi));
        far = std::max(far, (q - p).norm());
      }
    }
  }
  return far;
}

}  // namespace

std::string domain_name(int domain) {
  switch (domain) {
    case kOuter: return "outer";
    case kMiddle: return "middle";
    case kBody: return "body";
    default: return "prop" + std::to_string(domain - kFirstProp + 1);
  }
}

int parent_of(int domain) { return domain == kOuter ? -1 : domain <= kBody ? domain - 1 : kBody; }

CylinderShape pair_hub(const GridLayout& layout, int k) {
  const flight::AircraftGeometry& a = layout.geometry;
  const Eigen::Vector3d& c = layout.props[static_cast<std::size_t>(k)].centre;
  CylinderShape hub;
  hub.centre = Eigen::Vector3d(c.x(), a.pair_mid_y_m + layout.geometry_to_world.y(), c.z());
  hub.axis = Eigen::Vector3d::UnitY();
  hub.radius = a.rotor.hub_radius_m;
  hub.height = 2.0 * flight::hub_half_height_m(a);
  return hub;
}

GridLayout make_grid_layout(const flight::AircraftGeometry& geometry, double centre_of_mass_y,
                            double start_clearance_m, const GridParams& p, const ClimbLimits& limits) {
  flight::validate(geometry);
  evtol::require_positive<GeometryError>(p.length_scale_m, "grid: grid.length_scale_m");
  evtol::require_positive<GeometryError>(p.outer_radius_L, "grid: grid.outer_radius_L");
  evtol::require_positive<GeometryError>(p.middle_radius_L, "grid: grid.middle_radius_L");
  evtol::require_positive<GeometryError>(p.middle_length_L, "grid: grid.middle_length_L");
  evtol::require_positive<GeometryError>(p.body_radius_L, "grid: grid.body_radius_L");
  evtol::require_positive<GeometryError>(p.middle_offset_m, "grid: grid.middle_offset_m");
  evtol::require_positive<GeometryError>(p.required_climb_m, "grid: grid.required_climb_m");
  evtol::require_positive<GeometryError>(p.min_gap_m, "grid: grid.min_gap_m");
  evtol::require_positive<GeometryError>(p.min_ground_gap_m, "grid: grid.min_ground_gap_m");
  if (!std::isfinite(p.middle_axis_height_m)) fail("grid.middle_axis_height_m", "must be finite");
  if (!std::isfinite(start_clearance_m) || start_clearance_m < 0.0) {
    fail("aircraft.start_clearance_m", text("must be finite and non-negative, got ", start_clearance_m));
  }
  // At phi0 = 0 the body sits at the lowest point of its circle, where a vertical motion needs an
  // infinite turn rate and no downward motion is possible at all; at 90 deg the middle domain
  // would give half its climb sideways.
  if (!(p.start_angle_deg > 0.0 && p.start_angle_deg < 90.0)) {
    fail("grid.start_angle_deg", text("must lie in (0, 90) deg, got ", p.start_angle_deg));
  }

  const double L = p.length_scale_m;
  const double ro = p.outer_radius_L * L, rm = p.middle_radius_L * L, hm = p.middle_length_L * L;
  const double rb = p.body_radius_L * L, r = p.middle_offset_m, ya = p.middle_axis_height_m;
  const double phi0 = p.start_angle_deg * std::numbers::pi / 180.0;

  GridLayout out;
  out.geometry = geometry;
  out.length_scale_m = L;
  const double lowest = flight::lowest_point_y_m(geometry);
  out.geometry_to_world = Eigen::Vector3d(0.0, start_clearance_m - lowest, 0.0);
  out.centre_of_mass = Eigen::Vector3d(0.0, centre_of_mass_y, 0.0) + out.geometry_to_world;

  const Eigen::Vector3d axis_point(-r * std::sin(phi0), ya, 0.0);
  out.middle = CylinderShape{axis_point, Eigen::Vector3d::UnitZ(), rm, hm};
  out.outer = SphereShape{axis_point, ro};
  out.body = SphereShape{axis_point + Eigen::Vector3d(r * std::sin(phi0), -r * std::cos(phi0), 0.0), rb};
  for (int k = 0; k < 8; ++k) {
    out.props[static_cast<std::size_t>(k)] =
        CylinderShape{flight::propeller_centre_m(geometry, k + 1) + out.geometry_to_world, Eigen::Vector3d::UnitY(),
                      geometry.propeller_cylinder_radius_m, geometry.propeller_cylinder_height_m};
  }

  Placement& pl = out.placement;
  pl.middle_axis_height_m = ya;
  pl.offset_m = r;
  pl.start_angle_rad = phi0;
  pl.start_clearance_m = start_clearance_m;
  pl.body_centre_above_com_m = out.body.centre.y() - out.centre_of_mass.y();
  pl.ground_gap_m = ya - rm;
  pl.body_to_middle_gap_m = std::min(rm - (r + rb), 0.5 * hm - rb);
  const Eigen::Vector3d fuselage_centre = Eigen::Vector3d(0.0, geometry.fuselage.centre_y_m, 0.0) + out.geometry_to_world;
  pl.aircraft_to_body_gap_m = rb - farthest_aircraft_point(geometry, fuselage_centre, out.props, out.body.centre);
  pl.middle_to_outer_gap_m = ro - std::hypot(rm, 0.5 * hm);

  const std::string placement_keys = "grid.middle_axis_height_m, grid.middle_offset_m, grid.start_angle_deg";
  if (out.body.centre.y() - rb < 0.0) {
    fail(placement_keys + ", grid.body_radius_L",
         text("the body sphere reaches below the ground (its lowest point at y = ", out.body.centre.y() - rb,
              " m; its centre is at r cos phi0 = ", r * std::cos(phi0), " m below the middle axis at ", ya, " m)"));
  }
  if (pl.ground_gap_m < p.min_ground_gap_m) {
    fail("grid.middle_axis_height_m, grid.middle_radius_L, grid.min_ground_gap_m",
         text("the middle domain comes to ", pl.ground_gap_m, " m above the ground, less than the ",
              p.min_ground_gap_m, " m the outer domain needs under it"));
  }
  if (pl.body_to_middle_gap_m < p.min_gap_m) {
    fail("grid.middle_offset_m, grid.middle_radius_L, grid.middle_length_L, grid.body_radius_L",
         text("the body sphere comes to ", pl.body_to_middle_gap_m, " m of the middle cylinder's wall or ends, less than "
              "grid.min_gap_m = ", p.min_gap_m, " m"));
  }
  if (pl.aircraft_to_body_gap_m < p.min_gap_m) {
    fail("aircraft.start_clearance_m, " + placement_keys + ", grid.body_radius_L",
         text("the aircraft (its propeller cylinders or fuselage) reaches to ", rb - pl.aircraft_to_body_gap_m,
              " m from the body sphere's centre, which sits ", pl.body_centre_above_com_m,
              " m above the centre of mass for a start clearance of ", start_clearance_m,
              " m: it must stay grid.min_gap_m = ", p.min_gap_m, " m inside the body sphere (radius ", rb, " m)"));
  }
  if (pl.middle_to_outer_gap_m < p.min_gap_m) {
    fail("grid.outer_radius_L, grid.middle_radius_L, grid.middle_length_L",
         text("the middle cylinder's rim comes to ", pl.middle_to_outer_gap_m,
              " m of the outer sphere, less than grid.min_gap_m = ", p.min_gap_m, " m"));
  }
  if (!(ya < ro)) {
    fail("grid.middle_axis_height_m, grid.outer_radius_L", "the ground does not cut the outer sphere");
  }

  pl.max_climb_m = r * (1.0 + std::cos(phi0));
  pl.required_climb_m = p.required_climb_m;
  pl.sink_margin_m = r * (1.0 - std::cos(phi0));
  if (pl.max_climb_m < p.required_climb_m) {
    fail("grid.middle_offset_m, grid.start_angle_deg, grid.required_climb_m",
         text("turning the middle domain lifts the body by at most r (1 + cos phi0) = ", pl.max_climb_m,
              " m, less than the required climb of ", p.required_climb_m, " m"));
  }
  const double phi1 = std::acos(std::cos(phi0) - p.required_climb_m / r);
  pl.angle_at_required_climb_rad = phi1;
  pl.horizontal_shift_at_required_climb_m = r * (std::sin(phi1) - std::sin(phi0));
  pl.turn_rate_at_start_full_speed_radps = limits.max_speed_mps / (r * std::sin(phi0));
  double worst = 0.0;
  constexpr int samples = 4000;
  for (int i = 1; i <= samples; ++i) {
    const double phi = phi0 + (phi1 - phi0) * i / samples;
    const double dy = r * (std::cos(phi0) - std::cos(phi));
    const double v = std::min(limits.max_speed_mps, std::sqrt(2.0 * limits.max_accel_mps2 * dy));
    worst = std::max(worst, v / (r * std::sin(phi)));
  }
  pl.max_turn_rate_radps = worst;
  return out;
}

}  // namespace evtol::grid
