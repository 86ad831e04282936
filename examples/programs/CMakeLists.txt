# Example programs that combine the libraries (examples/programs/README.md). Each checks what it
# shows and exits 1 if that does not hold, so each is also a test; the consumer test builds them
# again against the installed package.
add_executable(example_flow_on_a_mesh flow_on_a_mesh.cpp)
target_link_libraries(example_flow_on_a_mesh PRIVATE evtol::mgfv)
add_executable(example_turning_child turning_child.cpp)
target_link_libraries(example_turning_child PRIVATE evtol::sliding)
foreach(example flow_on_a_mesh turning_child)
  evtol_warnings(example_${example})
  if(EVTOL_BUILD_TESTS)
    add_test(NAME "example: ${example}" COMMAND example_${example})
    set_tests_properties("example: ${example}" PROPERTIES LABELS unit)
  endif()
endforeach()
