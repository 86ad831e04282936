// The flight loop by identities: hover is an equilibrium, and the rotors trade angular momentum
// with the body without creating any.
#include <catch2/catch.hpp>

#include "control/mixing.hpp"
#include "flight/flight_case.hpp"
#include "flight/flight_sim.hpp"

namespace {

using evtol::flight::Airframe;
using evtol::flight::FlightSettings;

// An aircraft with a full inertia tensor (no symmetry to hide a sign) and heavy rotors.
Airframe test_airframe() {
  Eigen::Matrix3d inertia;
  inertia << 700.0, 12.0, -8.0, 12.0, 1100.0, 20.0, -8.0, 20.0, 650.0;
  const evtol::control::Layout layout = evtol::control::coaxial_quad_layout({1.2, 1.2, 0.25, 0.5});
  return Airframe{evtol::rigid::Model(400.0, inertia), layout, 0.8, 9.80665};
}

FlightSettings test_settings(const Airframe& a, double lag) {
  FlightSettings s;
  s.interval_s = 0.002;
  s.end_time_s = 3.0;
  s.motor_lag_s = lag;
  const double w0 = evtol::control::hover_speed(evtol::control::default_propeller_law(), a.body.mass(), a.g);
  const evtol::control::ChannelGains gains{{20.0, 0.0}, {60.0, 0.0}, {30.0, 0.0}, {60.0, 0.0}};
  s.controller = evtol::control::ControllerSettings{gains, s.interval_s, w0, {0.3 * w0, 1.6 * w0},
                                             evtol::control::mixing_table(a.layout)};
  return s;
}

// Thrust that balances the weight and no torque at all: the only yaw torques left are those the
// rotors exchange with the body.
class TorqueFreeThrust final : public evtol::flight::AerodynamicModel {
 public:
  explicit TorqueFreeThrust(double weight) : weight_(weight) {}
  std::string_view name() const override { return "test"; }
  evtol::rigid::Wrench loads(double, const evtol::rigid::State&, const evtol::control::PropellerSpeeds&) const override {
    return evtol::rigid::Wrench::in_world(Eigen::Vector3d(0.0, weight_, 0.0));
  }

 private:
  double weight_;
};

// Angular momentum of body and rotors, in the world frame.
Eigen::Vector3d total_momentum(const Airframe& a, const evtol::flight::FlightSample& r) {
  const Eigen::Vector3d h = -evtol::control::rotor_acceleration_torque(a.layout, a.rotor_inertia_kgm2, r.omega_radps);
  return r.state.orientation * (a.body.inertia() * r.state.angular_velocity + h);
}

}  // namespace

TEST_CASE("hover with zero targets is an equilibrium of the propeller-law model", "[flight]") {
  const Airframe a = test_airframe();
  const FlightSettings s = test_settings(a, 0.0);
  const evtol::flight::PropellerLawModel aero(a.layout, evtol::control::default_propeller_law());
  evtol::flight::StepSchedule hold(0.0, {0.0, 0.0, 0.0, 0.0});
  const auto h = evtol::flight::simulate(a, s, aero, hold);
  REQUIRE(h.size() == 1501);
  CHECK(h.back().state.position.norm() <= 1e-9);
  CHECK(h.back().state.angular_velocity.norm() <= 1e-12);
  for (double w : h.back().omega_radps) CHECK(w == Approx(s.controller.hover_omega_radps).epsilon(1e-12));
}

TEST_CASE("rotor spin-up exchanges angular momentum with the body and creates none", "[flight]") {
  const Airframe a = test_airframe();
  const TorqueFreeThrust aero(a.body.mass() * a.g);
  for (double lag : {0.0, 0.05}) {
    CAPTURE(lag);
    const FlightSettings s = test_settings(a, lag);
    evtol::flight::StepSchedule yaw(0.1, {0.0, 0.0, 1.0, 0.0});
    const auto h = evtol::flight::simulate(a, s, aero, yaw);
    const Eigen::Vector3d start = total_momentum(a, h.front());
    double worst = 0.0, largest_body = 0.0;
    for (std::size_t k = 1; k < h.size(); ++k) {
      // With a lag the rotors move within the interval too; compare at the samples, where the
      // stored speeds are the rotors' own.
      worst = std::max(worst, (total_momentum(a, h[k]) - start).norm());
      largest_body = std::max(largest_body, (a.body.inertia() * h[k].state.angular_velocity).norm());
    }
    REQUIRE(largest_body > 1.0);  // the rudder did spin the body
    CHECK(worst <= 1e-9 * largest_body);
  }
}
