# libcontrol: targets, PD control, mixing, propeller law, SISO models and tuning (Eigen only, SI units).
evtol_library(control
  SOURCES
    src/allocation.cpp
    src/controller.cpp
    src/flight_targets.cpp
    src/layout.cpp
    src/linear_plants.cpp
    src/mixing.cpp
    src/paper_gains.cpp
    src/pd_law.cpp
    src/propeller_law.cpp
    src/propeller_wrench.cpp
    src/step_response.cpp
    src/tuning.cpp
  PUBLIC_LIBS Eigen3::Eigen)
