#pragma once
// The coupled CFD flight (`evtol fly --aero disk|blades`), step by step as in the paper's
// Sec. 2.3: the aerodynamic loads of the last flow step -> the rigid-body and controller steps
// -> the grids moved to the new pose -> the inner iterations of the flow step.
//
// Time line. Flow steps and control intervals nest: in `disk` mode a flow step spans a whole
// number of control intervals, in `blades` mode a control interval a whole number of flow
// steps (CfdSettings' rules). A block is one of the larger: the flight loop runs its control
// intervals first (the loads held from the flow steps of the block before: explicit staggered
// coupling), then the flow follows the aircraft through the block, its poses in between
// interpolated (centre of mass linearly, attitude by slerp, rotor angles exactly from the
// rotors' speeds). The run starts with the spin-up: still air, the aircraft held at its start
// pose while the rotors ramp from rest to the hover speed (CfdSettings::spinup_s, rounded to
// whole flow steps; flight times are negative there), then it is released to the controller.
//
// What acts on the aircraft: in `disk` mode the rotors' thrust A w^2 and torque B w^2 along the
// rotor axes (the disks give the air the same loads, at the block's mean w^2) plus the
// pressure force and moment on the aircraft's walls (fuselage, arms, hubs); in `blades` mode
// the pressure on every wall, blades included. The disk-mode rotor domains do not turn (the
// disks carry the swirl; a turning faceted hub would only stir the air).
//
// Restart: each flow step leaves a FlowStepRecord with everything the flight loop took from the
// flow. replay() runs the flight loop of a step with its recorded loads and no flow, so a
// restart replays the records up to its checkpoint, takes the checkpoint's flow state and goes
// on: the same operations in the same order, the same history bit for bit.
#include <array>
#include <optional>
#include <vector>

#include "fsi/aircraft_tree.hpp"
#include "fsi/cfd_settings.hpp"
#include "fsi/domain_motion.hpp"
#include "fsi/ground_footprint.hpp"
#include "fsi/held_loads.hpp"
#include "flight/flight_case.hpp"
#include "flight/flight_sim.hpp"
#include "grid/grid_layout.hpp"
#include "sliding/tree_flow.hpp"

namespace evtol::fsi {

/// What one flow step gave the flight (SI), and how its inner loop went.
struct FlowStepRecord {
  HeldWrench applied;             // the loads the flight loop held over the step
  HeldWrench loads;               // pressure force and moment on the aircraft's walls
  double footprint_m = 0.0;       // ground_footprint.hpp, at the step's end
  double max_ground_wind_mps = 0.0;
  int inner_iterations = 0;       // of the last sub-iteration
  int residual_evaluations = 0;   // ... and their cost (evtol::mgfv::InnerReport)
  double first_residual = 0.0, final_residual = 0.0;
  int inner_stop = 0;             // evtol::mgfv::InnerStop
  int hlle_faces = 0;             // faces whose flux the step's last residual took from HLLE
  int sub_iterations = 1;
  double load_change = 0.0;       // |F_s - F_{s-1}| / |F_s| between the last two sub-iterations
};

/// One row of the history: a control interval's start (or, held, a spin-up interval's).
struct CoupledRow {
  flight::FlightSample sample;
  bool released = false;
  double footprint_m = 0.0;  // of the last flow step finished before the row
  double max_ground_wind_mps = 0.0;
};

class CoupledFlight {
 public:
  /// Throws std::invalid_argument for settings that cannot work (sub-iterations with a control
  /// interval split into flow steps, a disk with too few cells, ...), evtol::sliding::TreeError for a
  /// grid whose tags do not fit.
  CoupledFlight(const flight::FlightCase& flight_case, const flight::PreparedFlight& prepared,
                const grid::GridLayout& layout, evtol::sliding::DomainTree tree, grid::AeroMode mode,
                const CfdSettings& settings);

  [[nodiscard]] double flow_dt_s() const { return flow_dt_s_; }
  [[nodiscard]] int intervals_per_block() const { return intervals_per_block_; }
  [[nodiscard]] int steps_per_block() const { return steps_per_block_; }
  [[nodiscard]] long spinup_steps() const { return spinup_steps_; }
  /// Spin-up and flight to the case's end time, in flow steps.
  [[nodiscard]] long total_steps() const { return total_steps_; }
  [[nodiscard]] long steps_done() const { return static_cast<long>(records_.size()); }
  /// Flight time at the current step (negative during the spin-up).
  [[nodiscard]] double time_s() const;
  [[nodiscard]] bool released() const { return steps_done() >= spinup_steps_; }

  /// One flow step with everything before it. Throws evtol::mgfv::FlowError when the flow turns
  /// unphysical (the state is then that of the failed step), std::runtime_error when the
  /// rigid body's state stops being finite.
  const FlowStepRecord& step();
  /// The flight loop of the next step with the record's loads and no flow (restart).
  void replay(const FlowStepRecord& record);

  [[nodiscard]] const std::vector<CoupledRow>& history() const { return rows_; }
  [[nodiscard]] const std::vector<FlowStepRecord>& records() const { return records_; }
  [[nodiscard]] const evtol::mgfv::States& flow_state() const { return q_; }
  /// Replaces the flow state (a restart's); throws std::invalid_argument for the wrong size.
  void set_flow_state(const evtol::mgfv::States& q);
  [[nodiscard]] const evtol::sliding::TreeFlow& flow() const { return flow_; }
  [[nodiscard]] std::int32_t cells() const { return flow_.grid().topology.cells; }
  /// The composite tags of the aircraft's walls (fuselage, arms, hubs, blades).
  [[nodiscard]] const std::vector<std::int32_t>& wall_tags() const { return wall_tags_; }
  /// The aircraft's pose now (the end of the last step).
  [[nodiscard]] AircraftPose pose() const;
  [[nodiscard]] const grid::GridLayout& layout() const { return layout_; }
  [[nodiscard]] grid::AeroMode mode() const { return mode_; }
  [[nodiscard]] const CfdSettings& settings() const { return settings_; }
  /// Wall-clock seconds of the last flow step's parts.
  struct StepTimes {
    double flight = 0.0, grid_motion = 0.0, geometry = 0.0, interfaces = 0.0, sources = 0.0, inner = 0.0,
           loads = 0.0;
  };
  [[nodiscard]] const StepTimes& last_times() const { return times_; }

 private:
  // The flight loop's state: copied to repeat a block from the committed state.
  struct FlightPart {
    flight::TakeoffYawSchedule schedule;
    flight::FlightStepper stepper;
    std::array<double, 8> rotor_angle{};
    FlightPart(const FlightPart& o) : schedule(o.schedule), stepper(o.stepper), rotor_angle(o.rotor_angle) {
      stepper.rebind(schedule);
    }
    FlightPart& operator=(const FlightPart& o) {
      schedule = o.schedule;
      stepper = o.stepper;
      stepper.rebind(schedule);
      rotor_angle = o.rotor_angle;
      return *this;
    }
    FlightPart(flight::TakeoffYawSchedule s, const flight::Airframe& a, const flight::FlightSettings& f);
  };
  // A block's flight: its rows, the poses at its start and end, the rotors' mean w^2.
  struct Block {
    int steps = 1;  // flow steps in it: 1 in the spin-up, steps_per_block() in flight
    std::vector<CoupledRow> rows;
    evtol::rigid::State start, end;
    std::array<double, 8> angle_start{}, angle_end{};
    // A flight block of one control interval: the rotors' speeds over it give the exact angle
    // inside it; otherwise (spin-up steps, blocks of whole intervals) only the ends are needed.
    std::optional<flight::RotorSpeeds> rotors;
    evtol::control::PropellerSpeeds mean_omega_squared = evtol::control::PropellerSpeeds(grid::kPropellers, 0.0);
  };

  Block fly_block(FlightPart& part) const;
  Block spinup_block(long step) const;
  [[nodiscard]] AircraftPose pose_in(const Block& b, double fraction) const;
  FlowStepRecord flow_step(const Block& b, int sub);
  void hold_loads(const FlowStepRecord& r);
  void commit(const Block& b, const FlowStepRecord& r);
  void mark_rows(std::vector<CoupledRow>& rows) const;
  [[nodiscard]] double ramp_omega(double tau_s) const;
  [[nodiscard]] double ramp_turn(double tau_s) const;

  flight::FlightCase case_;
  const flight::PreparedFlight& prepared_;
  grid::GridLayout layout_;
  grid::AeroMode mode_;
  CfdSettings settings_;
  evtol::sliding::TreeFlow flow_;
  std::vector<std::int32_t> wall_tags_;
  GroundFootprint footprint_;
  HeldLoadsModel aero_;
  FlightPart part_;
  std::optional<Block> block_;  // the current block while its flow steps go on
  int sub_ = 0;                 // the next flow step within it
  double flow_dt_s_ = 0.0;
  int intervals_per_block_ = 1, steps_per_block_ = 1;
  long spinup_steps_ = 0, total_steps_ = 0;
  evtol::mgfv::States q_;
  std::vector<CoupledRow> rows_;
  std::vector<FlowStepRecord> records_;
  std::vector<FlowStepRecord> block_records_;  // the current block's, for its mean loads
  StepTimes times_;
};

/// The flow state in SI (density kg/m^3, momentum kg/(m^2 s), total energy J/m^3) for output.
[[nodiscard]] evtol::mgfv::States to_si(const evtol::mgfv::States& q, const FlowUnits& units);

}  // namespace evtol::fsi
