// A sliding-domain tree with libsliding: a box (the root, far field on its six sides) holding a
// cylinder domain that turns about its own axis, 6 degrees per step. The two sides of the
// interface are meshed apart, so their faces do not match; the interface intersects them into
// sub-faces whose 4-D normals close exactly on both sides. Then a uniform flow at Mach 0.3 stays
// uniform to round-off while the cylinder turns. Exits 1 if it leaves uniform by more.
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "mgfv/dual_time.hpp"
#include "mgfv/star_meshes.hpp"
#include "sliding/domain_tree.hpp"
#include "sliding/rigid_motion.hpp"
#include "sliding/tree_flow.hpp"

namespace {

const Eigen::Vector3d centre = Eigen::Vector3d::Zero();
const Eigen::Vector3d axis = Eigen::Vector3d::UnitY();  // star_shell: a cylinder in a box shares its axes

evtol::sliding::DomainTree box_with_cylinder() {
  const evtol::mgfv::StarShape box = evtol::mgfv::star_box(centre, Eigen::Vector3d::Ones());
  const evtol::mgfv::StarShape cylinder = evtol::mgfv::star_cylinder(centre, axis, 0.5, 0.3);
  const std::array<std::string, 6> far_field = {"far", "far", "far", "far", "far", "far"};
  evtol::sliding::DomainTree tree;
  // The box's hole and the cylinder's surface at different resolutions: no face matches.
  tree.add_root("box", evtol::mgfv::star_shell(cylinder, box, {{10, 10, 8}, 4, 1.0}, "hole", far_field));
  tree.add_child("cylinder", evtol::mgfv::star_ball(cylinder, {{7, 7, 5}, 3, 1.0}, "surface"), 0,
                 evtol::sliding::DomainShape::cylinder, centre, axis, "surface", "hole");
  return tree;
}

// The root stands still; the cylinder has turned by `angle` about its axis.
evtol::sliding::RelativeMotions turned(double angle) {
  return {evtol::sliding::translation(Eigen::Vector3d::Zero()), evtol::sliding::rotation_about(centre, axis, angle)};
}

}  // namespace

int main() {
  const evtol::mgfv::IdealGas gas;
  const evtol::mgfv::Primitive wind{1.0, Eigen::Vector3d(0.3, 0.0, 0.1), 1.0 / gas.gamma};  // |u| / c = 0.32
  evtol::sliding::TreeConditions conditions(2);
  conditions[0]["far"] = evtol::mgfv::BoundaryCondition{evtol::mgfv::BoundaryKind::far_field, wind};
  evtol::sliding::TreeFlow flow(box_with_cylinder(), conditions, evtol::mgfv::OperatorSettings{});
  const Eigen::Index cells = flow.grid().topology.cells;
  std::printf("%d domains, %ld cells\n", flow.tree().size(), static_cast<long>(cells));

  evtol::mgfv::States q(5, cells);
  q.colwise() = gas.conserved(wind);
  const evtol::mgfv::States q_wind = q;
  evtol::mgfv::DualTimeSettings inner;  // a few Runge-Kutta iterations; a uniform flow gives R = 0 anyway
  inner.max_iterations = 3;
  inner.relative_drop = 0.0;
  inner.absolute_floor = 0.0;
  const double dt = 0.05, step_angle = 6.0 * std::numbers::pi / 180.0;
  double worst = 0.0;
  for (int step = 0; step < 10; ++step) {
    flow.begin_step(turned(step * step_angle), turned((step + 1) * step_angle), dt, q);
    (void)evtol::mgfv::solve_step(flow.op(), q, inner);
    std::size_t sub_faces = 0;
    for (const evtol::sliding::InterfaceReport& r : flow.reports()) sub_faces += static_cast<std::size_t>(r.sub_faces);
    worst = std::max(worst, (q - q_wind).cwiseAbs().maxCoeff());
    std::printf("step %2d: turned %5.1f deg, %zu sub-faces, largest departure from the wind %.1e\n", step + 1,
                (step + 1) * 6.0, sub_faces, (q - q_wind).cwiseAbs().maxCoeff());
  }
  return worst < 1e-12 ? 0 : 1;
}
