// A downstream program using each evtol library through the installed package.
#include <cmath>
#include <cstdio>

#include "control/layout.hpp"
#include "control/propeller_law.hpp"
#include "mgfv/ideal_gas.hpp"
#include "mgfv/log.hpp"
#include "rigid/integrator.hpp"
#include "rigid/mass_properties.hpp"
#include "rigid/surface_shapes.hpp"
#include "sliding/rigid_motion.hpp"

int main() {
  evtol::mgfv::set_logger(nullptr);
  const evtol::mgfv::IdealGas gas{};
  const bool gas_ok = std::abs(gas.sound_speed(evtol::mgfv::still_air(gas)) - 1.0) < 1e-15;

  const evtol::rigid::Model box = evtol::rigid::model_from_surface(evtol::rigid::box(Eigen::Vector3d(4.0, 2.0, 4.0)), 400.0);
  const bool rigid_ok = std::abs(box.inertia()(1, 1) - 400.0 * 32.0 / 12.0) < 1e-9;
  const evtol::rigid::State moved = evtol::rigid::step(box, evtol::rigid::State{}, 0.01, evtol::rigid::Wrench::in_world(Eigen::Vector3d(400.0, 0, 0)));
  const bool step_ok = std::abs(moved.velocity.x() - 0.01) < 1e-15;

  const double w0 = evtol::control::hover_speed(evtol::control::default_propeller_law(), 400.0, 9.80665);
  const bool control_ok = std::abs(w0 - 189.66) < 0.01;

  const auto turn = evtol::sliding::rotation_about(Eigen::Vector3d(1.0, 2.0, 3.0), Eigen::Vector3d::UnitY(), 0.5);
  const bool sliding_ok = (turn.apply(Eigen::Vector3d(1.0, 2.0, 3.0)) - Eigen::Vector3d(1.0, 2.0, 3.0)).norm() < 1e-15;

  if (!(gas_ok && rigid_ok && step_ok && control_ok && sliding_ok)) {
    std::fprintf(stderr, "consumer: gas %d rigid %d step %d control %d sliding %d\n", gas_ok, rigid_ok, step_ok,
                 control_ok, sliding_ok);
    return 1;
  }
  return 0;
}
