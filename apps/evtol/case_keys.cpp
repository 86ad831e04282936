#include "case_keys.hpp"

#include <algorithm>
#include <functional>
#include <optional>
#include <limits>
#include <map>
#include <stdexcept>

#include <fmt/format.h>

#include "case_key_builders.hpp"
#include "inner_scheme_choice.hpp"

namespace evtol::app {
namespace {

using namespace key_builders;


// The gains' units: handling (rad/s of propeller speed) per error (m/s of climb rate, rad/s of
// a body rate) and per the error's rate.
void add_gains(std::vector<KeySpec>& keys) {
  for (const char* channel : {"throttle", "aileron", "rudder", "elevator"}) {
    const bool climb = std::string(channel) == "throttle";
    const std::string error = climb ? "m/s" : "rad/s";
    keys.push_back(number(fmt::format("control.custom.{}.kp", channel), fmt::format("(rad/s)/({})", error),
                          non_negative(), fmt::format("{} proportional gain (control.gains = \"custom\" only)", channel)));
    keys.push_back(number(fmt::format("control.custom.{}.kd", channel), fmt::format("(rad/s)/({}/s)", error),
                          non_negative(), fmt::format("{} derivative gain (control.gains = \"custom\" only)", channel)));
  }
}

void add_tune(std::vector<KeySpec>& keys) {
  for (const char* channel : {"throttle", "aileron", "rudder", "elevator"}) {
    const bool climb = std::string(channel) == "throttle";
    keys.push_back(number(fmt::format("tune.{}.settling_time_s", channel), "s", positive(),
                          fmt::format("requested 2 % settling time of a step in the {} channel's target", channel)));
    keys.push_back(number(fmt::format("tune.{}.step", channel), climb ? "m/s" : "rad/s", positive(),
                          fmt::format("the step's size ({})", climb ? "climb rate" : "body rate")));
  }
}

std::vector<KeySpec> make_keys() {
  using R = OnRestart;
  std::vector<KeySpec> k;
  // [aircraft]
  k.push_back(number("aircraft.mass_kg", "kg", positive(), "take-off mass"));
  k.push_back(number("aircraft.gravity_mps2", "m/s^2", positive(), "gravitational acceleration"));
  k.push_back(number("aircraft.start_clearance_m", "m", non_negative(),
                     "ground to the aircraft's lowest point at altitude 0"));
  k.push_back(vector3("aircraft.envelope_m", "m", positive(), "sizes (x, y, z) that hold everything, rotor tips included"));
  k.push_back(integer("aircraft.surface_resolution", whole_between(1, 6),
                      "tessellation level of the surface model behind the mass properties"));
  k.push_back(vector3("aircraft.fuselage.semi_axes_m", "m", positive(), "the fuselage ellipsoid's semi-axes (x, y, z)"));
  k.push_back(number("aircraft.fuselage.centre_y_m", "m", any(), "height of the fuselage's centre"));
  k.push_back(number("aircraft.arms.radius_m", "m", positive(), "radius of the arms that carry the pairs"));
  k.push_back(number("aircraft.arms.centre_y_m", "m", any(), "height of the arms' axes"));
  k.push_back(integer("aircraft.rotor.blades", whole_between(2, 8), "blades per rotor"));
  k.push_back(number("aircraft.rotor.radius_m", "m", positive(), "rotor radius"));
  k.push_back(number("aircraft.rotor.chord_m", "m", positive(), "blade chord"));
  k.push_back(number("aircraft.rotor.root_twist_deg", "deg", between(-45, 60), "blade pitch at the hub"));
  k.push_back(number("aircraft.rotor.tip_twist_deg", "deg", between(-45, 60), "blade pitch at the tip"));
  k.push_back(number("aircraft.rotor.thickness_ratio", "", between(0.01, 0.4), "section thickness over chord"));
  k.push_back(number("aircraft.rotor.hub_radius_m", "m", positive(), "hub radius"));
  k.push_back(number("aircraft.rotor.blade_mass_kg", "kg", non_negative(),
                     "mass of one blade (rotor inertia: slender rods, n m R^2 / 3)"));
  k.push_back(number("aircraft.layout.pair_half_x_m", "m", positive(), "coaxial pairs at x = +-this (front, rear)"));
  k.push_back(number("aircraft.layout.pair_half_z_m", "m", positive(), "coaxial pairs at z = -+this (port, starboard)"));
  k.push_back(number("aircraft.layout.pair_mid_y_m", "m", any(), "height midway between a pair's rotor planes"));
  k.push_back(number("aircraft.layout.coaxial_spacing_m", "m", positive(), "upper to lower rotor plane of a pair"));
  k.push_back(number("aircraft.layout.propeller_cylinder_radius_m", "m", positive(), "radius of a propeller domain"));
  k.push_back(number("aircraft.layout.propeller_cylinder_height_m", "m", positive(), "height of a propeller domain"));
  k.push_back(integer("aircraft.rotor_ring.rotors", whole_between(4, 12),
                      "model mode: this many rotors (even) on a flat ring instead of the four coaxial pairs (optional table)"));
  k.push_back(number("aircraft.rotor_ring.radius_m", "m", positive(), "the ring's radius about the vertical axis through the centre of mass"));
  k.push_back(number("aircraft.rotor_ring.height_m", "m", any(), "the ring's height above the centre of mass"));
  k.push_back(number("aircraft.rotor_ring.first_azimuth_deg", "deg", any(),
                     "the first rotor's azimuth from +x towards +z (45: a quadrotor in X); spins alternate from clockwise"));
  // [propellers]
  k.push_back(number("propellers.thrust_coeff_Ns2", "N s^2", positive(), "A of the propeller law T = A w^2 (Eq. 15)"));
  k.push_back(number("propellers.torque_coeff_Nms2", "N m s^2", positive(), "B of the propeller law Q = B w^2 (Eq. 16)"));
  k.push_back(number("propellers.min_speed_ratio", "", between(0.0, 0.999), "lowest propeller speed over the hover speed"));
  k.push_back(number("propellers.max_speed_ratio", "", above_open(1.0, 10.0, "a number in (1, 10]"),
                     "highest propeller speed over the hover speed"));
  k.push_back(number("propellers.motor_lag_s", "s", non_negative(), "first-order lag of the rotor speeds (0: none)"));
  // [aero]
  k.push_back(number("aero.body_drag_area_m2", "m^2", non_negative(), "C_d A of a simple body drag (0: off)"));
  k.push_back(number("aero.air_density_kgpm3", "kg/m^3", positive(), "air density"));
  // [control]
  k.push_back(number("control.interval_s", "s", positive(), "control update interval = the rigid body's time step"));
  k.push_back(choice("control.gains", {"tuned", "paper_table5", "custom"},
                     "the PD gains: tuned by [tune], the paper's Table 5, or [control.custom]"));
  add_gains(k);
  // [tune]
  add_tune(k);
  // [flight]
  k.push_back(number("flight.target_altitude_m", "m", above_open(0.0, inf, "an altitude above the start (0 m)"),
                     "the climb's target altitude"));
  k.push_back(number("flight.end_time_s", "s", positive(), "flight time (after the spin-up of the CFD modes)",
                     R::may_change));
  k.push_back(number("flight.climb_gain_per_s", "1/s", positive(), "Eq. 6: climb-speed target per metre below the target"));
  k.push_back(number("flight.max_climb_speed_mps", "m/s", positive(), "Eq. 6: the climb-speed target's cap"));
  k.push_back(number("flight.yaw_start_distance_m", "m", non_negative(), "the yaw starts this far below the target"));
  k.push_back(number("flight.yaw_rate_radps", "rad/s", any(), "the yaw-rate target"));
  k.push_back(number("flight.target_change.at_altitude_m", "m", positive(),
                     "the target changes when the aircraft passes this altitude (optional table)"));
  k.push_back(number("flight.target_change.new_target_altitude_m", "m",
                     above_open(0.0, inf, "an altitude above the start (0 m)"), "the new target altitude"));
  // [grid]
  k.push_back(number("grid.length_scale_m", "m", positive(), "L: the flow solver's length unit and the domains' size unit"));
  k.push_back(number("grid.outer_radius_L", "L", positive(), "outer sphere's radius (cut by the ground)"));
  k.push_back(number("grid.middle_radius_L", "L", positive(), "middle cylinder's radius"));
  k.push_back(number("grid.middle_length_L", "L", positive(), "middle cylinder's length"));
  k.push_back(number("grid.body_radius_L", "L", positive(), "body sphere's radius"));
  k.push_back(number("grid.middle_axis_height_m", "m", any(), "height of the middle cylinder's axis"));
  k.push_back(number("grid.middle_offset_m", "m", positive(), "r: the body sphere's centre from the middle axis"));
  k.push_back(number("grid.start_angle_deg", "deg", above_open(0.0, 90.0, "an angle in (0, 90) deg"),
                     "phi0: the body sphere's start angle from the lowest point of its circle"));
  k.push_back(number("grid.required_climb_m", "m", positive(), "the climb the middle domain must be able to give"));
  k.push_back(number("grid.min_gap_m", "m", positive(), "room kept between nested domains"));
  k.push_back(number("grid.min_ground_gap_m", "m", positive(), "room kept under the middle domain"));
  // [cfd]
  k.push_back(number("cfd.speed_of_sound_mps", "m/s", positive(), "U: the flow solver's speed unit"));
  k.push_back(number("cfd.courant", "", positive(), "disk mode: sets the flow step from the hover wake's speed"));
  k.push_back(number("cfd.rotor_turn_deg", "deg", above_open(0.0, 90.0, "an angle in (0, 90] deg"),
                     "blades mode: the largest rotor turn per flow step"));
  k.push_back(number("cfd.spinup_s", "s", non_negative(), "held start: rotors from rest to the hover speed"));
  k.push_back(integer("cfd.sub_iterations", whole_from(1), "1: explicit coupling; more: each step repeated with relaxed loads"));
  k.push_back(number("cfd.relaxation", "", above_open(0.0, 1.0, "a number in (0, 1]"), "the sub-iterations' load relaxation"));
  k.push_back(number("cfd.inner_cfl", "", positive(), "the inner loop's pseudo-time Courant number"));
  k.push_back(integer("cfd.inner_max_iterations", whole_from(1), "the iteration cap per flow step"));
  k.push_back(number("cfd.inner_relative_drop", "", non_negative(), "the residual drop that ends a step"));
  k.push_back(number("cfd.inner_absolute_floor", "", non_negative(), "the RMS residual (solver units) that ends a step"));
  k.push_back(integer("cfd.inner_min_iterations", whole_from(0), "iterations before the floor may end a step"));
  k.push_back(integer("cfd.inner_freeze_limiter_after", whole_from(0),
                      "iterations after which the limiters are held for the step (0: never)"));
  k.push_back(integer("cfd.inner_freeze_limiter_span", whole_from(1),
                      "the held limiters are the smallest of this many iterations up to the hold"));
  k.push_back(choice("cfd.inner_scheme", inner_schemes(), "the dual-time inner scheme"));
  k.push_back(number("cfd.flux_level", "", between(0.5, 1.0), "theta: fluxes at q^n + theta (q^{n+1} - q^n)"));
  add_flux_keys(k, "cfd");
  k.push_back(integer("cfd.inner_sweep_blocks", whole_from(1), "lu-sgs, newton-krylov: cell ranges that sweep in parallel"));
  k.push_back(integer("cfd.inner_krylov_dimension", whole_from(1), "newton-krylov: Jacobian products per iteration, at most"));
  k.push_back(number("cfd.inner_krylov_tolerance", "", above_open(0.0, 1.0, "a number in (0, 1)"),
                     "newton-krylov: the linear residual's drop that ends them"));
  k.push_back(choice("cfd.disk_loading", {"uniform", "linear"}, "actuator disks' thrust per unit area (linear: in r / R)"));
  k.push_back(number("cfd.disk_thickness_m", "m", positive(), "thickness of the disks' cell layer"));
  k.push_back(boolean("cfd.swirl", "the disks turn the air with the rotors' torque"));
  k.push_back(number("cfd.interface_sliver_fraction", "", Bounds{0.0, 0.5, false, "a fraction in [0, 0.5]"},
                     "sliding interfaces: overlaps under this fraction of the smaller face get no sub-face"));
  k.push_back(number("cfd.footprint_speed_mps", "m/s", positive(), "the ground footprint: where the ground wind reaches this"));
  k.push_back(integer("cfd.output_every", whole_from(0), "flow steps between saved flow fields (0: the last only)",
                      R::may_change));
  k.push_back(integer("cfd.checkpoint_every", whole_from(0), "flow steps between checkpoints (0: none)", R::may_change));
  k.push_back(number("cfd.inner_max_capped_fraction", "", between(0.0, 1.0),
                     "a warning when more of the flow steps than this end at the iteration cap", R::may_change));
  // [propcal]
  k.push_back(KeySpec{"propcal.speed_ratios", KeyKind::numbers, "", above_open(0.0, 3.0, "a ratio in (0, 3]"),
                      std::vector<std::string>{}, R::not_flown, "the speeds run, as fractions of the hover speed", false, {}});
  k.push_back(number("propcal.rotor_turn_deg", "deg", above_open(0.0, 90.0, "an angle in (0, 90] deg"),
                     "rotor turn per flow step", R::not_flown));
  k.push_back(number("propcal.spinup_revolutions", "", non_negative(), "turned while the speed ramps up", R::not_flown));
  k.push_back(number("propcal.revolutions", "", positive(), "turned in all, the spin-up included", R::not_flown));
  k.push_back(number("propcal.average_revolutions", "", positive(), "the last ones, whose loads are fitted", R::not_flown));
  k.push_back(number("propcal.far_field_radius_R", "R", above_open(1.0, 1e3, "a number > 1"),
                     "far-field cylinder's radius, in rotor radii", R::not_flown));
  k.push_back(number("propcal.far_field_above_R", "R", positive(), "far field above the rotor", R::not_flown));
  k.push_back(number("propcal.far_field_below_R", "R", positive(), "far field below the rotor (the wake's side)",
                     R::not_flown));
  return k;
}

const std::vector<KeySpec>& keys() {
  static const std::vector<KeySpec> k = make_keys();
  return k;
}

std::string table_of(const std::string& key) {
  const std::size_t dot = key.rfind('.');
  return dot == std::string::npos ? std::string() : key.substr(0, dot);
}

std::string_view restart_text(OnRestart r) {
  switch (r) {
    case OnRestart::refuse: return "refused";
    case OnRestart::may_change: return "may change";
    case OnRestart::not_flown: return "may change (not flown)";
  }
  return "";
}

std::string accepted(const KeySpec& k) {
  switch (k.kind) {
    case KeyKind::boolean: return "true or false";
    case KeyKind::choice: {
      std::vector<std::string> quoted;
      for (const std::string& c : k.choices) quoted.push_back(fmt::format("`\"{}\"`", c));
      return fmt::format("{}", fmt::join(quoted, ", "));
    }
    case KeyKind::text: return "a string";
    case KeyKind::vector3: return fmt::format("three numbers, each {}", k.bounds.text);
    case KeyKind::numbers: return fmt::format("numbers, each {}", k.bounds.text);
    default: return k.bounds.text;
  }
}

}  // namespace

std::string_view to_string(KeyKind kind) {
  switch (kind) {
    case KeyKind::number: return "number";
    case KeyKind::integer: return "integer";
    case KeyKind::boolean: return "boolean";
    case KeyKind::choice: return "choice";
    case KeyKind::text: return "text";
    case KeyKind::vector3: return "3 numbers";
    case KeyKind::numbers: return "numbers";
  }
  return "";
}

std::span<const KeySpec> flight_case_keys() { return keys(); }

const KeySpec* find_flight_case_key(std::string_view name) {
  static const std::map<std::string, const KeySpec*, std::less<>> index = [] {
    std::map<std::string, const KeySpec*, std::less<>> m;
    for (const KeySpec& k : keys()) m.emplace(k.name, &k);
    return m;
  }();
  const auto it = index.find(name);
  return it == index.end() ? nullptr : it->second;
}

const KeySpec& flight_case_key(std::string_view name) {
  const KeySpec* k = find_flight_case_key(name);
  if (k == nullptr) throw std::logic_error(fmt::format("case key '{}' is not registered", name));
  return *k;
}

std::string key_reference(std::span<const KeySpec> specs,
                          const std::function<std::optional<std::string>(const KeySpec&)>& default_of, bool restart) {
  std::string out;
  std::string table;
  for (const KeySpec& k : specs) {
    if (const std::string t = table_of(k.name); t != table) {
      table = t;
      out += restart ? fmt::format("\n### [{}]\n\n| key | kind | unit | default | accepted | restart | meaning |\n"
                                   "| --- | --- | --- | --- | --- | --- | --- |\n", table)
                     : fmt::format("\n### [{}]\n\n| key | kind | unit | default | accepted | meaning |\n"
                                   "| --- | --- | --- | --- | --- | --- |\n", table);
    }
    const std::optional<std::string> d = default_of(k);
    const std::string shown = !d ? std::string("required") : k.default_from_case.empty() ? fmt::format("`{}`", *d) : *d;
    out += fmt::format("| `{}` | {} | {} | {} | {} |", k.name.substr(table.size() + 1), to_string(k.kind),
                       k.unit.empty() ? "-" : k.unit, shown, accepted(k));
    out += restart ? fmt::format(" {} | {} |\n", restart_text(k.restart), k.what) : fmt::format(" {} |\n", k.what);
  }
  return out;
}

std::string case_key_reference(const CaseFile& c) {
  return key_reference(keys(), [&](const KeySpec& k) { return c.default_of(k.name); }, true);
}

}  // namespace evtol::app
