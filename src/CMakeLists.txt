# Three libraries in layers (docs/architecture.md), behind the one target users link, mrtt::mrtt:
#   mrtt::core    the computation: models, estimation, quality, assignment, tracking, simulation
#   mrtt::format  the file formats read and written (instance and result JSON, scenario YAML)
#   mrtt::report  the figures, tables and the replay page of simulations and comparisons
# Front ends that draw nothing (ROS) link core and format only.

function(mrtt_library name)
  add_library(mrtt_${name} ${ARGN})
  add_library(mrtt::${name} ALIAS mrtt_${name})
  target_include_directories(mrtt_${name} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_include_directories(mrtt_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_features(mrtt_${name} PUBLIC cxx_std_20)
  target_link_libraries(mrtt_${name} PRIVATE $<BUILD_INTERFACE:mrtt_warnings>)
  # The libraries lie side by side in the build tree (src/) as where installed: the same run path
  # serves both, so none is rewritten at install (see the top-level CMakeLists.txt).
  set_target_properties(mrtt_${name} PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
                                                EXPORT_NAME ${name} INSTALL_RPATH "$ORIGIN" BUILD_WITH_INSTALL_RPATH ON)
endfunction()

# Generates OUTPUT (in the build tree), which compiles FILES into the library as string literals:
# mrtt::detail::FUNCTION(), declared in HEADER, lists them by NAME_PART (NAME_WE or NAME) of their
# file names. Regenerated when a file changes.
function(mrtt_embed output header function name_part)
  add_custom_command(
    OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/${output}
    COMMAND ${CMAKE_COMMAND} "-DFILES=${ARGN}" -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/${output} -DHEADER=${header}
            -DFUNCTION=${function} -DNAME=${name_part} -P ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake
    DEPENDS ${ARGN} ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake
    COMMENT "Embedding ${function}" VERBATIM)
endfunction()

mrtt_library(core
  memory_limit.cpp
  execution_settings.cpp
  vector_isa.cpp
  parallel.cpp
  nearest_name.cpp
  model/robot.cpp
  model/sensor.cpp
  model/target_motion.cpp
  estimation/confidence_ellipse.cpp
  estimation/ekf.cpp
  estimation/metric.cpp
  problem/instance.cpp
  problem/random_instance.cpp
  quality/team_quality.cpp
  quality/joint_action_sweep.cpp
  quality/quality_table.cpp
  assign/algorithm.cpp
  assign/lsap.cpp
  assign/assignment.cpp
  assign/bounds.cpp
  assign/exhaustive.cpp
  assign/greedy.cpp
  assign/optimal.cpp
  assign/random_assignment.cpp
  assign/milp.cpp
  assign/set_packing.cpp
  resilient/plan_members.cpp
  resilient/robust_value.cpp
  resilient/resilient_greedy.cpp
  resilient/robust_local_search.cpp
  resilient/robust_optimal.cpp
  decentralized/communication.cpp
  decentralized/message.cpp
  decentralized/state_flood.cpp
  decentralized/local_step.cpp
  decentralized/robot_planner.cpp
  decentralized/gather.cpp
  decentralized/distributed_greedy.cpp
  decentralized/auction.cpp
  decentralized/synchronizer.cpp
  decentralized/network.cpp
  solve/solve.cpp
  tracking/target_bank.cpp
  tracking/planner.cpp
  tracking/track_planning.cpp
  tracking/search_map.cpp
  tracking/search_policy.cpp
  tracking/robot_tracker.cpp
  tracking/robot_scan_tracker.cpp
  tracking/measurement_broadcast.cpp
  tracking/scan_broadcast.cpp
  tracking/robot_agent.cpp
  tracking/agent_planning.cpp
  tracking/planning_envelope.cpp
  tracking/robot_scan_agent.cpp
  tracking/scan.cpp
  tracking/track.cpp
  tracking/association_settings.cpp
  tracking/gating.cpp
  tracking/cluster.cpp
  tracking/gnn.cpp
  tracking/jpda.cpp
  tracking/initiation.cpp
  tracking/gospa.cpp
  tracking/tracker.cpp
  sim/scenario.cpp
  sim/world.cpp
  sim/radio_plan.cpp
  sim/simulator.cpp
  experiment/compare.cpp
  experiment/trials.cpp
  quality/sparse_quality_table.cpp
  assign/sparse_assignment.cpp
  assign/sparse_greedy.cpp
  assign/sparse_lsap.cpp
  assign/sparse_relaxed_hungarian.cpp
  assign/sparse_packing.cpp
)
# errno is never read; without it sqrt is a plain instruction and the loops over targets vectorise.
# No fused multiply-adds, so the kernels of every instruction set round alike (bitwise-equal results).
# The kernels' vector types never cross the library's interface, so the compilers' ABI notes do not apply.
target_compile_options(mrtt_core PRIVATE -fno-math-errno -ffp-contract=off -Wno-psabi)
target_link_libraries(mrtt_core PUBLIC Eigen3::Eigen Threads::Threads PRIVATE PkgConfig::CBC)

mrtt_library(format
  format/output_file.cpp
  format/model_json.cpp
  format/instance_json.cpp
  format/result_json.cpp
  format/scenario_yaml.cpp
  format/scenario_json.cpp
  format/scenario_source.cpp
  format/comparison_store.cpp
  format/trials_store.cpp
  format/scan_json.cpp
  format/input_file.cpp
  format/json_reader.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/format/builtin_scenarios.cpp
)
target_link_libraries(mrtt_format PUBLIC mrtt_core PRIVATE nlohmann_json::nlohmann_json yaml-cpp)

# The shipped scenarios, compiled in (regenerated when a scenario file changes).
file(GLOB mrtt_scenarios CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/scenarios/*.yaml")
mrtt_embed(format/builtin_scenarios.cpp format/builtin_scenarios.hpp builtin_scenarios NAME_WE ${mrtt_scenarios})

mrtt_library(report
  report/svg_writer.cpp
  report/svg_chart.cpp
  report/detection_shape.cpp
  report/simulation_figures.cpp
  report/simulation_files.cpp
  report/replay_html.cpp
  report/tracks_csv.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/report/replay_assets.cpp
  report/comparison_report.cpp
  report/trials_report.cpp
)
target_link_libraries(mrtt_report PUBLIC mrtt_format PRIVATE nlohmann_json::nlohmann_json)
# The replay page's HTML, CSS and JS, kept as files of their own and compiled in.
mrtt_embed(report/replay_assets.cpp report/replay_assets.hpp replay_assets NAME
           ${CMAKE_CURRENT_SOURCE_DIR}/report/assets/replay.html ${CMAKE_CURRENT_SOURCE_DIR}/report/assets/replay.css
           ${CMAKE_CURRENT_SOURCE_DIR}/report/assets/replay.js ${CMAKE_CURRENT_SOURCE_DIR}/report/assets/replay_regions.js
           ${CMAKE_CURRENT_SOURCE_DIR}/report/assets/replay_links.js ${CMAKE_CURRENT_SOURCE_DIR}/report/assets/replay_tracks.js
           ${CMAKE_CURRENT_SOURCE_DIR}/report/assets/replay_search.js)

add_library(mrtt INTERFACE)
add_library(mrtt::mrtt ALIAS mrtt)
target_link_libraries(mrtt INTERFACE mrtt_core mrtt_format mrtt_report)
set_target_properties(mrtt PROPERTIES EXPORT_NAME mrtt)
