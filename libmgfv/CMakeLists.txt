# libmgfv: the space-time (moving-grid) finite-volume Euler kernel. Nondimensional, as in the
# paper: rho_inf = 1, p_inf = 1/gamma, c_inf = 1.
evtol_library(mgfv
  SOURCES
    src/log.cpp
  PUBLIC_LIBS Eigen3::Eigen spdlog::spdlog fmt::fmt)
