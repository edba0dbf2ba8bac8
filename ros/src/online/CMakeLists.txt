# The nodes' state without ROS or DDS: the planner node's roster, team planner and scan queue, the robot
# nodes' rounds, of measurements and of detections (unit-tested in ros/test/test_online.cpp); the tracking itself is the library's.
# The ROS 1 nodes (ros/) and the DDS nodes (dds/) are shells over it.
add_library(mrtt_online STATIC robot_roster.cpp team_planner.cpp scan_queue.cpp radio_inbox.cpp paced_rounds.cpp robot_rounds.cpp scan_rounds.cpp priors.cpp message_fields.cpp node_overrides.cpp team_claims.cpp)
target_include_directories(mrtt_online PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/..")
target_link_libraries(mrtt_online PUBLIC mrtt::core mrtt::format PRIVATE mrtt_warnings)
set_target_properties(mrtt_online PROPERTIES POSITION_INDEPENDENT_CODE ON)
