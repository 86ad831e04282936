# Installs this build into a scratch prefix and builds a small outside project against it with
# find_package(evtol), as a user of the libraries would.
set(_flags "")
if(EVTOL_SANITIZE)
  set(_flags "-fsanitize=address,undefined")
endif()
add_test(NAME "consumer: find_package(evtol) from an installed tree"
         COMMAND ${CMAKE_COMMAND}
           -DBUILD_DIR=${PROJECT_BINARY_DIR}
           -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/project
           -DEXAMPLES_DIR=${PROJECT_SOURCE_DIR}/examples/programs
           -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work
           -DGENERATOR=${CMAKE_GENERATOR}
           -DCXX=${CMAKE_CXX_COMPILER}
           -DC=${CMAKE_C_COMPILER}
           "-DFLAGS=${_flags}"
           -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer_test.cmake)
set_tests_properties("consumer: find_package(evtol) from an installed tree" PROPERTIES LABELS unit)
