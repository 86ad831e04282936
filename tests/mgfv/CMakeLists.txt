evtol_catch_test(mgfv_tests SOURCES ideal_gas_test.cpp log_test.cpp LIBS evtol::mgfv LABELS unit)
