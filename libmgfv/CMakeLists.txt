# libmgfv: the space-time (moving-grid) finite-volume Euler kernel. Nondimensional, as in the
# paper: rho_inf = 1, p_inf = 1/gamma, c_inf = 1.
evtol_library(mgfv
  SOURCES
    src/log.cpp
    src/mesh.cpp
    src/mesh_geometry.cpp
    src/mesh_generators.cpp
    src/mesh_quality.cpp
    src/star_meshes.cpp
    src/renumbering.cpp
    src/solver_topology.cpp
    src/step_geometry.cpp
    src/euler_operator.cpp
    src/dual_time.cpp
    src/lu_sgs.cpp
    src/newton_krylov.cpp
    src/actuator_disk.cpp
  PUBLIC_LIBS Eigen3::Eigen spdlog::spdlog fmt::fmt OpenMP::OpenMP_CXX)
