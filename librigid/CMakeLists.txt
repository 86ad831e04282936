# librigid: Newton–Euler rigid-body dynamics and mass properties (Eigen only, SI units).
evtol_library(rigid
  SOURCES
    src/dynamics.cpp
    src/euler_angles.cpp
    src/integrator.cpp
    src/invariants.cpp
    src/mass_properties.cpp
    src/model.cpp
    src/principal_axes.cpp
    src/so3.cpp
    src/surface.cpp
    src/surface_check.cpp
    src/surface_shapes.cpp
    src/wrench.cpp
  PUBLIC_LIBS Eigen3::Eigen)
