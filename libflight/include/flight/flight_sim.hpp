#pragma once
// The flight loop of model mode: each control interval the controller reads the state, the
// propellers take its speeds (at once, or through a first-order motor lag), and the rigid body
// is stepped under the aerodynamic loads, gravity and the rotors' own angular momentum.
#include <functional>
#include <vector>

#include "control/allocation.hpp"
#include "control/controller.hpp"
#include "control/handling.hpp"
#include "control/layout.hpp"
#include "control/propeller_law.hpp"
#include "flight/aero_model.hpp"
#include "flight/target_schedule.hpp"
#include "rigid/model.hpp"
#include "rigid/state.hpp"

namespace evtol::flight {

/// The fixed description of the flying aircraft (Pinocchio-style: apart from the state).
struct Airframe {
  evtol::rigid::Model body;                // mass and inertia tensor about the centre of mass
  evtol::control::Layout layout;           // rotor centres relative to the centre of mass
  double rotor_inertia_kgm2 = 0.0;  // each rotor about its own axis
  double g = 9.80665;
};

struct FlightSettings {
  double interval_s = 0.002;  // physical step = control interval
  double end_time_s = 30.0;
  double motor_lag_s = 0.0;   // 0: the rotors take the commanded speed at once
  evtol::control::ControllerSettings controller;
};

/// One row of the history, at the start of a control interval.
struct FlightSample {
  double t_s = 0.0;
  evtol::rigid::State state;
  evtol::control::Handling handling{};              // the controller's demand (throttle absolute)
  evtol::control::Handling unallocated{};           // what the speed limits left out
  evtol::control::PropellerSpeeds omega_radps{};    // the rotors' speeds over the interval's start
  Eigen::Vector3d aero_force_world_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d aero_torque_body_Nm = Eigen::Vector3d::Zero();
  double rotor_torque_y_Nm = 0.0;            // yaw reaction of the rotors' spin-up (body y)
  double target_altitude_m = 0.0;
  bool yawing = false;
};

/// Rotor speeds over one control interval, from `start` towards `command` with time constant
/// `lag` (exact solution of the first-order lag; lag 0: the command from the interval's start on).
struct RotorSpeeds {
  evtol::control::PropellerSpeeds start{}, command{};
  double lag_s = 0.0;

  [[nodiscard]] evtol::control::PropellerSpeeds at(double tau) const;
  [[nodiscard]] evtol::control::PropellerSpeeds rate_at(double tau) const;
  /// The angle each rotor turns through (its speed's integral) from the interval's start to tau.
  [[nodiscard]] evtol::control::PropellerSpeeds turn(double tau) const;
};

/// The flight loop one control interval at a time, for the model-mode loop below and for the
/// coupled CFD flight, which changes the aerodynamic model between intervals (loads held from
/// its last flow step). Each interval: sample() runs the controller at the interval's start
/// and records the row; advance() steps the rigid body over the interval under `aero`.
class FlightStepper {
 public:
  /// Throws std::invalid_argument for a nonpositive interval or a negative lag.
  FlightStepper(const Airframe& airframe, const FlightSettings& settings, TargetSchedule& schedule,
                const evtol::rigid::State& initial = {});

  /// The controller's update at time(): sets the rotors' command for the interval and returns
  /// the interval's row (loads from `aero` at its start).
  const FlightSample& sample(const AerodynamicModel& aero);
  /// Steps over the interval whose row sample() just made. Throws std::runtime_error if the
  /// state stops being finite, std::logic_error without a sample() before.
  void advance(const AerodynamicModel& aero);

  [[nodiscard]] double time() const { return static_cast<double>(intervals_) * settings_.interval_s; }
  [[nodiscard]] long intervals() const { return intervals_; }
  [[nodiscard]] const evtol::rigid::State& state() const { return state_; }
  /// The rotors over the current interval (valid after sample()).
  [[nodiscard]] const RotorSpeeds& rotors() const { return rotors_; }
  [[nodiscard]] const FlightSettings& settings() const { return settings_; }
  /// After copying a stepper together with its schedule (to repeat an interval from a committed
  /// state), points the copy at the copied schedule.
  void rebind(TargetSchedule& schedule) { schedule_ = &schedule; }

 private:
  const Airframe* airframe_;
  FlightSettings settings_;
  TargetSchedule* schedule_;
  evtol::control::Controller controller_;
  evtol::rigid::State state_;
  RotorSpeeds rotors_;
  FlightSample row_;
  long intervals_ = 0;
  bool sampled_ = false;
};

/// Called now and then with the simulated time; return false to stop early.
using FlightProgress = std::function<bool(double t_s)>;

/// Flies from `initial` (rotors at the hover speed) until end_time_s. Throws
/// std::runtime_error if the state stops being finite.
std::vector<FlightSample> simulate(const Airframe& airframe, const FlightSettings& settings,
                                   const AerodynamicModel& aero, TargetSchedule& schedule,
                                   const evtol::rigid::State& initial = {}, const FlightProgress& progress = {});

}  // namespace evtol::flight
