# Catch2 (v2) unit and validation tests, one executable per library, plus the app and
# package-consumer checks. Labels: unit, validation, slow (slow is left out of CI).
include(Catch)

add_library(evtol_test_main STATIC test_main.cpp)
target_link_libraries(evtol_test_main PUBLIC Catch2::Catch2)
target_compile_features(evtol_test_main PUBLIC cxx_std_20)

# evtol_catch_test(<name> SOURCES ... LIBS ... [LABELS ...] [ONE_THREAD])
# ONE_THREAD: its tests run with OMP_NUM_THREADS=1. ctest runs two tests at once; two OpenMP
# threads each oversubscribe two cores, and the threads that spin while they wait made the flow
# solver's validation runs several times slower (the piston: 17 s alone, 195 s in the suite).
# Their answers do not depend on the thread count (the solver's sums are in a fixed order).
function(evtol_catch_test name)
  cmake_parse_arguments(ARG "ONE_THREAD" "" "SOURCES;LIBS;LABELS" ${ARGN})
  if(NOT ARG_LABELS)
    set(ARG_LABELS unit)
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE evtol_test_main ${ARG_LIBS})
  evtol_warnings(${name})
  set(environment "")
  if(ARG_ONE_THREAD)
    set(environment ENVIRONMENT OMP_NUM_THREADS=1)
  endif()
  catch_discover_tests(${name} TEST_PREFIX "${name}: " PROPERTIES LABELS "${ARG_LABELS}" ${environment})
endfunction()

# evtol_cli_test(<name> CODE <n> [REGEX <re>] [OUT <dir>] [FILES ...] ARGS ...): runs `evtol ARGS`
# through tests/app/run_expect.cmake and checks the exit code, the output and the files left in
# OUT. The calling folder may set EVTOL_CLI_PREFIX (the test name's prefix, default "cli") and
# EVTOL_CLI_PROPERTIES (more test properties).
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
  string(REPLACE ";" "|" cmd "$<TARGET_FILE:evtol_app>;${ARG_ARGS}")
  set(prefix cli)
  if(DEFINED EVTOL_CLI_PREFIX)
    set(prefix ${EVTOL_CLI_PREFIX})
  endif()
  add_test(NAME "${prefix}: ${name}" COMMAND ${CMAKE_COMMAND} "-DCMD=${cmd}" ${defs}
           -P ${PROJECT_SOURCE_DIR}/tests/app/run_expect.cmake)
  set_tests_properties("${prefix}: ${name}" PROPERTIES LABELS unit ${EVTOL_CLI_PROPERTIES})
endfunction()

add_subdirectory(rigid)
add_subdirectory(control)
add_subdirectory(mgfv)
add_subdirectory(sliding)
if(EVTOL_BUILD_APPS)
  # The reader the command-line tests check the app's JSON files with.
  add_subdirectory(json_check)
  add_subdirectory(flight)
  add_subdirectory(flow_app)
  add_subdirectory(grid)
  add_subdirectory(fsi)
  add_subdirectory(io)
endif()
if(EVTOL_BUILD_APPS)
  add_subdirectory(app)
endif()
add_subdirectory(consumer)
