# Installs the build tree into PREFIX, then configures, builds and runs the consumer project.
function(run)
  execute_process(COMMAND ${ARGV} RESULT_VARIABLE status)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "failed (${status}): ${ARGV}")
  endif()
endfunction()
file(REMOVE_RECURSE "${PREFIX}" "${PROJECT_BINARY_DIR}/consumer-build")
run(${CMAKE_COMMAND} --install "${PROJECT_BINARY_DIR}" --prefix "${PREFIX}")
run(${CMAKE_COMMAND} -S "${CONSUMER_SOURCE}" -B "${PROJECT_BINARY_DIR}/consumer-build" -G "${GENERATOR}"
    -DCMAKE_CXX_COMPILER=${CXX} "-DCMAKE_CXX_FLAGS=${CXX_FLAGS}" -DCMAKE_PREFIX_PATH=${PREFIX} -DCMAKE_BUILD_TYPE=Release)
run(${CMAKE_COMMAND} --build "${PROJECT_BINARY_DIR}/consumer-build")
run("${PROJECT_BINARY_DIR}/consumer-build/consumer")
