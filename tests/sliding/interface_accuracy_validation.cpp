// What a sliding interface costs in accuracy: Sod's problem with its waves crossing a
// rotating cylinder interface, against the same problem on the same cells merged into one
// conforming mesh without the interface; and a sphere body in a rotating sphere domain, whose force must not depend
// on how fast the domain turns (its slip wall turns with it, which inviscid flow cannot feel).
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <map>
#include <numbers>

#include "mgfv/dual_time.hpp"
#include "mgfv/exact_riemann.hpp"
#include "mgfv/mesh_generators.hpp"
#include "mgfv/star_meshes.hpp"
#include "nested_domains.hpp"
#include "sliding/tree_flow.hpp"

namespace {

const evtol::mgfv::Primitive sod_left{1.0, Eigen::Vector3d::Zero(), 1.0};
const evtol::mgfv::Primitive sod_right{0.125, Eigen::Vector3d::Zero(), 0.1};
constexpr double sod_time = 0.2, sod_dt = 0.01;

evtol::mgfv::DualTimeSettings sod_inner() {
  evtol::mgfv::DualTimeSettings inner;
  inner.cfl = 3.0;
  inner.max_iterations = 40;
  inner.relative_drop = 1e-4;
  return inner;
}

// Volume-weighted L1 density error against the exact solution at sod_time.
double sod_error(const evtol::mgfv::States& q, const evtol::mgfv::StepGeometry& g, const evtol::mgfv::IdealGas& gas) {
  const evtol::mgfv::ExactRiemann exact({sod_left.rho, 0.0, sod_left.p}, {sod_right.rho, 0.0, sod_right.p}, gas.gamma);
  double error = 0.0, volume = 0.0;
  for (Eigen::Index c = 0; c < q.cols(); ++c) {
    error += g.volume_new[c] * std::abs(q(0, c) - exact.sample((g.cell_centre(0, c) - 0.5) / sod_time).rho);
    volume += g.volume_new[c];
  }
  return error / volume;
}

evtol::mgfv::States sod_initial(const evtol::mgfv::IdealGas& gas, const Eigen::Matrix3Xd& centres) {
  evtol::mgfv::States q(5, centres.cols());
  for (Eigen::Index c = 0; c < q.cols(); ++c) q.col(c) = gas.conserved(centres(0, c) < 0.5 ? sod_left : sod_right);
  return q;
}

// The unit cube holding a cylinder along x (x in [0.25, 0.75], radius 0.3); the diaphragm at
// x = 0.5 lies inside it, so the shock leaves it through one cap and the rarefaction reaches
// the other. Without the equal-angle warp, the cylinder's own surface nodes are those of the
// hole in the cube (the cylinder's local x, y, z are the world's y, z, x), so the pair can
// also be merged into one conforming mesh: the same cells without an interface.
const Eigen::Vector3d sod_centre(0.5, 0.5, 0.5);
const Eigen::Vector3d sod_axis = Eigen::Vector3d::UnitX();

struct SodMeshes {
  evtol::mgfv::Mesh cube, cylinder;
};

SodMeshes sod_meshes() {
  const evtol::mgfv::StarShape cube = evtol::mgfv::star_box(sod_centre, Eigen::Vector3d::Constant(0.5));
  const evtol::mgfv::StarShape cylinder = evtol::mgfv::star_cylinder(sod_centre, sod_axis, 0.3, 0.25);
  return {evtol::mgfv::star_shell(cylinder, cube, {{16, 8, 8}, 5, 1.0, false}, "interface_cylinder", nested::six("wall")),
          evtol::mgfv::star_ball(cylinder, {{8, 8, 16}, 3, 1.0, false}, "interface_parent")};
}

// The cube's and the cylinder's cells in one mesh, the shared surface nodes merged.
evtol::mgfv::Mesh merged(const SodMeshes& m) {
  evtol::mgfv::Mesh out;
  for (evtol::mgfv::Index n = 0; n < m.cube.num_nodes(); ++n) out.add_node(m.cube.nodes()[n]);
  const auto key = [](const Eigen::Vector3d& p) {
    return std::array<long long, 3>{std::llround(p.x() * 1e9), std::llround(p.y() * 1e9), std::llround(p.z() * 1e9)};
  };
  std::map<std::array<long long, 3>, evtol::mgfv::Index> hole;
  const evtol::mgfv::Index tag = m.cube.find_tag("interface_cylinder");
  for (evtol::mgfv::Index f = m.cube.tag_faces_begin(tag); f < m.cube.tag_faces_end(tag); ++f) {
    for (const evtol::mgfv::Index n : m.cube.face_nodes(f)) hole[key(m.cube.nodes()[n])] = n;
  }
  std::vector<evtol::mgfv::Index> map(static_cast<std::size_t>(m.cylinder.num_nodes()));
  for (evtol::mgfv::Index n = 0; n < m.cylinder.num_nodes(); ++n) {
    const auto it = hole.find(key(m.cylinder.nodes()[n]));
    map[n] = it != hole.end() ? it->second : out.add_node(m.cylinder.nodes()[n]);
  }
  for (evtol::mgfv::Index c = 0; c < m.cube.num_cells(); ++c) out.add_cell(m.cube.cell_type(c), m.cube.cell_nodes(c));
  for (evtol::mgfv::Index c = 0; c < m.cylinder.num_cells(); ++c) {
    std::vector<evtol::mgfv::Index> nodes;
    for (const evtol::mgfv::Index n : m.cylinder.cell_nodes(c)) nodes.push_back(map[n]);
    out.add_cell(m.cylinder.cell_type(c), nodes);
  }
  evtol::mgfv::tag_boundary_faces(out, [](const Eigen::Vector3d&, const Eigen::Vector3d&) { return std::string("wall"); });
  return out;
}

double sod_across_cylinder(double rate, double sliver_fraction = 0.0) {
  const evtol::mgfv::IdealGas gas{};
  SodMeshes m = sod_meshes();
  evtol::sliding::DomainTree tree;
  tree.add_root("box", std::move(m.cube));
  tree.add_child("cylinder", std::move(m.cylinder), 0, evtol::sliding::DomainShape::cylinder, sod_centre, sod_axis,
                 "interface_parent", "interface_cylinder");
  evtol::sliding::TreeConditions bcs(2);
  bcs[0]["wall"] = {evtol::mgfv::BoundaryKind::slip_wall, {}};
  evtol::sliding::TreeFlow flow(std::move(tree), bcs, {}, evtol::sliding::InterfaceSettings{sliver_fraction});
  const auto at = [&](double t) {
    return evtol::sliding::RelativeMotions{evtol::sliding::RigidMotion{}, evtol::sliding::rotation_about(sod_centre, sod_axis, rate * t)};
  };
  flow.begin_step(at(0.0), at(0.0), sod_dt, evtol::mgfv::States::Ones(5, flow.grid().topology.cells));
  evtol::mgfv::States q = sod_initial(gas, flow.op().geometry().cell_centre);
  const int steps = static_cast<int>(std::lround(sod_time / sod_dt));
  for (int s = 0; s < steps; ++s) {
    flow.begin_step(at(s * sod_dt), at((s + 1) * sod_dt), sod_dt, q);
    (void)evtol::mgfv::solve_step(flow.op(), q, sod_inner());
  }
  return sod_error(q, flow.op().geometry(), gas);
}

double sod_without_interface() {
  const evtol::mgfv::IdealGas gas{};
  const evtol::mgfv::Mesh mesh = merged(sod_meshes());
  const SodMeshes parts = sod_meshes();
  REQUIRE(mesh.num_nodes() < parts.cube.num_nodes() + parts.cylinder.num_nodes());
  REQUIRE(mesh.num_boundary_faces() == parts.cube.num_boundary_faces() -
                                           (parts.cube.tag_faces_end(parts.cube.find_tag("interface_cylinder")) -
                                            parts.cube.tag_faces_begin(parts.cube.find_tag("interface_cylinder"))));
  std::vector<evtol::mgfv::BoundaryCondition> bcs(1, {evtol::mgfv::BoundaryKind::slip_wall, {}});
  evtol::mgfv::EulerOperator op(evtol::mgfv::solver_topology(mesh), bcs, {});
  const Eigen::Matrix3Xd x = evtol::mgfv::node_positions(mesh.nodes());
  op.begin_step(x, x, sod_dt, evtol::mgfv::States::Ones(5, mesh.num_cells()));
  evtol::mgfv::States q = sod_initial(gas, op.geometry().cell_centre);
  const int steps = static_cast<int>(std::lround(sod_time / sod_dt));
  for (int s = 0; s < steps; ++s) {
    op.begin_step(x, x, sod_dt, q);
    (void)evtol::mgfv::solve_step(op, q, sod_inner());
  }
  return sod_error(q, op.geometry(), gas);
}

}  // namespace

TEST_CASE("Sod across a rotating cylinder interface is as accurate as without the interface",
          "[sliding][validation][sod]") {
  const double turning = sod_across_cylinder(2.0 * std::numbers::pi);  // a full turn per unit time
  const double still = sod_across_cylinder(0.0);
  // The slivers merged (InterfaceSettings): fewer sub-faces, the same accuracy.
  const double merged = sod_across_cylinder(2.0 * std::numbers::pi, 0.03);
  const double reference = sod_without_interface();
  INFO("L1 density error: turning " << turning << ", still " << still << ", turning with slivers merged " << merged
                                    << ", no interface " << reference);
  CHECK(turning <= 1.1 * reference);
  CHECK(still <= 1.1 * reference);
  CHECK(merged <= 1.1 * reference);
}

namespace {

// A sphere body of radius 0.4 at the centre of a sphere domain of radius 1 in a box [-2, 2]^3,
// in a Mach 0.3 flow along x started impulsively; the force on the body after `steps` steps,
// the domain turning at `rate` about a tilted axis. Inviscid drag is numerical here, and a
// turning grid meets the flow at other angles and speeds than a still one, so the bound is
// on the dynamic pressure (the 1% of q pi R^2); the meshes are fine enough for that.
Eigen::Vector3d body_force(double rate, int steps) {
  const evtol::mgfv::IdealGas gas{};
  const Eigen::Vector3d o = Eigen::Vector3d::Zero();
  const Eigen::Vector3d axis = Eigen::Vector3d(0.2, 1.0, 0.6).normalized();
  const evtol::mgfv::StarShape box = evtol::mgfv::star_box(o, Eigen::Vector3d::Constant(2.0));
  const evtol::mgfv::StarShape domain = evtol::mgfv::star_sphere(o, 1.0), body = evtol::mgfv::star_sphere(o, 0.4);
  evtol::sliding::DomainTree tree;
  tree.add_root("box", evtol::mgfv::star_shell(domain, box, {{12, 12, 12}, 5, 1.1}, "interface_domain", nested::six("far")));
  tree.add_child("domain", evtol::mgfv::star_shell(body, domain, {{12, 12, 12}, 6, 1.15}, "body", nested::six("interface_parent")),
                 0, evtol::sliding::DomainShape::sphere, o, axis, "interface_parent", "interface_domain");
  const evtol::mgfv::Primitive far{1.0, Eigen::Vector3d(0.3, 0.0, 0.0), 1.0 / gas.gamma};
  evtol::sliding::TreeConditions bcs(2);
  bcs[0]["far"] = {evtol::mgfv::BoundaryKind::far_field, far};
  bcs[1]["body"] = {evtol::mgfv::BoundaryKind::slip_wall, {}};
  evtol::sliding::TreeFlow flow(std::move(tree), bcs, {});
  const auto at = [&](double t) { return evtol::sliding::RelativeMotions{evtol::sliding::RigidMotion{}, evtol::sliding::rotation_about(o, axis, rate * t)}; };
  const double dt = 0.05;
  evtol::mgfv::States q(5, flow.grid().topology.cells);
  q.colwise() = gas.conserved(far);
  evtol::mgfv::DualTimeSettings inner;
  inner.max_iterations = 30;
  inner.relative_drop = 1e-3;
  for (int s = 0; s < steps; ++s) {
    flow.begin_step(at(s * dt), at((s + 1) * dt), dt, q);
    (void)evtol::mgfv::solve_step(flow.op(), q, inner);
  }
  evtol::mgfv::States r;
  flow.op().residual(q, r);  // the fluxes of the final state, which wall_loads sums
  return flow.op().wall_loads(flow.grid().global_tag(1, "body"), o).force;
}

}  // namespace

TEST_CASE("the force on a body does not depend on how fast its sphere domain turns", "[sliding][validation]") {
  const int steps = 60;
  const Eigen::Vector3d still = body_force(0.0, steps);
  const Eigen::Vector3d turning = body_force(0.3, steps);  // the domain's rim moves as fast as the flow
  const double dynamic_pressure = 0.5 * 1.0 * 0.3 * 0.3;
  const double scale = dynamic_pressure * std::numbers::pi * 0.4 * 0.4;
  INFO("force still " << still.transpose() << ", turning " << turning.transpose() << ", q pi R^2 = " << scale);
  CHECK((turning - still).norm() <= 0.01 * scale);
}
