#pragma once
// The settings of a coupled CFD flight (`evtol fly --aero disk|blades`), as plain data: the
// reference units of the flow solver, the physical time step's rule, the start, the inner
// iterations, the actuator disks and what is recorded. The app reads them from the case's [cfd]
// table (examples/takeoff_yaw/alt12.toml documents every key).
#include "mgfv/actuator_disk.hpp"
#include "mgfv/dual_time.hpp"
#include "mgfv/euler_operator.hpp"

namespace evtol::cfd {

/// The flow solver's units (DESIGN.md, the paper's Sec. 3.2): lengths over L, speeds over U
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
  // interval, the interval split into whole flow steps. On the tiny grid the inner loop's 30
  // iterations drop the residual twentyfold at 0.125 (0.5 ms), but only by half at 0.5 (2 ms),
  // where the flow diverges at the arms between the rotors once the wake has formed.
  // blades: the largest turn of a rotor per step at the top speed limit, the control interval
  // split into whole flow steps.
  double courant = 0.125;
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
  mgfv::DualTimeSettings inner{3.0, 30, 1e-2, 1e-13};
  mgfv::OperatorSettings flow{};
  // Actuator disks (disk mode): one per rotor, radius = the rotor's, this thick along its axis.
  mgfv::DiskLoading loading = mgfv::DiskLoading::linear;
  double disk_thickness_m = 0.2;
  bool swirl = true;
  // The ground footprint: where the ground-level wind reaches this speed.
  double footprint_speed_mps = 10.0;
};

}  // namespace evtol::cfd
