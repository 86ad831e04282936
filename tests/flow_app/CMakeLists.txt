# `evtol flow` from the command line: each example runs (shortened with --set) and writes its
# VTK series and summary; bad cases are refused with exit 2 before anything is written; a run
# that turns unphysical exits 1 and keeps its last good state. Same runner as tests/app.
set(_cases ${CMAKE_CURRENT_SOURCE_DIR}/cases)
set(_examples ${PROJECT_SOURCE_DIR}/examples/flow)
set(_work ${CMAKE_CURRENT_BINARY_DIR}/work)

# The display lock is not needed (nothing is rendered); one OpenMP thread per test, so that tests
# running side by side do not oversubscribe the cores.
set(EVTOL_CLI_PREFIX "flow cli")
set(EVTOL_CLI_PROPERTIES ENVIRONMENT OMP_NUM_THREADS=1)

# The examples, a few steps each.
evtol_cli_test("sod writes the series, summary and cells.csv" CODE 0 OUT ${_work}/sod
                FILES flow.pvd flow/step_000000.vtu flow/step_000010.vtu summary.json cells.csv
                REGEX "l1_rho [0-9.]+e-0[23]"
                ARGS flow ${_examples}/sod.toml --set time.end_time=0.02 --out ${_work}/sod)
evtol_cli_test("a ground condition runs as the slip wall it is" CODE 0 OUT ${_work}/ground
                FILES summary.json REGEX "l1_rho [0-9.]+e-0[23]"
                ARGS flow ${_examples}/sod.toml --set time.end_time=0.02 --set boundary.ymin.kind=ground
                     --out ${_work}/ground)
evtol_cli_test("piston runs" CODE 0 OUT ${_work}/piston
                FILES flow.pvd flow/step_000000.vtu flow/step_000010.vtu summary.json cells.csv
                ARGS flow ${_examples}/piston.toml --set time.end_time=0.02 --out ${_work}/piston)
# Sod with the limiters held after 3 iterations of each step: it runs, with the error of the
# unheld run's order.
evtol_cli_test("sod with held limiters" CODE 0 OUT ${_work}/sod-held FILES summary.json
                REGEX "l1_rho [0-9.]+e-0[23]"
                ARGS flow ${_examples}/sod.toml --set time.end_time=0.02 --set solver.freeze_limiter_after=3
                     --set output.cells_csv=false --out ${_work}/sod-held)
evtol_cli_test("vortex runs" CODE 0 OUT ${_work}/vortex
                FILES flow.pvd flow/step_000000.vtu flow/step_000002.vtu summary.json
                REGEX "exact vortex solution"
                ARGS flow ${_examples}/vortex.toml --set time.end_time=0.2 --out ${_work}/vortex)
evtol_cli_test("vortex writes cells.csv on request" CODE 0 OUT ${_work}/vortex-csv FILES cells.csv summary.json
                ARGS flow ${_examples}/vortex.toml --set time.end_time=0.1 --set output.cells_csv=true
                     --out ${_work}/vortex-csv)
# The whole case (50 steps, well under a second): the uniform flow stays uniform to 1e-12.
evtol_cli_test("free stream on a deforming grid stays uniform" CODE 0 OUT ${_work}/free-stream
                FILES flow.pvd flow/step_000000.vtu flow/step_000050.vtu summary.json
                REGEX "max_abs_q_minus_q_inf (0\\.0000e\\+00|[0-9]\\.[0-9]+e-(1[3-9]|[2-9][0-9]))"
                ARGS flow ${_examples}/free_stream_deforming.toml --out ${_work}/free-stream)
evtol_cli_test("mixed cells on a deforming grid" CODE 0 OUT ${_work}/mixed
                FILES flow.pvd flow/step_000005.vtu summary.json
                ARGS flow ${_examples}/free_stream_deforming.toml --set mesh.generator=box_mixed
                     --set mesh.cells=[4,3,3] --set time.end_time=0.1 --out ${_work}/mixed)

# Bad input: exit 2, nothing written.
evtol_cli_test("refuses a table name with a dot in it" CODE 2 OUT ${_work}/bad-dotted
                REGEX "dotted_name\\.toml:8: table name \"x\\.min\" in \\[boundary\\]: a name may not contain a dot"
                ARGS flow ${_cases}/dotted_name.toml --out ${_work}/bad-dotted)
evtol_cli_test("refuses a condition for a tag the mesh lacks" CODE 2 OUT ${_work}/bad-tag
                REGEX "unknown_tag\\.toml:4: key 'boundary\\.wing': a boundary condition for tag 'wing', which the mesh lacks"
                ARGS flow ${_cases}/unknown_tag.toml --out ${_work}/bad-tag)
evtol_cli_test("refuses a --set condition for a tag the mesh lacks" CODE 2 OUT ${_work}/bad-tag2
                REGEX "tag 'rotor', which the mesh lacks"
                ARGS flow ${_examples}/sod.toml --set boundary.rotor.kind=slip_wall --out ${_work}/bad-tag2)
evtol_cli_test("refuses a mesh tag without a condition" CODE 2 OUT ${_work}/bad-missing
                REGEX "missing_condition\\.toml: the mesh's boundary tag zmax has no boundary condition"
                ARGS flow ${_cases}/missing_condition.toml --out ${_work}/bad-missing)
evtol_cli_test("refuses an unknown key with its line" CODE 2 OUT ${_work}/bad-key
                REGEX "unknown_key\\.toml:5: unknown key 'solver\\.limitter' \\(expected one of: [a-z_, ]*limiter"
                ARGS flow ${_cases}/unknown_key.toml --out ${_work}/bad-key)
evtol_cli_test("refuses an array of region tables" CODE 2 OUT ${_work}/bad-regions
                REGEX "array_regions\\.toml:8: key 'initial\\.region': expected numbered tables \\[initial\\.region\\.1\\]"
                ARGS flow ${_cases}/array_regions.toml --out ${_work}/bad-regions)
evtol_cli_test("refuses a bad value" CODE 2 OUT ${_work}/bad-value
                REGEX "--set solver\\.limiter=minmod: key 'solver\\.limiter': expected one of"
                ARGS flow ${_examples}/sod.toml --set solver.limiter=minmod --out ${_work}/bad-value)
evtol_cli_test("refuses a negative iteration count for the held limiters" CODE 2 OUT ${_work}/bad-freeze
                REGEX "--set solver\\.freeze_limiter_after=-1: key 'solver\\.freeze_limiter_after': expected a whole number in \\[0, 100000\\]"
                ARGS flow ${_examples}/sod.toml --set solver.freeze_limiter_after=-1 --out ${_work}/bad-freeze)
evtol_cli_test("refuses a hold over no iterations" CODE 2 OUT ${_work}/bad-span
                REGEX "--set solver\\.freeze_limiter_span=0: key 'solver\\.freeze_limiter_span': expected a whole number in \\[1, 100000\\]"
                ARGS flow ${_examples}/sod.toml --set solver.freeze_limiter_span=0 --out ${_work}/bad-span)
evtol_cli_test("refuses a piston that would reach the far wall" CODE 2 OUT ${_work}/bad-piston
                REGEX "the piston reaches the xmax end"
                ARGS flow ${_examples}/piston.toml --set motion.speed=4 --out ${_work}/bad-piston)
evtol_cli_test("refuses a motion that folds cells" CODE 2 OUT ${_work}/bad-motion
                REGEX "turns cell [0-9]+ inside out"
                ARGS flow ${_examples}/free_stream_deforming.toml --set motion.amplitude=0.5 --out ${_work}/bad-motion)
evtol_cli_test("a Gmsh mesh moving rigidly keeps a uniform flow" CODE 0 OUT ${_work}/gmsh-box
                FILES flow.pvd summary.json
                REGEX "max_abs_q_minus_q_inf (0\\.0000e\\+00|[0-9]\\.[0-9]+e-(1[3-9]|[2-9][0-9]))"
                ARGS flow ${_cases}/gmsh_box.toml --out ${_work}/gmsh-box)
evtol_cli_test("a mesh file that is not there is refused with its name" CODE 2 OUT ${_work}/mesh-file
                REGEX "key 'mesh\\.file': .*wing\\.msh: no such mesh file"
                ARGS flow ${_cases}/gmsh_box.toml --set mesh.file=wing.msh --out ${_work}/mesh-file)
evtol_cli_test("a generator key beside a mesh file is refused" CODE 2 OUT ${_work}/mesh-file2
                REGEX "unknown key 'mesh\\.cells'"
                ARGS flow ${_cases}/gmsh_box.toml --set "mesh.cells=[2,2,2]" --out ${_work}/mesh-file2)

# A run that turns unphysical (a huge time step): exit 1 with the cell, its position, the step and
# the state; the folder is committed with the last good state and summary.json says "diverged".
set(_diverged ${_work}/diverged)
add_test(NAME "flow cli: diverged run, clean" COMMAND ${CMAKE_COMMAND} -E rm -rf ${_diverged})
evtol_cli_test("diverged run exits 1 naming the cell, position, step and state" CODE 1
                REGEX "error: step 1 of 2 \\(t = 0 -> 0\\.1\\)[^:]*: unphysical flow state in cell [0-9]+ at \\([-+0-9.e, ]+\\): rho [-+0-9.e]+, momentum \\([-+0-9.e, ]+\\), energy [-+0-9.e]+.*last good state \\(step 0, t = 0\\)"
                ARGS flow ${_examples}/sod.toml --set time.dt=0.1 --out ${_diverged})
add_test(NAME "flow cli: diverged run keeps the last good state"
         COMMAND evtol_json_check ${_diverged}/summary.json status==diverged failed_step==1 outputs/last_saved_step==0)
add_test(NAME "flow cli: diverged run wrote its series" COMMAND ${CMAKE_COMMAND} -E md5sum
         ${_diverged}/flow.pvd ${_diverged}/flow/step_000000.vtu ${_diverged}/cells.csv)
set_tests_properties("flow cli: diverged run, clean" PROPERTIES LABELS unit FIXTURES_SETUP flow_diverged_clean)
set_tests_properties("flow cli: diverged run exits 1 naming the cell, position, step and state" PROPERTIES
                     FIXTURES_REQUIRED flow_diverged_clean FIXTURES_SETUP flow_diverged)
set_tests_properties("flow cli: diverged run keeps the last good state" PROPERTIES LABELS unit
                     FIXTURES_REQUIRED flow_diverged)
set_tests_properties("flow cli: diverged run wrote its series" PROPERTIES LABELS unit FIXTURES_REQUIRED flow_diverged)

# Trees of sliding domains (the [domain.<name>] layout). Each example runs shortened; its
# summary.json is then checked against bounds by evtol_json_check (a fixture keeps the order); the
# checks come as arguments, or several in one with '|' between them.
function(flow_summary_test name dir fixture)
  string(REPLACE "|" ";" checks "${ARGN}")
  add_test(NAME "flow cli: ${name}" COMMAND evtol_json_check ${dir}/summary.json ${checks})
  set_tests_properties("flow cli: ${name}" PROPERTIES LABELS unit FIXTURES_REQUIRED ${fixture})
endfunction()
set(_checks_at_round_off
    "max_freestream_deviation<=1e-12|mass_relative_change<=1e-13|energy_relative_change<=1e-13")
foreach(i 0 1)
  string(APPEND _checks_at_round_off "|interfaces/${i}/closure_error_child_side/area<=1e-12"
         "|interfaces/${i}/closure_error_child_side/swept<=1e-12"
         "|interfaces/${i}/closure_error_parent_side/area<=1e-12"
         "|interfaces/${i}/closure_error_parent_side/swept<=1e-12"
         "|interfaces/${i}/closure_error_before_correction_child_side/area>=1e-6"
         "|interfaces/${i}/sub_faces_min>=100|interfaces/${i}/area_child_side>=1")
endforeach()

# Three levels in a uniform flow, 20 steps: the flow stays uniform, every interface closes.
evtol_cli_test("three levels of rotating interfaces keep a uniform flow" CODE 0 OUT ${_work}/rotating
                FILES flow.pvd flow/step_000000.vtm flow/step_000020.vtm flow/step_000020/step_000020_2.vtu summary.json
                REGEX "1246 cells in 3 domains.*max free-stream deviation [0-9.]+e-(1[3-9]|[2-9][0-9]).*interface sphere \\| box: .*interface cylinder \\| sphere: "
                ARGS flow ${_examples}/rotating_interfaces.toml --set time.end_time=1.0 --out ${_work}/rotating)
set_tests_properties("flow cli: three levels of rotating interfaces keep a uniform flow" PROPERTIES
                     FIXTURES_SETUP flow_rotating)
flow_summary_test("three levels: the summary's figures are at round-off" ${_work}/rotating flow_rotating
                  "${_checks_at_round_off}|domains/2/cells>=100|interfaces/1/steps>=20")
add_test(NAME "flow cli: three levels: the .vtm names every domain's block" COMMAND ${CMAKE_COMMAND} -E cat
         ${_work}/rotating/flow/step_000020.vtm)
set_tests_properties("flow cli: three levels: the .vtm names every domain's block" PROPERTIES LABELS unit
                     FIXTURES_REQUIRED flow_rotating
                     PASS_REGULAR_EXPRESSION "name=\"box\" file=\"step_000020/step_000020_0.vtu\".*name=\"sphere\".*name=\"cylinder\" file=\"step_000020/step_000020_2.vtu\"")

# Sod across the rotating cylinder, 5 steps: the error against the exact solution is printed.
evtol_cli_test("sod across a rotating interface" CODE 0 OUT ${_work}/sod-interface
                FILES flow.pvd flow/step_000005.vtm summary.json
                REGEX "6144 cells in 2 domains.*l1_rho [0-9.]+e-0[23].*interface cylinder \\| tube: "
                ARGS flow ${_examples}/sod_across_interface.toml --set time.end_time=0.05 --out ${_work}/sod-interface)
set_tests_properties("flow cli: sod across a rotating interface" PROPERTIES FIXTURES_SETUP flow_sod_interface)
# Both sides close (the overlaps fall into two halves joined by bridges here); the totals of the
# closed tube change only by the inner residuals.
flow_summary_test("sod across a rotating interface: closure and totals" ${_work}/sod-interface flow_sod_interface
                  "interfaces/0/closure_error_parent_side/area<=1e-12|interfaces/0/closure_error_parent_side/swept<=1e-12"
                  "interfaces/0/closure_error_child_side/area<=1e-12|interfaces/0/closure_error_child_side/swept<=1e-12"
                  "mass_relative_change<=1e-5|error/l1_rho<=0.05|error/l1_rho>=1e-4")

# The closed box with a pulse, 5 steps with the inner loop to round-off: the totals stay.
evtol_cli_test("a pulse in a closed box with turning domains" CODE 0 OUT ${_work}/pulse
                FILES flow.pvd flow/step_000005.vtm summary.json
                ARGS flow ${_examples}/pulse_closed_box.toml --set time.end_time=0.25 --out ${_work}/pulse)
set_tests_properties("flow cli: a pulse in a closed box with turning domains" PROPERTIES FIXTURES_SETUP flow_pulse)
flow_summary_test("a pulse in a closed box: the totals stay" ${_work}/pulse flow_pulse
                  "mass_relative_change<=1e-13|energy_relative_change<=1e-13"
                  "interfaces/0/closure_error_child_side/area<=1e-12|interfaces/1/closure_error_parent_side/area<=1e-12")

# Bad trees: exit 2, nothing written, the message names the key and the reason.
evtol_cli_test("a tree: refuses an unknown parent" CODE 2 OUT ${_work}/tree-parent
                REGEX "key 'domain\\.cylinder\\.parent': no domain called 'hub' \\(the domains: box, cylinder, sphere\\)"
                ARGS flow ${_examples}/rotating_interfaces.toml --set domain.cylinder.parent=hub --out ${_work}/tree-parent)
evtol_cli_test("a tree: refuses a cylinder whose interface tag its mesh lacks" CODE 2 OUT ${_work}/tree-tag
                REGEX "rotating_interfaces\\.toml:[0-9]+: key 'domain\\.cylinder\\.tag_in_self': 'interface_parent' is not a tag of the mesh of domain 'cylinder' \\(its tags: rim\\)"
                ARGS flow ${_examples}/rotating_interfaces.toml --set domain.cylinder.mesh.surface_tag=rim
                     --out ${_work}/tree-tag)
evtol_cli_test("a tree: refuses a condition for an interface tag" CODE 2 OUT ${_work}/tree-interface-bc
                REGEX "key 'boundary\\.sphere\\.interface_parent': tag 'interface_parent' of domain 'sphere' is its interface with 'box', which the tree couples: it takes no boundary condition"
                ARGS flow ${_examples}/rotating_interfaces.toml --set boundary.sphere.interface_parent.kind=slip_wall
                     --out ${_work}/tree-interface-bc)
evtol_cli_test("a tree: refuses a tag without a condition" CODE 2 OUT ${_work}/tree-missing
                REGEX "tree_missing_condition\\.toml: domain 'box': its boundary tag top has no boundary condition: add \\[boundary\\.box\\.top\\]"
                ARGS flow ${_cases}/tree_missing_condition.toml --out ${_work}/tree-missing)
evtol_cli_test("a tree: refuses a hole that is not the child's surface" CODE 2 OUT ${_work}/tree-hole
                REGEX "key 'domain\\.sphere\\.tag_in_parent': the hole 'interface_sphere' in domain 'box' is a sphere of radius 0\\.6 .*must be the same surface"
                ARGS flow ${_examples}/rotating_interfaces.toml --set domain.sphere.mesh.outer.radius=0.55
                     --out ${_work}/tree-hole)
evtol_cli_test("a tree: refuses single-domain conditions" CODE 2 OUT ${_work}/tree-single-bc
                REGEX "key 'boundary\\.far': no domain called 'far' .*\\[boundary\\.<domain>\\.<tag>\\]"
                ARGS flow ${_examples}/rotating_interfaces.toml --set boundary.far.kind=far_field --out ${_work}/tree-single-bc)
evtol_cli_test("a tree: runs once every tag has a condition" CODE 0 OUT ${_work}/tree-complete FILES summary.json
                REGEX "interface ball \\| box: "
                ARGS flow ${_cases}/tree_missing_condition.toml --set boundary.box.top.kind=slip_wall
                     --out ${_work}/tree-complete)

# A tree run that turns unphysical names the composite cell and its domain's own.
set(_tree_diverged ${_work}/tree-diverged)
add_test(NAME "flow cli: tree diverged run, clean" COMMAND ${CMAKE_COMMAND} -E rm -rf ${_tree_diverged})
set_tests_properties("flow cli: tree diverged run, clean" PROPERTIES LABELS unit FIXTURES_SETUP flow_tree_diverged_clean)
evtol_cli_test("a diverged tree run names the domain and its cell" CODE 1
                REGEX "error: step 1 of 2 [^:]*: unphysical flow state in cell [0-9]+ \\(cell [0-9]+ of domain '(tube|cylinder)'\\) at"
                ARGS flow ${_examples}/sod_across_interface.toml --set time.dt=0.1 --out ${_tree_diverged})
set_tests_properties("flow cli: a diverged tree run names the domain and its cell" PROPERTIES
                     FIXTURES_REQUIRED flow_tree_diverged_clean)

# The flux keys, the Gresho vortex and the capped-steps threshold: a bad value is refused naming
# the key.
foreach(bad "solver.low_mach=roe_turkel|solver\\.low_mach': expected one of"
            "solver.low_mach_cutoff=0|solver\\.low_mach_cutoff': expected a number in \\(0, 1., got 0"
            "solver.positivity_fallback=1|solver\\.positivity_fallback': expected"
            "solver.max_capped_fraction=1.5|solver\\.max_capped_fraction': expected a number in .0, 1., got 1\\.5"
            "solver.gradient=lsq|solver\\.gradient': expected one of")
  string(REPLACE "|" ";" bad "${bad}")
  list(GET bad 0 assignment)
  list(GET bad 1 regex)
  string(REGEX REPLACE "=.*" "" key "${assignment}")
  evtol_cli_test("refuses a bad ${key}" CODE 2 OUT ${_work}/bad-${key} REGEX "key '${regex}"
                  ARGS flow ${_examples}/sod.toml --set ${assignment} --out ${_work}/bad-${key})
endforeach()
evtol_cli_test("refuses a Gresho vortex above Mach 0.5" CODE 2 OUT ${_work}/bad-gresho-mach
                REGEX "key 'initial\\.gresho\\.mach': expected a number in \\(0, 0\\.5., got 0\\.6"
                ARGS flow ${_examples}/gresho.toml --set initial.gresho.mach=0.6 --out ${_work}/bad-gresho-mach)
evtol_cli_test("refuses a Gresho vortex beside an isentropic one" CODE 2 OUT ${_work}/bad-gresho-vortex
                REGEX "key 'initial\\.gresho': a case holds one vortex: \\[initial\\.vortex\\] or \\[initial\\.gresho\\], not both"
                ARGS flow ${_examples}/gresho.toml --set "initial.vortex.centre=[0,0,0]" --set initial.vortex.strength=1
                     --out ${_work}/bad-gresho-vortex)

# A run that does not converge says so: every step at the cap of two iterations, the warning on
# the console, inner_converged false in summary.json (status and outputs as ever); the default
# Sod run converges every step. The rarefactions of Toro's "123" take HLLE's flux at the near
# vacuum and run; without the fallback Roe's flux leaves a negative pressure in the first step.
evtol_cli_test("a run whose steps end at the cap warns" CODE 0 OUT ${_work}/capped FILES summary.json
                REGEX "warning.*10 of 10 steps \\(100\\.0 %\\) ended at the iteration cap \\(solver\\.max_inner = 2\\).*more than solver\\.max_capped_fraction = 0"
                ARGS flow ${_examples}/sod.toml --set time.end_time=0.02 --set solver.max_inner=2
                     --set output.cells_csv=false --out ${_work}/capped)
set_tests_properties("flow cli: a run whose steps end at the cap warns" PROPERTIES FIXTURES_SETUP flow_capped)
flow_summary_test("a capped run says it did not converge" ${_work}/capped flow_capped
                  "status==completed|inner_converged==false|inner_capped_fraction==1|inner_iterations/stops/iteration_cap==10")
evtol_cli_test("a capped run within its threshold does not warn" CODE 0 OUT ${_work}/capped-allowed FILES summary.json
                ARGS flow ${_examples}/sod.toml --set time.end_time=0.02 --set solver.max_inner=2
                     --set solver.max_capped_fraction=1 --set output.cells_csv=false --out ${_work}/capped-allowed)
set_tests_properties("flow cli: a capped run within its threshold does not warn" PROPERTIES
                     FAIL_REGULAR_EXPRESSION "warning")
set_tests_properties("flow cli: sod writes the series, summary and cells.csv" PROPERTIES FIXTURES_SETUP flow_sod)
flow_summary_test("sod converges every step, Roe's flux everywhere" ${_work}/sod flow_sod
                  "inner_converged==true|inner_capped_fraction==0|hlle_faces/total==0|kinetic_energy_ratio==null")
evtol_cli_test("the 123 rarefactions take HLLE's flux at the near vacuum" CODE 0 OUT ${_work}/expansion-123
                FILES summary.json REGEX "HLLE fluxes \\(positivity fallback\\): [1-9][0-9]* face-steps"
                ARGS flow ${_cases}/expansion_123.toml --out ${_work}/expansion-123)
set_tests_properties("flow cli: the 123 rarefactions take HLLE's flux at the near vacuum" PROPERTIES
                     FIXTURES_SETUP flow_123)
flow_summary_test("the 123 rarefactions: HLLE faces counted" ${_work}/expansion-123 flow_123
                  "status==completed|hlle_faces/total>=1|hlle_faces/max_per_step>=1|inner_converged==true")
evtol_cli_test("the 123 rarefactions without the fallback turn unphysical" CODE 1
                REGEX "step 1 of 25 .*unphysical flow state"
                ARGS flow ${_cases}/expansion_123.toml --set solver.positivity_fallback=false
                     --out ${_work}/expansion-123-roe)

# Gresho's vortex at M = 0.1, 0.01, 0.001 with Rieper's fix (label validation): every step
# converged, the kinetic energy after one turn the same within 2 % (docs/validation.md). On
# 20 x 20 cells with the Newton-Krylov inner loop to a drop of 1e-5, for each run to stay under
# a minute (the example's 40 x 40 cells take 260 s at M = 0.001); LU-SGS does not converge at
# M <= 0.01 within 200 iterations (dt = 0.02 / M: acoustic Courant numbers of 80 and 800).
set(_gresho_runs)
foreach(mach 0.1 0.01 0.001)
  if(mach STREQUAL "0.1")
    set(_dt 0.2)
    set(_end 12.566370614359172)
  elseif(mach STREQUAL "0.01")
    set(_dt 2)
    set(_end 125.66370614359172)
  else()
    set(_dt 20)
    set(_end 1256.6370614359173)
  endif()
  set(_dir ${_work}/gresho-lmroe-${mach})
  evtol_cli_test("Gresho's vortex at M = ${mach} with lmroe" CODE 0 OUT ${_dir} FILES summary.json
                  REGEX "kinetic energy relative to the default velocity"
                  ARGS flow ${_examples}/gresho.toml --set initial.gresho.mach=${mach} --set time.dt=${_dt}
                       --set time.end_time=${_end} --set "mesh.cells=[20,20,1]" --set solver.relative_drop=1e-5
                       --out ${_dir})
  set_tests_properties("flow cli: Gresho's vortex at M = ${mach} with lmroe" PROPERTIES LABELS validation
                       FIXTURES_SETUP flow_gresho_${mach})
  add_test(NAME "flow cli: Gresho's vortex at M = ${mach}: every step converged"
           COMMAND evtol_json_check ${_dir}/summary.json status==completed inner_converged==true
                   kinetic_energy_ratio>=0.8)
  set_tests_properties("flow cli: Gresho's vortex at M = ${mach}: every step converged" PROPERTIES LABELS validation
                       FIXTURES_REQUIRED flow_gresho_${mach})
  list(APPEND _gresho_runs ${_dir}/summary.json)
endforeach()
add_test(NAME "flow cli: Gresho's vortex with lmroe keeps the same kinetic energy at M = 0.1, 0.01, 0.001"
         COMMAND evtol_json_check --agree kinetic_energy_ratio 0.02 ${_gresho_runs})
set_tests_properties("flow cli: Gresho's vortex with lmroe keeps the same kinetic energy at M = 0.1, 0.01, 0.001"
                     PROPERTIES LABELS validation FIXTURES_REQUIRED "flow_gresho_0.1;flow_gresho_0.01;flow_gresho_0.001")
