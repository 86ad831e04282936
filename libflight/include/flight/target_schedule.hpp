#pragma once
// What the controller is asked to hold, step by step: the paper's takeoff -> climb -> yaw
// scenario (Eq. 6, yaw from 1 m below the target, a target that may change in flight) or a
// plain step of the rate targets (the step tests that compare the 6-DOF flight with the linear
// models, the paper's Fig. 6).
#include <limits>
#include <optional>

#include "control/flight_targets.hpp"
#include "rigid/state.hpp"

namespace evtol::flight {

class TargetSchedule {
 public:
  virtual ~TargetSchedule() = default;
  /// Targets for the control step at t_s; the altitude is the world y of the centre of mass.
  virtual evtol::control::RateTargets targets(double t_s, const evtol::rigid::State& state) = 0;
  [[nodiscard]] virtual bool yawing() const { return false; }
  [[nodiscard]] virtual double target_altitude_m() const { return std::numeric_limits<double>::quiet_NaN(); }
};

/// A new target altitude taken up when the aircraft first passes `at_altitude_m`.
struct TargetChange {
  double at_altitude_m;
  double new_target_altitude_m;
};

class TakeoffYawSchedule final : public TargetSchedule {
 public:
  TakeoffYawSchedule(double target_altitude_m, std::optional<TargetChange> change,
                     const evtol::control::FlightTargetSettings& settings)
      : targets_(target_altitude_m, settings), change_(change) {}

  evtol::control::RateTargets targets(double /*t_s*/, const evtol::rigid::State& state) override {
    const double altitude = state.position.y();
    if (change_ && altitude >= change_->at_altitude_m) {
      targets_.set_target_altitude(change_->new_target_altitude_m);
      change_.reset();
    }
    return targets_.update(altitude);
  }
  [[nodiscard]] bool yawing() const override { return targets_.yawing(); }
  [[nodiscard]] double target_altitude_m() const override { return targets_.target_altitude_m(); }

 private:
  evtol::control::FlightTargets targets_;
  std::optional<TargetChange> change_;
};

/// Zero targets before `at_s`, `after` from then on.
class StepSchedule final : public TargetSchedule {
 public:
  StepSchedule(double at_s, evtol::control::RateTargets after) : at_s_(at_s), after_(after) {}
  evtol::control::RateTargets targets(double t_s, const evtol::rigid::State& /*state*/) override {
    return t_s >= at_s_ ? after_ : evtol::control::RateTargets{0.0, 0.0, 0.0, 0.0};
  }

 private:
  double at_s_;
  evtol::control::RateTargets after_;
};

}  // namespace evtol::flight
