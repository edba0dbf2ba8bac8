# The IDL against rosidl's definitions (no DDS needed, but the generated IDL is the build's).
add_test(NAME dds_idl_matches_rosidl
         COMMAND Python3::Interpreter "${CMAKE_CURRENT_SOURCE_DIR}/test_rosidl_dds.py" "${PROJECT_SOURCE_DIR}"
                 "${mrtt_dds_idl_generated}")
set_tests_properties(dds_idl_matches_rosidl PROPERTIES LABELS dds)

find_package(GTest REQUIRED)
include(GoogleTest)
add_executable(test_step_trigger test_step_trigger.cpp)
target_link_libraries(test_step_trigger PRIVATE mrtt_dds_io GTest::gtest_main mrtt_warnings)
gtest_discover_tests(test_step_trigger DISCOVERY_TIMEOUT 60 PROPERTIES LABELS dds)

# Cross-vendor: the test's peer is on Fast DDS, the nodes on Cyclone DDS.
find_package(fastrtps CONFIG QUIET)
find_package(fastcdr CONFIG QUIET)
if(NOT fastrtps_FOUND OR NOT fastcdr_FOUND)
  message(STATUS "Fast DDS not found (Debian: libfastrtps-dev): the cross-vendor DDS tests are not built")
  add_test(NAME dds_cross_vendor COMMAND ${CMAKE_COMMAND} -E echo "Fast DDS not installed: the cross-vendor dds tests skipped")
  set_tests_properties(dds_cross_vendor PROPERTIES SKIP_REGULAR_EXPRESSION "skipped" LABELS dds)
  return()
endif()
add_library(mrtt_fastdds_peer STATIC fastdds_peer.cpp)
target_link_libraries(mrtt_fastdds_peer PUBLIC fastrtps fastcdr PRIVATE mrtt_warnings)
add_executable(mrtt_dds_check_planner check_planner.cpp)
target_link_libraries(mrtt_dds_check_planner PRIVATE mrtt_fastdds_peer mrtt::core mrtt::format mrtt_warnings)
add_executable(mrtt_dds_check_closed_loop check_closed_loop.cpp)
target_link_libraries(mrtt_dds_check_closed_loop PRIVATE mrtt_fastdds_peer mrtt::core mrtt::format mrtt_warnings)

# Per step, not by the wall clock: the planner's step waits for every robot's odometry (a
# robot down waits --step-wait); the pose timeout is the library test's (dt / 4).
set(mrtt_dds_run Python3::Interpreter "${CMAKE_CURRENT_SOURCE_DIR}/run_dds.py")
foreach(scenario paper-limited mixed-sensors failures)
  add_test(NAME dds_planner_against_simulator_${scenario}
           COMMAND ${mrtt_dds_run}
                   --node "$<TARGET_FILE:mrtt_dds_planner> --scenario ${scenario} --pose-timeout 0.125 --step-wait 1"
                   --check "$<TARGET_FILE:mrtt_dds_check_planner> ${scenario} 80")
  set_tests_properties(dds_planner_against_simulator_${scenario} PROPERTIES LABELS dds TIMEOUT 400)
endforeach()

# Closed loop: world and planner on Cyclone DDS, judged from Fast DDS; the world moves on at the
# planner's answer (--speed 0), its stamps from 0 as the library's.
add_test(NAME dds_closed_loop_paper-limited
         COMMAND ${mrtt_dds_run}
                 --node "$<TARGET_FILE:mrtt_dds_planner> --scenario paper-limited"
                 --node "$<TARGET_FILE:mrtt_dds_world> --scenario paper-limited --speed 0 --start-time 0"
                 --check "$<TARGET_FILE:mrtt_dds_check_closed_loop> paper-limited 120")
set_tests_properties(dds_closed_loop_paper-limited PROPERTIES LABELS dds TIMEOUT 400)

# Decentralized closed loop: the world and 6 robot nodes, their radio the DDS topic rt/mrtt/radio
# (every robot hears every other: partition.yaml's radio before its partition at step 60), for
# 40 steps of real time (the rounds are paced by the clock), each robot's own estimates judged
# against every robot's belief in the library's simulation. Alone (RUN_SERIAL), as the ROS 1
# decentralized test: another test's load would show as late rounds.
set(mrtt_dds_robot_nodes "")
foreach(robot RANGE 5)
  list(APPEND mrtt_dds_robot_nodes --node "$<TARGET_FILE:mrtt_dds_robot> --scenario partition --robot ${robot}")
endforeach()
add_test(NAME dds_closed_loop_decentralized
         COMMAND ${mrtt_dds_run}
                 --node "$<TARGET_FILE:mrtt_dds_world> --scenario partition --start-time 0"
                 ${mrtt_dds_robot_nodes}
                 --check "$<TARGET_FILE:mrtt_dds_check_closed_loop> partition 40 --robots 6")
# A serial test runs first (COST), as ros_decentralized does.
set_tests_properties(dds_closed_loop_decentralized PROPERTIES LABELS dds TIMEOUT 400 RUN_SERIAL TRUE COST 1000)
