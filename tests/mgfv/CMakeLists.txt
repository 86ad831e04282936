evtol_catch_test(mgfv_tests
  SOURCES ideal_gas_test.cpp log_test.cpp mesh_test.cpp mesh_quality_test.cpp mesh_renumbering_test.cpp
          roe_flux_test.cpp limiters_test.cpp space_time_test.cpp euler_operator_test.cpp
          star_meshes_test.cpp actuator_disk_test.cpp implicit_inner_test.cpp
          flux_level_test.cpp frozen_limiter_test.cpp flux_options_test.cpp
  LIBS evtol::mgfv LABELS unit)
evtol_catch_test(mgfv_validation
  SOURCES sod_validation.cpp piston_validation.cpp vortex_validation.cpp closed_box_validation.cpp
          toro_validation.cpp low_mach_validation.cpp
  LIBS evtol::mgfv LABELS validation ONE_THREAD)
evtol_catch_test(mgfv_disk_validation SOURCES actuator_disk_validation.cpp LIBS evtol::mgfv LABELS slow)
