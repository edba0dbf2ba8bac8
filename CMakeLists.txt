cmake_minimum_required(VERSION 3.25)
project(mrtt VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Assigning robots with actions to track targets")

option(MRTT_BUILD_TESTS "Build the GoogleTest suite" ${PROJECT_IS_TOP_LEVEL})
option(MRTT_BUILD_APPS "Build the mrtt command-line tool" ${PROJECT_IS_TOP_LEVEL})
option(MRTT_BUILD_EXAMPLES "Build the examples (run as tests)" ${PROJECT_IS_TOP_LEVEL})
option(MRTT_BUILD_BENCHMARKS "Build the Google Benchmark programs in bench/" OFF)
option(MRTT_BUILD_FUZZERS "Build the libFuzzer targets in tests/fuzz/ (clang; see the fuzz preset)" OFF)
option(MRTT_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(BUILD_SHARED_LIBS "Build mrtt as a shared library" ON)
option(MRTT_INSTALL_DEVELOPMENT "Install the libraries, headers and CMake package (off: the CLI and Python only, as pip does)" ON)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(GNUInstallDirs)
# Run paths relative to the binary ($ORIGIN), so a build tree can be moved. A binary that CMake
# rewrites at install carries a trailing empty run-path entry (room for the rewrite), and the
# loader reads an empty entry as the working directory; so every installed binary is linked with
# its install run path instead (libraries) or linked a second time for the install (the CLI and
# the Python module).
set(CMAKE_BUILD_RPATH_USE_ORIGIN ON)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(yaml-cpp 0.7 REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CBC REQUIRED IMPORTED_TARGET cbc)

add_library(mrtt_warnings INTERFACE)
target_compile_options(mrtt_warnings INTERFACE -Wall -Wextra -Wpedantic
                       $<$<BOOL:${MRTT_WARNINGS_AS_ERRORS}>:-Werror>)

if(MRTT_BUILD_TESTS)
  enable_testing()
endif()
add_subdirectory(src)
if(MRTT_BUILD_APPS)
  add_subdirectory(apps/mrtt)
endif()
if(MRTT_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(MRTT_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(MRTT_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(MRTT_BUILD_TESTS OR MRTT_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()

# Python bindings (python/): skipped with a warning when pybind11 or the Python headers are missing.
option(MRTT_BUILD_PYTHON "Build the Python module mrtt when pybind11 and the Python headers are found" ON)
if(MRTT_BUILD_PYTHON)
  add_subdirectory(python)
endif()

# ROS 1 nodes (ros/) and DDS nodes for ROS 2 systems (dds/), shells over one ROS-free core
# (ros/src/online/): each skipped with a message when its packages are missing.
option(MRTT_BUILD_ROS "Build the ROS 1 nodes in ros/ when the ROS packages are found" ON)
option(MRTT_BUILD_DDS "Build the DDS nodes in dds/ when Cyclone DDS is found" ON)
if(MRTT_BUILD_ROS OR MRTT_BUILD_DDS)
  add_subdirectory(ros/src/online)
endif()
if(MRTT_BUILD_ROS)
  add_subdirectory(ros)
endif()
if(MRTT_BUILD_DDS)
  add_subdirectory(dds)
endif()

if(MRTT_INSTALL_DEVELOPMENT)
  include(cmake/install.cmake)
endif()
