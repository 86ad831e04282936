#include "flight/flight_case.hpp"

#include <cmath>

#include "control/allocation.hpp"
#include "control/layout.hpp"
#include "control/mixing.hpp"

namespace evtol::flight {
namespace {

constexpr std::array<evtol::control::Channel, 4> kChannels{evtol::control::Channel::throttle, evtol::control::Channel::aileron,
                                                    evtol::control::Channel::rudder, evtol::control::Channel::elevator};



}  // namespace

PreparedFlight prepare(const FlightCase& c) {
  validate(c.geometry);
  AircraftMassModel mass = mass_model(c.geometry, c.mass_kg);
  // A ring of rotors replaces the four coaxial pairs as the propeller layout (model mode).
  if (c.rotor_ring) mass.layout = evtol::control::ring_layout(*c.rotor_ring);
  Airframe airframe{mass.model, mass.layout, mass.rotor_inertia_kgm2, c.g};
  PreparedFlight p{std::move(mass), std::move(airframe), 0.0, {}, {}, {}, {}, {}};
  p.hover_omega_radps = evtol::control::hover_speed(c.law, c.mass_kg, c.g, p.mass.layout.count());
  p.limits = evtol::control::SpeedLimits{c.min_speed_ratio * p.hover_omega_radps, c.max_speed_ratio * p.hover_omega_radps};

  const Eigen::Matrix3d& inertia = p.mass.model.inertia();
  const evtol::control::AirframeLinearisation lin{c.mass_kg, inertia.diagonal(), c.g, p.mass.rotor_inertia_kgm2};
  p.plants = evtol::control::linear_plants(p.mass.layout, c.law, lin);

  evtol::control::ChannelGains gains = c.gains == GainSource::paper_table5 ? evtol::control::paper_table5_gains() : c.custom_gains;
  for (std::size_t i = 0; i < kChannels.size(); ++i) {
    p.handling_ranges[i] = evtol::control::handling_range(kChannels[i], p.hover_omega_radps, p.limits);
    if (c.gains != GainSource::tuned) continue;
    const evtol::control::LoopSettings loop{c.interval_s, c.motor_lag_s, p.handling_ranges[i].min, p.handling_ranges[i].max};
    p.tuned[i] = evtol::control::tune_pd(evtol::control::plant_of(p.plants, kChannels[i]), loop, c.tune[i]);
    evtol::control::gains_of(gains, kChannels[i]) = p.tuned[i]->gains;
  }

  p.settings.interval_s = c.interval_s;
  p.settings.end_time_s = c.end_time_s;
  p.settings.motor_lag_s = c.motor_lag_s;
  p.settings.controller = evtol::control::ControllerSettings{gains, c.interval_s, p.hover_omega_radps, p.limits,
                                                      evtol::control::mixing_table(p.mass.layout)};
  return p;
}

TakeoffYawSchedule scenario_schedule(const FlightCase& c) {
  return TakeoffYawSchedule(c.target_altitude_m, c.change, c.targets);
}

YawReach yaw_reach(const PreparedFlight& p, double yaw_rate_radps) {
  const evtol::control::HandlingRange& r = p.handling_ranges[2];
  const double rudder = yaw_rate_radps >= 0.0 ? r.max : -r.min;
  // The propeller law has no yaw damping, so any rate is held with zero rudder once reached;
  // the full rudder accelerates at gain * rudder (plus the rotor-inertia jump at its start).
  const double jump = p.plants.yaw.feedthrough * rudder;
  const double time = std::max(0.0, std::abs(yaw_rate_radps) - jump) / (p.plants.yaw.gain * rudder);
  return YawReach{time, rudder};
}

}  // namespace evtol::flight
