// Tessellated spheres and cylinders converge to the smooth solid's inertia at second order in
// the edge length (the inscribed polyhedron misses a layer of thickness O(h²)).
#include <cmath>
#include <numbers>
#include <vector>

#include <catch2/catch.hpp>

#include "rigid/mass_properties.hpp"
#include "rigid/surface_shapes.hpp"
#include "rigid_test_support.hpp"

namespace {

double longest_edge(const evtol::rigid::Surface& s) {
  double longest = 0.0;
  for (int t = 0; t < s.triangles.rows(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d a = s.vertices.row(s.triangles(t, k));
      const Eigen::Vector3d b = s.vertices.row(s.triangles(t, (k + 1) % 3));
      longest = std::max(longest, (b - a).norm());
    }
  }
  return longest;
}

// Observed orders log(e_i / e_{i+1}) / log(h_i / h_{i+1}) of successive refinements.
std::vector<double> observed_orders(const std::vector<double>& error, const std::vector<double>& h) {
  std::vector<double> orders;
  for (std::size_t i = 0; i + 1 < error.size(); ++i) {
    orders.push_back(std::log(error[i] / error[i + 1]) / std::log(h[i] / h[i + 1]));
  }
  return orders;
}

}  // namespace

TEST_CASE("icosphere inertia converges at second order to 2/5 m R^2", "[rigid][mass]") {
  constexpr double radius = 0.8, mass = 5.0;
  const double exact_moment = 0.4 * mass * radius * radius;
  const double exact_volume = 4.0 / 3.0 * std::numbers::pi * radius * radius * radius;
  std::vector<double> moment_error, volume_error, h;
  for (int n = 1; n <= 5; ++n) {
    const evtol::rigid::Surface s = evtol::rigid::icosphere(radius, n);
    const evtol::rigid::MassProperties mp = evtol::rigid::mass_properties(s, mass);
    // Icosahedral symmetry makes the tensor exactly isotropic: a check of the integration.
    const Eigen::Matrix3d isotropic = mp.inertia.trace() / 3.0 * Eigen::Matrix3d::Identity();
    CHECK(rigid_test::relative_max_error(mp.inertia, isotropic) <= 1e-13);
    CHECK(mp.centroid.norm() <= 1e-14 * radius);
    moment_error.push_back(std::abs(mp.inertia(0, 0) - exact_moment) / exact_moment);
    volume_error.push_back(std::abs(mp.volume - exact_volume) / exact_volume);
    h.push_back(longest_edge(s));
  }
  const std::vector<double> moment_orders = observed_orders(moment_error, h);
  const std::vector<double> volume_orders = observed_orders(volume_error, h);
  for (std::size_t i = 0; i < moment_orders.size(); ++i) {
    INFO("refinement " << i << ": h " << h[i] << ", moment error " << moment_error[i] << " (order " << moment_orders[i]
                       << "), volume error " << volume_error[i] << " (order " << volume_orders[i] << ")");
    CHECK(moment_error[i + 1] < moment_error[i]);
    CHECK(moment_orders[i] == Approx(2.0).margin(0.15));
    CHECK(volume_orders[i] == Approx(2.0).margin(0.15));
  }
}

TEST_CASE("cylinder inertia converges at second order to the circular cylinder", "[rigid][mass]") {
  constexpr double radius = 0.3, length = 1.1, mass = 2.0;
  const double exact_axial = 0.5 * mass * radius * radius;
  const double exact_transverse = mass * (3.0 * radius * radius + length * length) / 12.0;
  std::vector<double> axial_error, transverse_error, h;
  for (int segments : {12, 24, 48, 96}) {
    const evtol::rigid::MassProperties mp = evtol::rigid::mass_properties(evtol::rigid::cylinder(radius, length, segments), mass);
    axial_error.push_back(std::abs(mp.inertia(2, 2) - exact_axial) / exact_axial);
    transverse_error.push_back(std::abs(mp.inertia(0, 0) - exact_transverse) / exact_transverse);
    h.push_back(2.0 * radius * std::sin(std::numbers::pi / segments));  // the polygon's side
  }
  const std::vector<double> axial_orders = observed_orders(axial_error, h);
  const std::vector<double> transverse_orders = observed_orders(transverse_error, h);
  for (std::size_t i = 0; i < axial_orders.size(); ++i) {
    INFO("refinement " << i << ": h " << h[i] << ", axial error " << axial_error[i] << " (order " << axial_orders[i]
                       << "), transverse error " << transverse_error[i] << " (order " << transverse_orders[i] << ")");
    CHECK(axial_error[i + 1] < axial_error[i]);
    CHECK(transverse_error[i + 1] < transverse_error[i]);
    CHECK(axial_orders[i] == Approx(2.0).margin(0.15));
    CHECK(transverse_orders[i] == Approx(2.0).margin(0.15));
  }
}

TEST_CASE("cylinder tessellation is exact for the regular prism it is", "[rigid][mass]") {
  // Regular n-gon of circumradius R: area n/2 R² sin(2π/n), polar moment
  // J = A R² (1 + 2 cos²(π/n)) / 6; in-plane second moments J/2 each (isotropic for n >= 3).
  constexpr double radius = 0.3, length = 1.1, mass = 2.0;
  for (int segments : {3, 5, 8, 17}) {
    const double c = std::cos(std::numbers::pi / segments);
    const double polar_per_mass = radius * radius * (1.0 + 2.0 * c * c) / 6.0;
    const Eigen::Matrix3d exact =
        Eigen::Vector3d(mass * (0.5 * polar_per_mass + length * length / 12.0),
                        mass * (0.5 * polar_per_mass + length * length / 12.0), mass * polar_per_mass)
            .asDiagonal();
    const evtol::rigid::MassProperties mp = evtol::rigid::mass_properties(evtol::rigid::cylinder(radius, length, segments), mass);
    const double area = 0.5 * segments * radius * radius * std::sin(2.0 * std::numbers::pi / segments);
    const double error = rigid_test::relative_max_error(mp.inertia, exact);
    INFO("segments " << segments << ", relative inertia error " << error);
    CHECK(error <= 1e-12);
    CHECK(std::abs(mp.volume - area * length) <= 1e-14 * area * length);
  }
}
