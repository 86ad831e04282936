# libsliding: the domain tree, rigid domain motion and conservative sliding interfaces.
evtol_library(sliding
  SOURCES
    src/rigid_motion.cpp
    src/domain_tree.cpp
    src/composite_grid.cpp
    src/star_intersection.cpp
    src/interface_closure.cpp
    src/sliding_interface.cpp
    src/tree_flow.cpp
  PUBLIC_LIBS evtol::mgfv Eigen3::Eigen fmt::fmt SuiteSparse::cholmod
  PRIVATE_LIBS OpenMP::OpenMP_CXX)  # the interfaces of a step couple in parallel
