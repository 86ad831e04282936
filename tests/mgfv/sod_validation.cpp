// Sod's shock tube in a 3-D tube of hexahedra and of tetrahedra, t = 0.2, against the exact
// Riemann solution: the second-order scheme beats the first-order one on the same mesh, and
// converges when the mesh is refined.
#include <catch2/catch.hpp>

#include <cmath>

#include "mgfv/exact_riemann.hpp"
#include "mgfv/dual_time.hpp"
#include "mgfv/euler_operator.hpp"
#include "mgfv/mesh_generators.hpp"

namespace {

// L1 density error at t = 0.2 on an nx x 2 x 2 tube of length 1 with the interface at 0.5.
double sod_l1(bool tetrahedra, int nx, bool second_order) {
  const double width = 2.0 / nx;
  evtol::mgfv::Mesh mesh = tetrahedra ? evtol::mgfv::box_tetrahedra(nx, 2, 2, Eigen::Vector3d(1.0, width, width))
                               : evtol::mgfv::box_hexahedra(nx, 2, 2, Eigen::Vector3d(1.0, width, width));
  const evtol::mgfv::IdealGas gas{};
  std::vector<evtol::mgfv::BoundaryCondition> bcs(6, evtol::mgfv::BoundaryCondition{evtol::mgfv::BoundaryKind::slip_wall, {}});
  evtol::mgfv::OperatorSettings settings;
  settings.second_order = second_order;
  evtol::mgfv::EulerOperator op(evtol::mgfv::solver_topology(mesh), bcs, settings);
  const Eigen::Matrix3Xd x = evtol::mgfv::node_positions(mesh.nodes());
  evtol::mgfv::States q(5, mesh.num_cells());
  const Eigen::Matrix3Xd centres = evtol::mgfv::step_geometry(evtol::mgfv::solver_topology(mesh), x, x).cell_centre;
  for (Eigen::Index c = 0; c < q.cols(); ++c) {
    const bool left = centres(0, c) < 0.5;
    q.col(c) = gas.conserved(left ? evtol::mgfv::Primitive{1.0, Eigen::Vector3d::Zero(), 1.0}
                                  : evtol::mgfv::Primitive{0.125, Eigen::Vector3d::Zero(), 0.1});
  }
  const double dt = 0.4 / nx;  // Courant number about 0.8 on the fastest wave (shock 1.75 + ...)
  evtol::mgfv::DualTimeSettings inner;
  inner.cfl = 3.0;
  inner.max_iterations = 40;
  inner.relative_drop = 1e-4;
  const int steps = static_cast<int>(std::lround(0.2 / dt));
  for (int s = 0; s < steps; ++s) {
    op.begin_step(x, x, dt, q);
    (void)evtol::mgfv::solve_step(op, q, inner);
  }
  const evtol::mgfv::ExactRiemann exact({1.0, 0.0, 1.0}, {0.125, 0.0, 0.1}, gas.gamma);
  const double t = steps * dt;
  double error = 0.0, volume = 0.0;
  for (Eigen::Index c = 0; c < q.cols(); ++c) {
    const double v = op.geometry().volume_new[c];
    error += v * std::abs(q(0, c) - exact.sample((centres(0, c) - 0.5) / t).rho);
    volume += v;
  }
  return error / volume;
}

}  // namespace

TEST_CASE("Sod's shock tube: second order beats first order and converges", "[mgfv][validation][sod]") {
  const bool tets = GENERATE(false, true);
  CAPTURE(tets);
  const double first = sod_l1(tets, 100, false);
  const double second = sod_l1(tets, 100, true);
  const double second_fine = sod_l1(tets, 200, true);
  CAPTURE(first, second, second_fine);
  CHECK(second < 0.6 * first);
  CHECK(second_fine <= 0.65 * second);
}
