#include "rigid/mass_properties.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "rigid/surface_check.hpp"

namespace evtol::rigid {
namespace {

Eigen::Vector3d vertex(const Surface& s, int t, int k) { return s.vertices.row(s.triangles(t, k)).transpose(); }

}  // namespace

VolumeIntegrals volume_integrals(const Surface& surface) {
  check_closed_surface(surface);

  // Pass 1: volume and centroid. Each triangle (a, b, c) with the reference point r spans the
  // signed tetrahedron (r, a, b, c): volume (a−r)·((b−r)×(c−r))/6, centroid r + (a+b+c−3r)/4.
  // The reference is a surface vertex so that a part far from the origin loses no digits.
  const Eigen::Vector3d ref = vertex(surface, 0, 0);
  double volume = 0.0;
  Eigen::Vector3d first_moment = Eigen::Vector3d::Zero();  // ∫ (x − r) dV
  for (int t = 0; t < surface.triangles.rows(); ++t) {
    const Eigen::Vector3d a = vertex(surface, t, 0) - ref;
    const Eigen::Vector3d b = vertex(surface, t, 1) - ref;
    const Eigen::Vector3d c = vertex(surface, t, 2) - ref;
    const double v = a.dot(b.cross(c)) / 6.0;
    volume += v;
    first_moment += v * (a + b + c) / 4.0;
  }
  const Eigen::Vector3d centroid = ref + first_moment / volume;

  // Pass 2: second moments about the centroid. For a tetrahedron with one vertex at the
  // origin and the others a, b, c (volume V):  ∫ x x^T dV = V/20 (a a^T + b b^T + c c^T + s s^T),
  // s = a + b + c (the exact quadrature of a quadratic over a simplex).
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
  for (int t = 0; t < surface.triangles.rows(); ++t) {
    const Eigen::Vector3d a = vertex(surface, t, 0) - centroid;
    const Eigen::Vector3d b = vertex(surface, t, 1) - centroid;
    const Eigen::Vector3d c = vertex(surface, t, 2) - centroid;
    const Eigen::Vector3d s = a + b + c;
    const double v = a.dot(b.cross(c)) / 6.0;
    second += (v / 20.0) * (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
  }
  // Each term is symmetric; make the sum exactly so.
  second = 0.5 * (second + second.transpose()).eval();
  return VolumeIntegrals{volume, centroid, second};
}

MassProperties mass_properties(const Surface& surface, double mass) {
  if (!std::isfinite(mass) || !(mass > 0.0)) {
    std::ostringstream out;
    out << "evtol::rigid::mass_properties: mass must be finite and positive, got " << mass;
    throw std::invalid_argument(out.str());
  }
  const VolumeIntegrals vi = volume_integrals(surface);
  const double density = mass / vi.volume;
  // I = ρ ∫ (|x|² 1 − x x^T) dV = ρ (tr(C) 1 − C) with C the second moment.
  const Eigen::Matrix3d inertia = density * (vi.second_moment.trace() * Eigen::Matrix3d::Identity() - vi.second_moment);
  return MassProperties{mass, vi.volume, density, vi.centroid, inertia, principal_axes(inertia)};
}

Model model_from_surface(const Surface& surface, double mass) {
  return Model(mass, mass_properties(surface, mass).inertia);
}

}  // namespace evtol::rigid
