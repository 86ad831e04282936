# The flight of model mode: identities of the flight loop and the summary's yaw figures against
# an analytic response (unit), and the paper's scenario against its requirements (validation).
evtol_catch_test(flight_tests SOURCES aircraft_geometry_test.cpp flight_loop_test.cpp flight_summary_test.cpp LIBS evtol::flight LABELS unit)
evtol_catch_test(flight_validation SOURCES takeoff_yaw_validation.cpp LIBS evtol_app_core LABELS validation)
target_compile_definitions(flight_validation PRIVATE EVTOL_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
