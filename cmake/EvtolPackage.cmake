# Installs the libraries and an evtolConfig.cmake so that find_package(evtol) gives the
# evtol:: targets to another project.
include(CMakePackageConfigHelpers)
if(TARGET evtol_io)
  set(EVTOL_HAS_IO ON)
else()
  set(EVTOL_HAS_IO OFF)
endif()
if(Gmsh_FOUND)
  set(EVTOL_HAS_GMSH ON)
else()
  set(EVTOL_HAS_GMSH OFF)
endif()
get_property(_evtol_targets GLOBAL PROPERTY EVTOL_EXPORTED_TARGETS)
install(TARGETS ${_evtol_targets} evtol EXPORT evtolTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
set(EVTOL_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/evtol)
install(EXPORT evtolTargets NAMESPACE evtol:: DESTINATION ${EVTOL_CMAKE_DIR})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/evtolConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/evtolConfig.cmake INSTALL_DESTINATION ${EVTOL_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/evtolConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/evtolConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/evtolConfigVersion.cmake
              ${CMAKE_CURRENT_LIST_DIR}/FindSuiteSparse.cmake
              ${CMAKE_CURRENT_LIST_DIR}/FindGmsh.cmake
        DESTINATION ${EVTOL_CMAKE_DIR})
