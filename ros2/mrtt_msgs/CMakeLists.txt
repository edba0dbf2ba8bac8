# mrtt's messages as a ROS 2 interface package: `colcon build` in a workspace holding this
# directory, then ROS 2 tools see mrtt_msgs/msg/Assignment etc. by name (docs/ros2.md). Not part
# of mrtt's own build, which generates the same types' DDS IDL from these .msg files.
cmake_minimum_required(VERSION 3.8)
project(mrtt_msgs)

find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)
find_package(std_msgs REQUIRED)
find_package(geometry_msgs REQUIRED)

rosidl_generate_interfaces(${PROJECT_NAME}
  "msg/Measurement.msg"
  "msg/Team.msg"
  "msg/Assignment.msg"
  "msg/TargetEstimates.msg"
  "msg/RadioMessage.msg"
  "msg/RobotTeam.msg"
  "msg/RobotDiagnostics.msg"
  DEPENDENCIES std_msgs geometry_msgs)

ament_export_dependencies(rosidl_default_runtime)
ament_package()
