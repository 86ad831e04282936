// The MGFV operator and dual time stepping by exactness and conservation identities, on meshes
// built in code: a uniform flow stays uniform on a deforming, rotating grid; in a closed box
// the totals change only by the remaining inner residual (with either inner scheme).
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include <omp.h>

#include <Eigen/Geometry>

#include "mgfv/dual_time.hpp"
#include "mgfv/euler_operator.hpp"
#include "mgfv/mesh_generators.hpp"

namespace {

using evtol::mgfv::States;

States uniform(const evtol::mgfv::IdealGas& gas, const evtol::mgfv::Primitive& w, Eigen::Index cells) {
  States q(5, cells);
  const evtol::mgfv::Conserved c = gas.conserved(w);
  for (Eigen::Index i = 0; i < cells; ++i) q.col(i) = c;
  return q;
}

// A smooth deformation of the unit box plus a rotation about a tilted axis through its centre,
// at time t (every node moves, the boundary too).
Eigen::Matrix3Xd moved(const Eigen::Matrix3Xd& x0, double t) {
  const Eigen::Vector3d centre(0.5, 0.5, 0.5);
  const Eigen::Matrix3d rot = Eigen::AngleAxisd(0.8 * t, Eigen::Vector3d(1.0, 2.0, -0.5).normalized()).toRotationMatrix();
  Eigen::Matrix3Xd x(3, x0.cols());
  for (Eigen::Index n = 0; n < x0.cols(); ++n) {
    const Eigen::Vector3d p = x0.col(n);
    const double a = 0.04 * std::sin(3.0 * t);
    const Eigen::Vector3d d(a * std::sin(M_PI * p.y()) * std::sin(M_PI * p.z()),
                            a * std::sin(M_PI * p.z()) * std::sin(M_PI * p.x()),
                            a * std::sin(M_PI * p.x()) * std::sin(M_PI * p.y()));
    x.col(n) = centre + rot * (p + d - centre);
  }
  return x;
}

}  // namespace

TEST_CASE("a uniform flow stays uniform to round-off on a deforming, rotating tetrahedral grid",
          "[mgfv][operator][gcl]") {
  const bool second_order = GENERATE(false, true);
  const auto scheme = GENERATE(evtol::mgfv::InnerScheme::runge_kutta, evtol::mgfv::InnerScheme::lu_sgs);
  CAPTURE(second_order, evtol::mgfv::to_string(scheme));
  evtol::mgfv::Mesh mesh = evtol::mgfv::box_tetrahedra(4, 4, 4);
  evtol::mgfv::jitter(mesh, 0.2, 3);
  const evtol::mgfv::IdealGas gas{};
  const Eigen::Vector3d direction = Eigen::Vector3d(0.6, -0.3, 0.74).normalized();
  const evtol::mgfv::Primitive inf{1.0, 0.3 * direction, 1.0 / gas.gamma};  // Mach 0.3
  std::vector<evtol::mgfv::BoundaryCondition> bcs(6, evtol::mgfv::BoundaryCondition{evtol::mgfv::BoundaryKind::far_field, inf});
  evtol::mgfv::OperatorSettings settings;
  settings.second_order = second_order;
  evtol::mgfv::EulerOperator op(evtol::mgfv::solver_topology(mesh), bcs, settings);

  const Eigen::Matrix3Xd x0 = evtol::mgfv::node_positions(mesh.nodes());
  States q = uniform(gas, inf, mesh.num_cells());
  const States q_inf = q;
  evtol::mgfv::DualTimeSettings inner;
  inner.max_iterations = 3;
  inner.absolute_floor = 0.0;  // iterate anyway: any geometric error would move q
  inner.relative_drop = 0.0;
  inner.scheme = scheme;
  if (scheme == evtol::mgfv::InnerScheme::lu_sgs) inner.cfl = 1e6;
  const double dt = 0.05;
  for (int step = 0; step < 50; ++step) {
    op.begin_step(moved(x0, step * dt), moved(x0, (step + 1) * dt), dt, q);
    (void)evtol::mgfv::solve_step(op, q, inner);
  }
  const double error = (q - q_inf).cwiseAbs().maxCoeff();
  CAPTURE(error);
  CHECK(error <= 1e-12);
}

TEST_CASE("in a closed box the totals change only by the remaining inner residual", "[mgfv][operator][conservation]") {
  const auto scheme = GENERATE(evtol::mgfv::InnerScheme::runge_kutta, evtol::mgfv::InnerScheme::lu_sgs);
  CAPTURE(evtol::mgfv::to_string(scheme));
  evtol::mgfv::Mesh mesh = evtol::mgfv::box_mixed(5, 4, 4);
  evtol::mgfv::jitter(mesh, 0.2, 5);
  const evtol::mgfv::IdealGas gas{};
  std::vector<evtol::mgfv::BoundaryCondition> bcs(6, evtol::mgfv::BoundaryCondition{evtol::mgfv::BoundaryKind::slip_wall, {}});
  evtol::mgfv::EulerOperator op(evtol::mgfv::solver_topology(mesh), bcs, {});
  const Eigen::Matrix3Xd x = evtol::mgfv::node_positions(mesh.nodes());

  // A smooth random state (no jumps), at rest on average.
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double kx = u(rng), ky = u(rng), kz = u(rng);
  op.begin_step(x, x, 0.01, uniform(gas, evtol::mgfv::still_air(gas), mesh.num_cells()));
  States q(5, mesh.num_cells());
  for (Eigen::Index c = 0; c < q.cols(); ++c) {
    const Eigen::Vector3d p = op.geometry().cell_centre.col(c);
    const double s = std::sin(3.0 * kx * p.x() + 2.0 * ky * p.y() + kz * p.z());
    q.col(c) = gas.conserved({1.0 + 0.2 * s, Eigen::Vector3d(0.1 * s, -0.05 * s, 0.08 * s), 0.7 + 0.1 * s});
  }
  evtol::mgfv::DualTimeSettings inner;
  inner.max_iterations = 4;  // deliberately unconverged: the identity must hold anyway
  inner.scheme = scheme;
  double worst_mass = 0.0, worst_energy = 0.0;
  for (int step = 0; step < 20; ++step) {
    op.begin_step(x, x, 0.01, q);
    const States q0 = q;
    (void)evtol::mgfv::solve_step(op, q, inner);
    States r;
    op.residual(q, r);
    const auto& g = op.geometry();
    double dm = 0.0, de = 0.0, rm = 0.0, re = 0.0, m = 0.0, e = 0.0;
    for (Eigen::Index c = 0; c < q.cols(); ++c) {
      dm += g.volume_new[c] * q(0, c) - g.volume_old[c] * q0(0, c);
      de += g.volume_new[c] * q(4, c) - g.volume_old[c] * q0(4, c);
      rm += g.volume_new[c] * r(0, c);
      re += g.volume_new[c] * r(4, c);
      m += g.volume_new[c] * q(0, c);
      e += g.volume_new[c] * q(4, c);
    }
    worst_mass = std::max(worst_mass, std::abs(dm - rm) / m);
    worst_energy = std::max(worst_energy, std::abs(de - re) / e);
  }
  CAPTURE(worst_mass, worst_energy);
  CHECK(worst_mass <= 1e-12);
  CHECK(worst_energy <= 1e-12);
}

TEST_CASE("an unphysical state stops the operator and names the cell", "[mgfv][operator]") {
  evtol::mgfv::Mesh mesh = evtol::mgfv::box_hexahedra(2, 2, 2);
  const evtol::mgfv::IdealGas gas{};
  std::vector<evtol::mgfv::BoundaryCondition> bcs(6, evtol::mgfv::BoundaryCondition{});
  evtol::mgfv::EulerOperator op(evtol::mgfv::solver_topology(mesh), bcs, {});
  const Eigen::Matrix3Xd x = evtol::mgfv::node_positions(mesh.nodes());
  States q = uniform(gas, evtol::mgfv::still_air(gas), mesh.num_cells());
  op.begin_step(x, x, 0.1, q);
  q(4, 5) = -3.0;  // the half-level energy of cell 5 turns negative
  States r;
  CHECK_THROWS_WITH(op.residual(q, r), Catch::Contains("cell 5"));
}

TEST_CASE("the residual is the same bit for bit on one and on two threads", "[mgfv][operator][threads]") {
  evtol::mgfv::Mesh mesh = evtol::mgfv::box_mixed(6, 5, 4);
  evtol::mgfv::jitter(mesh, 0.2, 13);
  const evtol::mgfv::IdealGas gas{};
  const evtol::mgfv::Primitive inf{1.0, Eigen::Vector3d(0.3, 0.1, 0.0), 1.0 / gas.gamma};
  std::vector<evtol::mgfv::BoundaryCondition> bcs(6, evtol::mgfv::BoundaryCondition{evtol::mgfv::BoundaryKind::far_field, inf});
  bcs[2].kind = evtol::mgfv::BoundaryKind::slip_wall;
  evtol::mgfv::EulerOperator op(evtol::mgfv::solver_topology(mesh), bcs, {});
  const Eigen::Matrix3Xd x0 = evtol::mgfv::node_positions(mesh.nodes());
  op.begin_step(x0, moved(x0, 0.02), 0.02, uniform(gas, inf, mesh.num_cells()));
  States q(5, mesh.num_cells());
  for (Eigen::Index c = 0; c < q.cols(); ++c) {
    const Eigen::Vector3d p = op.geometry().cell_centre.col(c);
    q.col(c) = gas.conserved({1.0 + 0.1 * std::sin(4.0 * p.x()), inf.u, inf.p * (1.0 + 0.2 * std::cos(3.0 * p.y()))});
  }
  const int threads = omp_get_max_threads();
  States r1, r2;
  omp_set_num_threads(1);
  op.residual(q, r1);
  omp_set_num_threads(2);
  op.residual(q, r2);
  omp_set_num_threads(threads);
  CHECK((r1.array() == r2.array()).all());
  CHECK(r1.cwiseAbs().maxCoeff() > 0.0);
}
