# libsliding: the domain tree, rigid domain motion and conservative sliding interfaces.
evtol_library(sliding
  SOURCES
    src/rigid_motion.cpp
  PUBLIC_LIBS evtol::mgfv Eigen3::Eigen)
