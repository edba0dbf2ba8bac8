find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(test_online test_online.cpp)
target_link_libraries(test_online PRIVATE mrtt_online GTest::gtest_main mrtt_warnings)
gtest_discover_tests(test_online DISCOVERY_TIMEOUT 60)

add_executable(mrtt_ros_check check_node.cpp)
target_link_libraries(mrtt_ros_check PRIVATE mrtt_ros_io mrtt_warnings)

# Real time: 65 s of tracking, a failure and a recovery, about 80 s in all.
add_test(NAME ros_integration
         COMMAND "${MRTT_ROS_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/run_integration.py"
                 --planner $<TARGET_FILE:mrtt_planner> --world $<TARGET_FILE:mrtt_world>
                 --check $<TARGET_FILE:mrtt_ros_check> --scenario "${PROJECT_SOURCE_DIR}/scenarios/paper-limited.yaml")
set_tests_properties(ros_integration PROPERTIES TIMEOUT 600 LABELS ros)

add_executable(mrtt_ros_check_decentralized check_decentralized.cpp)
target_link_libraries(mrtt_ros_check_decentralized PRIVATE mrtt_ros_io mrtt_warnings)

# Real time: 12 robot nodes for 50 s of simulated time, a node killed and restarted, a partition.
# Alone on the machine (RUN_SERIAL): its rounds are paced by the clock, so another test's load
# would show as late radio messages.
add_test(NAME ros_decentralized
         COMMAND "${MRTT_ROS_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/run_decentralized.py"
                 --robot $<TARGET_FILE:mrtt_robot> --world $<TARGET_FILE:mrtt_world> --radio $<TARGET_FILE:mrtt_radio>
                 --check $<TARGET_FILE:mrtt_ros_check_decentralized> --scenario "${PROJECT_SOURCE_DIR}/scenarios/decentralized.yaml")
# Serial tests first (COST), while nothing else runs: then the pip packaging build, which runs
# beside the rest.
set_tests_properties(ros_decentralized PROPERTIES TIMEOUT 400 LABELS "ros;ros_decentralized" RUN_SERIAL TRUE COST 1000)

add_executable(mrtt_ros_check_tracks check_tracks.cpp)
target_link_libraries(mrtt_ros_check_tracks PRIVATE mrtt_ros_io mrtt_warnings)

# Real time: clutter.launch (world and planner) for 30 steps of scans, about 22 s in all; the
# library's simulation of the same steps gives the reference GOSPA (the ratio is the same over
# 30, 60 and 200 steps: docs/ros.md).
add_test(NAME ros_clutter
         COMMAND "${MRTT_ROS_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/run_clutter.py"
                 --cli $<TARGET_FILE:mrtt_cli> --package "${MRTT_ROS_PACKAGE_DIR}" --check $<TARGET_FILE:mrtt_ros_check_tracks>
                 --scenario "${PROJECT_SOURCE_DIR}/scenarios/clutter.yaml" --steps 30)
set_tests_properties(ros_clutter PROPERTIES TIMEOUT 400 LABELS ros)

# Real time: clutter_decentralized.launch (world, radio, eight robot nodes) for 30 steps of scans
# on clutter.yaml with a lossless all-to-all radio, robot 0's tracks against the library's
# decentralized simulation of the same copy. Alone on the machine, as its rounds are clock-paced.
add_test(NAME ros_clutter_decentralized
         COMMAND "${MRTT_ROS_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/run_clutter.py"
                 --cli $<TARGET_FILE:mrtt_cli> --package "${MRTT_ROS_PACKAGE_DIR}" --check $<TARGET_FILE:mrtt_ros_check_tracks>
                 --scenario "${PROJECT_SOURCE_DIR}/scenarios/clutter.yaml" --steps 30 --decentralized distributed-greedy)
set_tests_properties(ros_clutter_decentralized PROPERTIES TIMEOUT 400 LABELS "ros;ros_decentralized" RUN_SERIAL TRUE COST 900)
