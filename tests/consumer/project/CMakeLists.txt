# A downstream project: nothing but find_package(evtol) and the exported targets.
cmake_minimum_required(VERSION 3.25)
project(evtol_consumer LANGUAGES CXX)
find_package(evtol 0.2 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE evtol::evtol)
add_executable(consumer_rigid_only rigid_only.cpp)
target_link_libraries(consumer_rigid_only PRIVATE evtol::rigid)
# The example programs, built against the installed package as a user would build them.
add_executable(flow_on_a_mesh ${EXAMPLES_DIR}/flow_on_a_mesh.cpp)
target_link_libraries(flow_on_a_mesh PRIVATE evtol::mgfv)
add_executable(turning_child ${EXAMPLES_DIR}/turning_child.cpp)
target_link_libraries(turning_child PRIVATE evtol::sliding)
