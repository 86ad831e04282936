# FindSuiteSparse
# ---------------
# Debian's SuiteSparse 5.12 ships no CMake configuration; this module finds its headers and
# libraries and defines imported targets.
#
# Components: config amd camd colamd ccolamd cholmod umfpack spqr (default: config amd cholmod).
# Imported targets: SuiteSparse::<component>, each linking what it needs
# (cholmod -> amd camd colamd ccolamd config; umfpack -> amd cholmod config; spqr -> cholmod config).
# Result variables: SuiteSparse_FOUND, SuiteSparse_VERSION, SuiteSparse_INCLUDE_DIR,
# SuiteSparse_<component>_FOUND, SuiteSparse_<component>_LIBRARY.

set(_ss_all config amd camd colamd ccolamd cholmod umfpack spqr)
set(_ss_header_config SuiteSparse_config.h)
set(_ss_header_amd amd.h)
set(_ss_header_camd camd.h)
set(_ss_header_colamd colamd.h)
set(_ss_header_ccolamd ccolamd.h)
set(_ss_header_cholmod cholmod.h)
set(_ss_header_umfpack umfpack.h)
set(_ss_header_spqr SuiteSparseQR.hpp)
set(_ss_lib_config suitesparseconfig)
set(_ss_deps_amd config)
set(_ss_deps_camd config)
set(_ss_deps_colamd config)
set(_ss_deps_ccolamd config)
set(_ss_deps_cholmod amd camd colamd ccolamd config)
set(_ss_deps_umfpack amd cholmod config)
set(_ss_deps_spqr cholmod config)

set(_ss_wanted ${SuiteSparse_FIND_COMPONENTS})
if(NOT _ss_wanted)
  set(_ss_wanted config amd cholmod)
endif()
# Close the wanted set over the dependencies.
set(_ss_closed)
set(_ss_queue ${_ss_wanted})
while(_ss_queue)
  list(POP_FRONT _ss_queue _c)
  if(NOT _c IN_LIST _ss_all)
    message(FATAL_ERROR "FindSuiteSparse: unknown component '${_c}' (known: ${_ss_all})")
  endif()
  if(NOT _c IN_LIST _ss_closed)
    list(APPEND _ss_closed ${_c})
    list(APPEND _ss_queue ${_ss_deps_${_c}})
  endif()
endwhile()

find_path(SuiteSparse_INCLUDE_DIR NAMES SuiteSparse_config.h PATH_SUFFIXES suitesparse)
if(SuiteSparse_INCLUDE_DIR AND EXISTS "${SuiteSparse_INCLUDE_DIR}/SuiteSparse_config.h")
  file(STRINGS "${SuiteSparse_INCLUDE_DIR}/SuiteSparse_config.h" _ss_ver
       REGEX "^#define SUITESPARSE_(MAIN|SUB|SUBSUB)_VERSION +[0-9]+")
  string(REGEX REPLACE ".*MAIN_VERSION +([0-9]+).*" "\\1" _ss_major "${_ss_ver}")
  string(REGEX REPLACE ".*SUB_VERSION +([0-9]+).*SUBSUB.*" "\\1" _ss_minor "${_ss_ver}")
  string(REGEX REPLACE ".*SUBSUB_VERSION +([0-9]+).*" "\\1" _ss_patch "${_ss_ver}")
  set(SuiteSparse_VERSION "${_ss_major}.${_ss_minor}.${_ss_patch}")
endif()

foreach(_c IN LISTS _ss_closed)
  if(DEFINED _ss_lib_${_c})
    set(_name ${_ss_lib_${_c}})
  else()
    set(_name ${_c})
  endif()
  find_library(SuiteSparse_${_c}_LIBRARY NAMES ${_name})
  if(SuiteSparse_${_c}_LIBRARY AND EXISTS "${SuiteSparse_INCLUDE_DIR}/${_ss_header_${_c}}")
    set(SuiteSparse_${_c}_FOUND TRUE)
  else()
    set(SuiteSparse_${_c}_FOUND FALSE)
  endif()
  mark_as_advanced(SuiteSparse_${_c}_LIBRARY)
endforeach()

include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(SuiteSparse
  REQUIRED_VARS SuiteSparse_INCLUDE_DIR
  VERSION_VAR SuiteSparse_VERSION
  HANDLE_COMPONENTS)
mark_as_advanced(SuiteSparse_INCLUDE_DIR)

if(SuiteSparse_FOUND)
  foreach(_c IN LISTS _ss_closed)
    if(SuiteSparse_${_c}_FOUND AND NOT TARGET SuiteSparse::${_c})
      add_library(SuiteSparse::${_c} UNKNOWN IMPORTED)
      set_target_properties(SuiteSparse::${_c} PROPERTIES
        IMPORTED_LOCATION "${SuiteSparse_${_c}_LIBRARY}"
        INTERFACE_INCLUDE_DIRECTORIES "${SuiteSparse_INCLUDE_DIR}")
    endif()
  endforeach()
  foreach(_c IN LISTS _ss_closed)
    if(TARGET SuiteSparse::${_c})
      set(_links)
      foreach(_d IN LISTS _ss_deps_${_c})
        if(TARGET SuiteSparse::${_d})
          list(APPEND _links SuiteSparse::${_d})
        endif()
      endforeach()
      if(_links)
        set_property(TARGET SuiteSparse::${_c} PROPERTY INTERFACE_LINK_LIBRARIES "${_links}")
      endif()
    endif()
  endforeach()
endif()
