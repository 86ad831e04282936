// A flow on a mesh with libmgfv alone: a pressure pulse in a closed box of jittered tetrahedra,
// ten implicit steps, and the totals. Still walls keep the mass and the energy in the box: they
// change only by what the inner loop leaves unconverged, sum over cells of V R, at most
// sqrt(sum V^2) sqrt(5 N) times the RMS residual per step. Exits 1 if they change by more.
#include <cmath>
#include <cstdio>

#include "mgfv/dual_time.hpp"
#include "mgfv/euler_operator.hpp"
#include "mgfv/mesh_generators.hpp"
#include "mgfv/step_geometry.hpp"

int main() {
  // 12 x 12 x 12 cubes of six tetrahedra, nodes moved by up to 20 % of a cell: 10 368 cells.
  evtol::mgfv::Mesh mesh = evtol::mgfv::box_tetrahedra(12, 12, 12);
  evtol::mgfv::jitter(mesh, 0.2, 7);
  const evtol::mgfv::SolverTopology topo = evtol::mgfv::solver_topology(mesh);
  const Eigen::Matrix3Xd x = evtol::mgfv::node_positions(mesh.nodes());  // the grid stands still
  const std::vector<evtol::mgfv::BoundaryCondition> walls(mesh.num_tags(), {evtol::mgfv::BoundaryKind::slip_wall, {}});
  evtol::mgfv::EulerOperator op(topo, walls, evtol::mgfv::OperatorSettings{});

  // Still air (rho = 1, p = 1/gamma: the speed of sound is 1) with a pulse of 20 % in pressure.
  const evtol::mgfv::IdealGas gas;
  const Eigen::Matrix3Xd centre = evtol::mgfv::step_geometry(topo, x, x).cell_centre;
  evtol::mgfv::States q(5, topo.cells);
  for (Eigen::Index c = 0; c < q.cols(); ++c) {
    const double r2 = (centre.col(c) - Eigen::Vector3d::Constant(0.5)).squaredNorm();
    q.col(c) = gas.conserved({1.0, Eigen::Vector3d::Zero(), (1.0 + 0.2 * std::exp(-r2 / 0.01)) / gas.gamma});
  }
  const auto& volume = op.geometry().volume_new;
  const auto totals = [&] {
    return Eigen::Matrix<double, 5, 1>(q * Eigen::Map<const Eigen::VectorXd>(volume.data(), q.cols()));
  };

  evtol::mgfv::DualTimeSettings inner;
  inner.scheme = evtol::mgfv::InnerScheme::lu_sgs;
  inner.cfl = 1000.0;
  inner.relative_drop = 1e-8;
  inner.max_iterations = 60;
  const double dt = 0.02;  // the pulse crosses a cell in about four steps
  op.begin_step(x, x, dt, q);
  const Eigen::Matrix<double, 5, 1> start = totals();
  double bound = 1e-13;  // round-off of the sums
  for (int step = 0; step < 10; ++step) {
    op.begin_step(x, x, dt, q);
    const evtol::mgfv::InnerReport r = evtol::mgfv::solve_step(op, q, inner);
    bound += Eigen::Map<const Eigen::VectorXd>(volume.data(), q.cols()).norm() * std::sqrt(5.0 * q.cols()) *
             r.final_residual;
    std::printf("step %2d: %2d iterations, residual %.2e -> %.2e\n", step + 1, r.iterations, r.first_residual,
                r.final_residual);
  }
  const Eigen::Matrix<double, 5, 1> change = totals() - start;
  std::printf("totals at the start: mass %.15f, energy %.15f\n", start[0], start[4]);
  std::printf("change after 10 steps: mass %.1e, momentum (%.1e, %.1e, %.1e), energy %.1e\n", change[0], change[1],
              change[2], change[3], change[4]);
  std::printf("allowed by the residuals left: %.1e\n", bound);
  return std::abs(change[0]) <= bound && std::abs(change[4]) <= bound ? 0 : 1;
}
