# Example programs that combine the libraries (examples/programs/README.md). Each checks what it
# shows and exits 1 if that does not hold, so each is also a test; the consumer test builds them
# again against the installed package.
add_executable(example_flow_on_a_mesh flow_on_a_mesh.cpp)
target_link_libraries(example_flow_on_a_mesh PRIVATE evtol::mgfv)
add_executable(example_turning_child turning_child.cpp)
target_link_libraries(example_turning_child PRIVATE evtol::sliding)
set(_examples flow_on_a_mesh turning_child)
if(TARGET evtol_fsi)
  add_executable(example_takeoff_yaw takeoff_yaw.cpp)
  target_link_libraries(example_takeoff_yaw PRIVATE evtol::fsi)
  list(APPEND _examples takeoff_yaw)
endif()
foreach(example ${_examples})
  evtol_warnings(example_${example})
  if(EVTOL_BUILD_TESTS)
    add_test(NAME "example: ${example}" COMMAND example_${example})
    set_tests_properties("example: ${example}" PROPERTIES LABELS unit)
  endif()
endforeach()
if(TARGET example_takeoff_yaw AND EVTOL_BUILD_TESTS)
  # The disk flight meshes the tiny grid and flies the spin-up and 20 ms: about four minutes of
  # CPU, so outside CI.
  add_test(NAME "example: takeoff_yaw --disk" COMMAND example_takeoff_yaw --disk 0.02)
  set_tests_properties("example: takeoff_yaw --disk" PROPERTIES LABELS slow)
endif()
