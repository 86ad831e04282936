#include "flight/aircraft_geometry.hpp"
#include "flight/message_text.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "control/conventions.hpp"
#include "rigid/mass_properties.hpp"
#include "rigid/surface_shapes.hpp"
#include "common/checks.hpp"

namespace evtol::flight {
namespace {

constexpr int kMaxResolution = 6;  // icosphere level 6 = 81920 triangles; the library stops at 8
constexpr double kMaxTwistDeg = 60.0;
constexpr double kMinThicknessRatio = 0.01;
constexpr double kMaxThicknessRatio = 0.4;

[[noreturn]] void fail(const std::string& parameters, const std::string& reason) {
  throw GeometryError("aircraft geometry: " + parameters + ": " + reason);
}

void require_finite(const char* name, double value) {
  if (!std::isfinite(value)) fail(name, text("must be finite, got ", value));
}

// Segments of every tessellated circle: a multiple of 8, so that a vertex sits at angle 0 and the
// polygons are symmetric about both of their axes.
int segments(int resolution) { return 8 << resolution; }

double upper_plane_y(const AircraftGeometry& g) { return g.pair_mid_y_m + 0.5 * g.coaxial_spacing_m; }
double lower_plane_y(const AircraftGeometry& g) { return g.pair_mid_y_m - 0.5 * g.coaxial_spacing_m; }
double hub_half_height(const AircraftGeometry& g) { return 0.5 * g.coaxial_spacing_m + g.rotor.hub_radius_m; }

// Half the vertical extent of a blade section (chord c, thickness t c) pitched by the twist:
// c (sin θ + t cos θ) / 2, largest at the larger |θ| (it grows with |θ| below atan(1/t) > 68 deg).
double blade_half_height(const RotorParams& r) {
  const double theta = std::max(std::abs(r.root_twist_deg), std::abs(r.tip_twist_deg)) * std::numbers::pi / 180.0;
  return 0.5 * r.chord_m * (std::sin(theta) + r.thickness_ratio * std::cos(theta));
}

// ---- The fuselage's horizontal sections: ellipses (k a, k c) at height y, k = sqrt(1 - ((y - y0)/b)^2).

// Positive root of Eberly's secular function (D. Eberly, "Distance from a point to an ellipse, an
// ellipsoid, or a hyperellipsoid"), by bisection to the last bit: robust for any aspect ratio.
double ellipse_root(double r0, double z0, double z1, double g) {
  const double n0 = r0 * z0;
  double s0 = z1 - 1.0;
  double s1 = g < 0.0 ? 0.0 : std::hypot(n0, z1) - 1.0;
  double s = 0.0;
  for (int i = 0; i < 2200; ++i) {
    s = 0.5 * (s0 + s1);
    if (s == s0 || s == s1) break;
    const double ratio0 = n0 / (s + r0), ratio1 = z1 / (s + 1.0);
    const double value = ratio0 * ratio0 + ratio1 * ratio1 - 1.0;
    if (value > 0.0) {
      s0 = s;
    } else if (value < 0.0) {
      s1 = s;
    } else {
      break;
    }
  }
  return s;
}

// The point of the ellipse (x / e0)^2 + (y / e1)^2 = 1 closest to p.
Eigen::Vector2d closest_point_on_ellipse(double e0, double e1, const Eigen::Vector2d& p) {
  if (e0 < e1) {
    const Eigen::Vector2d swapped = closest_point_on_ellipse(e1, e0, Eigen::Vector2d(p.y(), p.x()));
    return {swapped.y(), swapped.x()};
  }
  const double y0 = std::abs(p.x()), y1 = std::abs(p.y());
  double x0 = 0.0, x1 = 0.0;
  if (y1 > 0.0) {
    if (y0 > 0.0) {
      const double z0 = y0 / e0, z1 = y1 / e1, g = z0 * z0 + z1 * z1 - 1.0;
      if (g == 0.0) return p;
      const double r0 = (e0 / e1) * (e0 / e1);
      const double s = ellipse_root(r0, z0, z1, g);
      x0 = r0 * y0 / (s + r0);
      x1 = y1 / (s + 1.0);
    } else {
      x1 = e1;
    }
  } else {
    const double numer0 = e0 * y0, denom0 = e0 * e0 - e1 * e1;
    if (numer0 < denom0) {
      const double xde0 = numer0 / denom0;
      x0 = e0 * xde0;
      x1 = e1 * std::sqrt(1.0 - xde0 * xde0);
    } else {
      x0 = e0;
    }
  }
  return {std::copysign(x0, p.x()), std::copysign(x1, p.y())};
}

// Horizontal clearance between the vertical line through (x, z) and the fuselage within the heights
// [y_lo, y_hi] (0 where the line passes through it). The sections are nested ellipses, so the
// widest one in the range, at the height nearest the centre, is the one to test.
double fuselage_clearance(const FuselageParams& f, double y_lo, double y_hi, double x, double z) {
  const double t = (std::clamp(f.centre_y_m, y_lo, y_hi) - f.centre_y_m) / f.semi_axes_m.y();
  if (t * t >= 1.0) return std::numeric_limits<double>::infinity();
  const double k = std::sqrt(1.0 - t * t);
  const double ea = k * f.semi_axes_m.x(), ec = k * f.semi_axes_m.z();
  const Eigen::Vector2d p(x, z);
  if ((x / ea) * (x / ea) + (z / ec) * (z / ec) <= 1.0) return 0.0;
  return (p - closest_point_on_ellipse(ea, ec, p)).norm();
}

// ---- The front-starboard arm. A point of it is hub + w e_w + v e_v + s u: u horizontal along the
// arm towards the hub axis (s = 0 there), e_v up, e_w = e_v x u, so that (w, v, s) is right-handed.
// The arm is the prism over the regular polygon (w_i, v_i) of radius arms.radius (a vertex at
// angle 0, on e_w) between two end surfaces:
//   - inner: a flat cap parallel to the fuselage's tangent plane at the point where the arm axis
//     meets the wall, sunk just deep enough (cap_depth) that every rim vertex lies inside the
//     ellipsoid, the deepest on it. The arm is then solidly joined, and what it shares with the
//     fuselage lies in the slab between the cap and the tangent plane.
//   - outer: every rim vertex on the smooth hub wall, s = -sqrt(R^2 - w^2); the cap is triangulated
//     in vertical strips between rim vertices of equal w, so each strip is a chord of the wall.
struct ArmFrame {
  Eigen::Vector3d hub, u, e_w, e_v;
  Eigen::Vector3d wall_point, wall_normal;  // where the arm axis meets the ellipsoid; outward unit normal
  double cap_depth = 0.0;                   // depth of the inner cap below the tangent plane, along the normal
  std::vector<Eigen::Vector2d> polygon;     // (w, v) of the rim vertices, counter-clockwise seen from +u
  std::vector<double> s_inner, s_outer;     // axial position of each rim vertex on the two ends

  Eigen::Vector3d point(std::size_t i, double s) const {
    return hub + polygon[i].x() * e_w + polygon[i].y() * e_v + s * u;
  }
};

ArmFrame front_starboard_arm(const AircraftGeometry& g) {
  const FuselageParams& f = g.fuselage;
  const double ra = g.arms.radius_m, rh = g.rotor.hub_radius_m, ya = g.arms.centre_y_m;
  const Eigen::Vector3d centre(0.0, f.centre_y_m, 0.0);
  const Eigen::Vector3d inv_sq = f.semi_axes_m.cwiseProduct(f.semi_axes_m).cwiseInverse();  // A = diag(1/a^2...)
  const auto quadratic_form = [&](const Eigen::Vector3d& d) { return d.dot(inv_sq.cwiseProduct(d)); };

  ArmFrame arm;
  arm.hub = Eigen::Vector3d(g.pair_half_x_m, ya, g.pair_half_z_m);
  // The arm axis runs along the wall's normal: from the hub axis to the closest point of the
  // fuselage section at arm height, so the wall meets the arm squarely in the horizontal.
  const double t = (ya - f.centre_y_m) / f.semi_axes_m.y();
  const double k = std::sqrt(1.0 - t * t);  // validate() has made |t| < 1
  const Eigen::Vector2d q = closest_point_on_ellipse(k * f.semi_axes_m.x(), k * f.semi_axes_m.z(),
                                                     Eigen::Vector2d(g.pair_half_x_m, g.pair_half_z_m));
  arm.wall_point = Eigen::Vector3d(q.x(), ya, q.y());
  const double length = (arm.hub - arm.wall_point).norm();
  arm.u = (arm.hub - arm.wall_point) / length;
  arm.e_v = Eigen::Vector3d::UnitY();
  arm.e_w = arm.e_v.cross(arm.u);
  arm.wall_normal = inv_sq.cwiseProduct(arm.wall_point - centre).normalized();
  const Eigen::Vector3d& n = arm.wall_normal;

  const int segs = segments(g.resolution);
  for (int i = 0; i < segs; ++i) {
    // The lower half mirrors the upper exactly, so that rim vertices i and n - i share their w.
    if (i <= segs / 2) {
      const double angle = 2.0 * std::numbers::pi * i / segs;
      arm.polygon.emplace_back(ra * std::cos(angle), ra * std::sin(angle));
    } else {
      const Eigen::Vector2d& mirror = arm.polygon[static_cast<std::size_t>(segs - i)];
      arm.polygon.emplace_back(mirror.x(), -mirror.y());
    }
  }

  // Depth of the wall below the tangent plane where each rim line leaves the ellipsoid.
  for (std::size_t i = 0; i < arm.polygon.size(); ++i) {
    const Eigen::Vector3d d0 = arm.point(i, 0.0) - centre;
    const double alpha = quadratic_form(arm.u), beta = arm.u.dot(inv_sq.cwiseProduct(d0));
    const double disc = beta * beta - alpha * (quadratic_form(d0) - 1.0);
    if (!(disc > 0.0)) fail("arms.radius_m, arms.centre_y_m", "the rim of an arm misses the fuselage");
    const double s_exit = (-beta + std::sqrt(disc)) / alpha;
    arm.cap_depth = std::max(arm.cap_depth, -n.dot(arm.point(i, s_exit) - arm.wall_point));
  }
  // Rim vertex i on the cap plane n . (p - wall_point) = -cap_depth; p - wall_point = w e_w + v e_v + (s + length) u.
  const double n_u = n.dot(arm.u), n_w = n.dot(arm.e_w), n_v = n.dot(arm.e_v);
  for (std::size_t i = 0; i < arm.polygon.size(); ++i) {
    const Eigen::Vector2d& wv = arm.polygon[i];
    const double s_in = -length - (arm.cap_depth + wv.x() * n_w + wv.y() * n_v) / n_u;
    const double s_out = -std::sqrt(rh * rh - wv.x() * wv.x());
    if (quadratic_form(arm.point(i, s_in) - centre) > 1.0 + 1e-12) {
      fail("arms.radius_m, fuselage.semi_axes_m",
           "an arm is too thick for the fuselage: its end cap does not fit inside");
    }
    if (!(s_out > s_in))
      fail("pair_half_x_m, pair_half_z_m, rotor.hub_radius_m", "an arm has no length: the hub reaches the fuselage");
    arm.s_inner.push_back(s_in);
    arm.s_outer.push_back(s_out);
    for (const double s : {s_in, s_out}) {
      const Eigen::Vector3d p = arm.point(i, s);
      if (!(p.x() > 0.0 && p.z() > 0.0)) {
        fail("pair_half_x_m, pair_half_z_m, arms.radius_m",
             "an arm crosses the plane x = 0 or z = 0 and would overlap its mirror image");
      }
    }
  }
  return arm;
}

evtol::rigid::Surface arm_surface(const ArmFrame& arm) {
  const int n = static_cast<int>(arm.polygon.size());
  evtol::rigid::Surface s;
  s.vertices.resize(2 * n, 3);  // 0..n-1 inner rim, n..2n-1 outer rim
  for (int i = 0; i < n; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    s.vertices.row(i) = arm.point(ui, arm.s_inner[ui]).transpose();
    s.vertices.row(n + i) = arm.point(ui, arm.s_outer[ui]).transpose();
  }
  std::vector<std::array<int, 3>> t;
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    t.push_back({i, j, n + j});  // side, as evtol::rigid::cylinder's with the inner end as its bottom
    t.push_back({i, n + j, n + i});
  }
  // Strip k is the quad (k, k+1, n-k-1, n-k), counter-clockwise seen from +u; the first and the last
  // degenerate into one triangle. Outer cap as is (normal +u), inner cap reversed (normal -u).
  for (int k = 0; k < n / 2; ++k) {
    const int a0 = k, a1 = k + 1, b1 = n - k - 1, b0 = (n - k) % n;
    if (a1 != b1) {
      t.push_back({n + a0, n + a1, n + b1});
      t.push_back({a0, b1, a1});
    }
    if (a0 != b0) {
      t.push_back({n + a0, n + b1, n + b0});
      t.push_back({a0, b0, b1});
    }
  }
  s.triangles.resize(static_cast<Eigen::Index>(t.size()), 3);
  for (std::size_t i = 0; i < t.size(); ++i) {
    for (int c = 0; c < 3; ++c) s.triangles(static_cast<Eigen::Index>(i), c) = t[i][static_cast<std::size_t>(c)];
  }
  return s;
}

// Upper bound of the volume one arm shares with the fuselage and its hub. Each part of the
// surface model lies inside its smooth solid (vertices on it, faces chords of a convex body), so
// bounding the overlap of the arm with the smooth ellipsoid and hub is rigorous:
//   - fuselage: the ellipsoid lies below its tangent plane at the wall point, the arm above the cap
//     plane parallel to it, so they share at most the slab between the two within the polygon's
//     prism: area * cap_depth / (n . u).
//   - hub: in the strip between w_{k+1} and w_k the cap is the chord of the convex wall
//     s(w) = -sqrt(R^2 - w^2), which it exceeds by at most max s'' * dw^2 / 8 (linear interpolation
//     error), s'' = R^2 / (R^2 - w^2)^(3/2).
double arm_overlap_bound(const ArmFrame& arm, double arm_radius, double hub_radius) {
  const auto n = arm.polygon.size();
  const double polygon_area = 0.5 * static_cast<double>(n) * arm_radius * arm_radius *
                              std::sin(2.0 * std::numbers::pi / static_cast<double>(n));
  double bound = polygon_area * arm.cap_depth / arm.wall_normal.dot(arm.u);
  const double r2 = hub_radius * hub_radius;
  for (std::size_t k = 0; k < n / 2; ++k) {
    const Eigen::Vector2d& p0 = arm.polygon[k];  // upper half: w falls from +r to -r, v >= 0
    const Eigen::Vector2d& p1 = arm.polygon[k + 1];
    const double dw = p0.x() - p1.x();
    const double strip_area = dw * (p0.y() + p1.y());
    const double w2 = std::max(p0.x() * p0.x(), p1.x() * p1.x());
    const double curvature = r2 / std::pow(r2 - w2, 1.5);
    bound += strip_area * curvature * dw * dw / 8.0;
  }
  return bound;
}

// The four corners: the front-starboard part and its images in x = 0, z = 0 and both.
std::vector<evtol::rigid::Surface> four_corners(const evtol::rigid::Surface& front_starboard) {
  std::vector<evtol::rigid::Surface> corners;
  for (const double sx : {1.0, -1.0}) {
    for (const double sz : {1.0, -1.0}) {
      corners.push_back(
          evtol::rigid::transformed(front_starboard, Eigen::Vector3d(sx, 1.0, sz).asDiagonal(), Eigen::Vector3d::Zero()));
    }
  }
  return corners;
}

evtol::rigid::Surface front_starboard_hub(const AircraftGeometry& g) {
  // evtol::rigid::cylinder's axis is z; this proper rotation turns it to y exactly (entries 0, +-1).
  Eigen::Matrix3d z_to_y;
  z_to_y << 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, -1.0, 0.0;
  const evtol::rigid::Surface hub = evtol::rigid::cylinder(g.rotor.hub_radius_m, 2.0 * hub_half_height(g), segments(g.resolution));
  return evtol::rigid::transformed(hub, z_to_y, Eigen::Vector3d(g.pair_half_x_m, g.pair_mid_y_m, g.pair_half_z_m));
}

struct Box {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  void include(const Eigen::Vector3d& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
};

// The rotor disks, thickened by the blade's height, at all eight rotors.
void include_rotor_disks(const AircraftGeometry& g, Box& box) {
  const double r = g.rotor.radius_m, h = blade_half_height(g.rotor);
  for (int number = 1; number <= 8; ++number) {
    const Eigen::Vector3d c = propeller_centre_m(g, number);
    box.include(c + Eigen::Vector3d(r, h, r));
    box.include(c - Eigen::Vector3d(r, h, r));
  }
}

}  // namespace

Eigen::Vector3d propeller_centre_m(const AircraftGeometry& g, int number) {
  if (number < 1 || number > 8)
    throw std::invalid_argument(text("propeller_centre_m: number must be 1..8, got ", number));
  const evtol::control::PropellerPlace& place = evtol::control::kPropellerTable[static_cast<std::size_t>(number - 1)];
  return {place.fore_aft == evtol::control::ForeAft::front ? g.pair_half_x_m : -g.pair_half_x_m,
          place.level == evtol::control::Level::upper ? upper_plane_y(g) : lower_plane_y(g),
          place.side == evtol::control::Side::starboard ? g.pair_half_z_m : -g.pair_half_z_m};
}

double blade_half_height_m(const RotorParams& rotor) { return blade_half_height(rotor); }

double hub_half_height_m(const AircraftGeometry& geometry) { return hub_half_height(geometry); }

ArmAxis front_starboard_arm_axis(const AircraftGeometry& g) {
  const FuselageParams& f = g.fuselage;
  const double t = (g.arms.centre_y_m - f.centre_y_m) / f.semi_axes_m.y();
  const double k = std::sqrt(std::max(0.0, 1.0 - t * t));
  const Eigen::Vector2d q = closest_point_on_ellipse(k * f.semi_axes_m.x(), k * f.semi_axes_m.z(),
                                                     Eigen::Vector2d(g.pair_half_x_m, g.pair_half_z_m));
  return {Eigen::Vector3d(q.x(), g.arms.centre_y_m, q.y()),
          Eigen::Vector3d(g.pair_half_x_m, g.arms.centre_y_m, g.pair_half_z_m)};
}

double lowest_point_y_m(const AircraftGeometry& g) {
  return std::min({g.fuselage.centre_y_m - g.fuselage.semi_axes_m.y(), g.pair_mid_y_m - hub_half_height(g),
                   lower_plane_y(g) - blade_half_height(g.rotor)});
}

void validate(const AircraftGeometry& g) {
  const FuselageParams& f = g.fuselage;
  const RotorParams& r = g.rotor;
  evtol::require_positive<GeometryError>(f.semi_axes_m.x(), "aircraft geometry: fuselage.semi_axes_m.x");
  evtol::require_positive<GeometryError>(f.semi_axes_m.y(), "aircraft geometry: fuselage.semi_axes_m.y");
  evtol::require_positive<GeometryError>(f.semi_axes_m.z(), "aircraft geometry: fuselage.semi_axes_m.z");
  require_finite("fuselage.centre_y_m", f.centre_y_m);
  evtol::require_positive<GeometryError>(g.arms.radius_m, "aircraft geometry: arms.radius_m");
  require_finite("arms.centre_y_m", g.arms.centre_y_m);
  if (r.blades < 2) fail("rotor.blades", text("must be at least 2, got ", r.blades));
  evtol::require_positive<GeometryError>(r.radius_m, "aircraft geometry: rotor.radius_m");
  evtol::require_positive<GeometryError>(r.chord_m, "aircraft geometry: rotor.chord_m");
  evtol::require_positive<GeometryError>(r.hub_radius_m, "aircraft geometry: rotor.hub_radius_m");
  // A massless blade is allowed: it leaves out the rotors' own inertia.
  if (!std::isfinite(r.blade_mass_kg) || r.blade_mass_kg < 0.0) {
    fail("rotor.blade_mass_kg", text("must be finite and non-negative, got ", r.blade_mass_kg));
  }
  for (const auto& [name, twist] :
       {std::pair{"rotor.root_twist_deg", r.root_twist_deg}, std::pair{"rotor.tip_twist_deg", r.tip_twist_deg}}) {
    if (!(std::abs(twist) <= kMaxTwistDeg)) fail(name, text("must lie in [-60, 60] deg, got ", twist));
  }
  if (!(r.thickness_ratio >= kMinThicknessRatio && r.thickness_ratio <= kMaxThicknessRatio)) {
    fail("rotor.thickness_ratio", text("must lie in [0.01, 0.4], got ", r.thickness_ratio));
  }
  evtol::require_positive<GeometryError>(g.pair_half_x_m, "aircraft geometry: pair_half_x_m");
  evtol::require_positive<GeometryError>(g.pair_half_z_m, "aircraft geometry: pair_half_z_m");
  require_finite("pair_mid_y_m", g.pair_mid_y_m);
  evtol::require_positive<GeometryError>(g.coaxial_spacing_m, "aircraft geometry: coaxial_spacing_m");
  evtol::require_positive<GeometryError>(g.propeller_cylinder_radius_m, "aircraft geometry: propeller_cylinder_radius_m");
  evtol::require_positive<GeometryError>(g.propeller_cylinder_height_m, "aircraft geometry: propeller_cylinder_height_m");
  evtol::require_positive<GeometryError>(g.envelope_m.x(), "aircraft geometry: envelope_m.x");
  evtol::require_positive<GeometryError>(g.envelope_m.y(), "aircraft geometry: envelope_m.y");
  evtol::require_positive<GeometryError>(g.envelope_m.z(), "aircraft geometry: envelope_m.z");
  if (g.resolution < 0 || g.resolution > kMaxResolution) {
    fail("resolution", text("must lie in 0..", kMaxResolution, ", got ", g.resolution));
  }

  // Each rotor inside its own sliding cylinder.
  const double cyl_r = g.propeller_cylinder_radius_m, cyl_half_h = 0.5 * g.propeller_cylinder_height_m;
  if (r.radius_m >= cyl_r) {
    fail("rotor.radius_m, propeller_cylinder_radius_m",
         text("the blade tips (radius ", r.radius_m, " m) must stay inside the propeller cylinder (radius ", cyl_r,
              " m)"));
  }
  if (r.hub_radius_m >= r.radius_m) {
    fail("rotor.hub_radius_m, rotor.radius_m",
         text("the hub (radius ", r.hub_radius_m, " m) leaves no blade inside the rotor radius ", r.radius_m, " m"));
  }
  if (blade_half_height(r) >= cyl_half_h) {
    fail("rotor.chord_m, rotor.root_twist_deg, rotor.tip_twist_deg, rotor.thickness_ratio, propeller_cylinder_height_m",
         text("the twisted blade (height ", 2.0 * blade_half_height(r),
              " m) does not fit in its propeller cylinder (height ", g.propeller_cylinder_height_m, " m)"));
  }
  if (r.hub_radius_m >= cyl_half_h) {
    fail("rotor.hub_radius_m, propeller_cylinder_height_m",
         text("the hub reaches hub_radius beyond each rotor plane and must end inside the propeller cylinders "
              "(hub_radius ",
              r.hub_radius_m, " m, cylinder half height ", cyl_half_h, " m)"));
  }

  // The sliding cylinders stand apart, with body cells between them.
  if (g.coaxial_spacing_m <= g.propeller_cylinder_height_m) {
    fail("coaxial_spacing_m, propeller_cylinder_height_m",
         text("the upper and lower propeller cylinders of a pair overlap or touch (spacing ", g.coaxial_spacing_m,
              " m, cylinder height ", g.propeller_cylinder_height_m, " m)"));
  }
  if (g.pair_half_x_m <= cyl_r) {
    fail("pair_half_x_m, propeller_cylinder_radius_m",
         text("the front and rear propeller cylinders overlap or touch (axes ", 2.0 * g.pair_half_x_m,
              " m apart, radius ", cyl_r, " m)"));
  }
  if (g.pair_half_z_m <= cyl_r) {
    fail("pair_half_z_m, propeller_cylinder_radius_m",
         text("the port and starboard propeller cylinders overlap or touch (axes ", 2.0 * g.pair_half_z_m,
              " m apart, radius ", cyl_r, " m)"));
  }

  // The fuselage clear of the cylinders and the hubs (by symmetry one corner tells for all four).
  for (const auto& [level, y] : {std::pair{"upper", upper_plane_y(g)}, std::pair{"lower", lower_plane_y(g)}}) {
    const double clearance = fuselage_clearance(f, y - cyl_half_h, y + cyl_half_h, g.pair_half_x_m, g.pair_half_z_m);
    if (clearance <= cyl_r) {
      fail("fuselage.semi_axes_m, fuselage.centre_y_m, pair_half_x_m, pair_half_z_m, propeller_cylinder_radius_m",
           text("the fuselage reaches into the ", level, " propeller cylinders (", clearance,
                " m from the rotor axis, cylinder radius ", cyl_r, " m)"));
    }
  }
  const double hub_clearance = fuselage_clearance(
      f, g.pair_mid_y_m - hub_half_height(g), g.pair_mid_y_m + hub_half_height(g), g.pair_half_x_m, g.pair_half_z_m);
  if (hub_clearance <= r.hub_radius_m) {
    fail("fuselage.semi_axes_m, fuselage.centre_y_m, pair_half_x_m, pair_half_z_m, rotor.hub_radius_m",
         text("the fuselage reaches the hubs (", hub_clearance, " m from the rotor axis, hub radius ", r.hub_radius_m,
              " m)"));
  }

  // The arms: between each pair's cylinders (all pairs stand at the same heights, so they clear
  // every cylinder), thinner than the hub, and meeting the fuselage's side.
  const double ra = g.arms.radius_m, ya = g.arms.centre_y_m;
  const double gap_lo = lower_plane_y(g) + cyl_half_h, gap_hi = upper_plane_y(g) - cyl_half_h;
  if (!(ya - ra > gap_lo && ya + ra < gap_hi)) {
    fail("arms.centre_y_m, arms.radius_m",
         text("the arms (y ", ya - ra, " to ", ya + ra,
              " m) must pass between the two propeller cylinders of a pair (y ", gap_lo, " to ", gap_hi, " m)"));
  }
  if (ra >= r.hub_radius_m) {
    fail("arms.radius_m, rotor.hub_radius_m",
         text("an arm (radius ", ra, " m) must be thinner than the hub it ends on (radius ", r.hub_radius_m, " m)"));
  }
  if (std::abs(ya - f.centre_y_m) + ra >= f.semi_axes_m.y()) {
    fail("arms.centre_y_m, arms.radius_m, fuselage.centre_y_m, fuselage.semi_axes_m",
         "the arms must meet the fuselage's side: their heights must lie within the fuselage's");
  }
  const ArmFrame arm = front_starboard_arm(g);  // throws for what is left: misses, no length, mirror overlap

  // The envelope, rotor tips and blade height included. Every part lies within the convex hull of
  // its smooth solid's extremes and the arm's vertices.
  Box box;
  box.include(Eigen::Vector3d(0.0, f.centre_y_m, 0.0) + f.semi_axes_m);
  box.include(Eigen::Vector3d(0.0, f.centre_y_m, 0.0) - f.semi_axes_m);
  include_rotor_disks(g, box);
  const Eigen::Vector3d hub_corner(g.pair_half_x_m + r.hub_radius_m, 0.0, g.pair_half_z_m + r.hub_radius_m);
  for (const double y : {g.pair_mid_y_m - hub_half_height(g), g.pair_mid_y_m + hub_half_height(g)}) {
    box.include(Eigen::Vector3d(hub_corner.x(), y, hub_corner.z()));
    box.include(Eigen::Vector3d(-hub_corner.x(), y, -hub_corner.z()));
  }
  for (std::size_t i = 0; i < arm.polygon.size(); ++i) {
    for (const double s : {arm.s_inner[i], arm.s_outer[i]}) {
      const Eigen::Vector3d p = arm.point(i, s);
      box.include(p);
      box.include(Eigen::Vector3d(-p.x(), p.y(), -p.z()));
    }
  }
  const char* axis_names[3] = {"x", "y", "z"};
  for (int axis = 0; axis < 3; ++axis) {
    const double size = box.hi[axis] - box.lo[axis];
    if (size > g.envelope_m[axis]) {
      fail("envelope_m", text("the aircraft with its rotor disks measures ", size, " m along ", axis_names[axis],
                              ", more than the envelope's ", g.envelope_m[axis], " m"));
    }
  }
}

evtol::rigid::Surface fuselage_surface(const AircraftGeometry& g) {
  validate(g);
  // The icosphere's vertex set is symmetric under each coordinate reflection, bit for bit.
  return evtol::rigid::transformed(evtol::rigid::icosphere(1.0, g.resolution), g.fuselage.semi_axes_m.asDiagonal(),
                            Eigen::Vector3d(0.0, g.fuselage.centre_y_m, 0.0));
}

evtol::rigid::Surface aircraft_surface(const AircraftGeometry& g) {
  std::vector<evtol::rigid::Surface> parts{fuselage_surface(g)};  // validates
  const evtol::rigid::Surface corner = evtol::rigid::merged({front_starboard_hub(g), arm_surface(front_starboard_arm(g))});
  for (evtol::rigid::Surface& c : four_corners(corner)) parts.push_back(std::move(c));
  return evtol::rigid::merged(parts);
}

AircraftMassModel mass_model(const AircraftGeometry& g, double mass_kg) {
  if (!std::isfinite(mass_kg) || !(mass_kg > 0.0)) {
    throw std::invalid_argument(text("mass_model: mass_kg must be finite and positive, got ", mass_kg));
  }
  const evtol::rigid::Surface surface = aircraft_surface(g);
  const evtol::rigid::MassProperties props = evtol::rigid::mass_properties(surface, mass_kg);

  evtol::control::Layout layout{};
  for (std::size_t i = 0; i < evtol::control::kPropellerTable.size(); ++i) {
    layout.propellers.push_back(evtol::control::Propeller{propeller_centre_m(g, static_cast<int>(i) + 1) - props.centroid,
                                                          evtol::control::kPropellerTable[i].spin});
  }
  evtol::control::validate_layout(layout);

  Box box;
  for (Eigen::Index i = 0; i < surface.vertices.rows(); ++i) box.include(surface.vertices.row(i).transpose());
  const double lowest = box.lo.y();
  include_rotor_disks(g, box);

  const RotorParams& r = g.rotor;
  const double overlap = 4.0 * arm_overlap_bound(front_starboard_arm(g), g.arms.radius_m, r.hub_radius_m);
  return AircraftMassModel{evtol::rigid::Model(props.mass, props.inertia),
                           props.centroid,
                           layout,
                           r.blades * r.blade_mass_kg * r.radius_m * r.radius_m / 3.0,
                           props.volume,
                           overlap,
                           props.centroid.y() - lowest,
                           box.lo,
                           box.hi};
}

}  // namespace evtol::flight
