# Catch2 (v2) unit and validation tests, one executable per library, plus the app and
# package-consumer checks. Labels: unit, validation, slow (slow is left out of CI).
include(Catch)

add_library(evtol_test_main STATIC test_main.cpp)
target_link_libraries(evtol_test_main PUBLIC Catch2::Catch2)
target_compile_features(evtol_test_main PUBLIC cxx_std_20)

# evtol_catch_test(<name> SOURCES ... LIBS ... [LABELS ...])
function(evtol_catch_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  if(NOT ARG_LABELS)
    set(ARG_LABELS unit)
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE evtol_test_main ${ARG_LIBS})
  evtol_warnings(${name})
  catch_discover_tests(${name} TEST_PREFIX "${name}: " PROPERTIES LABELS "${ARG_LABELS}")
endfunction()

add_subdirectory(rigid)
add_subdirectory(control)
add_subdirectory(mgfv)
add_subdirectory(sliding)
if(EVTOL_BUILD_APPS)
  add_subdirectory(flight)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/flow_app/CMakeLists.txt)  # `evtol flow` tests, while it is being built
    add_subdirectory(flow_app)
  endif()
endif()
if(EVTOL_BUILD_APPS)
  add_subdirectory(app)
endif()
add_subdirectory(consumer)
