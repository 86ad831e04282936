#include "control/controller.hpp"

#include <cmath>
#include <stdexcept>

namespace evtol::control {

namespace {

const ControllerSettings& validated(const ControllerSettings& s) {
  if (!(std::isfinite(s.hover_omega_radps) && s.hover_omega_radps > 0.0))
    throw std::invalid_argument("Controller: hover_omega_radps must be positive");
  return s;
}

}  // namespace

Controller::Controller(const ControllerSettings& settings)
    : settings_(validated(settings)),
      climb_(settings.gains.throttle, settings.interval_s),
      roll_(settings.gains.aileron, settings.interval_s),
      yaw_(settings.gains.rudder, settings.interval_s),
      pitch_(settings.gains.elevator, settings.interval_s) {}

ControlOutput Controller::update(const RateTargets& targets, const RateMeasurement& measured) {
  ControlOutput out{};
  out.demanded.throttle =
      settings_.hover_omega_radps + climb_.update(targets.climb_mps - measured.climb_mps);
  out.demanded.aileron = roll_.update(targets.roll_radps - measured.roll_radps);
  out.demanded.rudder = yaw_.update(targets.yaw_radps - measured.yaw_radps);
  out.demanded.elevator = pitch_.update(targets.pitch_radps - measured.pitch_radps);
  out.allocation = allocate(settings_.mixing, out.demanded, settings_.limits);
  return out;
}

void Controller::reset() {
  climb_.reset();
  roll_.reset();
  yaw_.reset();
  pitch_.reset();
}

}  // namespace evtol::control
