# The Python package mrtt: the compiled extension mrtt._mrtt plus the pure-Python files around it,
# laid out in the build tree as they are installed, so that tests import it from there.

# Debian's python3-pybind11 and python3-numpy serve /usr/bin/python3, while an interpreter earlier
# in PATH (pyenv, a toolchain's own) has neither: look in /usr first unless told which to use.
# An active virtualenv or conda environment still comes first (FindPython's default).
if(NOT DEFINED Python3_EXECUTABLE AND NOT DEFINED Python3_ROOT_DIR AND EXISTS /usr/bin/python3)
  set(Python3_ROOT_DIR /usr)
endif()
find_package(Python3 3.8 COMPONENTS Interpreter Development.Module)
if(Python3_FOUND)
  find_package(pybind11 2.6 CONFIG)
endif()
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(WARNING "Python headers or pybind11 not found (Debian: python3-dev python3-pybind11): "
                  "the Python module is not built")
  return()
endif()

# The bindings are compiled once and linked twice: the build tree's extension (tests import it
# from there) with the build run path, the installed one with its install run path (see the
# top-level CMakeLists.txt).
add_library(mrtt_python_objects OBJECT
  src/module.cpp
  src/conversions.cpp
  src/instance.cpp
  src/solve.cpp
  src/quality_table.cpp
  src/simulate.cpp
  src/compare.cpp
  src/decentralized.cpp
  src/resilient.cpp
  src/tracker.cpp)
target_link_libraries(mrtt_python_objects PRIVATE mrtt::mrtt pybind11::module pybind11::lto mrtt_warnings)
target_compile_definitions(mrtt_python_objects PRIVATE MRTT_VERSION="${PROJECT_VERSION}")
set_target_properties(mrtt_python_objects PROPERTIES CXX_VISIBILITY_PRESET hidden POSITION_INDEPENDENT_CODE ON)
foreach(module IN ITEMS mrtt_python mrtt_python_installed)
  pybind11_add_module(${module} MODULE $<TARGET_OBJECTS:mrtt_python_objects>)
  target_link_libraries(${module} PRIVATE mrtt::mrtt)
endforeach()
# The extension is linked into a shared object, so a static libmrtt must be position independent.
get_target_property(mrtt_type mrtt_core TYPE)
if(mrtt_type STREQUAL "STATIC_LIBRARY")
  set_target_properties(mrtt_core mrtt_format mrtt_report PROPERTIES POSITION_INDEPENDENT_CODE ON)
endif()

set(package_dir "${CMAKE_CURRENT_BINARY_DIR}/mrtt")
set(package_files mrtt/__init__.py mrtt/_cli.py mrtt/_mrtt.pyi mrtt/py.typed)
foreach(file IN LISTS package_files)
  configure_file(${file} "${CMAKE_CURRENT_BINARY_DIR}/${file}" COPYONLY)
endforeach()

# Install next to the interpreter's own site packages: its platlib when that lies under the
# install prefix (Debian: /usr/local/lib/python3.X/dist-packages), else the usual layout.
execute_process(COMMAND "${Python3_EXECUTABLE}" -c "import sysconfig; print(sysconfig.get_path('platlib'))"
                OUTPUT_VARIABLE platlib OUTPUT_STRIP_TRAILING_WHITESPACE)
cmake_path(IS_PREFIX CMAKE_INSTALL_PREFIX "${platlib}" NORMALIZE platlib_under_prefix)
if(platlib_under_prefix)
  cmake_path(RELATIVE_PATH platlib BASE_DIRECTORY "${CMAKE_INSTALL_PREFIX}" OUTPUT_VARIABLE python_dir)
else()
  set(python_dir "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages")
endif()
set(MRTT_PYTHON_INSTALL_DIR "${python_dir}" CACHE STRING
    "Where the Python package mrtt is installed, relative to CMAKE_INSTALL_PREFIX")

# The installed extension finds the installed libmrtt relative to itself, or by its absolute
# path from a copy installed elsewhere (below).
cmake_path(RELATIVE_PATH CMAKE_INSTALL_LIBDIR BASE_DIRECTORY "${MRTT_PYTHON_INSTALL_DIR}/mrtt"
           OUTPUT_VARIABLE libdir_from_package)
# MRTT_INTERPRETER: the Python the extension is built for (tests elsewhere import it with it).
set_target_properties(mrtt_python PROPERTIES OUTPUT_NAME _mrtt LIBRARY_OUTPUT_DIRECTORY "${package_dir}"
                      MRTT_INTERPRETER "${Python3_EXECUTABLE}")
set_target_properties(mrtt_python_installed PROPERTIES
  OUTPUT_NAME _mrtt LIBRARY_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/installed" BUILD_WITH_INSTALL_RPATH ON)
if(BUILD_SHARED_LIBS)
  set_target_properties(mrtt_python_installed PROPERTIES
                        INSTALL_RPATH "$ORIGIN/${libdir_from_package};${CMAKE_INSTALL_FULL_LIBDIR}")
endif()
install(TARGETS mrtt_python_installed LIBRARY DESTINATION "${MRTT_PYTHON_INSTALL_DIR}/mrtt")
install(FILES ${package_files} DESTINATION "${MRTT_PYTHON_INSTALL_DIR}/mrtt")

# `python3` as the user types it may be another interpreter than the one built against (pyenv,
# a toolchain's own). When it is the same version, and so loads the same extension, a plain
# `cmake --install` (to the configured prefix, not a scratch one) also copies the installed
# package into its site packages, so that `python3 -c "import mrtt"` works after the install;
# unless it lacks numpy, which the install then says.
option(MRTT_PYTHON_INSTALL_FOR_PATH_PYTHON "Also install for the python3 first on PATH when it has the same version" ON)
find_program(MRTT_PATH_PYTHON3 python3 NO_CACHE)
if(MRTT_PYTHON_INSTALL_FOR_PATH_PYTHON AND MRTT_PATH_PYTHON3)
  execute_process(COMMAND "${MRTT_PATH_PYTHON3}" -c
                          "import importlib.util, sys, sysconfig; print(f'{sys.version_info[0]}.{sys.version_info[1]}', sys.executable, sysconfig.get_path('platlib'), importlib.util.find_spec('numpy') is not None, sep=chr(10))"
                  OUTPUT_VARIABLE path_python OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE path_python_failed)
  string(REPLACE "\n" ";" path_python "${path_python}")
  list(LENGTH path_python path_python_fields)
  if(NOT path_python_failed AND path_python_fields EQUAL 4)
    list(GET path_python 0 path_version)
    list(GET path_python 1 path_executable)
    list(GET path_python 2 path_platlib)
    list(GET path_python 3 path_has_numpy)
    file(REAL_PATH "${path_executable}" path_executable)
    file(REAL_PATH "${Python3_EXECUTABLE}" built_executable)
    if(path_version VERSION_EQUAL "${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}"
       AND NOT path_executable STREQUAL built_executable AND NOT path_has_numpy)
      # mrtt imports numpy when it loads: a copy there could only fail to import.
      string(CONCAT why "the Python module is not installed for ${path_executable}: it cannot import numpy "
                        "(${path_executable} -m pip install numpy, then install again)")
      message(STATUS "cmake --install: ${why}")
      install(CODE "message(STATUS \"${why}\")")
    elseif(path_version VERSION_EQUAL "${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}"
           AND NOT path_executable STREQUAL built_executable)
      message(STATUS "cmake --install also installs the Python module for ${path_executable}, into ${path_platlib}")
      install(CODE "
        if(CMAKE_INSTALL_PREFIX STREQUAL \"${CMAKE_INSTALL_PREFIX}\")
          file(INSTALL \"\${CMAKE_INSTALL_PREFIX}/${MRTT_PYTHON_INSTALL_DIR}/mrtt\" DESTINATION \"${path_platlib}\")
        endif()")
    endif()
  endif()
endif()

# What the tests and examples run with: the build-tree package first on the path.
set(MRTT_PYTHON_TEST_ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR}" PYTHONDONTWRITEBYTECODE=1)
if(MRTT_BUILD_TESTS)
  add_subdirectory("${PROJECT_SOURCE_DIR}/tests/python" "${PROJECT_BINARY_DIR}/tests/python")
endif()
if(MRTT_BUILD_TESTS AND MRTT_BUILD_EXAMPLES)
  add_subdirectory("${PROJECT_SOURCE_DIR}/examples/python" "${PROJECT_BINARY_DIR}/examples/python")
endif()
