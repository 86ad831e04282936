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
add_test(NAME "flow cli: diverged run keeps the last good state" COMMAND ${CMAKE_COMMAND} -E cat ${_diverged}/summary.json)
add_test(NAME "flow cli: diverged run wrote its series" COMMAND ${CMAKE_COMMAND} -E md5sum
         ${_diverged}/flow.pvd ${_diverged}/flow/step_000000.vtu ${_diverged}/cells.csv)
set_tests_properties("flow cli: diverged run, clean" PROPERTIES LABELS unit FIXTURES_SETUP flow_diverged_clean)
set_tests_properties("flow cli: diverged run exits 1 naming the cell, position, step and state" PROPERTIES
                     FIXTURES_REQUIRED flow_diverged_clean FIXTURES_SETUP flow_diverged)
set_tests_properties("flow cli: diverged run keeps the last good state" PROPERTIES LABELS unit
                     FIXTURES_REQUIRED flow_diverged
                     PASS_REGULAR_EXPRESSION "\"status\": \"diverged\".*\"failed_step\": 1.*\"last_saved_step\": 0")
set_tests_properties("flow cli: diverged run wrote its series" PROPERTIES LABELS unit FIXTURES_REQUIRED flow_diverged)
