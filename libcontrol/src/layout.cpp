#include "control/layout.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace evtol::control {

namespace {

void require_positive(double value, const char* name) {
  if (!(std::isfinite(value) && value > 0.0))
    throw std::invalid_argument(std::string("coaxial_quad_layout: ") + name +
                                " must be positive and finite");
}

}  // namespace

Layout coaxial_quad_layout(const CoaxialLayoutParams& params) {
  require_positive(params.half_length_x_m, "half_length_x_m");
  require_positive(params.half_width_z_m, "half_width_z_m");
  require_positive(params.coaxial_spacing_m, "coaxial_spacing_m");
  if (!std::isfinite(params.mid_height_y_m))
    throw std::invalid_argument("coaxial_quad_layout: mid_height_y_m must be finite");

  Layout layout{};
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

void validate_layout(const Layout& layout) {
  int spin_balance = 0;
  for (std::size_t i = 0; i < layout.propellers.size(); ++i) {
    const Propeller& p = layout.propellers[i];
    const std::string name = "propeller " + std::to_string(i + 1);
    if (!p.position_m.allFinite())
      throw std::invalid_argument("validate_layout: " + name + " has a non-finite position");
    // Table 4 needs a side (sign of z) and a front/rear (sign of x) for every rotor.
    if (p.position_m.x() == 0.0)
      throw std::invalid_argument("validate_layout: " + name +
                                  " lies on the pitch axis (x = 0): front/rear undefined");
    if (p.position_m.z() == 0.0)
      throw std::invalid_argument("validate_layout: " + name +
                                  " lies on the roll axis (z = 0): side undefined");
    spin_balance += p.spin == Spin::clockwise ? 1 : -1;
  }
  if (spin_balance != 0)
    throw std::invalid_argument(
        "validate_layout: unequal numbers of clockwise and counter-clockwise rotors");
}

}  // namespace evtol::control
