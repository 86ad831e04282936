# The eleven-domain grid of `evtol mesh`: its geometry and placement (unit, no meshing), the tiny
# grid built in both forms and checked as libmgfv reads it (unit, about 20 s), the command line
# with its refusals, and the paper preset against Table 2 (slow).
evtol_catch_test(grid_layout_tests SOURCES grid_layout_test.cpp LIBS evtol::grid evtol::flight LABELS unit)
evtol_catch_test(grid_mesh_tests SOURCES grid_mesh_test.cpp LIBS evtol::grid evtol_app_core LABELS unit)
target_compile_definitions(grid_mesh_tests PRIVATE EVTOL_GRID_TEST_DIR="${CMAKE_CURRENT_BINARY_DIR}/meshes")

set(_work ${CMAKE_CURRENT_BINARY_DIR}/work)
set(_takeoff ${PROJECT_SOURCE_DIR}/examples/takeoff_yaw)
set(EVTOL_CLI_PREFIX "mesh cli")
# The picture needs the shared virtual display, one render at a time.
set(EVTOL_CLI_PROPERTIES RESOURCE_LOCK display)
set(_grid_files grid/outer.msh grid/middle.msh grid/body.msh grid/prop1.msh grid/prop2.msh grid/prop3.msh
    grid/prop4.msh grid/prop5.msh grid/prop6.msh grid/prop7.msh grid/prop8.msh mesh_report.json aircraft_surface.png)
evtol_cli_test("tiny disk grid of the default case" CODE 0 OUT ${_work}/disk FILES ${_grid_files}
               REGEX "total +[1-5][0-9][0-9][0-9][0-9] +in"
               ARGS mesh --preset tiny --aero disk --out ${_work}/disk)
evtol_cli_test("tiny blades grid of the example case" CODE 0 OUT ${_work}/blades FILES ${_grid_files}
               REGEX "prop8 +[0-9]+"
               ARGS mesh ${_takeoff}/alt12.toml --preset tiny --aero blades --out ${_work}/blades)
# Refusals: exit 2, nothing written, the reason named.
evtol_cli_test("refuses a rotor crossing its cylinder" CODE 2 OUT ${_work}/bad-rotor
               REGEX "aircraft geometry does not fit: .*blade tips \\(radius 0\\.85 m\\) must stay inside the propeller cylinder"
               ARGS mesh --set aircraft.rotor.radius_m=0.85 --out ${_work}/bad-rotor)
evtol_cli_test("refuses a body sphere below the ground" CODE 2 OUT ${_work}/bad-ground
               REGEX "the grid does not fit: grid: .*the body sphere reaches below the ground"
               ARGS mesh --set grid.middle_axis_height_m=15 --out ${_work}/bad-ground)
evtol_cli_test("refuses a middle domain that cannot climb 18 m" CODE 2 OUT ${_work}/bad-climb
               REGEX "lifts the body by at most r \\(1 \\+ cos phi0\\) = 14\\.89 m, less than the required climb of 18 m"
               ARGS mesh --set grid.middle_radius_L=3 --set grid.middle_offset_m=7.5 --set grid.middle_axis_height_m=13.12
                    --out ${_work}/bad-climb)
evtol_cli_test("refuses an aircraft out of its body sphere" CODE 2 OUT ${_work}/bad-clearance
               REGEX "reaches to [0-9.]+ m from the body sphere's centre"
               ARGS mesh --set aircraft.start_clearance_m=1.0 --out ${_work}/bad-clearance)
evtol_cli_test("refuses an unknown grid key" CODE 2 OUT ${_work}/bad-key
               REGEX "unknown key 'grid\\.middle_ofset_m'"
               ARGS mesh --set grid.middle_ofset_m=3 --out ${_work}/bad-key)

# The paper preset: about 3.2M cells, many minutes; its counts against Table 2 (within 25 %) are
# checked from its report. bench/RESULTS.md records a run.
add_test(NAME "mesh cli: paper preset matches Table 2"
         COMMAND ${CMAKE_COMMAND} -DEVTOL=$<TARGET_FILE:evtol_app> -DJSON_CHECK=$<TARGET_FILE:evtol_json_check>
                 -DOUT=${_work}/paper
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_paper_counts.cmake)
set_tests_properties("mesh cli: paper preset matches Table 2" PROPERTIES LABELS slow TIMEOUT 7200 RESOURCE_LOCK display)
