// The flow solver on a tree of sliding domains, by the identities the interfaces must keep:
// a uniform flow stays uniform to round-off while every domain moves, and in a closed box the
// totals change only by the remaining inner residuals (the two sides of every interface share
// their fluxes), so that with the inner loop driven to round-off they stay constant.
#include <catch2/catch.hpp>

#include <omp.h>

#include <cmath>
#include <numbers>

#include "mgfv/dual_time.hpp"
#include "mgfv/star_meshes.hpp"
#include "nested_domains.hpp"
#include "sliding/tree_flow.hpp"

namespace {

constexpr double degree = std::numbers::pi / 180.0;

evtol::sliding::TreeConditions conditions(evtol::mgfv::BoundaryKind wall_kind, const evtol::mgfv::Primitive& far) {
  evtol::sliding::TreeConditions c(3);
  c[0]["wall"] = evtol::mgfv::BoundaryCondition{wall_kind, far};
  return c;
}

evtol::mgfv::States uniform(const evtol::mgfv::IdealGas& gas, const evtol::mgfv::Primitive& w, Eigen::Index cells) {
  evtol::mgfv::States q(5, cells);
  q.colwise() = gas.conserved(w);
  return q;
}

}  // namespace

TEST_CASE("the interfaces couple to the same coupling faces, bit for bit, on one thread and on two",
          "[sliding][validation]") {
  const evtol::mgfv::Primitive still{1.0, Eigen::Vector3d::Zero(), 1.0 / evtol::mgfv::IdealGas{}.gamma};
  const auto coupled = [&](int threads) {
    const int before = omp_get_max_threads();
    omp_set_num_threads(threads);
    evtol::sliding::TreeFlow flow(nested::three_levels(), conditions(evtol::mgfv::BoundaryKind::far_field, still), {});
    const evtol::mgfv::States q = uniform(evtol::mgfv::IdealGas{}, still, flow.grid().topology.cells);
    const double dt = 0.05;
    std::vector<double> faces;
    for (int step = 0; step < 3; ++step) {
      flow.begin_step(nested::motions(step * dt, Eigen::Vector3d(0.05, 0.02, -0.03), 0.4, 2.0 * degree / dt),
                      nested::motions((step + 1) * dt, Eigen::Vector3d(0.05, 0.02, -0.03), 0.4, 2.0 * degree / dt), dt, q);
      const auto& g = flow.op().geometry();
      for (std::int32_t f = flow.op().own_faces(); f < flow.op().topology().faces(); ++f) {
        faces.insert(faces.end(), {static_cast<double>(flow.op().topology().owner[f]),
                                   static_cast<double>(flow.op().topology().neighbour[f]), g.mean_area(0, f),
                                   g.mean_area(1, f), g.mean_area(2, f), g.swept[f], g.face_centre(0, f)});
      }
    }
    omp_set_num_threads(before);
    return faces;
  };
  const std::vector<double> one = coupled(1), two = coupled(2);
  REQUIRE(!one.empty());
  CHECK(one == two);  // exact comparison on purpose: the result must not depend on the threads
}

TEST_CASE("a uniform flow stays uniform while every domain of the tree moves", "[sliding][validation]") {
  // Every overlapping pair a sub-face, or the slivers merged into their neighbours (the closure
  // still makes every face's sub-faces add up to its 4-D normal).
  const double sliver_fraction = GENERATE(0.0, 0.03);
  const evtol::mgfv::IdealGas gas{};
  const Eigen::Vector3d direction = Eigen::Vector3d(1.0, 0.5, -0.7).normalized();
  const evtol::mgfv::Primitive far{1.0, 0.3 * direction, 1.0 / gas.gamma};  // Mach 0.3
  evtol::sliding::TreeFlow flow(nested::three_levels(), conditions(evtol::mgfv::BoundaryKind::far_field, far), {},
                         evtol::sliding::InterfaceSettings{sliver_fraction});
  const double dt = 0.05;
  const Eigen::Vector3d grid_velocity(0.05, 0.02, -0.03);
  const double sphere_rate = 0.4, cylinder_rate = 2.0 * degree / dt;  // the cylinder: 2 degrees per step
  const evtol::mgfv::States q_inf = uniform(gas, far, flow.grid().topology.cells);
  evtol::mgfv::States q = q_inf;
  evtol::mgfv::DualTimeSettings inner;
  inner.max_iterations = 3;  // stages run whatever the residual: no shortcut at round-off
  inner.relative_drop = 0.0;
  inner.absolute_floor = 0.0;
  double worst = 0.0, worst_closure = 0.0;
  std::int32_t merged = 0;
  for (int step = 0; step < 200; ++step) {
    flow.begin_step(nested::motions(step * dt, grid_velocity, sphere_rate, cylinder_rate),
                    nested::motions((step + 1) * dt, grid_velocity, sphere_rate, cylinder_rate), dt, q);
    (void)evtol::mgfv::solve_step(flow.op(), q, inner);
    worst = std::max(worst, (q - q_inf).cwiseAbs().maxCoeff());
    for (const auto& r : flow.reports()) {
      worst_closure = std::max({worst_closure, r.after_a.area, r.after_b.area, r.after_a.swept, r.after_b.swept});
      merged += r.merged_slivers;
    }
  }
  INFO("sliver fraction " << sliver_fraction << " (" << merged << " pairs merged): max |q - q_inf| = " << worst
                          << ", worst closure after the correction " << worst_closure);
  CHECK(worst <= 1e-12);
  CHECK(worst_closure <= 1e-12);
  CHECK((merged > 0) == (sliver_fraction > 0.0));
}

TEST_CASE("a uniform flow stays uniform where lattice lines split an interface into groups that only touch",
          "[sliding][validation]") {
  // A cylinder along x in a cube, both sides' nodes on the circle of the cylinder's middle
  // plane, which the turn about the axis keeps in that plane: no face crosses it, and the
  // overlaps fall into two halves joined only by bridges (sliding_interface.cpp).
  const evtol::mgfv::IdealGas gas{};
  const Eigen::Vector3d centre(0.5, 0.5, 0.5), axis = Eigen::Vector3d::UnitX();
  const evtol::mgfv::StarShape cube = evtol::mgfv::star_box(centre, Eigen::Vector3d::Constant(0.5));
  const evtol::mgfv::StarShape cylinder = evtol::mgfv::star_cylinder(centre, axis, 0.3, 0.25);
  evtol::sliding::DomainTree tree;
  tree.add_root("box", evtol::mgfv::star_shell(cylinder, cube, {{8, 6, 6}, 3, 1.0}, "interface_cylinder", nested::six("wall")));
  tree.add_child("cylinder", evtol::mgfv::star_ball(cylinder, {{6, 6, 6}, 2, 1.0}, "interface_parent"), 0,
                 evtol::sliding::DomainShape::cylinder, centre, axis, "interface_parent", "interface_cylinder");
  const evtol::mgfv::Primitive far{1.0, Eigen::Vector3d(0.2, -0.15, 0.1), 1.0 / gas.gamma};
  evtol::sliding::TreeConditions bcs(2);
  bcs[0]["wall"] = {evtol::mgfv::BoundaryKind::far_field, far};
  evtol::sliding::TreeFlow flow(std::move(tree), bcs, {});
  const double dt = 0.01;
  const auto at = [&](int step) {
    return evtol::sliding::RelativeMotions{evtol::sliding::translation(step * dt * Eigen::Vector3d(0.1, 0.0, 0.05)),
                                    evtol::sliding::rotation_about(centre, axis, 2.0 * std::numbers::pi * step * dt)};
  };
  const evtol::mgfv::States q_inf = uniform(gas, far, flow.grid().topology.cells);
  evtol::mgfv::States q = q_inf;
  evtol::mgfv::DualTimeSettings inner;
  inner.max_iterations = 2;
  inner.relative_drop = 0.0;
  inner.absolute_floor = 0.0;
  double worst = 0.0, worst_closure = 0.0;
  int bridges = 0;
  for (int step = 0; step < 50; ++step) {
    flow.begin_step(at(step), at(step + 1), dt, q);
    (void)evtol::mgfv::solve_step(flow.op(), q, inner);
    worst = std::max(worst, (q - q_inf).cwiseAbs().maxCoeff());
    const auto& r = flow.reports().front();
    worst_closure = std::max({worst_closure, r.after_a.area, r.after_b.area, r.after_a.swept, r.after_b.swept});
    bridges = std::max(bridges, r.bridges);
  }
  INFO("max |q - q_inf| = " << worst << ", worst closure " << worst_closure << ", bridges " << bridges);
  CHECK(bridges > 0);
  CHECK(worst <= 1e-12);
  CHECK(worst_closure <= 1e-12);
}

namespace {

struct Totals {
  double mass = 0.0, energy = 0.0;
};

Totals totals(const std::vector<double>& volume, const evtol::mgfv::States& q) {
  Totals t;
  for (Eigen::Index c = 0; c < q.cols(); ++c) {
    t.mass += volume[c] * q(0, c);
    t.energy += volume[c] * q(4, c);
  }
  return t;
}

// A closed slip-wall box with the sphere and cylinder turning inside and a pressure pulse
// off the centre, so that its waves cross both interfaces. Returns the worst relative
// mismatch per step between the totals' change and the summed remaining residuals, and the
// relative change of the totals over the run.
struct BoxRun {
  double identity_mass = 0.0, identity_energy = 0.0;
  double change_mass = 0.0, change_energy = 0.0;
};

BoxRun closed_box(const evtol::mgfv::DualTimeSettings& inner, int steps, double sliver_fraction = 0.0) {
  const evtol::mgfv::IdealGas gas{};
  evtol::sliding::TreeFlow flow(nested::three_levels(), conditions(evtol::mgfv::BoundaryKind::slip_wall, {}), {},
                         evtol::sliding::InterfaceSettings{sliver_fraction});
  const double dt = 0.05, sphere_rate = 0.5, cylinder_rate = 2.0 * degree / dt;
  const Eigen::Vector3d still = Eigen::Vector3d::Zero();
  flow.begin_step(nested::motions(0.0, still, sphere_rate, cylinder_rate),
                  nested::motions(dt, still, sphere_rate, cylinder_rate), dt,
                  uniform(gas, evtol::mgfv::still_air(gas), flow.grid().topology.cells));
  evtol::mgfv::States q(5, flow.grid().topology.cells);
  for (Eigen::Index c = 0; c < q.cols(); ++c) {
    const Eigen::Vector3d x = flow.op().geometry().cell_centre.col(c);
    const double bump = std::exp(-(x - Eigen::Vector3d(0.35, 0.2, -0.1)).squaredNorm() / 0.05);
    q.col(c) = gas.conserved({1.0 + 0.3 * bump, Eigen::Vector3d::Zero(), (1.0 + 0.5 * bump) / gas.gamma});
  }
  BoxRun run;
  Totals first{}, last{};
  for (int step = 0; step < steps; ++step) {
    flow.begin_step(nested::motions(step * dt, still, sphere_rate, cylinder_rate),
                    nested::motions((step + 1) * dt, still, sphere_rate, cylinder_rate), dt, q);
    const evtol::mgfv::States q0 = q;
    (void)evtol::mgfv::solve_step(flow.op(), q, inner);
    evtol::mgfv::States r;
    flow.op().residual(q, r);
    const auto& g = flow.op().geometry();
    const Totals before = totals(g.volume_old, q0), after = totals(g.volume_new, q);
    evtol::mgfv::States vr = r;
    for (Eigen::Index c = 0; c < r.cols(); ++c) vr.col(c) *= g.volume_new[c];
    const Eigen::VectorXd remaining = vr.rowwise().sum();
    run.identity_mass = std::max(run.identity_mass, std::abs(after.mass - before.mass - remaining[0]) / after.mass);
    run.identity_energy =
        std::max(run.identity_energy, std::abs(after.energy - before.energy - remaining[4]) / after.energy);
    if (step == 0) first = before;
    last = after;
  }
  run.change_mass = std::abs(last.mass - first.mass) / first.mass;
  run.change_energy = std::abs(last.energy - first.energy) / first.energy;
  return run;
}

}  // namespace

TEST_CASE("in a closed box with turning domains the totals change only by the remaining residuals",
          "[sliding][validation]") {
  evtol::mgfv::DualTimeSettings inner;
  inner.max_iterations = 5;  // deliberately unconverged: the identity must hold anyway
  const double sliver_fraction = GENERATE(0.0, 0.03);  // with the slivers merged too
  const BoxRun run = closed_box(inner, 200, sliver_fraction);
  INFO("sliver fraction " << sliver_fraction << "; identity: mass " << run.identity_mass << ", energy " << run.identity_energy << "; change: mass "
                         << run.change_mass << ", energy " << run.change_energy);
  CHECK(run.identity_mass <= 1e-12);
  CHECK(run.identity_energy <= 1e-12);
  // Unconverged, the totals do drift: the identity is what holds them.
  CHECK(run.change_mass > 1e-10);
}

TEST_CASE("with the inner loop driven to round-off the totals of the closed box stay constant",
          "[sliding][validation]") {
  evtol::mgfv::DualTimeSettings inner;
  inner.max_iterations = 400;
  inner.relative_drop = 0.0;
  inner.absolute_floor = 1e-15;
  inner.cfl = 5.0;
  const BoxRun run = closed_box(inner, 200);
  INFO("change: mass " << run.change_mass << ", energy " << run.change_energy);
  CHECK(run.change_mass <= 1e-12);
  CHECK(run.change_energy <= 1e-12);
}
