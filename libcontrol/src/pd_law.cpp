#include "control/pd_law.hpp"

#include <cmath>
#include <stdexcept>

namespace evtol::control {

PdLaw::PdLaw(PdGains gains, double interval_s) : gains_(gains), interval_s_(interval_s) {
  if (!(std::isfinite(interval_s) && interval_s > 0.0))
    throw std::invalid_argument("PdLaw: interval_s must be positive");
  if (!(std::isfinite(gains.kp) && std::isfinite(gains.kd)))
    throw std::invalid_argument("PdLaw: gains must be finite");
}

double PdLaw::update(double error) {
  const double derivative =
      previous_error_ ? (error - *previous_error_) / interval_s_ : 0.0;
  previous_error_ = error;
  return gains_.kp * error + gains_.kd * derivative;
}

}  // namespace evtol::control
