#include "control/step_response.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace evtol::control {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

void validate(const LoopSettings& s, double step, double duration_s) {
  if (!(std::isfinite(s.interval_s) && s.interval_s > 0.0))
    throw std::invalid_argument("step_response: interval_s must be positive");
  if (!(std::isfinite(s.motor_lag_s) && s.motor_lag_s >= 0.0))
    throw std::invalid_argument("step_response: motor_lag_s must be non-negative");
  if (!(s.handling_min <= s.handling_max))
    throw std::invalid_argument("step_response: handling_min must not exceed handling_max");
  if (!(std::isfinite(step) && step != 0.0))
    throw std::invalid_argument("step_response: step must be finite and non-zero");
  if (!(std::isfinite(duration_s) && duration_s > 0.0))
    throw std::invalid_argument("step_response: duration_s must be positive");
}

// Time at which the sampled, normalised output first reaches `level` (linear between samples).
double first_crossing(const std::vector<double>& t, const std::vector<double>& z, double level) {
  for (std::size_t k = 0; k < z.size(); ++k) {
    if (z[k] >= level) {
      if (k == 0) return t[0];
      return t[k - 1] + (level - z[k - 1]) / (z[k] - z[k - 1]) * (t[k] - t[k - 1]);
    }
  }
  return kInf;
}

double settling_time(const std::vector<double>& t, const std::vector<double>& z) {
  std::size_t last_out = z.size();
  for (std::size_t k = z.size(); k-- > 0;) {
    if (std::abs(z[k] - 1.0) > kSettlingBand) {
      last_out = k;
      break;
    }
  }
  if (last_out == z.size()) return 0.0;        // never out of the band
  if (last_out + 1 == z.size()) return kInf;   // still out at the end
  const double edge = z[last_out] < 1.0 ? 1.0 - kSettlingBand : 1.0 + kSettlingBand;
  const std::size_t k = last_out;
  return t[k] + (edge - z[k]) / (z[k + 1] - z[k]) * (t[k + 1] - t[k]);
}

}  // namespace

StepResponse step_response(const SisoPlant& plant, const PdGains& gains,
                           const LoopSettings& settings, double step, double duration_s) {
  validate(settings, step, duration_s);
  const double dt = settings.interval_s;
  const double lag = settings.motor_lag_s;
  const double g = plant.gain;
  const double f = plant.feedthrough;
  const auto n = static_cast<std::size_t>(std::ceil(duration_s / dt - 1e-9));
  const double decay = lag > 0.0 ? std::exp(-dt / lag) : 0.0;

  PdLaw pd(gains, dt);
  pd.set_previous_error(0.0);  // at rest with a zero target before the step

  StepResponse r{};
  r.t_s.reserve(n + 1);
  r.output.reserve(n + 1);
  r.handling.reserve(n + 1);
  r.peak_abs_handling = 0.0;
  r.saturated = false;

  double y = 0.0;  // plant output
  double u = 0.0;  // handling as it reaches the rotors (after the lag)
  double y_max = 0.0, y_min = 0.0;
  const auto note = [&](double value) {
    y_max = std::max(y_max, value);
    y_min = std::min(y_min, value);
  };

  for (std::size_t k = 0; k <= n; ++k) {
    r.t_s.push_back(static_cast<double>(k) * dt);
    r.output.push_back(y);
    const double command = pd.update(step - y);
    const double h = std::clamp(command, settings.handling_min, settings.handling_max);
    r.saturated = r.saturated || h != command;
    r.handling.push_back(h);
    r.peak_abs_handling = std::max(r.peak_abs_handling, std::abs(h));
    if (k == n) break;

    double y_end, u_end;
    if (lag > 0.0) {
      // u(s) = h + (u0 - h) e^{-s/lag}; y(s) = y0 + g int u + f (u(s) - u0).
      const double du = u - h;
      u_end = h + du * decay;
      y_end = y + g * (h * dt + du * lag * (1.0 - decay)) + f * (u_end - u);
      // dy/ds = g h + du (g - f/lag) e^{-s/lag} has at most one zero inside the interval.
      const double b = du * (g - f / lag);
      if (b != 0.0) {
        const double q = -g * h / b;  // e^{-s/lag} at the extremum
        if (q > decay && q < 1.0) {
          const double s = -lag * std::log(q);
          note(y + g * (h * s + du * lag * (1.0 - q)) + f * du * (q - 1.0));
        }
      }
    } else {
      // The command reaches the rotors at once: the feedthrough jumps, then y is linear.
      const double y_plus = y + f * (h - u);
      note(y_plus);
      y_end = y_plus + g * h * dt;
      u_end = h;
    }
    y = y_end;
    u = u_end;
    note(y);
  }

  std::vector<double> z(r.output.size());
  for (std::size_t k = 0; k < z.size(); ++k) z[k] = r.output[k] / step;
  r.rise_time_s = first_crossing(r.t_s, z, 0.9) - first_crossing(r.t_s, z, 0.1);
  if (std::isnan(r.rise_time_s)) r.rise_time_s = kInf;
  const double extreme = step > 0.0 ? y_max : y_min;
  r.overshoot_fraction = std::max(0.0, extreme / step - 1.0);
  r.settling_time_s = settling_time(r.t_s, z);
  return r;
}

}  // namespace evtol::control
