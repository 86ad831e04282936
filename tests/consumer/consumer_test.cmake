# Driver of the consumer test: install, configure, build and run the outside project.
file(REMOVE_RECURSE "${WORK_DIR}")
function(run step)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "consumer test: ${step} failed (${code})\n${out}\n${err}")
  endif()
endfunction()
run(install ${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${WORK_DIR}/prefix")
run(configure ${CMAKE_COMMAND} -S "${SOURCE_DIR}" -B "${WORK_DIR}/build" -G "${GENERATOR}"
    -DCMAKE_BUILD_TYPE=Release "-DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix" "-DEXAMPLES_DIR=${EXAMPLES_DIR}"
    -DCMAKE_CXX_COMPILER=${CXX} -DCMAKE_C_COMPILER=${C}
    "-DCMAKE_EXE_LINKER_FLAGS=${FLAGS}" "-DCMAKE_CXX_FLAGS=${FLAGS}")
run(build ${CMAKE_COMMAND} --build "${WORK_DIR}/build")
run(run "${WORK_DIR}/build/consumer")
run(example "${WORK_DIR}/build/flow_on_a_mesh")
run(example "${WORK_DIR}/build/turning_child")
run(example "${WORK_DIR}/build/takeoff_yaw")
