# evtol_library(<short> SOURCES ... [PUBLIC_LIBS ...] [PRIVATE_LIBS ...])
# Declares the static library evtol_<short> with alias evtol::<short>, public headers under
# lib<short>/include/<short>/, and marks it for installation and export.
function(evtol_library short)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_LIBS;PRIVATE_LIBS" ${ARGN})
  set(target evtol_${short})
  add_library(${target} STATIC ${ARG_SOURCES})
  add_library(evtol::${short} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${short} OUTPUT_NAME evtol_${short}
                                             POSITION_INDEPENDENT_CODE ON)
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_features(${target} PUBLIC cxx_std_20)
  target_link_libraries(${target} PUBLIC ${ARG_PUBLIC_LIBS} PRIVATE evtol::common ${ARG_PRIVATE_LIBS})
  evtol_warnings(${target})
  install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/include/${short}
          DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  set_property(GLOBAL APPEND PROPERTY EVTOL_EXPORTED_TARGETS ${target})
endfunction()
