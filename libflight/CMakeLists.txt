# libflight: the aircraft (geometry, mass model, rotor layout), the aerodynamic-model interface
# and the model-mode flight loop with its summary (docs/design.md). Eigen, librigid and libcontrol.
evtol_library(flight
  SOURCES
    src/aircraft_geometry.cpp
    src/aero_model.cpp
    src/flight_case.cpp
    src/flight_sim.cpp
    src/flight_summary.cpp
  PUBLIC_LIBS evtol::rigid evtol::control
  PRIVATE_LIBS fmt::fmt)
