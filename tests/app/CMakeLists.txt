# The command line: exit codes, error messages that name the file, line and key, and outputs
# that exist only when complete.
evtol_catch_test(app_tests SOURCES case_file_test.cpp json_writer_test.cpp output_dir_test.cpp
                 LIBS evtol_app_core LABELS unit)

set(_run ${CMAKE_COMMAND} -P ${CMAKE_CURRENT_SOURCE_DIR}/run_expect.cmake)
set(_cases ${CMAKE_CURRENT_SOURCE_DIR}/cases)
set(_evtol $<TARGET_FILE:evtol_app>)
set(_work ${CMAKE_CURRENT_BINARY_DIR}/work)

# evtol_cli_test(<name> CODE <n> [REGEX <re>] [OUT <dir>] [FILES ...] ARGS ...)
function(evtol_cli_test name)
  cmake_parse_arguments(ARG "" "CODE;REGEX;OUT" "FILES;ARGS" ${ARGN})
  set(defs -DEXPECT_CODE=${ARG_CODE})
  if(DEFINED ARG_REGEX)
    list(APPEND defs "-DEXPECT_REGEX=${ARG_REGEX}")
  endif()
  if(DEFINED ARG_OUT)
    list(APPEND defs -DOUT_DIR=${ARG_OUT})
  endif()
  # Lists travel to the script with '|' between their elements.
  if(ARG_FILES)
    string(REPLACE ";" "|" files "${ARG_FILES}")
    list(APPEND defs "-DEXPECT_FILES=${files}")
  endif()
  string(REPLACE ";" "|" cmd "${_evtol};${ARG_ARGS}")
  add_test(NAME "cli: ${name}" COMMAND ${CMAKE_COMMAND} "-DCMD=${cmd}" ${defs}
           -P ${CMAKE_CURRENT_SOURCE_DIR}/run_expect.cmake)
  # One VTK render at a time on the shared virtual display.
  set_tests_properties("cli: ${name}" PROPERTIES LABELS unit RESOURCE_LOCK display)
endfunction()

evtol_cli_test(help CODE 0 REGEX "tune" ARGS --help)
foreach(cmd fly tune mesh flow)
  evtol_cli_test("${cmd} --help" CODE 0 REGEX "--out" ARGS ${cmd} --help)
endforeach()
evtol_cli_test(version CODE 0 REGEX "VTK 9\\.1.*gmsh 4\\.8" ARGS --version)
evtol_cli_test("tune writes json and png" CODE 0 OUT ${_work}/tune FILES tune.json tune.png
               ARGS tune --out ${_work}/tune)
evtol_cli_test("tune with an override" CODE 0 OUT ${_work}/tune-set FILES tune.json tune.png
               ARGS tune --set control.motor_lag_s=0.02 --out ${_work}/tune-set)
evtol_cli_test("unknown key" CODE 2 OUT ${_work}/bad1
               REGEX "unknown_key\\.toml:24: unknown key 'control\\.intervall_s' \\(expected one of: interval_s, motor_lag_s\\)"
               ARGS tune ${_cases}/unknown_key.toml --out ${_work}/bad1)
evtol_cli_test("negative mass" CODE 2 OUT ${_work}/bad2
               REGEX "negative_mass\\.toml:3: key 'aircraft\\.mass_kg': expected a positive number, got -400"
               ARGS tune ${_cases}/negative_mass.toml --out ${_work}/bad2)
evtol_cli_test("wrong type" CODE 2 OUT ${_work}/bad3
               REGEX "wrong_type\\.toml:5: key 'aircraft\\.inertia_kgm2': expected an array of three numbers"
               ARGS tune ${_cases}/wrong_type.toml --out ${_work}/bad3)
evtol_cli_test("bad syntax" CODE 2 OUT ${_work}/bad4 REGEX "bad_syntax\\.toml:4:[0-9]+: not valid TOML"
               ARGS tune ${_cases}/bad_syntax.toml --out ${_work}/bad4)
evtol_cli_test("bad override" CODE 2 OUT ${_work}/bad5
               REGEX "--set control\\.interval_s=-1: key 'control\\.interval_s': expected a positive number"
               ARGS tune --set control.interval_s=-1 --out ${_work}/bad5)
evtol_cli_test("unknown override" CODE 2 OUT ${_work}/bad6 REGEX "--set tune\\.yaw\\.step=1: unknown key 'tune\\.yaw\\.step'"
               ARGS tune --set tune.yaw.step=1 --out ${_work}/bad6)
evtol_cli_test("missing case file" CODE 2 REGEX "CASE" ARGS tune ${_cases}/no_such_case.toml)
foreach(cmd fly mesh flow)
  evtol_cli_test("${cmd} is not available yet" CODE 3 REGEX "not available in this build" ARGS ${cmd})
endforeach()
