# libcontrol unit tests: conventions, mixing, propeller law, allocation, plants, tuning, targets.
evtol_catch_test(control_tests
  SOURCES
    test_allocation.cpp
    test_controller.cpp
    test_flight_targets.cpp
    test_layout.cpp
    test_linear_plants.cpp
    test_mixing_table.cpp
    test_propeller_law.cpp
    test_ring_layouts.cpp
    test_step_response.cpp
    test_tuning.cpp
  LIBS evtol::control
  LABELS unit)
