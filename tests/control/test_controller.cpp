// The controller: PD per channel -> Table 4 mixing -> limits; and a closed loop on the
// propeller law that flies the paper's takeoff, climb and yaw.
#include <cmath>
#include <numbers>

#include <catch2/catch.hpp>

#include "sd03_fixture.hpp"

using namespace evtol::control;

namespace {

ControllerSettings settings_with(const ChannelGains& gains, double interval_s = 0.01) {
  const double w0 = sd03::hover_omega();
  return ControllerSettings{gains, interval_s, w0, default_speed_limits(w0),
                            mixing_table(sd03::layout())};
}

}  // namespace

TEST_CASE("Controller: zero errors hold hover", "[control][controller]") {
  Controller c(settings_with(paper_table5_gains()));
  const RateTargets t{1.0, 0.1, 0.2, -0.3};
  const ControlOutput out = c.update(t, RateMeasurement{1.0, 0.1, 0.2, -0.3});
  const double w0 = sd03::hover_omega();
  CHECK(out.demanded.throttle == w0);
  CHECK(out.demanded.aileron == 0.0);
  CHECK(out.demanded.rudder == 0.0);
  CHECK(out.demanded.elevator == 0.0);
  for (double w : out.allocation.omega_radps) CHECK(w == w0);
}

TEST_CASE("Controller: each channel's PD, the first-sample rule and the target kick",
          "[control][controller]") {
  const ChannelGains gains{{10.0, 2.0}, {20.0, 1.0}, {30.0, 4.0}, {40.0, 3.0}};
  Controller c(settings_with(gains, 0.01));
  const double w0 = sd03::hover_omega();
  const RateMeasurement still{0.0, 0.0, 0.0, 0.0};

  // First sample: proportional only.
  ControlOutput out = c.update(RateTargets{0.5, 0.25, 0.5, -0.25}, still);
  CHECK(out.demanded.throttle == Approx(w0 + 5.0).epsilon(1e-15));
  CHECK(out.demanded.aileron == Approx(5.0).epsilon(1e-15));
  CHECK(out.demanded.rudder == Approx(15.0).epsilon(1e-15));
  CHECK(out.demanded.elevator == Approx(-10.0).epsilon(1e-15));
  // Table 4 signs: propeller 5 (front port clockwise) gets +aileron +rudder +elevator.
  const Allocation& a = out.allocation;
  CHECK(a.omega_radps[4] == Approx(w0 + 5.0 + 5.0 + 15.0 - 10.0).epsilon(1e-14));
  CHECK(a.omega_radps[3] == Approx(w0 + 5.0 - 5.0 - 15.0 + 10.0).epsilon(1e-14));

  // The yaw target jumps by 0.25 rad/s: the derivative on the error kicks by Kd * 0.25 / dt.
  out = c.update(RateTargets{0.5, 0.25, 0.75, -0.25}, still);
  CHECK(out.demanded.rudder == Approx(30.0 * 0.75 + 4.0 * 0.25 / 0.01).epsilon(1e-12));
  CHECK(out.demanded.aileron == Approx(5.0).epsilon(1e-15));  // unchanged error: no derivative

  // A measured rate change enters the same backward difference.
  out = c.update(RateTargets{0.5, 0.25, 0.75, -0.25}, RateMeasurement{0.1, 0.0, 0.0, 0.0});
  CHECK(out.demanded.throttle == Approx(w0 + 10.0 * 0.4 + 2.0 * (-0.1) / 0.01).epsilon(1e-12));

  // reset(): the next sample is proportional only again.
  c.reset();
  out = c.update(RateTargets{0.0, 0.0, 2.0, 0.0}, still);
  CHECK(out.demanded.rudder == Approx(60.0).epsilon(1e-15));
}

TEST_CASE("Controller: saturated yaw is reported, thrust and attitude kept", "[control][controller]") {
  const ChannelGains gains{{10.0, 0.0}, {20.0, 0.0}, {500.0, 0.0}, {40.0, 0.0}};
  Controller c(settings_with(gains));
  const double w0 = sd03::hover_omega();
  const ControlOutput out = c.update(RateTargets{0.0, 0.5, std::numbers::pi, 0.0},
                                     RateMeasurement{0.0, 0.0, 0.0, 0.0});
  CHECK(out.allocation.allocated.throttle == w0);
  CHECK(out.allocation.allocated.aileron == Approx(10.0).epsilon(1e-15));
  CHECK(out.allocation.unallocated.rudder > 0.0);
  CHECK(out.allocation.allocated.rudder + out.allocation.unallocated.rudder ==
        Approx(500.0 * std::numbers::pi).epsilon(1e-14));
  double max_w = 0.0;
  for (double w : out.allocation.omega_radps) max_w = std::max(max_w, w);
  CHECK(max_w == Approx(1.6 * w0).epsilon(1e-14));
}

TEST_CASE("closed loop on the propeller law: takeoff to 12 m, then yaw at pi rad/s",
          "[control][controller]") {
  // Tuned gains (climb 3 s for 15 km/h, roll/pitch 1 s for 0.5 rad/s, yaw 25 s for pi rad/s)
  // fly a vertical/rotational model driven by the exact propeller law, the motor lag and the
  // rotors' inertia. Attitude stays level (roll/pitch targets are zero and the layout is
  // symmetric), so only the climb and the yaw move.
  const double lag = 0.05, dt = 0.01, rotor_inertia = 0.6;
  const Layout layout = sd03::layout();
  const PropellerLaw law = sd03::law();
  const ChannelPlants plants = linear_plants(layout, law, sd03::airframe(rotor_inertia));
  const double w0 = sd03::hover_omega();
  const SpeedLimits limits = default_speed_limits(w0);
  const auto loop = [&](Channel c) {
    const HandlingRange r = handling_range(c, w0, limits);
    return LoopSettings{dt, lag, r.min, r.max};
  };
  const ChannelGains gains{
      tune_pd(plants.climb, loop(Channel::throttle), {3.0, 15.0 / 3.6}).gains,
      tune_pd(plants.roll, loop(Channel::aileron), {1.0, 0.5}).gains,
      tune_pd(plants.yaw, loop(Channel::rudder), {25.0, std::numbers::pi}).gains,
      tune_pd(plants.pitch, loop(Channel::elevator), {1.0, 0.5}).gains,
  };
  Controller controller(settings_with(gains, dt));
  FlightTargets targets(12.0);

  const Eigen::Vector3d inertia = sd03::box_inertia();
  double altitude = 0.0, climb = 0.0, max_climb = 0.0, max_altitude = 0.0, yaw_start_t = -1.0;
  Eigen::Vector3d rates = Eigen::Vector3d::Zero();
  PropellerSpeeds w = sd03::uniform_speeds(w0);
  const int substeps = 10;
  const double h = dt / substeps;
  const double decay = std::exp(-h / lag);
  for (int k = 0; k < 4500; ++k) {
    const RateTargets t = targets.update(altitude);
    if (targets.yawing() && yaw_start_t < 0.0) yaw_start_t = k * dt;
    const ControlOutput out =
        controller.update(t, RateMeasurement{climb, rates.x(), rates.y(), rates.z()});
    for (int j = 0; j < substeps; ++j) {
      PropellerSpeeds w_dot(8);
      for (std::size_t i = 0; i < 8; ++i) {
        const double next = out.allocation.omega_radps[i] + (w[i] - out.allocation.omega_radps[i]) * decay;
        w_dot[i] = (next - w[i]) / h;
        w[i] = next;
      }
      const Wrench f = propeller_wrench(layout, law, w);
      const Eigen::Vector3d torque = f.torque_Nm + rotor_acceleration_torque(layout, rotor_inertia, w_dot);
      climb += h * (f.force_N.y() / sd03::kMass_kg - sd03::kG);
      altitude += h * climb;
      rates += h * torque.cwiseQuotient(inertia);
    }
    max_climb = std::max(max_climb, climb);
    max_altitude = std::max(max_altitude, altitude);
  }
  CAPTURE(altitude, climb, rates.transpose(), max_climb, max_altitude, yaw_start_t);
  CHECK(altitude == Approx(12.0).margin(0.02));
  CHECK(std::abs(climb) < 0.01);
  CHECK(rates.y() == Approx(std::numbers::pi).epsilon(0.02));
  CHECK(std::abs(rates.x()) < 1e-9);
  CHECK(std::abs(rates.z()) < 1e-9);
  CHECK(max_climb <= 15.0 / 3.6 * 1.05);
  CHECK(yaw_start_t > 0.0);
}
