# libfsi: the coupled CFD flight (docs/design.md): the aircraft grid as a sliding domain tree,
# the domains' motions for a pose, the held loads and the spin-up, the ground footprint, the
# coupled flight loop and its checkpoint records, and the propeller test. Needs the gmsh reader
# of libio (the grid's domains are gmsh files).
evtol_library(fsi
  SOURCES
    src/domain_motion.cpp
    src/aircraft_tree.cpp
    src/held_loads.cpp
    src/ground_footprint.cpp
    src/coupled_flight.cpp
    src/checkpoint.cpp
    src/propeller_test.cpp
  PUBLIC_LIBS evtol::grid evtol::flight evtol::sliding evtol::mgfv
  PRIVATE_LIBS evtol::io fmt::fmt)
