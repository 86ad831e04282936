# The `evtol` command line: parse flags and cases, compose the libraries, write outputs.
set(_flight_case ${PROJECT_SOURCE_DIR}/examples/takeoff_yaw/alt12.toml)
file(READ ${_flight_case} EVTOL_DEFAULT_FLIGHT_CASE)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_flight_case})

# The flight of model mode: aircraft geometry and mass model, aerodynamic-model interface,
# flight loop and its summary. No I/O: the app and the tests share it.
add_library(evtol_flight STATIC
  flight/aircraft_geometry.cpp
  flight/aero_model.cpp
  flight/flight_case.cpp
  flight/flight_sim.cpp
  flight/flight_summary.cpp)
target_include_directories(evtol_flight PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(evtol_flight PUBLIC evtol::rigid evtol::control PRIVATE fmt::fmt)
target_compile_features(evtol_flight PUBLIC cxx_std_20)
evtol_warnings(evtol_flight)
configure_file(embedded_cases.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/embedded_cases.cpp @ONLY)

# The eleven-domain grid (paper Sec. 3.1, Table 2): its layout, blades and size field (Eigen
# only), the gmsh model that meshes and writes it, and the metrics of the meshes read back.
add_library(evtol_grid STATIC
  grid/grid_presets.cpp
  grid/grid_layout.cpp
  grid/blade_geometry.cpp
  grid/mesh_size.cpp
  grid/gmsh_cad.cpp
  grid/aircraft_grid.cpp
  grid/propeller_grid.cpp
  grid/grid_metrics.cpp)
target_include_directories(evtol_grid PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(evtol_grid PUBLIC evtol_flight evtol::mgfv PRIVATE Gmsh::Gmsh)
target_compile_features(evtol_grid PUBLIC cxx_std_20)
evtol_warnings(evtol_grid)

# The app's own plumbing (cases, output folders, JSON), kept apart so tests can link it.
add_library(evtol_app_core STATIC case_file.cpp case_keys.cpp output_dir.cpp json_writer.cpp flight_case_reader.cpp
  grid/grid_case_reader.cpp cfd_case_reader.cpp propcal_case_reader.cpp gmsh_mesh_reader.cpp vtu_mesh_reader.cpp
  flow_output.cpp flow_case.cpp flow_tree_case.cpp)
target_include_directories(evtol_app_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(evtol_app_core PUBLIC evtol_flight evtol::mgfv evtol::sliding tomlplusplus::tomlplusplus fmt::fmt
  PRIVATE Gmsh::Gmsh spdlog::spdlog VTK::CommonCore VTK::CommonDataModel VTK::IOXML VTK::FiltersCore)
target_compile_features(evtol_app_core PUBLIC cxx_std_20)
evtol_warnings(evtol_app_core)

# The coupled CFD flight: the grid as a domain tree, the domains' motions for a pose of the
# aircraft. No printing: the app and the tests share it.
add_library(evtol_cfd STATIC cfd/domain_motion.cpp cfd/aircraft_tree.cpp cfd/held_loads.cpp cfd/ground_footprint.cpp
  cfd/coupled_flight.cpp cfd/checkpoint.cpp cfd/restart_inputs.cpp cfd/propeller_test.cpp cfd/flight_flow_series.cpp)
target_include_directories(evtol_cfd PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(evtol_cfd PUBLIC evtol_grid evtol_app_core evtol::sliding PRIVATE fmt::fmt)
target_compile_features(evtol_cfd PUBLIC cxx_std_20)
evtol_warnings(evtol_cfd)

add_executable(evtol_app
  main.cpp
  figure.cpp
  display_check.cpp
  tune_command.cpp
  keys_command.cpp
  fly_command.cpp
  fly_cfd.cpp
  flow_picture.cpp
  case_layout.cpp
  flow_command.cpp
  flow_tree_grid.cpp
  mesh_command.cpp
  propcal_command.cpp
  grid/surface_picture.cpp
  unavailable_command.cpp
  versions.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/embedded_cases.cpp)
set_target_properties(evtol_app PROPERTIES OUTPUT_NAME evtol RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_compile_definitions(evtol_app PRIVATE EVTOL_VERSION="${PROJECT_VERSION}")
target_link_libraries(evtol_app PRIVATE
  evtol_app_core evtol_grid evtol_cfd evtol::evtol CLI11::CLI11 Gmsh::Gmsh SuiteSparse::config
  fmt::fmt spdlog::spdlog X11::X11 ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS evtol_app MODULES ${VTK_LIBRARIES})
evtol_warnings(evtol_app)
install(TARGETS evtol_app RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
