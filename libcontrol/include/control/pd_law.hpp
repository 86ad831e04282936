#pragma once
// The discrete PD law of Eqs. 7-8: h = Kp e + Kd de/dt with e = r_target - r_current, the
// derivative a backward difference over the control interval. The derivative acts on the
// error, as Eq. 7 writes it, so a jump of the target kicks the handling value (the paper's
// handling values "fluctuate sharply when the target values change").
//
// First sample: the first update after construction or reset() has no previous error and uses
// a zero derivative, so switching the controller on does not kick. A caller that models a
// running loop (the step response: at rest with a zero target before t = 0) sets the previous
// error explicitly, and the step then kicks like any later target change.

#include <optional>

namespace evtol::control {

struct PdGains {
  double kp;  // handling [rad/s] per unit error
  double kd;  // handling [rad/s] per unit error rate
};

class PdLaw {
 public:
  // Throws std::invalid_argument unless interval_s > 0 and the gains are finite.
  PdLaw(PdGains gains, double interval_s);

  // One control interval: returns the handling value for this error.
  double update(double error);

  void reset() { previous_error_.reset(); }
  void set_previous_error(double error) { previous_error_ = error; }

  const PdGains& gains() const { return gains_; }
  double interval_s() const { return interval_s_; }

 private:
  PdGains gains_;
  double interval_s_;
  std::optional<double> previous_error_;
};

}  // namespace evtol::control
