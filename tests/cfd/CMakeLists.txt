# The coupled CFD flight's pieces: the domains' motions for a pose (unit, no mesh) and the
# aircraft's domain tree on the tiny grid, built in the test (unit, a few seconds).
evtol_catch_test(cfd_tests SOURCES domain_motion_test.cpp aircraft_tree_test.cpp LIBS evtol_cfd LABELS unit)
target_compile_definitions(cfd_tests PRIVATE EVTOL_CFD_TEST_DIR="${CMAKE_CURRENT_BINARY_DIR}/meshes")
