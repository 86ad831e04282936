# libFuzzer targets for the project's own readers of outside bytes (docs/reliability.md): the
# flight case, `--set` overrides, the flow case, the checkpoint, a mesh handed over as arrays.
# Built by the fuzz preset (clang, EVTOL_FUZZ); run by scripts/fuzz.
function(evtol_fuzz_target name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  evtol_warnings(${name})
endfunction()

evtol_fuzz_target(fuzz_flight_case evtol_app_core)
evtol_fuzz_target(fuzz_set_override evtol_app_core)
target_compile_definitions(fuzz_set_override PRIVATE EVTOL_FLIGHT_CASE="${PROJECT_SOURCE_DIR}/examples/takeoff_yaw/alt12.toml")
evtol_fuzz_target(fuzz_flow_case evtol_app_core)
evtol_fuzz_target(fuzz_checkpoint evtol::fsi)
evtol_fuzz_target(fuzz_mesh_arrays evtol::mgfv)
