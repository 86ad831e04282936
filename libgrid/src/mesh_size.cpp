#include "grid/mesh_size.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>
#include <limits>

#include "grid/blade_geometry.hpp"

namespace evtol::grid {
namespace {

double segment_distance(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& x) {
  const Eigen::Vector3d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((x - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - x).norm();
}

// Distance to the surface of the solid cylinder (centre, unit axis, radius, height).
double cylinder_distance(const Eigen::Vector3d& centre, const Eigen::Vector3d& axis, double radius, double height,
                         const Eigen::Vector3d& x) {
  const Eigen::Vector3d d = x - centre;
  const double zeta = d.dot(axis);
  const double rho = (d - zeta * axis).norm();
  const double half = 0.5 * height;
  const double out_r = rho - radius, out_z = std::abs(zeta) - half;
  if (out_r <= 0.0 && out_z <= 0.0) return std::min(-out_r, -out_z);
  return std::hypot(std::max(out_r, 0.0), std::max(out_z, 0.0));
}

}  // namespace

SizeField::SizeField(const GridLayout& g, const MeshSizes& s, AeroMode mode) {
  max_[kOuter] = s.outer_max;
  max_[kMiddle] = s.middle_max;
  max_[kBody] = s.body_max;
  growth_[kOuter] = s.outer_growth;
  growth_[kMiddle] = s.middle_growth;
  growth_[kBody] = s.body_growth;
  for (int k = 0; k < 8; ++k) {
    max_[static_cast<std::size_t>(kFirstProp + k)] = s.prop_max;
    growth_[static_cast<std::size_t>(kFirstProp + k)] = s.prop_growth;
  }

  const auto add = [this](const Feature& f) { global_.push_back(f); };
  const CylinderShape& m = g.middle;
  const Eigen::Vector3d A = m.centre;
  // The ground under the middle domain, where the downwash spreads (paper: to 17 m).
  add(feature(Kind::disc, Eigen::Vector3d(A.x(), 0.0, A.z()), Eigen::Vector3d::Zero(), m.radius, 0.0, s.ground));
  add(feature(Kind::cylinder, m.centre, m.axis, m.radius, m.height, s.middle_interface));
  add(feature(Kind::sphere, g.body.centre, Eigen::Vector3d::Zero(), g.body.radius, 0.0, s.body_interface));
  // The narrow gaps: under the middle domain's lowest line, and where the body sphere comes
  // closest to the middle cylinder's wall and ends.
  const int n = std::max(1, s.cells_across_gap);
  const Eigen::Vector3d bottom = A - m.radius * Eigen::Vector3d::UnitY();
  add(feature(Kind::segment, bottom - 0.5 * m.height * m.axis, bottom + 0.5 * m.height * m.axis, 0.0, 0.0,
              g.placement.ground_gap_m / n));
  const Eigen::Vector3d radial = (g.body.centre - A - (g.body.centre - A).dot(m.axis) * m.axis).normalized();
  const double radial_gap = m.radius - (g.body.centre - A).norm();  // body centre to the wall
  const double end_gap = 0.5 * m.height - g.body.radius;
  add(feature(Kind::segment, g.body.centre + g.body.radius * radial, g.body.centre + radial_gap * radial, 0.0, 0.0,
              (radial_gap - g.body.radius) / n));
  for (const double side : {-1.0, 1.0}) {
    const Eigen::Vector3d p = g.body.centre + side * g.body.radius * m.axis;
    add(feature(Kind::segment, p, p + side * end_gap * m.axis, 0.0, 0.0, end_gap / n));
  }

  // The aircraft's walls in the body domain.
  const flight::AircraftGeometry& a = g.geometry;
  const Eigen::Vector3d fuselage_centre = Eigen::Vector3d(0.0, a.fuselage.centre_y_m, 0.0) + g.geometry_to_world;
  add(feature(Kind::ellipsoid, fuselage_centre, a.fuselage.semi_axes_m, 0.0, 0.0, s.fuselage));
  const flight::ArmAxis arm = flight::front_starboard_arm_axis(a);
  const double hub_half = flight::hub_half_height_m(a);
  for (const double sx : {1.0, -1.0}) {
    for (const double sz : {1.0, -1.0}) {
      const Eigen::Vector3d mirror(sx, 1.0, sz);
      add(feature(Kind::capsule, mirror.cwiseProduct(arm.wall_point_m) + g.geometry_to_world,
                  mirror.cwiseProduct(arm.hub_point_m) + g.geometry_to_world, a.arms.radius_m, 0.0, s.arms));
      const Eigen::Vector3d hub_mid = Eigen::Vector3d(sx * a.pair_half_x_m, a.pair_mid_y_m, sz * a.pair_half_z_m) +
                                      g.geometry_to_world;
      add(feature(Kind::cylinder, hub_mid, Eigen::Vector3d::UnitY(), a.rotor.hub_radius_m, 2.0 * hub_half, s.hubs));
    }
  }
  for (const CylinderShape& c : g.props) add(feature(Kind::cylinder, c.centre, c.axis, c.radius, c.height, s.prop_interface));

  smallest_ = std::numeric_limits<double>::infinity();
  for (const Feature& f : global_) smallest_ = std::min(smallest_, f.size);
  if (mode == AeroMode::blades) {
    const flight::RotorParams& r = a.rotor;
    for (int k = 0; k < 8; ++k) {
      const CylinderShape& c = g.props[static_cast<std::size_t>(k)];
      Group group{c.centre, r.radius_m + r.chord_m, std::min(s.blade, s.blade_edge), {}};  // holds the edges
      // The edges from more stations than the loft has: the loft through its sections follows the
      // same linear twist, so these polylines lie on its edges to well under a millimetre.
      for (const Blade& blade : rotor_blades(r, k + 1, c.centre, 17)) {
        const BladeSection& root = blade.sections.front();
        const BladeSection& tip = blade.sections.back();
        BladeRibbon rib;
        rib.centre = c.centre;
        rib.span_dir = root.span_dir;
        rib.motion = spin_axis(k + 1).cross(root.span_dir);
        rib.root = r.hub_radius_m;
        rib.tip = tip.span_m;
        rib.semi_chord = root.semi_chord_m;
        rib.semi_thickness = root.semi_thickness_m;
        rib.twist_root = twist_rad(r, r.hub_radius_m);
        rib.twist_slope = (twist_rad(r, r.radius_m) - rib.twist_root) / (r.radius_m - r.hub_radius_m);
        blades_.push_back(rib);
        group.features.push_back(
            feature(Kind::blade, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 0.0, 0.0, s.blade, static_cast<int>(blades_.size()) - 1));
        for (std::size_t i = 1; i < blade.sections.size(); ++i) {
          const BladeSection& p = blade.sections[i - 1];
          const BladeSection& q = blade.sections[i];
          if (q.span_m <= r.hub_radius_m) continue;  // inside the hub
          group.features.push_back(feature(Kind::segment, p.leading_edge(), q.leading_edge(), 0.0, 0.0, s.blade_edge));
          group.features.push_back(feature(Kind::segment, p.trailing_edge(), q.trailing_edge(), 0.0, 0.0, s.blade_edge));
        }
        group.features.push_back(feature(Kind::segment, tip.leading_edge(), tip.trailing_edge(), 0.0, 0.0, s.blade_edge));
      }
      smallest_ = std::min(smallest_, group.smallest);
      groups_.push_back(std::move(group));
    }
  }
}

double SizeField::blade_distance(const BladeRibbon& b, const Eigen::Vector3d& x) const {
  const Eigen::Vector3d d = x - b.centre;
  const double s = d.dot(b.span_dir);
  const double sc = std::clamp(s, b.root, b.tip);
  const double theta = b.twist_root + b.twist_slope * (sc - b.root);
  const Eigen::Vector3d chord = std::cos(theta) * b.motion + std::sin(theta) * Eigen::Vector3d::UnitY();
  const Eigen::Vector3d q = d - s * b.span_dir;  // in the section plane
  const double u = q.dot(chord);
  const double w = (q - u * chord).norm();
  const double du = std::max(std::abs(u) - b.semi_chord, 0.0);
  return std::max(std::sqrt(du * du + w * w + (s - sc) * (s - sc)) - b.semi_thickness, 0.0);
}

double SizeField::distance(const Feature& f, const Eigen::Vector3d& x) const {
  switch (f.kind) {
    case Kind::sphere: return std::abs((x - f.a).norm() - f.r);
    case Kind::cylinder: return cylinder_distance(f.a, f.b, f.r, f.h, x);
    case Kind::disc: {
      const double rho = std::hypot(x.x() - f.a.x(), x.z() - f.a.z());
      return std::hypot(std::max(rho - f.r, 0.0), x.y() - f.a.y());
    }
    case Kind::segment: return segment_distance(f.a, f.b, x);
    case Kind::capsule: return std::max(segment_distance(f.a, f.b, x) - f.r, 0.0);
    case Kind::ellipsoid: {
      // Along the ray from the centre: |x - c| |1 - 1/q| with q the scaled radius of x.
      const Eigen::Vector3d d = x - f.a;
      const double q = d.cwiseQuotient(f.b).norm();
      if (q == 0.0) return f.b.minCoeff();
      return d.norm() * std::abs(1.0 - 1.0 / q);
    }
    case Kind::blade: return blade_distance(blades_[static_cast<std::size_t>(f.blade_index)], x);
  }
  return 0.0;
}

double SizeField::size(int domain, const Eigen::Vector3d& x) const {
  const auto d = static_cast<std::size_t>(domain);
  const double g = growth_[d];
  double h = max_[d];
  for (const Feature& f : global_) h = std::min(h, f.size + g * distance(f, x));
  for (const Group& group : groups_) {
    // No feature of the group is nearer than the distance to its bounding sphere.
    if (group.smallest + g * std::max((x - group.centre).norm() - group.radius, 0.0) >= h) continue;
    for (const Feature& f : group.features) h = std::min(h, f.size + g * distance(f, x));
  }
  return h;
}

double SizeField::size(std::span<const int> domains, const Eigen::Vector3d& x) const {
  double h = std::numeric_limits<double>::infinity();
  for (const int d : domains) h = std::min(h, size(d, x));
  return h;
}

double SizeField::smallest() const { return smallest_; }

}  // namespace evtol::grid
