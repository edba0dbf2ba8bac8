# The pytest suite of the Python module, one ctest per file; it needs numpy, scipy and pytest.
execute_process(COMMAND "${Python3_EXECUTABLE}" -c "import numpy, scipy, pytest"
                RESULT_VARIABLE python_test_modules_missing OUTPUT_QUIET ERROR_QUIET)
if(python_test_modules_missing)
  message(WARNING "${Python3_EXECUTABLE} lacks numpy, scipy or pytest (Debian: python3-numpy python3-scipy "
                  "python3-pytest): the Python tests are not registered")
  return()
endif()

set(environment ${MRTT_PYTHON_TEST_ENVIRONMENT})
if(TARGET mrtt_cli)
  list(APPEND environment "MRTT_CLI=$<TARGET_FILE:mrtt_cli>")
endif()
file(GLOB test_files CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.py")
foreach(file IN LISTS test_files)
  cmake_path(GET file STEM name)
  add_test(NAME python.${name} COMMAND "${Python3_EXECUTABLE}" -m pytest -q -p no:cacheprovider "${file}")
  set_tests_properties(python.${name} PROPERTIES ENVIRONMENT "${environment}")
endforeach()

# pip install . into a venv, the wheel into another, and their refusals without numpy: each builds
# the package from a copy of the source, so this test takes minutes. Its COST has ctest start it
# as soon as the serial tests (COST 1000) are done, not last (the suite's wall time in CI).
add_test(NAME python_packaging
         COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/check_packaging.py" "${PROJECT_SOURCE_DIR}" "${Python3_EXECUTABLE}")
set_tests_properties(python_packaging PROPERTIES LABELS python_packaging TIMEOUT 1800 COST 900)
