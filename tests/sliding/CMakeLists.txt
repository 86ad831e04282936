evtol_catch_test(sliding_tests SOURCES rigid_motion_test.cpp LIBS evtol::sliding LABELS unit)
