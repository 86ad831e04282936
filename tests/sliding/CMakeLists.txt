evtol_catch_test(sliding_tests
  SOURCES rigid_motion_test.cpp domain_tree_test.cpp star_intersection_test.cpp interface_closure_test.cpp
          coupling_faces_test.cpp
  LIBS evtol::sliding evtol::rigid LABELS unit)
evtol_catch_test(sliding_validation
  SOURCES tree_flow_validation.cpp interface_accuracy_validation.cpp
  LIBS evtol::sliding LABELS validation)
