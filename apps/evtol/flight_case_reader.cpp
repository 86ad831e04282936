#include "flight_case_reader.hpp"

#include "cfd_case_reader.hpp"

#include <fmt/format.h>

#include "grid/grid_case_reader.hpp"

namespace evtol::app {
namespace {

Eigen::Vector3d vec(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }

void read_geometry(CaseFile& c, flight::AircraftGeometry& g) {
  const Bounds pos = Bounds::positive();
  g.fuselage.semi_axes_m = vec(c.vector3("aircraft.fuselage.semi_axes_m", pos));
  g.fuselage.centre_y_m = c.number_or("aircraft.fuselage.centre_y_m", g.fuselage.centre_y_m);
  g.arms.radius_m = c.number_or("aircraft.arms.radius_m", g.arms.radius_m, pos);
  g.arms.centre_y_m = c.number_or("aircraft.arms.centre_y_m", g.arms.centre_y_m);
  auto& r = g.rotor;
  r.blades = static_cast<int>(c.number_or("aircraft.rotor.blades", r.blades, Bounds::between(2, 8)));
  r.radius_m = c.number("aircraft.rotor.radius_m", pos);
  r.chord_m = c.number_or("aircraft.rotor.chord_m", r.chord_m, pos);
  r.root_twist_deg = c.number_or("aircraft.rotor.root_twist_deg", r.root_twist_deg, Bounds::between(-45, 60));
  r.tip_twist_deg = c.number_or("aircraft.rotor.tip_twist_deg", r.tip_twist_deg, Bounds::between(-45, 60));
  r.thickness_ratio = c.number_or("aircraft.rotor.thickness_ratio", r.thickness_ratio, Bounds::between(0.01, 0.4));
  r.hub_radius_m = c.number_or("aircraft.rotor.hub_radius_m", r.hub_radius_m, pos);
  r.blade_mass_kg = c.number_or("aircraft.rotor.blade_mass_kg", r.blade_mass_kg, Bounds::non_negative());
  g.pair_half_x_m = c.number("aircraft.layout.pair_half_x_m", pos);
  g.pair_half_z_m = c.number("aircraft.layout.pair_half_z_m", pos);
  g.pair_mid_y_m = c.number_or("aircraft.layout.pair_mid_y_m", g.pair_mid_y_m);
  g.coaxial_spacing_m = c.number("aircraft.layout.coaxial_spacing_m", pos);
  g.propeller_cylinder_radius_m =
      c.number_or("aircraft.layout.propeller_cylinder_radius_m", g.propeller_cylinder_radius_m, pos);
  g.propeller_cylinder_height_m =
      c.number_or("aircraft.layout.propeller_cylinder_height_m", g.propeller_cylinder_height_m, pos);
  g.envelope_m = vec(c.vector3("aircraft.envelope_m", pos));
  g.resolution = static_cast<int>(c.number_or("aircraft.surface_resolution", g.resolution, Bounds::between(1, 6)));
}

void read_tune(CaseFile& c, std::array<control::TuneRequest, 4>& tune) {
  constexpr std::array<const char*, 4> names{"throttle", "aileron", "rudder", "elevator"};
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string section = std::string("tune.") + names[i];
    tune[i].settling_time_s = c.number(section + ".settling_time_s", Bounds::positive());
    tune[i].step = c.number(section + ".step", Bounds::positive());
  }
}

control::PdGains read_gains(CaseFile& c, const std::string& key) {
  return control::PdGains{c.number(key + ".kp", Bounds::non_negative()), c.number(key + ".kd", Bounds::non_negative())};
}

// The aircraft starts at altitude 0: a target must lie above it.
const Bounds above_start{0.0, std::numeric_limits<double>::infinity(), true, "an altitude above the start (0 m)"};

// Every flight key, read and range-checked; the checks that involve the whole case come after
// the unknown-key check (finish_flight_case).
flight::FlightCase read_flight_keys(CaseFile& c) {
  flight::FlightCase f;
  f.mass_kg = c.number("aircraft.mass_kg", Bounds::positive());
  f.g = c.number_or("aircraft.gravity_mps2", f.g, Bounds::positive());
  f.start_clearance_m = c.number_or("aircraft.start_clearance_m", f.start_clearance_m, Bounds::non_negative());
  read_geometry(c, f.geometry);

  f.law.thrust_coeff = c.number("propellers.thrust_coeff_Ns2", Bounds::positive());
  f.law.torque_coeff = c.number("propellers.torque_coeff_Nms2", Bounds::positive());
  f.min_speed_ratio = c.number_or("propellers.min_speed_ratio", f.min_speed_ratio, Bounds::between(0.0, 0.999));
  f.max_speed_ratio = c.number_or("propellers.max_speed_ratio", f.max_speed_ratio,
                                  Bounds{1.0, 10.0, true, "a number in (1, 10]"});
  f.motor_lag_s = c.number_or("propellers.motor_lag_s", f.motor_lag_s, Bounds::non_negative());

  f.drag.cd_area_m2 = c.number_or("aero.body_drag_area_m2", f.drag.cd_area_m2, Bounds::non_negative());
  f.drag.air_density_kgpm3 = c.number_or("aero.air_density_kgpm3", f.drag.air_density_kgpm3, Bounds::positive());

  f.interval_s = c.number("control.interval_s", Bounds::positive());
  const std::string gains = c.choice_or("control.gains", "tuned", {"tuned", "paper_table5", "custom"});
  f.gains = gains == "tuned" ? flight::GainSource::tuned
            : gains == "paper_table5" ? flight::GainSource::paper_table5 : flight::GainSource::custom;
  if (f.gains == flight::GainSource::custom) {
    f.custom_gains = control::ChannelGains{read_gains(c, "control.custom.throttle"), read_gains(c, "control.custom.aileron"),
                                           read_gains(c, "control.custom.rudder"), read_gains(c, "control.custom.elevator")};
  }
  read_tune(c, f.tune);

  f.target_altitude_m = c.number("flight.target_altitude_m", above_start);
  f.end_time_s = c.number("flight.end_time_s", Bounds::positive());
  f.targets.climb_gain_per_s = c.number_or("flight.climb_gain_per_s", f.targets.climb_gain_per_s, Bounds::positive());
  f.targets.max_climb_speed_mps = c.number_or("flight.max_climb_speed_mps", f.targets.max_climb_speed_mps, Bounds::positive());
  f.targets.yaw_start_distance_m = c.number_or("flight.yaw_start_distance_m", f.targets.yaw_start_distance_m, Bounds::non_negative());
  f.targets.yaw_rate_radps = c.number_or("flight.yaw_rate_radps", f.targets.yaw_rate_radps);
  if (c.has("flight.target_change.at_altitude_m") || c.has("flight.target_change.new_target_altitude_m")) {
    f.change = flight::TargetChange{c.number("flight.target_change.at_altitude_m", Bounds::positive()),
                                    c.number("flight.target_change.new_target_altitude_m", above_start)};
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
  flight::FlightCase f = read_flight_keys(c);
  const grid::GridParams g = read_grid_params(c);
  MeshCase m{f, g, read_cfd_settings(c, g.length_scale_m, f.drag.air_density_kgpm3), read_propcal_settings(c)};
  c.reject_unknown_keys();
  finish_flight_case(c, m.flight);
  return m;
}

}  // namespace evtol::app
