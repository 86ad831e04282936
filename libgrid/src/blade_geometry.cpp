#include "grid/blade_geometry.hpp"

#include <cmath>

#include <Eigen/Geometry>
#include <numbers>
#include <stdexcept>

#include "control/conventions.hpp"

namespace evtol::grid {

Eigen::Vector3d spin_axis(int propeller) {
  if (propeller < 1 || propeller > 8) throw std::invalid_argument("spin_axis: propeller must be 1..8");
  const auto spin = evtol::control::kPropellerTable[static_cast<std::size_t>(propeller - 1)].spin;
  return spin == evtol::control::Spin::counter_clockwise ? Eigen::Vector3d::UnitY() : Eigen::Vector3d(-Eigen::Vector3d::UnitY());
}

double twist_rad(const flight::RotorParams& r, double s) {
  const double f = (s - r.hub_radius_m) / (r.radius_m - r.hub_radius_m);
  return (r.root_twist_deg + f * (r.tip_twist_deg - r.root_twist_deg)) * std::numbers::pi / 180.0;
}

std::vector<Blade> rotor_blades(const flight::RotorParams& r, int propeller, const Eigen::Vector3d& centre,
                                int sections) {
  if (sections < 2) throw std::invalid_argument("rotor_blades: at least 2 sections");
  const Eigen::Vector3d omega = spin_axis(propeller);
  const double root = 0.5 * r.hub_radius_m;
  std::vector<Blade> blades(static_cast<std::size_t>(r.blades));
  for (int b = 0; b < r.blades; ++b) {
    const double psi = 2.0 * std::numbers::pi * b / r.blades;
    const Eigen::Vector3d span(std::cos(psi), 0.0, std::sin(psi));
    const Eigen::Vector3d motion = omega.cross(span);  // unit: omega is a unit vector normal to span
    for (int i = 0; i < sections; ++i) {
      BladeSection sec;
      sec.span_m = root + (r.radius_m - root) * i / (sections - 1);
      const double theta = twist_rad(r, sec.span_m);
      sec.centre = centre + sec.span_m * span;
      sec.chord_dir = std::cos(theta) * motion + std::sin(theta) * Eigen::Vector3d::UnitY();
      sec.span_dir = span;
      sec.normal = span.cross(sec.chord_dir);  // (chord, normal, span) is right-handed
      sec.semi_chord_m = 0.5 * r.chord_m;
      sec.semi_thickness_m = 0.5 * r.thickness_ratio * r.chord_m;
      blades[static_cast<std::size_t>(b)].sections.push_back(sec);
    }
  }
  return blades;
}

}  // namespace evtol::grid
