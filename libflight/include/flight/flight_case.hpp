#pragma once
// A flight case as plain data (the app reads it from TOML), and its preparation: the aircraft's
// mass model from its geometry, the hover speed, the speed limits, the linear plants and the
// PD gains (tuned on them by the paper's procedure, or a preset), ready for simulate().
#include <array>
#include <optional>
#include <string>

#include "control/controller.hpp"
#include "control/flight_targets.hpp"
#include "control/layout.hpp"
#include "control/linear_plants.hpp"
#include "control/paper_gains.hpp"
#include "control/propeller_law.hpp"
#include "control/tuning.hpp"
#include "flight/aero_model.hpp"
#include "flight/aircraft_geometry.hpp"
#include "flight/flight_sim.hpp"
#include "flight/target_schedule.hpp"

namespace evtol::flight {

enum class GainSource { tuned, paper_table5, custom };

struct FlightCase {
  AircraftGeometry geometry;
  double mass_kg = 400.0;
  double g = 9.80665;
  double start_clearance_m = 2.8;  // ground to the aircraft's lowest point at altitude 0
  // A flat ring of rotors (a quadrotor, a hexacopter) instead of the four coaxial pairs as the
  // propeller layout; the body's surface and mass model stay the geometry's. The coupled CFD
  // flight has a grid for the eight rotors only and refuses a ring.
  std::optional<evtol::control::RingLayoutParams> rotor_ring;
  evtol::control::PropellerLaw law = evtol::control::default_propeller_law();
  double min_speed_ratio = 0.3;    // speed limits as fractions of the hover speed
  double max_speed_ratio = 1.6;
  double motor_lag_s = 0.0;
  BodyDrag drag;
  double interval_s = 0.002;
  GainSource gains = GainSource::tuned;
  evtol::control::ChannelGains custom_gains{};
  std::array<evtol::control::TuneRequest, 4> tune{};  // throttle, aileron, rudder, elevator
  double target_altitude_m = 12.0;
  std::optional<TargetChange> change;
  double end_time_s = 30.0;
  evtol::control::FlightTargetSettings targets;
};

struct PreparedFlight {
  AircraftMassModel mass;
  Airframe airframe;
  double hover_omega_radps = 0.0;
  evtol::control::SpeedLimits limits{};
  evtol::control::ChannelPlants plants{};
  std::array<evtol::control::HandlingRange, 4> handling_ranges{};
  std::array<std::optional<evtol::control::TuneResult>, 4> tuned;  // when the gains are tuned
  FlightSettings settings;
};

/// Throws GeometryError for a geometry that does not fit, evtol::control::TuningError when the
/// requested settling times cannot be met.
PreparedFlight prepare(const FlightCase& c);

/// The scenario's target schedule.
TakeoffYawSchedule scenario_schedule(const FlightCase& c);

/// The largest yaw rate the rudder can hold against the aircraft's yaw damping (infinite in
/// model mode, which has none) and the time the full rudder needs to reach `yaw_rate_radps`
/// from rest, from the linear yaw plant. Used to warn before a run that cannot reach its target.
struct YawReach {
  double time_at_full_rudder_s;
  double available_rudder_radps;
};
YawReach yaw_reach(const PreparedFlight& p, double yaw_rate_radps);

}  // namespace evtol::flight
