find_package(CLI11 2.1 REQUIRED)
add_executable(mrtt_cli main.cpp solve_command.cpp random_instance_command.cpp compare_command.cpp simulate_command.cpp
               text_report.cpp)
set_target_properties(mrtt_cli PROPERTIES OUTPUT_NAME mrtt INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
target_compile_definitions(mrtt_cli PRIVATE MRTT_VERSION="${PROJECT_VERSION}")
target_link_libraries(mrtt_cli PRIVATE mrtt::mrtt CLI11::CLI11 mrtt_warnings)
install(TARGETS mrtt_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
