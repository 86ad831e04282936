#include "control/allocation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace evtol::control {

namespace {

using Eigen::VectorXd;

constexpr int col(Channel c) { return static_cast<int>(channel_index(c)); }

void validate_limits(const SpeedLimits& limits) {
  if (!(std::isfinite(limits.min_radps) && std::isfinite(limits.max_radps)) ||
      limits.min_radps > limits.max_radps)
    throw std::invalid_argument("speed limits must be finite with min_radps <= max_radps");
}

// Interval of t such that min <= base + t * column <= max for every propeller; base must
// already lie within the limits, so the interval contains 0.
HandlingRange scalar_room(const VectorXd& base, const VectorXd& column, const SpeedLimits& limits) {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < column.size(); ++i) {
    const double c = column(i);
    if (c > 0.0) {
      hi = std::min(hi, (limits.max_radps - base(i)) / c);
      lo = std::max(lo, (limits.min_radps - base(i)) / c);
    } else if (c < 0.0) {
      hi = std::min(hi, (limits.min_radps - base(i)) / c);
      lo = std::max(lo, (limits.max_radps - base(i)) / c);
    }
  }
  // Round-off can push a bound a hair past zero; zero is always feasible here.
  return HandlingRange{std::min(lo, 0.0), std::max(hi, 0.0)};
}

}  // namespace

SpeedLimits default_speed_limits(double hover_omega_radps) {
  if (!(std::isfinite(hover_omega_radps) && hover_omega_radps > 0.0))
    throw std::invalid_argument("default_speed_limits: hover speed must be positive");
  return SpeedLimits{kDefaultMinSpeedFraction * hover_omega_radps,
                     kDefaultMaxSpeedFraction * hover_omega_radps};
}

Allocation allocate(const MixingTable& mixing, const Handling& demand, const SpeedLimits& limits) {
  validate_limits(limits);
  if (!as_vector(demand).allFinite())
    throw std::invalid_argument("allocate: non-finite handling demand");
  if (mixing.rows() == 0) throw std::invalid_argument("allocate: a mixing table without propellers");
  const VectorXd collective = mixing.col(col(Channel::throttle));
  const double c = collective(0);
  if (!(c > 0.0) || (collective.array() != c).any())
    throw std::invalid_argument("allocate: the throttle column must be one positive constant");

  // 1. Roll/pitch, scaled together if their spread cannot fit at any collective.
  VectorXd roll_pitch = mixing.col(col(Channel::aileron)) * demand.aileron +
                       mixing.col(col(Channel::elevator)) * demand.elevator;
  const double spread = roll_pitch.maxCoeff() - roll_pitch.minCoeff();
  const double range = limits.max_radps - limits.min_radps;
  double scale = 1.0;
  if (spread > range) {
    scale = range / spread;
    roll_pitch *= scale;
  }

  // 2. Thrust: the collective closest to the demand that keeps roll/pitch inside the limits.
  const double t_lo = (limits.min_radps - roll_pitch.minCoeff()) / c;
  const double t_hi = (limits.max_radps - roll_pitch.maxCoeff()) / c;
  const double throttle =
      t_lo <= t_hi ? std::clamp(demand.throttle, t_lo, t_hi) : 0.5 * (t_lo + t_hi);
  VectorXd base = collective * throttle + roll_pitch;
  base = base.cwiseMax(limits.min_radps).cwiseMin(limits.max_radps);

  // 3. Yaw: whatever room is left, nothing else is moved for it.
  const VectorXd yaw_column = mixing.col(col(Channel::rudder));
  const HandlingRange room = scalar_room(base, yaw_column, limits);
  const double rudder = std::clamp(demand.rudder, room.min, room.max);

  Allocation out{};
  out.omega_radps.resize(static_cast<std::size_t>(mixing.rows()));
  for (Eigen::Index i = 0; i < mixing.rows(); ++i)
    out.omega_radps[static_cast<std::size_t>(i)] =
        std::clamp(base(i) + rudder * yaw_column(i), limits.min_radps, limits.max_radps);
  out.allocated = Handling{throttle, scale * demand.aileron, rudder, scale * demand.elevator};
  out.unallocated = handling_from_vector(as_vector(demand) - as_vector(out.allocated));
  return out;
}

HandlingRange handling_range(Channel channel, double hover_omega_radps, const SpeedLimits& limits) {
  validate_limits(limits);
  if (!(hover_omega_radps >= limits.min_radps && hover_omega_radps <= limits.max_radps))
    throw std::invalid_argument("handling_range: hover speed outside the speed limits");
  if (channel == Channel::throttle)
    return HandlingRange{limits.min_radps - hover_omega_radps,
                         limits.max_radps - hover_omega_radps};
  const double room =
      std::min(limits.max_radps - hover_omega_radps, hover_omega_radps - limits.min_radps);
  return HandlingRange{-room, room};
}

}  // namespace evtol::control
