# libcommon: header-only pieces every library shares (argument checks with one wording, a wall
# clock for the step timings). No dependency beyond the standard library.
add_library(evtol_common INTERFACE)
add_library(evtol::common ALIAS evtol_common)
set_target_properties(evtol_common PROPERTIES EXPORT_NAME common)
target_include_directories(evtol_common INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(evtol_common INTERFACE cxx_std_20)
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/include/common DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
set_property(GLOBAL APPEND PROPERTY EVTOL_EXPORTED_TARGETS evtol_common)
