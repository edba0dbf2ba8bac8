add_library(mrtt
  model/robot.cpp
  model/sensor.cpp
  model/target_motion.cpp
  estimation/ekf.cpp
  quality/metric.cpp
  quality/team_quality.cpp
  quality/joint_action_sweep.cpp
  quality/quality_table.cpp
  quality/vector_isa.cpp
  assign/instance.cpp
  assign/lsap.cpp
  assign/random_instance.cpp
  assign/assignment.cpp
  assign/bounds.cpp
  assign/exhaustive.cpp
  assign/greedy.cpp
  assign/optimal.cpp
  assign/random_assignment.cpp
  assign/set_packing.cpp
  assign/solve.cpp
  experiment/compare.cpp
  memory_limit.cpp
  sim/scenario.cpp
  sim/scenario_yaml.cpp
  sim/scenario_json.cpp
  sim/simulator.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/sim/builtin_scenarios.cpp
  io/comparison_files.cpp
  io/instance_json.cpp
  io/svg_chart.cpp
  io/svg_writer.cpp
  io/simulation_figures.cpp
  io/output_file.cpp
  io/simulation_files.cpp
  io/replay_html.cpp
)
add_library(mrtt::mrtt ALIAS mrtt)

# The shipped scenarios, compiled in (regenerated when a scenario file changes).
file(GLOB mrtt_scenarios CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/scenarios/*.yaml")
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/sim/builtin_scenarios.cpp
  COMMAND ${CMAKE_COMMAND} "-DSCENARIOS=${mrtt_scenarios}" -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/sim/builtin_scenarios.cpp
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_scenarios.cmake
  DEPENDS ${mrtt_scenarios} ${PROJECT_SOURCE_DIR}/cmake/embed_scenarios.cmake
  COMMENT "Embedding scenarios/*.yaml" VERBATIM)
target_include_directories(mrtt PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(mrtt PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_features(mrtt PUBLIC cxx_std_20)
# errno is never read; without it sqrt is a plain instruction and the loops over targets vectorise.
# No fused multiply-adds, so the kernels of every instruction set round alike (bitwise-equal results).
# The kernels' vector types never cross the library's interface, so the compilers' ABI notes do not apply.
target_compile_options(mrtt PRIVATE -fno-math-errno -ffp-contract=off -Wno-psabi)
target_link_libraries(mrtt
  PUBLIC Eigen3::Eigen Threads::Threads
  PRIVATE nlohmann_json::nlohmann_json yaml-cpp PkgConfig::CBC $<BUILD_INTERFACE:mrtt_warnings>)
set_target_properties(mrtt PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
                                      EXPORT_NAME mrtt)
