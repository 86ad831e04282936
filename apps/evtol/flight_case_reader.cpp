#include "flight_case_reader.hpp"

#include "cfd_case_reader.hpp"

#include <fmt/format.h>

#include "case_keys.hpp"
#include "grid_case_reader.hpp"

namespace evtol::app {
namespace {

Eigen::Vector3d vec(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }

void read_geometry(CaseFile& c, flight::AircraftGeometry& g) {
  g.fuselage.semi_axes_m = vec(c.vector3("aircraft.fuselage.semi_axes_m"));
  g.fuselage.centre_y_m = c.number_or("aircraft.fuselage.centre_y_m", g.fuselage.centre_y_m);
  g.arms.radius_m = c.number_or("aircraft.arms.radius_m", g.arms.radius_m);
  g.arms.centre_y_m = c.number_or("aircraft.arms.centre_y_m", g.arms.centre_y_m);
  auto& r = g.rotor;
  r.blades = static_cast<int>(c.integer_or("aircraft.rotor.blades", r.blades));
  r.radius_m = c.number("aircraft.rotor.radius_m");
  r.chord_m = c.number_or("aircraft.rotor.chord_m", r.chord_m);
  r.root_twist_deg = c.number_or("aircraft.rotor.root_twist_deg", r.root_twist_deg);
  r.tip_twist_deg = c.number_or("aircraft.rotor.tip_twist_deg", r.tip_twist_deg);
  r.thickness_ratio = c.number_or("aircraft.rotor.thickness_ratio", r.thickness_ratio);
  r.hub_radius_m = c.number_or("aircraft.rotor.hub_radius_m", r.hub_radius_m);
  r.blade_mass_kg = c.number_or("aircraft.rotor.blade_mass_kg", r.blade_mass_kg);
  g.pair_half_x_m = c.number("aircraft.layout.pair_half_x_m");
  g.pair_half_z_m = c.number("aircraft.layout.pair_half_z_m");
  g.pair_mid_y_m = c.number_or("aircraft.layout.pair_mid_y_m", g.pair_mid_y_m);
  g.coaxial_spacing_m = c.number("aircraft.layout.coaxial_spacing_m");
  g.propeller_cylinder_radius_m =
      c.number_or("aircraft.layout.propeller_cylinder_radius_m", g.propeller_cylinder_radius_m);
  g.propeller_cylinder_height_m =
      c.number_or("aircraft.layout.propeller_cylinder_height_m", g.propeller_cylinder_height_m);
  g.envelope_m = vec(c.vector3("aircraft.envelope_m"));
  g.resolution = static_cast<int>(c.integer_or("aircraft.surface_resolution", g.resolution));
}

void read_tune(CaseFile& c, std::array<evtol::control::TuneRequest, 4>& tune) {
  constexpr std::array<const char*, 4> names{"throttle", "aileron", "rudder", "elevator"};
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string section = std::string("tune.") + names[i];
    tune[i].settling_time_s = c.number(section + ".settling_time_s");
    tune[i].step = c.number(section + ".step");
  }
}

evtol::control::PdGains read_gains(CaseFile& c, const std::string& key) {
  return evtol::control::PdGains{c.number(key + ".kp"), c.number(key + ".kd")};
}

// Every flight key, read and range-checked; the checks that involve the whole case come after
// the unknown-key check (finish_flight_case).
flight::FlightCase read_flight_keys(CaseFile& c) {
  flight::FlightCase f;
  f.mass_kg = c.number("aircraft.mass_kg");
  f.g = c.number_or("aircraft.gravity_mps2", f.g);
  f.start_clearance_m = c.number_or("aircraft.start_clearance_m", f.start_clearance_m);
  read_geometry(c, f.geometry);
  if (c.has("aircraft.rotor_ring.rotors") || c.has("aircraft.rotor_ring.radius_m")) {
    evtol::control::RingLayoutParams ring;
    if (!c.has("aircraft.rotor_ring.rotors")) throw c.error_at("aircraft.rotor_ring.radius_m", "the rotor ring needs its `rotors` too");
    ring.rotors = static_cast<int>(c.integer_or("aircraft.rotor_ring.rotors", 0));
    if (ring.rotors % 2 != 0) throw c.error_at("aircraft.rotor_ring.rotors", "must be even (the spins alternate)");
    ring.radius_m = c.number("aircraft.rotor_ring.radius_m");
    ring.height_m = c.number_or("aircraft.rotor_ring.height_m", 0.0);
    ring.first_azimuth_deg = c.number_or("aircraft.rotor_ring.first_azimuth_deg", 45.0);
    f.rotor_ring = ring;
  }

  f.law.thrust_coeff = c.number("propellers.thrust_coeff_Ns2");
  f.law.torque_coeff = c.number("propellers.torque_coeff_Nms2");
  f.min_speed_ratio = c.number_or("propellers.min_speed_ratio", f.min_speed_ratio);
  f.max_speed_ratio = c.number_or("propellers.max_speed_ratio", f.max_speed_ratio);
  f.motor_lag_s = c.number_or("propellers.motor_lag_s", f.motor_lag_s);

  f.drag.cd_area_m2 = c.number_or("aero.body_drag_area_m2", f.drag.cd_area_m2);
  f.drag.air_density_kgpm3 = c.number_or("aero.air_density_kgpm3", f.drag.air_density_kgpm3);

  f.interval_s = c.number("control.interval_s");
  const std::string gains = c.choice_or("control.gains", "tuned");
  f.gains = gains == "tuned" ? flight::GainSource::tuned
            : gains == "paper_table5" ? flight::GainSource::paper_table5 : flight::GainSource::custom;
  if (f.gains == flight::GainSource::custom) {
    f.custom_gains = evtol::control::ChannelGains{read_gains(c, "control.custom.throttle"), read_gains(c, "control.custom.aileron"),
                                           read_gains(c, "control.custom.rudder"), read_gains(c, "control.custom.elevator")};
  }
  read_tune(c, f.tune);

  f.target_altitude_m = c.number("flight.target_altitude_m");
  f.end_time_s = c.number("flight.end_time_s");
  f.targets.climb_gain_per_s = c.number_or("flight.climb_gain_per_s", f.targets.climb_gain_per_s);
  f.targets.max_climb_speed_mps = c.number_or("flight.max_climb_speed_mps", f.targets.max_climb_speed_mps);
  f.targets.yaw_start_distance_m = c.number_or("flight.yaw_start_distance_m", f.targets.yaw_start_distance_m);
  f.targets.yaw_rate_radps = c.number_or("flight.yaw_rate_radps", f.targets.yaw_rate_radps);
  if (c.has("flight.target_change.at_altitude_m") || c.has("flight.target_change.new_target_altitude_m")) {
    f.change = flight::TargetChange{c.number("flight.target_change.at_altitude_m"),
                                    c.number("flight.target_change.new_target_altitude_m")};
    if (f.change->at_altitude_m >= f.target_altitude_m) {
      throw c.error_at("flight.target_change.at_altitude_m",
                       fmt::format("the change must come below the first target altitude ({:g} m)", f.target_altitude_m));
    }
  }
  return f;
}

void finish_flight_case(const CaseFile& c, const flight::FlightCase& f) {
  if (f.end_time_s < 10.0 * f.interval_s) {
    throw c.error_at("flight.end_time_s", fmt::format("{:g} s is shorter than ten control intervals", f.end_time_s));
  }
  try {
    flight::validate(f.geometry);
  } catch (const flight::GeometryError& e) {
    throw CaseError(fmt::format("{}: the aircraft geometry does not fit: {}", c.source(), e.what()));
  }
}

}  // namespace

flight::FlightCase read_flight_case(CaseFile& c) {
  c.bind_registry(&find_flight_case_key);
  flight::FlightCase f = read_flight_keys(c);
  // The [grid], [cfd] and [propcal] tables belong to `evtol mesh`, the CFD flights and `evtol
  // propcal`; checked here all the same.
  const grid::GridParams g = read_grid_params(c);
  (void)read_cfd_settings(c, g.length_scale_m, f.drag.air_density_kgpm3);
  (void)read_propcal_settings(c);
  c.reject_unknown_keys();
  finish_flight_case(c, f);
  return f;
}

MeshCase read_mesh_case(CaseFile& c) {
  c.bind_registry(&find_flight_case_key);
  flight::FlightCase f = read_flight_keys(c);
  const grid::GridParams g = read_grid_params(c);
  if (f.rotor_ring) {
    throw c.error_at("aircraft.rotor_ring.rotors",
                     "the grids of `evtol mesh`, `propcal` and the CFD flights have the four coaxial pairs' eight rotors; "
                     "a rotor ring flies in model mode (`evtol fly --aero model`, `evtol tune`) only");
  }
  MeshCase m{f, g, read_cfd_settings(c, g.length_scale_m, f.drag.air_density_kgpm3), read_propcal_settings(c)};
  c.reject_unknown_keys();
  finish_flight_case(c, m.flight);
  return m;
}

}  // namespace evtol::app
