add_executable(example_solve_instance solve_instance.cpp)
target_link_libraries(example_solve_instance PRIVATE mrtt::mrtt mrtt_warnings)
if(MRTT_BUILD_TESTS)
  add_test(NAME example.solve_instance COMMAND example_solve_instance)

  # The installed package works with find_package(mrtt): install into a scratch prefix, then
  # configure, build and run the stand-alone consumer project against it (with the same compiler
  # flags, which a sanitizer build needs).
  set(prefix "${PROJECT_BINARY_DIR}/install-test")
  add_test(NAME example.find_package
           COMMAND ${CMAKE_COMMAND} -DPROJECT_BINARY_DIR=${PROJECT_BINARY_DIR} -DPREFIX=${prefix}
                   -DCONSUMER_SOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer -DGENERATOR=${CMAKE_GENERATOR}
                   -DCXX=${CMAKE_CXX_COMPILER} "-DCXX_FLAGS=${CMAKE_CXX_FLAGS}" -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run.cmake)
endif()
