# Every Python example runs as a test, writing what it produces into the build tree.
file(GLOB example_files CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.py")
foreach(file IN LISTS example_files)
  cmake_path(GET file STEM name)
  set(out "${CMAKE_CURRENT_BINARY_DIR}/${name}")
  file(MAKE_DIRECTORY "${out}")
  add_test(NAME example.python.${name} COMMAND "${Python3_EXECUTABLE}" "${file}" WORKING_DIRECTORY "${out}")
  set_tests_properties(example.python.${name} PROPERTIES ENVIRONMENT "${MRTT_PYTHON_TEST_ENVIRONMENT}")
endforeach()
