# The `evtol` command line: parse flags and cases, compose the libraries, write outputs.
set(_flight_case ${PROJECT_SOURCE_DIR}/examples/takeoff_yaw/alt12.toml)
file(READ ${_flight_case} EVTOL_DEFAULT_FLIGHT_CASE)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_flight_case})

configure_file(embedded_cases.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/embedded_cases.cpp @ONLY)

# The app's own plumbing (cases and their keys, output folders, JSON, what `evtol flow` and the
# coupled flight write, the restart's input check), kept apart so tests can link it. The
# libraries it composes are evtol::flight, io, grid and fsi (docs/design.md).
add_library(evtol_app_core STATIC case_file.cpp case_keys.cpp output_dir.cpp json_file.cpp flight_case_reader.cpp
  grid_case_reader.cpp cfd_case_reader.cpp propcal_case_reader.cpp flow_output.cpp flow_case.cpp flow_case_keys.cpp flow_tree_case.cpp
  restart_inputs.cpp flight_flow_series.cpp)
target_include_directories(evtol_app_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(evtol_app_core PUBLIC evtol::common evtol::flight evtol::grid evtol::fsi evtol::io evtol::mgfv evtol::sliding
  tomlplusplus::tomlplusplus fmt::fmt nlohmann_json::nlohmann_json
  PRIVATE spdlog::spdlog VTK::CommonCore VTK::CommonDataModel VTK::IOXML VTK::FiltersCore)
target_compile_features(evtol_app_core PUBLIC cxx_std_20)
evtol_warnings(evtol_app_core)

add_executable(evtol_app
  main.cpp
  figure.cpp
  display_check.cpp
  tune_command.cpp
  keys_command.cpp
  fly_command.cpp
  fly_cfd.cpp
  flow_picture.cpp
  picture_annotations.cpp
  case_layout.cpp
  flow_command.cpp
  flow_tree_grid.cpp
  mesh_command.cpp
  propcal_command.cpp
  surface_picture.cpp
  unavailable_command.cpp
  versions.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/embedded_cases.cpp)
set_target_properties(evtol_app PROPERTIES OUTPUT_NAME evtol RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_compile_definitions(evtol_app PRIVATE EVTOL_VERSION="${PROJECT_VERSION}")
target_link_libraries(evtol_app PRIVATE
  evtol_app_core evtol::evtol CLI11::CLI11 Gmsh::Gmsh SuiteSparse::config
  fmt::fmt spdlog::spdlog X11::X11 ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS evtol_app MODULES ${VTK_LIBRARIES})
evtol_warnings(evtol_app)
install(TARGETS evtol_app RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
