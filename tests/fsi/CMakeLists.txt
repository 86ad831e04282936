# The coupled CFD flight's pieces: the domains' motions for a pose (unit, no mesh) and the
# aircraft's domain tree on the tiny grid, built in the test (unit, a few seconds).
evtol_catch_test(fsi_tests SOURCES domain_motion_test.cpp aircraft_tree_test.cpp propeller_law_fit_test.cpp
                 checkpoint_test.cpp LIBS evtol::fsi evtol_app_core LABELS unit)
target_compile_definitions(fsi_tests PRIVATE EVTOL_CFD_TEST_DIR="${CMAKE_CURRENT_BINARY_DIR}/meshes"
  EVTOL_FLIGHT_CASE="${PROJECT_SOURCE_DIR}/examples/takeoff_yaw/alt12.toml")
evtol_catch_test(fsi_coupled_tests SOURCES coupled_flight_test.cpp LIBS evtol::fsi evtol_app_core LABELS unit)
target_compile_definitions(fsi_coupled_tests PRIVATE EVTOL_CFD_TEST_DIR="${CMAKE_CURRENT_BINARY_DIR}/meshes"
  EVTOL_FLIGHT_CASE="${PROJECT_SOURCE_DIR}/examples/takeoff_yaw/alt12.toml")
# A longer disk flight (about 17 minutes on two cores): outside CI.
evtol_catch_test(fsi_coupled_slow_tests SOURCES coupled_flight_slow_test.cpp LIBS evtol::fsi evtol_app_core LABELS slow)
target_compile_definitions(fsi_coupled_slow_tests PRIVATE EVTOL_CFD_TEST_DIR="${CMAKE_CURRENT_BINARY_DIR}/meshes"
  EVTOL_FLIGHT_CASE="${PROJECT_SOURCE_DIR}/examples/takeoff_yaw/alt12.toml")
