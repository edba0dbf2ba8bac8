find_package(CLI11 2.1 REQUIRED)
add_library(mrtt_cli_objects OBJECT main.cpp solve_command.cpp random_instance_command.cpp compare_command.cpp
            simulate_command.cpp track_command.cpp text_report.cpp)
target_compile_definitions(mrtt_cli_objects PRIVATE MRTT_VERSION="${PROJECT_VERSION}")
target_link_libraries(mrtt_cli_objects PUBLIC mrtt::mrtt CLI11::CLI11 PRIVATE mrtt_warnings)

# The build tree's mrtt finds the libraries by its build run path; the installed one, linked from
# the same objects, by its install run path (see the top-level CMakeLists.txt).
add_executable(mrtt_cli)
target_link_libraries(mrtt_cli PRIVATE mrtt_cli_objects)
add_executable(mrtt_cli_installed)
target_link_libraries(mrtt_cli_installed PRIVATE mrtt_cli_objects)
set_target_properties(mrtt_cli PROPERTIES OUTPUT_NAME mrtt)
set_target_properties(mrtt_cli_installed PROPERTIES OUTPUT_NAME mrtt RUNTIME_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/installed"
                      BUILD_WITH_INSTALL_RPATH ON)
if(BUILD_SHARED_LIBS)
  set_target_properties(mrtt_cli_installed PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
endif()
set(MRTT_CLI_INSTALL_DIR "${CMAKE_INSTALL_BINDIR}" CACHE STRING
    "Where the CLI is installed, relative to CMAKE_INSTALL_PREFIX (pip: into the Python package)")
install(TARGETS mrtt_cli_installed RUNTIME DESTINATION ${MRTT_CLI_INSTALL_DIR})
