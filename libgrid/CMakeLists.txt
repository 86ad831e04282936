# libgrid: the eleven-domain aircraft grid (paper Sec. 3.1, Table 2) and the propeller-test
# grid: presets, layout, blades and size field (Eigen only), the gmsh model that meshes and writes
# them (when gmsh is found: EVTOL_GRID_HAS_GMSH), and the metrics of the meshes read back.
set(_grid_sources src/grid_presets.cpp src/grid_layout.cpp src/blade_geometry.cpp src/mesh_size.cpp
    src/grid_metrics.cpp)
set(_grid_private fmt::fmt)
if(Gmsh_FOUND)
  list(APPEND _grid_sources src/gmsh_cad.cpp src/aircraft_grid.cpp src/propeller_grid.cpp)
  list(APPEND _grid_private Gmsh::Gmsh)
endif()
evtol_library(grid SOURCES ${_grid_sources} PUBLIC_LIBS evtol::flight evtol::mgfv PRIVATE_LIBS ${_grid_private})
target_compile_definitions(evtol_grid PUBLIC EVTOL_GRID_HAS_GMSH=$<BOOL:${Gmsh_FOUND}>)
if(Gmsh_FOUND)
  target_link_libraries(evtol_grid PRIVATE evtol::io)
endif()
