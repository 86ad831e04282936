// A closed box of slip walls holding a smooth random flow, 100 steps. Every interior face flux is
// added to one cell and taken from the other, and a slip wall lets no mass through, so
//   sum_c (V^{n+1} q^{n+1} - V^n q^n) = sum_c V^{n+1} R_c - sum_{boundary faces} H_f,
// R the residual left by the inner loop and H_f = dt |S̄| F̂ the boundary fluxes (the
// operator's residual, euler_operator.hpp, times V^{n+1}). On a fixed box the wall fluxes
// carry no mass and no energy (the wall does not move), so the change of total mass and energy
// equals sum V R to round-off, whether or not the inner loop converged (a); with the inner loop
// driven to round-off the totals themselves stay put (b). When the box moves rigidly (c) the
// walls still let no mass through, but they do work on the gas: the energy component of the
// wall fluxes, which the test evaluates face by face from the public geometry and Roe flux
// exactly as the operator does (first order, where the face state is the cell state). At both
// orders the energy identity is closed by the work that EulerOperator::wall_loads reports from
// the fluxes of the last residual.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include <Eigen/Geometry>

#include "mgfv/dual_time.hpp"
#include "mgfv/euler_operator.hpp"
#include "mgfv/mesh_generators.hpp"

namespace {

using evtol::mgfv::States;

// A smooth random state: each primitive variable the sum of three plane waves with random wave
// vectors (components in [-3, 3]) and phases. Raw mt19937 words, so the state is the same with
// every standard library.
States smooth_random_state(const evtol::mgfv::IdealGas& gas, const Eigen::Matrix3Xd& centres, std::uint32_t seed) {
  std::mt19937 rng(seed);
  const auto uniform = [&rng](double a, double b) { return a + (b - a) * (static_cast<double>(rng()) / 4294967296.0); };
  struct Wave {
    Eigen::Vector3d k;
    double phase;
  };
  std::vector<std::vector<Wave>> waves(5);
  for (auto& w : waves) {
    for (int m = 0; m < 3; ++m) {
      const Eigen::Vector3d k(uniform(-3.0, 3.0), uniform(-3.0, 3.0), uniform(-3.0, 3.0));
      w.push_back({k, uniform(0.0, 2.0 * M_PI)});
    }
  }
  const auto field = [&](int v, const Eigen::Vector3d& x) {
    double s = 0.0;
    for (const Wave& w : waves[static_cast<std::size_t>(v)]) s += std::sin(w.k.dot(x) + w.phase) / 3.0;
    return s;
  };
  States q(5, centres.cols());
  for (Eigen::Index c = 0; c < q.cols(); ++c) {
    const Eigen::Vector3d x = centres.col(c);
    const evtol::mgfv::Primitive w{1.0 + 0.2 * field(0, x), Eigen::Vector3d(0.2 * field(1, x), 0.2 * field(2, x), 0.2 * field(3, x)),
                            1.0 / gas.gamma + 0.15 * field(4, x)};
    q.col(c) = gas.conserved(w);
  }
  return q;
}

struct Totals {
  double mass = 0.0, energy = 0.0;
};

Totals totals(const States& q, const std::vector<double>& volume) {
  Totals t;
  for (Eigen::Index c = 0; c < q.cols(); ++c) {
    t.mass += volume[static_cast<std::size_t>(c)] * q(0, c);
    t.energy += volume[static_cast<std::size_t>(c)] * q(4, c);
  }
  return t;
}

// sum_c V^{n+1} R_c, mass and energy components.
Totals residual_totals(const States& r, const std::vector<double>& volume) { return totals(r, volume); }

std::vector<evtol::mgfv::BoundaryCondition> slip_walls() {
  return std::vector<evtol::mgfv::BoundaryCondition>(6, evtol::mgfv::BoundaryCondition{evtol::mgfv::BoundaryKind::slip_wall, {}});
}

// The boundary fluxes H_f = dt |S̄| F̂ summed over all slip-wall faces, mass and energy, at the
// half level of q, for a first-order operator: the operator's own boundary flux (the Roe flux
// against the state mirrored in the moving face), from its public geometry.
struct WallFlux {
  Totals sum;
  std::vector<Eigen::Vector3d> force = std::vector<Eigen::Vector3d>(6, Eigen::Vector3d::Zero());  // per tag, H_mom / dt
  double worst_energy_vs_momentum = 0.0;  // max_f |H_E - (H_mom . n) v_gn| / max_f |H_E|
  double largest_energy = 0.0;
  int hlle = 0;  // faces whose flux is HLLE's
};

WallFlux first_order_wall_fluxes(const evtol::mgfv::EulerOperator& op, const States& q) {
  const auto& topo = op.topology();
  const auto& g = op.geometry();
  const auto& settings = op.settings();
  const evtol::mgfv::IdealGas& gas = settings.gas;
  WallFlux out;
  double worst = 0.0;
  for (std::int32_t f = 0; f < topo.faces(); ++f) {
    if (topo.neighbour[f] >= 0) continue;
    const std::int32_t o = topo.owner[f];
    const Eigen::Vector3d s = g.mean_area.col(f);
    const double area = s.norm();
    if (area == 0.0) continue;
    const Eigen::Vector3d n = s / area;
    const double vgn = g.swept[static_cast<std::size_t>(f)] / (op.dt() * area);
    const evtol::mgfv::Primitive in = gas.primitive(0.5 * (op.old_state().col(o) + q.col(o)));
    evtol::mgfv::Primitive ghost = in;
    ghost.u = in.u - 2.0 * (in.u.dot(n) - vgn) * n;
    // Roe's flux, or HLLE where Roe's star states are not physical, as the operator decides.
    evtol::mgfv::FaceFlux choice = evtol::mgfv::FaceFlux::roe;
    const evtol::mgfv::Conserved h =
        (op.dt() * area) * evtol::mgfv::face_flux(gas, in, ghost, n, vgn, vgn * n, settings.roe, choice, true);
    out.hlle += choice == evtol::mgfv::FaceFlux::hlle ? 1 : 0;
    out.sum.mass += h[0];
    out.sum.energy += h[4];
    // The flux of a slip wall is pressure alone, [0, p* n, p* v_gn] (docs/method-notes.md §5): the
    // energy it carries is the wall's pressure force times its normal speed.
    out.force[static_cast<std::size_t>(topo.boundary_tag[f])] += h.segment<3>(1) / op.dt();
    worst = std::max(worst, std::abs(h[4] - h.segment<3>(1).dot(n) * vgn));
    out.largest_energy = std::max(out.largest_energy, std::abs(h[4]));
  }
  out.worst_energy_vs_momentum = out.largest_energy > 0.0 ? worst / out.largest_energy : 0.0;
  return out;
}

// The box [0, 1]^3 moved rigidly: translated at a constant velocity and turned about a tilted
// axis through its (moving) centre.
const Eigen::Vector3d box_velocity(0.3, -0.2, 0.1);
const Eigen::Vector3d spin_axis = Eigen::Vector3d(1.0, 2.0, -0.5).normalized();
constexpr double spin_rate = 1.5;

Eigen::Matrix3Xd rigidly_moved(const Eigen::Matrix3Xd& x0, double t) {
  const Eigen::Vector3d centre(0.5, 0.5, 0.5);
  const Eigen::Matrix3d rot = Eigen::AngleAxisd(spin_rate * t, spin_axis).toRotationMatrix();
  Eigen::Matrix3Xd x(3, x0.cols());
  for (Eigen::Index n = 0; n < x0.cols(); ++n) x.col(n) = centre + t * box_velocity + rot * (x0.col(n) - centre);
  return x;
}

}  // namespace

TEST_CASE("closed box, jittered tetrahedra: each step the totals change by sum V R alone",
          "[mgfv][validation][conservation]") {
  evtol::mgfv::Mesh mesh = evtol::mgfv::box_tetrahedra(5, 5, 5);
  evtol::mgfv::jitter(mesh, 0.2, 21);
  const evtol::mgfv::IdealGas gas{};
  evtol::mgfv::EulerOperator op(evtol::mgfv::solver_topology(mesh), slip_walls(), evtol::mgfv::OperatorSettings{});
  const Eigen::Matrix3Xd x = evtol::mgfv::node_positions(mesh.nodes());
  States q = smooth_random_state(gas, evtol::mgfv::step_geometry(op.topology(), x, x).cell_centre, 7);
  evtol::mgfv::DualTimeSettings inner;
  inner.max_iterations = 4;  // deliberately unconverged: the identity must hold anyway
  const double dt = 0.05;    // Courant number about 0.5 on the cubes of side 0.2
  double worst_mass = 0.0, worst_energy = 0.0, largest_mass_rv = 0.0, largest_energy_rv = 0.0;
  for (int step = 0; step < 100; ++step) {
    op.begin_step(x, x, dt, q);
    const States q0 = q;
    (void)evtol::mgfv::solve_step(op, q, inner);
    States r;
    op.residual(q, r);
    const auto& g = op.geometry();
    const Totals before = totals(q0, g.volume_old), after = totals(q, g.volume_new);
    const Totals rv = residual_totals(r, g.volume_new);
    worst_mass = std::max(worst_mass, std::abs(after.mass - before.mass - rv.mass) / after.mass);
    worst_energy = std::max(worst_energy, std::abs(after.energy - before.energy - rv.energy) / after.energy);
    largest_mass_rv = std::max(largest_mass_rv, std::abs(rv.mass) / after.mass);
    largest_energy_rv = std::max(largest_energy_rv, std::abs(rv.energy) / after.energy);
  }
  INFO("worst per-step residue: mass " << worst_mass << ", energy " << worst_energy);
  INFO("largest |sum V R| per step, relative: mass " << largest_mass_rv << ", energy " << largest_energy_rv);
  CHECK(worst_mass <= 1e-12);
  CHECK(worst_energy <= 1e-12);
  // The identity is not empty: the unconverged inner loop leaves a sum V R far above round-off.
  CHECK(largest_mass_rv > 1e-8);
  CHECK(largest_energy_rv > 1e-8);
}

TEST_CASE("closed box, inner loop to round-off: mass and energy stay constant",
          "[mgfv][validation][conservation]") {
  evtol::mgfv::Mesh mesh = evtol::mgfv::box_mixed(4, 3, 3);
  evtol::mgfv::jitter(mesh, 0.2, 22);
  const evtol::mgfv::IdealGas gas{};
  evtol::mgfv::EulerOperator op(evtol::mgfv::solver_topology(mesh), slip_walls(), evtol::mgfv::OperatorSettings{});
  const Eigen::Matrix3Xd x = evtol::mgfv::node_positions(mesh.nodes());
  const evtol::mgfv::StepGeometry g0 = evtol::mgfv::step_geometry(op.topology(), x, x);
  States q = smooth_random_state(gas, g0.cell_centre, 8);
  const Totals start = totals(q, g0.volume_new);
  evtol::mgfv::DualTimeSettings inner;
  inner.cfl = 2.0;
  inner.max_iterations = 400;
  inner.relative_drop = 0.0;
  inner.absolute_floor = 1e-15;
  const double dt = 0.08;  // Courant number about 0.5 on the cells of side 1/3 and 1/4
  double worst_mass = 0.0, worst_energy = 0.0, worst_final_residual = 0.0;
  int capped = 0;
  for (int step = 0; step < 100; ++step) {
    op.begin_step(x, x, dt, q);
    const evtol::mgfv::InnerReport rep = evtol::mgfv::solve_step(op, q, inner);
    if (rep.stop == evtol::mgfv::InnerStop::iteration_cap) ++capped;
    worst_final_residual = std::max(worst_final_residual, rep.final_residual);
    const Totals now = totals(q, op.geometry().volume_new);
    worst_mass = std::max(worst_mass, std::abs(now.mass - start.mass) / start.mass);
    worst_energy = std::max(worst_energy, std::abs(now.energy - start.energy) / start.energy);
  }
  INFO("largest drift from the start: mass " << worst_mass << ", energy " << worst_energy);
  INFO("largest final inner residual " << worst_final_residual << ", steps at the iteration cap " << capped);
  CHECK(worst_mass <= 1e-12);
  CHECK(worst_energy <= 1e-12);
}

TEST_CASE("closed box moving rigidly: mass by sum V R alone, energy also by the work of the walls",
          "[mgfv][validation][conservation]") {
  const bool second_order = GENERATE(false, true);
  CAPTURE(second_order);
  evtol::mgfv::Mesh mesh = evtol::mgfv::box_tetrahedra(4, 4, 4);
  evtol::mgfv::jitter(mesh, 0.2, 23);
  const evtol::mgfv::IdealGas gas{};
  evtol::mgfv::OperatorSettings settings;
  settings.second_order = second_order;
  evtol::mgfv::EulerOperator op(evtol::mgfv::solver_topology(mesh), slip_walls(), settings);
  const Eigen::Matrix3Xd x0 = evtol::mgfv::node_positions(mesh.nodes());
  States q = smooth_random_state(gas, evtol::mgfv::step_geometry(op.topology(), x0, x0).cell_centre, 9);
  evtol::mgfv::DualTimeSettings inner;
  inner.max_iterations = 4;  // unconverged on purpose, as above
  const double dt = 0.02;    // 100 steps: the box turns 3 rad and travels 0.75
  double worst_mass = 0.0, worst_energy = 0.0, largest_wall_mass = 0.0, worst_energy_vs_momentum = 0.0;
  double worst_loads_vs_flux = 0.0, last_loads_vs_flux = 0.0, worst_loads_work = 0.0;
  double work = 0.0, work_from_identity = 0.0, start_energy = 0.0;
  for (int step = 0; step < 100; ++step) {
    op.begin_step(rigidly_moved(x0, step * dt), rigidly_moved(x0, (step + 1) * dt), dt, q);
    const States q0 = q;
    (void)evtol::mgfv::solve_step(op, q, inner);
    States r;
    op.residual(q, r);
    const auto& g = op.geometry();
    const Totals before = totals(q0, g.volume_old), after = totals(q, g.volume_new);
    if (step == 0) start_energy = before.energy;
    const Totals rv = residual_totals(r, g.volume_new);
    worst_mass = std::max(worst_mass, std::abs(after.mass - before.mass - rv.mass) / after.mass);
    // What the residual identity leaves for the walls: the work they did on the gas this step.
    const double identity_work = after.energy - before.energy - rv.energy;
    work_from_identity += identity_work;
    // The work wall_loads reports (from the fluxes of that last residual) closes it, at either order.
    double loads_work = 0.0;
    for (int tag = 0; tag < 6; ++tag) loads_work += op.wall_loads(tag, Eigen::Vector3d::Zero()).work;
    worst_loads_work = std::max(worst_loads_work, std::abs(loads_work - identity_work) / after.energy);
    if (!second_order) {
      // The face state of a first-order operator is the cell's half-level state, so the wall
      // fluxes can be evaluated here exactly as the operator does: their energy is the work
      // of the walls, and the identity must close with it.
      const WallFlux wall = first_order_wall_fluxes(op, q);
      work += -wall.sum.energy;
      worst_energy = std::max(worst_energy, std::abs(identity_work + wall.sum.energy) / after.energy);
      largest_wall_mass = std::max(largest_wall_mass, std::abs(wall.sum.mass) / after.mass);
      worst_energy_vs_momentum = std::max(worst_energy_vs_momentum, wall.worst_energy_vs_momentum);
      // wall_loads reports the force of the same fluxes (the Riemann pressure p*).
      for (int tag = 0; tag < 6; ++tag) {
        const Eigen::Vector3d loads = op.wall_loads(tag, Eigen::Vector3d::Zero()).force;
        const Eigen::Vector3d& flux = wall.force[static_cast<std::size_t>(tag)];
        const double d = (loads - flux).norm() / flux.norm();
        worst_loads_vs_flux = std::max(worst_loads_vs_flux, d);
        if (step == 99) last_loads_vs_flux = std::max(last_loads_vs_flux, d);
      }
    }
  }
  INFO("worst per-step mass residue " << worst_mass);
  INFO("work of the walls over the run by the residual identity, relative to the energy: "
       << work_from_identity / start_energy);
  CHECK(worst_mass <= 1e-12);
  INFO("energy identity closed by the work of wall_loads, worst per-step residue " << worst_loads_work);
  CHECK(worst_loads_work <= 1e-12);
  if (!second_order) {
    INFO("... and by the energy of the wall fluxes: " << work / start_energy);
    INFO("worst per-step energy residue with the wall work " << worst_energy << "; wall mass flux at most "
                                                             << largest_wall_mass);
    INFO("wall energy flux against (momentum flux . n) v_gn, worst face: " << worst_energy_vs_momentum);
    INFO("force of a wall by wall_loads against that of its fluxes, worst relative difference: "
         << worst_loads_vs_flux << " (last step " << last_loads_vs_flux << ")");
    CHECK(worst_loads_vs_flux <= 1e-12);
    CHECK(worst_energy <= 1e-12);
    CHECK(worst_energy_vs_momentum <= 1e-12);
    CHECK(largest_wall_mass <= 1e-12);
    // The walls did work far above round-off: the check above is not empty.
    CHECK(std::abs(work) / start_energy > 1e-6);
  }
}
