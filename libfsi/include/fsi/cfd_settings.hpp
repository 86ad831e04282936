#pragma once
// The settings of a coupled CFD flight (`evtol fly --aero disk|blades`), as plain data: the
// reference units of the flow solver, the physical time step's rule, the start, the inner
// iterations, the actuator disks and what is recorded. The app reads them from the case's [cfd]
// table (examples/takeoff_yaw/alt12.toml documents every key).
#include "mgfv/actuator_disk.hpp"
#include "mgfv/dual_time.hpp"
#include "mgfv/euler_operator.hpp"
#include "sliding/sliding_interface.hpp"

namespace evtol::fsi {

/// The flow solver's units (docs/design.md, the paper's Sec. 3.2): lengths over L, speeds over U
/// (the still air's speed of sound: rho = 1, p = 1/gamma), densities over rho. The one place
/// where solver quantities become SI.
struct FlowUnits {
  double length_m = 4.0;
  double speed_mps = 340.0;
  double density_kgpm3 = 1.25;

  [[nodiscard]] double time_s() const { return length_m / speed_mps; }
  [[nodiscard]] double force_N() const { return density_kgpm3 * speed_mps * speed_mps * length_m * length_m; }
  [[nodiscard]] double moment_Nm() const { return force_N() * length_m; }
  [[nodiscard]] double pressure_Pa() const { return density_kgpm3 * speed_mps * speed_mps; }
};

struct CfdSettings {
  FlowUnits units;
  // Physical time step. disk: the convective Courant number 2 v_h dt / h of the hover wake
  // (v_h from momentum theory for one rotor carrying an eighth of the weight, h the cube root
  // of the disk cells' mean volume), rounded down to whole control intervals, or, below one
  // interval, the interval split into whole flow steps. 0.5 is 2 ms on the tiny grid, where the
  // flight and its wall loads stay within 2 % of a run at 0.5 ms (docs/results.md).
  // blades: the largest turn of a rotor per step at the top speed limit, the control interval
  // split into whole flow steps.
  double courant = 0.5;
  double rotor_turn_deg = 10.0;
  // The start: still air, the aircraft held while the rotors spin up from rest to the hover
  // speed over spinup_s (w = w0 (3 s^2 - 2 s^3), s = t / spinup_s, so thrust and its rate
  // start smoothly); at the end of the ramp the rotors' thrust equals the weight and the
  // aircraft is released to the controller (flight time 0).
  double spinup_s = 0.5;
  // Staggered coupling: 1 = explicit (the loads of step n act over step n + 1); more: each
  // step repeated from the committed state at t^n with relaxed loads.
  int sub_iterations = 1;
  double relaxation = 0.5;
  // The inner loop: implicit LU-SGS at a pseudo Courant number of 1000 (nearly a Newton step;
  // at 10 or less the error of the last step lingers) until the step's residual has dropped
  // tenfold or is below 1e-4 (RMS, solver units: a momentum error of about 0.03 m/s times the
  // density per step), 45 iterations at most. Every step iterates at least once: early in the
  // spin-up the disks' growing thrust leaves a step's first residual below the floor, and a
  // step that stopped there would drop its thrust. After 30 iterations the limiters are held for
  // the rest of the step, at their smallest over the last six iterations: in a few small cells
  // between the coaxial rotors the limiter switches from one iteration to the next, a step's
  // residual then cycles instead of converging, and holding the last iteration's values alone
  // makes each step converge to another draw of the switching. The measurements behind each
  // choice: docs/results.md, "The flow step and the inner loop".
  evtol::mgfv::DualTimeSettings inner{.cfl = 1000.0, .max_iterations = 45, .relative_drop = 0.1, .absolute_floor = 1e-4,
                               .scheme = evtol::mgfv::InnerScheme::lu_sgs, .min_iterations = 1, .freeze_limiter_after = 30,
                               .freeze_limiter_span = 6};
  // The flow operator, with the fluxes at θ = 0.6 between q^n and q^{n+1}: at 2 ms the acoustic
  // Courant number on the arms' cells is about 20, where the paper's half level (θ = 0.5) leaves
  // the acoustic modes undamped and the flow diverges at the arms between the coaxial rotors.
  evtol::mgfv::OperatorSettings flow = [] {
    evtol::mgfv::OperatorSettings s;
    s.flux_level = 0.6;
    return s;
  }();
  // Actuator disks (disk mode): one per rotor, radius = the rotor's, this thick along its axis.
  evtol::mgfv::DiskLoading loading = evtol::mgfv::DiskLoading::linear;
  double disk_thickness_m = 0.2;
  bool swirl = true;
  // The sliding interfaces: face pairs that overlap in less than 3 % of the smaller face get no
  // sub-face of their own (evtol::sliding::InterfaceSettings): a third fewer coupling faces at every
  // residual, both sides still closing exactly; the wall loads stay within 2 % of the weight of
  // a reference that keeps every overlap (fsi_coupled_slow_tests).
  evtol::sliding::InterfaceSettings interfaces{0.03};
  // The ground footprint: where the ground-level wind reaches this speed.
  double footprint_speed_mps = 10.0;
};

}  // namespace evtol::fsi
