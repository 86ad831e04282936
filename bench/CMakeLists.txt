# Benchmarks: built with the project, never run by the test command. See README.md here.
if(EVTOL_BUILD_APPS)
  add_executable(bench_flight_model flight_model_bench.cpp)
  target_link_libraries(bench_flight_model PRIVATE evtol_app_core)
  target_compile_definitions(bench_flight_model PRIVATE EVTOL_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
  evtol_warnings(bench_flight_model)
endif()
