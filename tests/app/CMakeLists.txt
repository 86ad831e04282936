# The command line: exit codes, error messages that name the file, line and key, and outputs
# that exist only when complete.
evtol_catch_test(app_tests SOURCES case_file_test.cpp json_file_test.cpp output_dir_test.cpp restart_inputs_test.cpp
                 flow_case_keys_test.cpp low_mach_keys_test.cpp LIBS evtol_app_core LABELS unit)
target_compile_definitions(app_tests PRIVATE EVTOL_FLIGHT_CASE="${PROJECT_SOURCE_DIR}/examples/takeoff_yaw/alt12.toml"
                           EVTOL_FLOW_EXAMPLES="${PROJECT_SOURCE_DIR}/examples/flow"
                           EVTOL_FLOW_TEST_CASES="${PROJECT_SOURCE_DIR}/tests/flow_app/cases")

set(_cases ${CMAKE_CURRENT_SOURCE_DIR}/cases)
set(_work ${CMAKE_CURRENT_BINARY_DIR}/work)

# One VTK render at a time on the shared virtual display.
set(EVTOL_CLI_PROPERTIES RESOURCE_LOCK display)

evtol_cli_test(help CODE 0 REGEX "tune" ARGS --help)
foreach(cmd fly tune mesh flow)
  evtol_cli_test("${cmd} --help" CODE 0 REGEX "--out" ARGS ${cmd} --help)
endforeach()
evtol_cli_test(version CODE 0 REGEX "VTK 9\\.1.*gmsh 4\\.8" ARGS --version)
evtol_cli_test("tune writes json and png" CODE 0 OUT ${_work}/tune FILES tune.json tune.png
               ARGS tune --out ${_work}/tune)
# A second run into the same folder says that it replaces the first one's results.
evtol_cli_test("tune says it replaces an earlier run's results" CODE 0 REGEX "tune holds an earlier run's results"
               ARGS tune --out ${_work}/tune)
set_tests_properties("cli: tune writes json and png" PROPERTIES FIXTURES_SETUP tune_out)
set_tests_properties("cli: tune says it replaces an earlier run's results" PROPERTIES FIXTURES_REQUIRED tune_out)
evtol_cli_test("tune with an override" CODE 0 OUT ${_work}/tune-set FILES tune.json tune.png
               ARGS tune --set propellers.motor_lag_s=0.02 --out ${_work}/tune-set)
evtol_cli_test("unknown key" CODE 2 OUT ${_work}/bad1
               REGEX "unknown_key\\.toml:53: unknown key 'control\\.intervall_s' \\(expected one of: gains, interval_s\\)"
               ARGS tune ${_cases}/unknown_key.toml --out ${_work}/bad1)
evtol_cli_test("negative mass" CODE 2 OUT ${_work}/bad2
               REGEX "negative_mass\\.toml:3: key 'aircraft\\.mass_kg': expected a positive number, got -400"
               ARGS tune ${_cases}/negative_mass.toml --out ${_work}/bad2)
evtol_cli_test("wrong type" CODE 2 OUT ${_work}/bad3
               REGEX "wrong_type\\.toml:5: key 'aircraft\\.fuselage\\.semi_axes_m': expected an array of three numbers"
               ARGS tune ${_cases}/wrong_type.toml --out ${_work}/bad3)
evtol_cli_test("bad syntax" CODE 2 OUT ${_work}/bad4 REGEX "bad_syntax\\.toml:4:[0-9]+: not valid TOML"
               ARGS tune ${_cases}/bad_syntax.toml --out ${_work}/bad4)
evtol_cli_test("bad override" CODE 2 OUT ${_work}/bad5
               REGEX "--set control\\.interval_s=-1: key 'control\\.interval_s': expected a positive number"
               ARGS tune --set control.interval_s=-1 --out ${_work}/bad5)
evtol_cli_test("unknown override" CODE 2 OUT ${_work}/bad6 REGEX "--set tune\\.yaw\\.step=1: unknown key 'tune\\.yaw\\.step'"
               ARGS tune --set tune.yaw.step=1 --out ${_work}/bad6)
evtol_cli_test("missing case file" CODE 2 REGEX "CASE" ARGS tune ${_cases}/no_such_case.toml)
# The case-key reference in docs/ is what this build generates from its registry.
evtol_cli_test("keys writes the case-key reference" CODE 0 REGEX "wrote .*case-keys\\.md"
               ARGS keys --out ${_work}/case-keys.md)
set_tests_properties("cli: keys writes the case-key reference" PROPERTIES FIXTURES_SETUP case_keys)
add_test(NAME "cli: docs/case-keys.md is the generated reference"
         COMMAND ${CMAKE_COMMAND} -E compare_files ${PROJECT_SOURCE_DIR}/docs/case-keys.md ${_work}/case-keys.md)
set_tests_properties("cli: docs/case-keys.md is the generated reference" PROPERTIES LABELS unit
                     FIXTURES_REQUIRED case_keys)
evtol_cli_test("keys --flow writes the flow case's reference" CODE 0 REGEX "wrote .*flow-case-keys\\.md"
               ARGS keys --flow --out ${_work}/flow-case-keys.md)
set_tests_properties("cli: keys --flow writes the flow case's reference" PROPERTIES FIXTURES_SETUP flow_case_keys)
add_test(NAME "cli: docs/flow-case-keys.md is the generated reference"
         COMMAND ${CMAKE_COMMAND} -E compare_files ${PROJECT_SOURCE_DIR}/docs/flow-case-keys.md ${_work}/flow-case-keys.md)
set_tests_properties("cli: docs/flow-case-keys.md is the generated reference" PROPERTIES LABELS unit
                     FIXTURES_REQUIRED flow_case_keys)
evtol_cli_test("flow without a case says it needs one" CODE 3 REGEX "not available in this build" ARGS flow)
# The CFD flight on the tiny disk grid, a few flow steps (the spin-up and the first of the
# flight), with a checkpoint; then the same run restarted from it must write the same history.
set(_cfd_short --set flight.end_time_s=0.02 --set cfd.courant=0.5 --set cfd.spinup_s=0.004
               --set cfd.checkpoint_every=5 --set cfd.output_every=5)
evtol_cli_test("fly --aero disk flies on the tiny grid" CODE 0 OUT ${_work}/fly-disk
               FILES history.csv flow_steps.csv summary.json flow.pvd flow/step_000005.vtm flow/step_000005/step_000005_10.vtu grid/outer.msh figures/altitude_yaw.png
                     figures/flow_end_iso.png figures/flow_end_slice.png
               REGEX "flow steps"
               ARGS fly --aero disk ${_cfd_short} --checkpoints ${_work}/fly-disk-checkpoints --out ${_work}/fly-disk)
evtol_cli_test("fly --aero disk restarts from its checkpoint" CODE 0 OUT ${_work}/fly-disk-restart
               FILES history.csv summary.json REGEX "restarted from .*step_00000010"
               ARGS fly --aero disk ${_cfd_short} --restart ${_work}/fly-disk-checkpoints
                    --checkpoints ${_work}/fly-disk-restart-checkpoints --out ${_work}/fly-disk-restart)
add_test(NAME "cli: fly --aero disk restart has the same history"
         COMMAND ${CMAKE_COMMAND} -E compare_files ${_work}/fly-disk/history.csv ${_work}/fly-disk-restart/history.csv)
# The inner loop's statistics say how the steps ended: the two spin-up steps start below the
# floor, and no step of this short run reaches the cap (so its drop at the cap is null).
add_test(NAME "cli: fly --aero disk counts the steps the floor ended"
         COMMAND evtol_json_check ${_work}/fly-disk/summary.json inner/steps_at_absolute_floor>=1
                 inner/worst_residual_drop_at_iteration_cap==null inner/worst_final_residual>=0
                 inner_converged==true inner_capped_fraction==0 hlle_faces/total>=0 hlle_faces/max_per_step>=0)
add_test(NAME "cli: fly --aero disk writes the HLLE faces per flow step"
         COMMAND ${CMAKE_COMMAND} -DFILE=${_work}/fly-disk/flow_steps.csv "-DPATTERN=,inner_stop,hlle_faces,sub_iterations,"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/file_contains.cmake)
set_tests_properties("cli: fly --aero disk writes the HLLE faces per flow step" PROPERTIES LABELS unit
                     FIXTURES_REQUIRED fly_disk)
set_tests_properties("cli: fly --aero disk counts the steps the floor ended" PROPERTIES LABELS unit
                     FIXTURES_REQUIRED fly_disk)
set_tests_properties("cli: fly --aero disk flies on the tiny grid" PROPERTIES FIXTURES_SETUP fly_disk)
set_tests_properties("cli: fly --aero disk restarts from its checkpoint" PROPERTIES FIXTURES_REQUIRED fly_disk
                     FIXTURES_SETUP fly_disk_restart)
set_tests_properties("cli: fly --aero disk restart has the same history" PROPERTIES LABELS unit
                     FIXTURES_REQUIRED "fly_disk;fly_disk_restart")
# The run above continued from its last checkpoint to a later end: the same history as a run
# flown there at once (the end time is not part of a checkpoint's fingerprint).
evtol_cli_test("fly --aero disk flies a longer run" CODE 0 OUT ${_work}/fly-disk-long FILES history.csv
               ARGS fly --aero disk ${_cfd_short} --set flight.end_time_s=0.026 --out ${_work}/fly-disk-long)
# Its cost per simulated second counts only the steps it solved (5 of 2 ms), not the replayed ones.
evtol_cli_test("fly --aero disk continues a run past its end" CODE 0 OUT ${_work}/fly-disk-extended
               FILES history.csv REGEX "of wall time for 0\\.010 simulated s.*restarted from .*step_00000010"
               ARGS fly --aero disk ${_cfd_short} --set flight.end_time_s=0.026 --restart ${_work}/fly-disk-checkpoints
                    --checkpoints ${_work}/fly-disk-extended-checkpoints --out ${_work}/fly-disk-extended)
add_test(NAME "cli: fly --aero disk continued past its end has the history of the longer run"
         COMMAND ${CMAKE_COMMAND} -E compare_files ${_work}/fly-disk-long/history.csv ${_work}/fly-disk-extended/history.csv)
set_tests_properties("cli: fly --aero disk flies a longer run" PROPERTIES FIXTURES_SETUP fly_disk_long)
set_tests_properties("cli: fly --aero disk continues a run past its end" PROPERTIES
                     FIXTURES_REQUIRED fly_disk FIXTURES_SETUP fly_disk_extended)
set_tests_properties("cli: fly --aero disk continued past its end has the history of the longer run" PROPERTIES
                     LABELS unit FIXTURES_REQUIRED "fly_disk_long;fly_disk_extended")
# The longer run's last checkpoint is its end (step 15): restarted there, it solves no step, says
# so, and its summary has no rate rather than a rate of 0.
evtol_cli_test("fly --aero disk restarted at its own end solves no step" CODE 0 OUT ${_work}/fly-disk-at-end
               FILES history.csv summary.json REGEX "0\\.000 simulated s \\(no flow step solved in this run\\)"
               ARGS fly --aero disk ${_cfd_short} --set flight.end_time_s=0.026
                    --restart ${_work}/fly-disk-extended-checkpoints/step_00000015.ckpt
                    --checkpoints ${_work}/fly-disk-at-end-checkpoints --out ${_work}/fly-disk-at-end)
set_tests_properties("cli: fly --aero disk restarted at its own end solves no step" PROPERTIES
                     FIXTURES_REQUIRED fly_disk_extended FIXTURES_SETUP fly_disk_at_end)
add_test(NAME "cli: fly --aero disk restarted at its own end has no rate in its summary"
         COMMAND evtol_json_check ${_work}/fly-disk-at-end/summary.json simulated_s_this_run==0
                 wall_time_s_per_simulated_s==null)
set_tests_properties("cli: fly --aero disk restarted at its own end has no rate in its summary" PROPERTIES
                     LABELS unit FIXTURES_REQUIRED fly_disk_at_end)
evtol_cli_test("fly --aero disk refuses a checkpoint of another run" CODE 2 OUT ${_work}/fly-disk-other
               REGEX "step_00000010\\.ckpt: the checkpoint was written with other inputs: cfd\\.inner_max_iterations \\(checkpoint 45, this run 29\\); a restart may change only flight\\.end_time_s, cfd\\.output_every, cfd\\.checkpoint_every"
               ARGS fly --aero disk ${_cfd_short} --set cfd.inner_max_iterations=29 --restart ${_work}/fly-disk-checkpoints
                    --out ${_work}/fly-disk-other)
set_tests_properties("cli: fly --aero disk refuses a checkpoint of another run" PROPERTIES FIXTURES_REQUIRED fly_disk)
# The flow operator's flux keys join the fingerprint.
evtol_cli_test("fly --aero disk refuses a restart with another low-Mach fix" CODE 2 OUT ${_work}/fly-disk-other-lm
               REGEX "cfd\\.low_mach \\(checkpoint \"none\", this run \"lmroe\"\\)"
               ARGS fly --aero disk ${_cfd_short} --set cfd.low_mach=lmroe --restart ${_work}/fly-disk-checkpoints
                    --out ${_work}/fly-disk-other-lm)
set_tests_properties("cli: fly --aero disk refuses a restart with another low-Mach fix" PROPERTIES
                     FIXTURES_REQUIRED fly_disk)
# A flight whose flow steps end at the cap (two inner iterations) says so: the warning on the
# console, inner_converged false in summary.json.
evtol_cli_test("fly --aero disk warns when its flow steps end at the cap" CODE 0 OUT ${_work}/fly-disk-capped
               FILES summary.json flow_steps.csv
               REGEX "warning.*% of the [0-9]+ flow steps ended at the iteration cap \\(cfd\\.inner_max_iterations = 2\\).*more than cfd\\.inner_max_capped_fraction = 0\\.05"
               ARGS fly --aero disk ${_cfd_short} --set cfd.inner_max_iterations=2
                    --set cfd.inner_absolute_floor=0 --set cfd.checkpoint_every=0 --no-figures --grid ${_work}/fly-disk/grid
                    --out ${_work}/fly-disk-capped)
set_tests_properties("cli: fly --aero disk warns when its flow steps end at the cap" PROPERTIES FIXTURES_SETUP fly_disk_capped
                     FIXTURES_REQUIRED fly_disk)
add_test(NAME "cli: fly --aero disk at the cap says it did not converge"
         COMMAND evtol_json_check ${_work}/fly-disk-capped/summary.json status==completed inner_converged==false
                 inner_capped_fraction>=0.5)
set_tests_properties("cli: fly --aero disk at the cap says it did not converge" PROPERTIES LABELS unit
                     FIXTURES_REQUIRED fly_disk_capped)
# Keys the fingerprint of the builds before did not hold: each is refused by name, two at once.
evtol_cli_test("fly --aero disk refuses a changed footprint speed and speed limit" CODE 2 OUT ${_work}/fly-disk-other2
               REGEX "cfd\\.footprint_speed_mps \\(checkpoint 10, this run 12\\); propellers\\.max_speed_ratio \\(checkpoint 1\\.6, this run 1\\.7\\)"
               ARGS fly --aero disk ${_cfd_short} --set cfd.footprint_speed_mps=12 --set propellers.max_speed_ratio=1.7
                    --restart ${_work}/fly-disk-checkpoints --out ${_work}/fly-disk-other2)
set_tests_properties("cli: fly --aero disk refuses a changed footprint speed and speed limit" PROPERTIES
                     FIXTURES_REQUIRED fly_disk)
# What a restart may change: how often it writes flow fields and checkpoints.
evtol_cli_test("fly --aero disk restarts with other output intervals" CODE 0 OUT ${_work}/fly-disk-intervals
               FILES history.csv REGEX "restarted from .*step_00000010"
               ARGS fly --aero disk ${_cfd_short} --set cfd.output_every=2 --set cfd.checkpoint_every=3
                    --restart ${_work}/fly-disk-checkpoints --checkpoints ${_work}/fly-disk-intervals-checkpoints
                    --out ${_work}/fly-disk-intervals)
add_test(NAME "cli: fly --aero disk restarted with other output intervals has the same history"
         COMMAND ${CMAKE_COMMAND} -E compare_files ${_work}/fly-disk/history.csv ${_work}/fly-disk-intervals/history.csv)
set_tests_properties("cli: fly --aero disk restarts with other output intervals" PROPERTIES FIXTURES_REQUIRED fly_disk
                     FIXTURES_SETUP fly_disk_intervals)
set_tests_properties("cli: fly --aero disk restarted with other output intervals has the same history" PROPERTIES
                     LABELS unit FIXTURES_REQUIRED "fly_disk;fly_disk_intervals")
# Killed with SIGKILL in a checkpoint write and at a random moment, restarted each time: the
# history of the uninterrupted run above (its grid, a checkpoint every step).
add_test(NAME "cli: fly --aero disk killed twice and restarted has the uninterrupted history"
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/kill_restart_test.sh $<TARGET_FILE:evtol_app> ${_work}/fly-disk-killed
                 ${_work}/fly-disk/grid ${_work}/fly-disk/history.csv ${_cfd_short} --set cfd.checkpoint_every=1)
set_tests_properties("cli: fly --aero disk killed twice and restarted has the uninterrupted history" PROPERTIES
                     LABELS unit FIXTURES_REQUIRED fly_disk RESOURCE_LOCK display)
evtol_cli_test("fly --aero disk refuses sub-iterations below zero" CODE 2 OUT ${_work}/fly-disk-bad
               REGEX "cfd\\.sub_iterations"
               ARGS fly --aero disk --set cfd.sub_iterations=0 --out ${_work}/fly-disk-bad)
evtol_cli_test("fly --aero disk refuses an inner scheme it does not have" CODE 2 OUT ${_work}/fly-disk-bad-scheme
               REGEX "cfd\\.inner_scheme.*runge-kutta.*lu-sgs.*newton-krylov"
               ARGS fly --aero disk --set cfd.inner_scheme=multigrid --out ${_work}/fly-disk-bad-scheme)
evtol_cli_test("fly --aero disk refuses a negative residual floor" CODE 2 OUT ${_work}/fly-disk-bad-floor
               REGEX "cfd\\.inner_absolute_floor"
               ARGS fly --aero disk --set cfd.inner_absolute_floor=-1e-4 --out ${_work}/fly-disk-bad-floor)
evtol_cli_test("fly --aero disk refuses a negative iteration count for the held limiters" CODE 2
               OUT ${_work}/fly-disk-bad-freeze REGEX "cfd\\.inner_freeze_limiter_after"
               ARGS fly --aero disk --set cfd.inner_freeze_limiter_after=-1 --out ${_work}/fly-disk-bad-freeze)
evtol_cli_test("fly --aero disk refuses a hold over no iterations" CODE 2
               OUT ${_work}/fly-disk-bad-span REGEX "cfd\\.inner_freeze_limiter_span"
               ARGS fly --aero disk --set cfd.inner_freeze_limiter_span=0 --out ${_work}/fly-disk-bad-span)
evtol_cli_test("fly --aero disk refuses a flux level below one half" CODE 2 OUT ${_work}/fly-disk-bad-level
               REGEX "cfd\\.flux_level"
               ARGS fly --aero disk --set cfd.flux_level=0.4 --out ${_work}/fly-disk-bad-level)
evtol_cli_test("tune writes the Fig. 6 comparison" CODE 0 OUT ${_work}/tune6 FILES fig6_model_vs_flight.png
               ARGS tune --out ${_work}/tune6)
evtol_cli_test("fly writes history, summary and figures" CODE 0 OUT ${_work}/fly
               FILES history.csv summary.json figures/altitude_yaw.png figures/handling.png figures/force_torque.png
               REGEX "time to target"
               ARGS fly --out ${_work}/fly)
# A hexacopter in model mode: six rotor speeds in the history; the grids refuse the ring.
evtol_cli_test("fly a hexacopter in model mode" CODE 0 OUT ${_work}/fly-hexa FILES history.csv summary.json
               REGEX "time to target"
               ARGS fly --no-figures --set aircraft.rotor_ring.rotors=6 --set aircraft.rotor_ring.radius_m=1.7
                    --set aircraft.rotor_ring.first_azimuth_deg=0 --set flight.end_time_s=8 --out ${_work}/fly-hexa)
add_test(NAME "cli: the hexacopter's history has six rotor speeds"
         COMMAND ${CMAKE_COMMAND} -DFILE=${_work}/fly-hexa/history.csv
         "-DPATTERN=,omega6_radps,force_y_N" -P ${CMAKE_CURRENT_SOURCE_DIR}/file_contains.cmake)
set_tests_properties("cli: the hexacopter's history has six rotor speeds" PROPERTIES LABELS unit DEPENDS "cli: fly a hexacopter in model mode")
evtol_cli_test("fly --aero disk refuses a rotor ring" CODE 2 OUT ${_work}/fly-disk-ring
               REGEX "aircraft\\.rotor_ring\\.rotors.*eight rotors.*model mode"
               ARGS fly --aero disk --set aircraft.rotor_ring.rotors=4 --set aircraft.rotor_ring.radius_m=1.7
                    --out ${_work}/fly-disk-ring)
set(_takeoff ${PROJECT_SOURCE_DIR}/examples/takeoff_yaw)
evtol_cli_test("fly both cases overlaid" CODE 0 OUT ${_work}/fly2
               FILES alt12/history.csv alt12/summary.json alt12to18/history.csv alt12to18/summary.json
                     figures/altitude_yaw.png
               ARGS fly ${_takeoff}/alt12.toml ${_takeoff}/alt12to18.toml --out ${_work}/fly2)
evtol_cli_test("fly refuses a negative mass" CODE 2 OUT ${_work}/fly-bad1
               REGEX "negative_mass\\.toml:3: key 'aircraft\\.mass_kg': expected a positive number, got -400"
               ARGS fly ${_cases}/negative_mass.toml --out ${_work}/fly-bad1)
evtol_cli_test("fly refuses an unknown key" CODE 2 OUT ${_work}/fly-bad2 REGEX "unknown key 'control\\.intervall_s'"
               ARGS fly ${_cases}/unknown_key.toml --out ${_work}/fly-bad2)
evtol_cli_test("fly refuses a target below the start" CODE 2 OUT ${_work}/fly-bad3
               REGEX "target_below_start\\.toml:5: key 'flight\\.target_altitude_m': expected an altitude above the start \\(0 m\\), got -3"
               ARGS fly ${_cases}/target_below_start.toml --out ${_work}/fly-bad3)
evtol_cli_test("fly warns about a yaw target it cannot reach in time" CODE 0 OUT ${_work}/fly-warn
               REGEX "warning.*needs [0-9.]+ s to reach"
               ARGS fly --set flight.end_time_s=2.9 --out ${_work}/fly-warn)

# A diverging CFD flight (a 2 ms flow step with the paper's half-level fluxes and Runge-Kutta inner
# loop: the undamped acoustic modes grow at the arms between the rotors, README)
# stops as libmgfv reports it, names the domain, the position in metres and the last good
# checkpoint, exits 1 and keeps what it flew (summary.json status "diverged").
set(_fly_diverged ${_work}/fly-diverged)
add_test(NAME "cli: fly --aero disk diverged run, clean" COMMAND ${CMAKE_COMMAND} -E rm -rf ${_fly_diverged}
         ${_fly_diverged}.checkpoints)
evtol_cli_test("fly --aero disk diverged run names the cell and the last good checkpoint" CODE 1
               REGEX "diverged: flow step [0-9]+ .*unphysical flow state in cell .*domain '[a-z0-9]+'.* m\\); last good checkpoint: .*step_000000[0-9]0\\.ckpt"
               ARGS fly --aero disk --set cfd.courant=0.5 --set cfd.flux_level=0.5 --set cfd.inner_scheme=runge-kutta
                    --set cfd.inner_cfl=3 --set cfd.inner_max_iterations=30 --set cfd.spinup_s=0.03
                    --set flight.end_time_s=0.1
                    --set cfd.checkpoint_every=10 --out ${_fly_diverged})
add_test(NAME "cli: fly --aero disk diverged run keeps its summary"
         COMMAND evtol_json_check ${_fly_diverged}/summary.json status==diverged)
set_tests_properties("cli: fly --aero disk diverged run, clean" PROPERTIES LABELS unit FIXTURES_SETUP fly_diverged_clean)
set_tests_properties("cli: fly --aero disk diverged run names the cell and the last good checkpoint" PROPERTIES
                     FIXTURES_REQUIRED fly_diverged_clean FIXTURES_SETUP fly_diverged)
set_tests_properties("cli: fly --aero disk diverged run keeps its summary" PROPERTIES LABELS unit
                     FIXTURES_REQUIRED fly_diverged)

# A full disk, as a file-size limit: the flight's history cannot be written whole. The run says
# which file, exits 1 and leaves neither the output folder nor a partial one behind.
add_test(NAME "cli: fly with a full disk names the file and leaves nothing"
         COMMAND ${CMAKE_COMMAND} "-DCMD=sh|-c|ulimit -f 40 && exec $<TARGET_FILE:evtol_app> fly --out ${_work}/fly-full-disk"
                 -DEXPECT_CODE=1 "-DEXPECT_REGEX=error: could not write .*history\\.csv" -DOUT_DIR=${_work}/fly-full-disk
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/run_expect.cmake)
set_tests_properties("cli: fly with a full disk names the file and leaves nothing" PROPERTIES LABELS unit
                     RESOURCE_LOCK display)

# The blades flight made to diverge (the paper's Runge-Kutta inner loop far past its stable
# pseudo-time Courant number of about 3: 8): it stops in its first flow step, names the cell, its
# state, its domain and its place in metres, says that there is no checkpoint yet, exits 1 and
# keeps its summary with status "diverged".
set(_blades_diverged ${_work}/fly-blades-diverged)
evtol_cli_test("fly --aero blades diverged run names the cell, its state and no checkpoint" CODE 1
               REGEX "diverged: flow step 1 .*unphysical flow state in cell [0-9]+ at [^:]*: rho [-0-9.e]+, momentum [^,]+, [^,]+, [^)]+\\), energy [-0-9.e]+ \\(domain 'prop[1-8]', at \\([-0-9., ]+\\) m\\); last good checkpoint: none"
               ARGS fly --aero blades --no-figures --set cfd.inner_scheme=runge-kutta --set cfd.inner_cfl=8
                    --set cfd.inner_max_iterations=30 --set cfd.spinup_s=0.005 --set flight.end_time_s=0.02
                    --set cfd.checkpoint_every=1 --out ${_blades_diverged})
add_test(NAME "cli: fly --aero blades diverged run keeps its summary"
         COMMAND evtol_json_check ${_blades_diverged}/summary.json status==diverged)
set_tests_properties("cli: fly --aero blades diverged run names the cell, its state and no checkpoint" PROPERTIES
                     FIXTURES_SETUP fly_blades_diverged)
set_tests_properties("cli: fly --aero blades diverged run keeps its summary" PROPERTIES LABELS unit
                     FIXTURES_REQUIRED fly_blades_diverged)

# evtol propcal on the tiny grid, shortened: two speeds 10 % either side of the hover speed, each
# turned 1.5 revolutions in 15 deg steps (half a revolution of spin-up, the last half averaged).
set(_propcal_short --set propcal.speed_ratios=[0.9,1.1] --set propcal.rotor_turn_deg=15 --set propcal.revolutions=1.5
                   --set propcal.spinup_revolutions=0.5 --set propcal.average_revolutions=0.5)
evtol_cli_test("propcal fits the propeller law on the tiny grid" CODE 0 OUT ${_work}/propcal
               FILES propcal.json propcal_steps.csv propcal.png flow.pvd flow/step_000001.vtm flow/step_000001/step_000001_1.vtu
                     grid/farfield.msh grid/prop.msh
               REGEX "fit: A = .*paper 4\\.26e-05.*B = .*paper 1\\.89e-06"
               ARGS propcal ${_propcal_short} --out ${_work}/propcal)
set_tests_properties("cli: propcal fits the propeller law on the tiny grid" PROPERTIES FIXTURES_SETUP propcal)
# The physics of the runs:
# - the blades push the air down (thrust up) and the air resists their turn (torque > 0);
# - momentum theory: the ideal power T^1.5 / sqrt(2 rho A) cannot exceed the power Q w, so the
#   figure of merit is at most 1;
# - after the same turn, the flows at two speeds are similar but for compressibility (tip Mach
#   0.35 and 0.43; Prandtl-Glauert's 1 / sqrt(1 - M^2) differs by 4 % between them), so T / w^2
#   of each is within 5 % of the common fit.
add_test(NAME "cli: propcal: thrust, torque, figure of merit and the w^2 law"
         COMMAND evtol_json_check ${_work}/propcal/propcal.json runs/0/thrust_N>=1 runs/1/thrust_N>=1
                 runs/0/torque_Nm>=0.01 runs/1/torque_Nm>=0.01 runs/0/figure_of_merit>=1e-3 runs/0/figure_of_merit<=1
                 runs/1/figure_of_merit>=1e-3 runs/1/figure_of_merit<=1 fit/thrust_worst_deviation<=0.05
                 fit/thrust_coeff>=1e-7)
set_tests_properties("cli: propcal: thrust, torque, figure of merit and the w^2 law" PROPERTIES LABELS unit
                     FIXTURES_REQUIRED propcal)
evtol_cli_test("propcal refuses an empty list of speeds" CODE 2 OUT ${_work}/propcal-bad1
               REGEX "alt12\\.toml|--set.*propcal\\.speed_ratios.*non-empty array"
               ARGS propcal --set propcal.speed_ratios=[] --out ${_work}/propcal-bad1)
evtol_cli_test("propcal refuses too few revolutions" CODE 2 OUT ${_work}/propcal-bad2
               REGEX "propcal\\.revolutions.*cannot hold the spin-up"
               ARGS propcal --set propcal.revolutions=2 --out ${_work}/propcal-bad2)
evtol_cli_test("propcal refuses a far field too small for the propeller" CODE 2 OUT ${_work}/propcal-bad3
               REGEX "\\[propcal\\] the far-field cylinder .* leaves .* m around the propeller cylinder and hub"
               ARGS propcal --set propcal.far_field_radius_R=1.1 --out ${_work}/propcal-bad3)

# Without an X server the drawing commands start a virtual one of their own and draw; without
# Xvfb either (no PATH to it) they say so in one line and write everything but the figures; with
# --no-figures they draw nothing. The numbers are the same each way.
function(evtol_no_display_test name)
  cmake_parse_arguments(ARG "" "ENV;REGEX;OUT" "FILES;ARGS" ${ARGN})
  string(REPLACE ";" "|" cmd "$<TARGET_FILE:evtol_app>;${ARG_ARGS}")
  string(REPLACE ";" "|" files "${ARG_FILES}")
  add_test(NAME "cli: ${name}" COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY ${ARG_ENV}
           ${CMAKE_COMMAND} "-DCMD=${cmd}" -DEXPECT_CODE=0 "-DEXPECT_REGEX=${ARG_REGEX}" -DOUT_DIR=${ARG_OUT}
           "-DEXPECT_FILES=${files}" -P ${CMAKE_CURRENT_SOURCE_DIR}/run_expect.cmake)
  set_tests_properties("cli: ${name}" PROPERTIES LABELS unit)
endfunction()
evtol_no_display_test("tune without an X display draws on a virtual one" OUT ${_work}/no-display-tune
                      REGEX "wrote .*tune\\.json, tune\\.png" FILES tune.json tune.png fig6_model_vs_flight.png
                      ARGS tune --out ${_work}/no-display-tune)
evtol_no_display_test("fly without an X display draws on a virtual one" OUT ${_work}/no-display-fly
                      REGEX "summary\\.json, figures/" FILES history.csv figures/altitude_yaw.png
                      ARGS fly --set flight.end_time_s=2 --out ${_work}/no-display-fly)
evtol_no_display_test("tune without an X display or Xvfb skips its figures with a warning" ENV PATH=/nonexistent
                      OUT ${_work}/no-xvfb-tune FILES tune.json
                      REGEX "wrote [^\n]*tune\\.json\n.*warning.*evtol tune: no X server to draw the figures with \\(DISPLAY is not set\\) and no Xvfb could be started"
                      ARGS tune --out ${_work}/no-xvfb-tune)
evtol_no_display_test("fly --no-figures draws nothing" OUT ${_work}/no-figures-fly FILES history.csv summary.json
                      REGEX "wrote [^\n]*\\(history\\.csv, summary\\.json\\)"
                      ARGS fly --no-figures --set flight.end_time_s=2 --out ${_work}/no-figures-fly)
# The figures do not change the numbers: the history with and without them is the same.
evtol_cli_test("fly with its figures for the comparison" CODE 0 OUT ${_work}/figures-fly FILES figures/altitude_yaw.png
               ARGS fly --set flight.end_time_s=2 --out ${_work}/figures-fly)
add_test(NAME "cli: fly --no-figures has the history of a run with figures"
         COMMAND ${CMAKE_COMMAND} -E compare_files ${_work}/no-figures-fly/history.csv ${_work}/figures-fly/history.csv)
set_tests_properties("cli: fly --no-figures draws nothing" PROPERTIES FIXTURES_SETUP no_figures_fly)
set_tests_properties("cli: fly with its figures for the comparison" PROPERTIES FIXTURES_SETUP figures_fly)
set_tests_properties("cli: fly --no-figures has the history of a run with figures" PROPERTIES LABELS unit
                     FIXTURES_REQUIRED "no_figures_fly;figures_fly")
evtol_cli_test("fly --aero disk refuses a sliver fraction above one half" CODE 2 OUT ${_work}/fly-disk-bad-sliver
               REGEX "cfd\\.interface_sliver_fraction.*a fraction in \\[0, 0\\.5\\]"
               ARGS fly --aero disk --set cfd.interface_sliver_fraction=0.7 --out ${_work}/fly-disk-bad-sliver)
