# Checks numbers in a summary.json against bounds, for the tests that need more than the exit
# code and the console output:
#   cmake -DSUMMARY=<summary.json> -DCHECKS=<check>|<check>... -P check_summary.cmake
# A check is <path><=<bound> (|value| <= bound) or <path>>=<bound> (value >= bound), the path
# a '/'-separated list of object keys and array indices, e.g.
# interfaces/0/closure_error_child_side/area<=1e-12. A missing field or a null fails.
if(NOT EXISTS "${SUMMARY}")
  message(FATAL_ERROR "no summary ${SUMMARY}")
endif()
file(READ "${SUMMARY}" json)
string(REPLACE "|" ";" CHECKS "${CHECKS}")
foreach(check IN LISTS CHECKS)
  if(check MATCHES "^([^<>=]+)(<=|>=)(.+)$")
    set(path "${CMAKE_MATCH_1}")
    set(op "${CMAKE_MATCH_2}")
    set(bound "${CMAKE_MATCH_3}")
  else()
    message(FATAL_ERROR "bad check '${check}': expected <path><=<bound> or <path>>=<bound>")
  endif()
  string(REPLACE "/" ";" keys "${path}")
  string(JSON value ERROR_VARIABLE error GET "${json}" ${keys})
  if(error)
    message(FATAL_ERROR "${SUMMARY}: ${path}: ${error}")
  endif()
  string(JSON type TYPE "${json}" ${keys})
  if(NOT type STREQUAL "NUMBER")
    message(FATAL_ERROR "${SUMMARY}: ${path} is ${type} (${value}), expected a number")
  endif()
  # CMake compares numbers in floating point; the magnitude without its sign for <=.
  string(REGEX REPLACE "^-" "" magnitude "${value}")
  if(op STREQUAL "<=" AND magnitude GREATER bound)
    message(FATAL_ERROR "${SUMMARY}: ${path} = ${value}, expected |value| <= ${bound}")
  elseif(op STREQUAL ">=" AND value LESS bound)
    message(FATAL_ERROR "${SUMMARY}: ${path} = ${value}, expected >= ${bound}")
  endif()
  message(STATUS "${path} = ${value} (${op} ${bound})")
endforeach()
