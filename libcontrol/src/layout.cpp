#include "control/layout.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include "common/checks.hpp"

namespace evtol::control {

namespace {

}  // namespace

Layout coaxial_quad_layout(const CoaxialLayoutParams& params) {
  constexpr const char* where = "coaxial_quad_layout";
  evtol::require_positive(params.half_length_x_m, std::string(where) + ": half_length_x_m");
  evtol::require_positive(params.half_width_z_m, std::string(where) + ": half_width_z_m");
  evtol::require_positive(params.coaxial_spacing_m, std::string(where) + ": coaxial_spacing_m");
  if (!std::isfinite(params.mid_height_y_m))
    throw std::invalid_argument("coaxial_quad_layout: mid_height_y_m must be finite");

  Layout layout{};
  layout.propellers.resize(kPropellerTable.size());
  for (std::size_t i = 0; i < kPropellerTable.size(); ++i) {
    const PropellerPlace& place = kPropellerTable[i];
    const double x = place.fore_aft == ForeAft::front ? params.half_length_x_m
                                                      : -params.half_length_x_m;
    const double z = place.side == Side::starboard ? params.half_width_z_m
                                                   : -params.half_width_z_m;
    const double half_gap = 0.5 * params.coaxial_spacing_m;
    const double y = params.mid_height_y_m + (place.level == Level::upper ? half_gap : -half_gap);
    layout.propellers[i] = Propeller{Eigen::Vector3d(x, y, z), place.spin};
  }
  validate_layout(layout);
  return layout;
}

Layout ring_layout(const RingLayoutParams& params) {
  constexpr const char* where = "ring_layout";
  if (params.rotors < 4 || params.rotors % 2 != 0)
    throw std::invalid_argument(std::string(where) + ": rotors must be an even number of at least 4, got " +
                                std::to_string(params.rotors));
  evtol::require_positive(params.radius_m, std::string(where) + ": radius_m");
  if (!std::isfinite(params.height_m) || !std::isfinite(params.first_azimuth_deg))
    throw std::invalid_argument(std::string(where) + ": height_m and first_azimuth_deg must be finite");
  Layout layout{};
  for (int k = 0; k < params.rotors; ++k) {
    const double azimuth = (params.first_azimuth_deg + 360.0 * k / params.rotors) * std::numbers::pi / 180.0;
    // Azimuth from +x towards +z; sin/cos of the axes' multiples leave ~1e-16 that the mixing snaps.
    const Eigen::Vector3d at(params.radius_m * std::cos(azimuth), params.height_m, params.radius_m * std::sin(azimuth));
    layout.propellers.push_back(Propeller{at, k % 2 == 0 ? Spin::clockwise : Spin::counter_clockwise});
  }
  validate_layout(layout);
  return layout;
}

void validate_layout(const Layout& layout) {
  if (layout.count() < 4)
    throw std::invalid_argument("validate_layout: a layout needs at least 4 propellers, got " +
                                std::to_string(layout.count()));
  int spin_balance = 0;
  bool port = false, starboard = false, front = false, rear = false;
  for (std::size_t i = 0; i < layout.propellers.size(); ++i) {
    const Propeller& p = layout.propellers[i];
    const std::string name = "propeller " + std::to_string(i + 1);
    if (!p.position_m.allFinite())
      throw std::invalid_argument("validate_layout: " + name + " has a non-finite position");
    port = port || p.position_m.z() < 0.0;
    starboard = starboard || p.position_m.z() > 0.0;
    front = front || p.position_m.x() > 0.0;
    rear = rear || p.position_m.x() < 0.0;
    spin_balance += p.spin == Spin::clockwise ? 1 : -1;
  }
  // Roll and pitch both ways need rotors on both sides of each axis.
  if (!(port && starboard))
    throw std::invalid_argument("validate_layout: no rotor on one side of the roll axis (z < 0 and z > 0 needed)");
  if (!(front && rear))
    throw std::invalid_argument("validate_layout: no rotor on one side of the pitch axis (x > 0 and x < 0 needed)");
  if (spin_balance != 0)
    throw std::invalid_argument(
        "validate_layout: unequal numbers of clockwise and counter-clockwise rotors");
}

}  // namespace evtol::control
