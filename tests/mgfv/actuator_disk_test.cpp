// Actuator disks as volume sources: on an irregular mesh and a tilted axis the air gets exactly
// the thrust and the torque (to round-off), the cells are exactly those in the disk's
// cylinder, the energy source is f . u, the disks move with the grid, several disks add, and
// bad disks are refused by name.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

#include <Eigen/Geometry>

#include "mgfv/actuator_disk.hpp"
#include "mgfv/mesh_generators.hpp"
#include "mgfv/step_geometry.hpp"

namespace {

using Catch::Matchers::Contains;
using Eigen::Vector3d;

// A jittered box of tetrahedra over [-1, 1]^3: cells of many shapes and sizes.
struct Cells {
  Eigen::Matrix3Xd centre;
  std::vector<double> volume;
};

Cells irregular_cells() {
  evtol::mgfv::Mesh mesh = evtol::mgfv::box_tetrahedra(12, 12, 12, Vector3d(2.0, 2.0, 2.0), Vector3d(-1.0, -1.0, -1.0));
  evtol::mgfv::jitter(mesh, 0.25, 5);
  const auto topo = evtol::mgfv::solver_topology(mesh);
  const Eigen::Matrix3Xd x = evtol::mgfv::node_positions(mesh.nodes());
  const evtol::mgfv::StepGeometry g = evtol::mgfv::step_geometry(topo, x, x);
  return {g.cell_centre, g.volume_half};
}

evtol::mgfv::ActuatorDisk tilted_disk(evtol::mgfv::DiskLoading loading) {
  evtol::mgfv::ActuatorDisk d;
  d.name = "rotor-3";
  d.centre = Vector3d(0.05, -0.1, 0.08);
  d.axis = Vector3d(0.3, 1.0, -0.4);  // not normalised on purpose
  d.radius = 0.6;
  d.thickness = 0.25;
  d.thrust = 0.37;
  d.torque = 0.052;
  d.loading = loading;
  return d;
}

// A state with a random velocity field and density, pressure irrelevant here.
evtol::mgfv::States random_state(Eigen::Index n, std::uint32_t seed) {
  std::mt19937 rng(seed);
  const auto uniform = [&rng](double a, double b) { return a + (b - a) * (static_cast<double>(rng()) / 4294967296.0); };
  evtol::mgfv::States q(5, n);
  for (Eigen::Index c = 0; c < n; ++c) {
    const double rho = uniform(0.8, 1.2);
    const Vector3d u(uniform(-0.3, 0.3), uniform(-0.3, 0.3), uniform(-0.3, 0.3));
    q.col(c) << rho, rho * u, 1.0 / 0.4 / 1.4 + 0.5 * rho * u.squaredNorm();
  }
  return q;
}

struct Totals {
  Vector3d force = Vector3d::Zero();
  Vector3d moment = Vector3d::Zero();  // about the disk's centre
};

Totals totals(const evtol::mgfv::States& s, const Cells& cells, const Vector3d& centre) {
  Totals t;
  for (Eigen::Index c = 0; c < s.cols(); ++c) {
    const Vector3d f = cells.volume[static_cast<std::size_t>(c)] * s.block<3, 1>(1, c);
    t.force += f;
    t.moment += (cells.centre.col(c) - centre).cross(f);
  }
  return t;
}

}  // namespace

TEST_CASE("actuator disk on jittered tetrahedra, tilted axis: total force -T axis and torque Q to round-off",
          "[mgfv][disk]") {
  const Cells cells = irregular_cells();
  for (const auto loading : {evtol::mgfv::DiskLoading::uniform, evtol::mgfv::DiskLoading::linear}) {
    const evtol::mgfv::ActuatorDisk d = tilted_disk(loading);
    const evtol::mgfv::DiskSources disks(std::span(&d, 1), cells.centre, cells.volume);
    const Vector3d axis = d.axis.normalized();
    const evtol::mgfv::States q = random_state(cells.centre.cols(), 3);
    const evtol::mgfv::States s = disks.sources(q);
    const Totals t = totals(s, cells, d.centre);
    INFO("loading " << (loading == evtol::mgfv::DiskLoading::uniform ? "uniform" : "linear") << ", "
                    << disks.disk_cells(0).size() << " cells");
    CHECK(disks.disk_cells(0).size() > 100);
    CHECK((t.force + d.thrust * axis).norm() <= 1e-14 * d.thrust);
    CHECK(std::abs(t.moment.dot(axis) - d.torque) <= 1e-14 * d.torque);
    CHECK(s.row(0).cwiseAbs().maxCoeff() == 0.0);  // no mass source

    // Exactly the cells whose centres lie in the cylinder, and the law's radial shape: the
    // axial force density is -T phi / sum(V phi) (uniform: the same in every cell; linear: in
    // proportion to r).
    std::size_t inside = 0;
    double vphi = 0.0;
    for (Eigen::Index c = 0; c < cells.centre.cols(); ++c) {
      const Vector3d x = cells.centre.col(c) - d.centre;
      const double a = x.dot(axis), r = (x - a * axis).norm();
      const bool in = std::abs(a) <= 0.5 * d.thickness && r <= d.radius;
      if (in) {
        ++inside;
        vphi += cells.volume[static_cast<std::size_t>(c)] * (loading == evtol::mgfv::DiskLoading::uniform ? 1.0 : r / d.radius);
      } else {
        REQUIRE(s.col(c).cwiseAbs().maxCoeff() == 0.0);
      }
    }
    CHECK(inside == disks.disk_cells(0).size());
    for (Eigen::Index c = 0; c < cells.centre.cols(); ++c) {
      const Vector3d x = cells.centre.col(c) - d.centre;
      const double a = x.dot(axis), r = (x - a * axis).norm();
      if (std::abs(a) > 0.5 * d.thickness || r > d.radius) continue;
      const double phi = loading == evtol::mgfv::DiskLoading::uniform ? 1.0 : r / d.radius;
      REQUIRE(s.block<3, 1>(1, c).dot(axis) == Approx(-d.thrust * phi / vphi).epsilon(1e-12).margin(1e-15));
    }
  }
}

TEST_CASE("actuator disk: energy source f . u; induced velocity and power of a uniform stream", "[mgfv][disk]") {
  const Cells cells = irregular_cells();
  const evtol::mgfv::ActuatorDisk d = tilted_disk(evtol::mgfv::DiskLoading::uniform);
  const evtol::mgfv::DiskSources disks(std::span(&d, 1), cells.centre, cells.volume);
  const evtol::mgfv::States q = random_state(cells.centre.cols(), 11);
  const evtol::mgfv::States s = disks.sources(q);
  for (Eigen::Index c = 0; c < q.cols(); ++c) {
    const Vector3d u = q.block<3, 1>(1, c) / q(0, c);
    REQUIRE(s(4, c) == Approx(s.block<3, 1>(1, c).dot(u)).margin(1e-15));
  }
  // A uniform stream through the disk along -axis at speed v, with a cross-flow: the induced
  // velocity is v, and the power is T v exactly (the swirl force sums to zero, so the cross-flow
  // and the swirl do no net work).
  const Vector3d axis = d.axis.normalized();
  const Vector3d cross = axis.cross(Vector3d::UnitX()).normalized();
  const double v = 0.07;
  evtol::mgfv::States uniform(5, q.cols());
  for (Eigen::Index c = 0; c < q.cols(); ++c) {
    const Vector3d u = -v * axis + 0.05 * cross;
    uniform.col(c) << 1.1, 1.1 * u, 2.0;
  }
  CHECK(disks.mean_induced_velocity(0, uniform) == Approx(v).epsilon(1e-13));
  CHECK(disks.power(0, uniform) == Approx(d.thrust * v).epsilon(1e-12));
  double energy = 0.0;
  const evtol::mgfv::States su = disks.sources(uniform);
  for (Eigen::Index c = 0; c < q.cols(); ++c) energy += cells.volume[static_cast<std::size_t>(c)] * su(4, c);
  CHECK(energy == Approx(d.thrust * v).epsilon(1e-12));
}

TEST_CASE("actuator disk moves with the grid: same cells, forces turned with it", "[mgfv][disk]") {
  const Cells cells = irregular_cells();
  const evtol::mgfv::ActuatorDisk d = tilted_disk(evtol::mgfv::DiskLoading::linear);
  const evtol::mgfv::DiskSources before(std::span(&d, 1), cells.centre, cells.volume);
  // A rigid motion of the cells and the disk together: the aircraft climbing and turning.
  const Eigen::Matrix3d rot = Eigen::AngleAxisd(0.8, Vector3d(0.2, 1.0, 0.5).normalized()).toRotationMatrix();
  const Vector3d shift(0.4, 2.5, -0.3);
  Cells moved = cells;
  for (Eigen::Index c = 0; c < cells.centre.cols(); ++c) moved.centre.col(c) = rot * cells.centre.col(c) + shift;
  evtol::mgfv::ActuatorDisk dm = d;
  dm.centre = rot * d.centre + shift;
  dm.axis = rot * d.axis;
  const evtol::mgfv::DiskSources after(std::span(&dm, 1), moved.centre, moved.volume);
  // Cells near the cylinder's surface could flip under round-off; none of this mesh does.
  REQUIRE(after.disk_cells(0) == before.disk_cells(0));
  const Eigen::Matrix3Xd turned = rot * before.force_density(0);
  CHECK((after.force_density(0) - turned).cwiseAbs().maxCoeff() <= 1e-13 * turned.cwiseAbs().maxCoeff());
}

TEST_CASE("actuator disks: several add up, overlapping or not", "[mgfv][disk]") {
  const Cells cells = irregular_cells();
  evtol::mgfv::ActuatorDisk a = tilted_disk(evtol::mgfv::DiskLoading::uniform);
  evtol::mgfv::ActuatorDisk b = a;
  b.name = "rotor-4";
  b.centre += 0.1 * a.axis.normalized();  // a coaxial partner, overlapping a's layer
  b.torque = -a.torque;                   // counter-rotating
  b.loading = evtol::mgfv::DiskLoading::linear;
  evtol::mgfv::ActuatorDisk c = a;
  c.name = "rotor-5";
  c.centre = Vector3d(0.5, 0.6, -0.5);
  c.axis = Vector3d(1.0, 0.0, 0.0);
  c.radius = 0.3;
  const std::vector<evtol::mgfv::ActuatorDisk> all = {a, b, c};
  const evtol::mgfv::States q = random_state(cells.centre.cols(), 17);
  const evtol::mgfv::States together = evtol::mgfv::DiskSources(all, cells.centre, cells.volume).sources(q);
  evtol::mgfv::States apart = evtol::mgfv::States::Zero(5, q.cols());
  for (const auto& d : all) evtol::mgfv::DiskSources(std::span(&d, 1), cells.centre, cells.volume).add_to(q, apart);
  CHECK((together - apart).cwiseAbs().maxCoeff() <= 1e-15);
  const Totals t = totals(together, cells, a.centre);
  CHECK((t.force + a.thrust * a.axis.normalized() + b.thrust * b.axis.normalized() + c.thrust * c.axis).norm() <= 1e-14);
}

TEST_CASE("actuator disks refused by name: bad values, too few cells, mismatched arrays", "[mgfv][disk]") {
  const Cells cells = irregular_cells();
  const auto refuse = [&](evtol::mgfv::ActuatorDisk d, const char* what) {
    d.name = "rotor-7";
    INFO(what);
    CHECK_THROWS_WITH(evtol::mgfv::DiskSources(std::span(&d, 1), cells.centre, cells.volume),
                      Contains("'rotor-7'") && Contains(what));
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  evtol::mgfv::ActuatorDisk d = tilted_disk(evtol::mgfv::DiskLoading::uniform);
  evtol::mgfv::ActuatorDisk bad = d;
  bad.axis = Vector3d::Zero();
  refuse(bad, "axis");
  bad = d;
  bad.axis.x() = nan;
  refuse(bad, "axis");
  bad = d;
  bad.thrust = std::numeric_limits<double>::infinity();
  refuse(bad, "thrust");
  bad = d;
  bad.torque = nan;
  refuse(bad, "torque");
  bad = d;
  bad.radius = 0.0;
  refuse(bad, "radius");
  bad = d;
  bad.thickness = -0.1;
  refuse(bad, "thickness");
  bad = d;
  bad.centre.y() = nan;
  refuse(bad, "centre");
  bad = d;
  bad.centre = Vector3d(5.0, 0.0, 0.0);  // outside the mesh: no cell
  refuse(bad, "selects 0 cell");
  bad = d;
  bad.radius = 0.08;  // a cell or two (the cells are about 0.09 across)
  bad.thickness = 0.05;
  refuse(bad, "needs at least");

  CHECK_THROWS_AS(evtol::mgfv::DiskSources(std::span(&d, 1), cells.centre, std::vector<double>(3, 1.0)),
                  std::invalid_argument);
  const evtol::mgfv::DiskSources ok(std::span(&d, 1), cells.centre, cells.volume);
  evtol::mgfv::States s = evtol::mgfv::States::Zero(5, 10);
  CHECK_THROWS_AS(ok.add_to(random_state(cells.centre.cols(), 1), s), std::invalid_argument);
  CHECK_THROWS_AS(ok.sources(random_state(10, 1)), std::invalid_argument);
}
