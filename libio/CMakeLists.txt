# libio: meshes in (gmsh's files through the gmsh API, VTK's .vtu) and flow fields out (a VTK
# time series that ParaView reads). VTK is required; gmsh is optional (without it, no
# read_gmsh_mesh: EVTOL_IO_HAS_GMSH is 0).
set(_io_sources src/vtu_mesh_reader.cpp src/vtk_series.cpp)
set(_io_private VTK::CommonCore VTK::CommonDataModel VTK::IOXML VTK::FiltersCore fmt::fmt)
if(Gmsh_FOUND)
  list(APPEND _io_sources src/gmsh_mesh_reader.cpp)
  list(APPEND _io_private Gmsh::Gmsh)
endif()
evtol_library(io SOURCES ${_io_sources} PUBLIC_LIBS evtol::mgfv PRIVATE_LIBS ${_io_private})
target_compile_definitions(evtol_io PUBLIC EVTOL_IO_HAS_GMSH=$<BOOL:${Gmsh_FOUND}>)
if(Gmsh_FOUND)
  # GmshSession (io/gmsh_session.hpp) is header-only and used by whoever links gmsh.
  target_link_libraries(evtol_io PUBLIC OpenMP::OpenMP_CXX)
endif()
