<?xml version="1.0"?>
<!-- Lets rospack and roslaunch find the nodes: the build copies this file next to them. -->
<package format="2">
  <name>mrtt_ros</name>
  <version>0.1.0</version>
  <description>mrtt's ROS 1 nodes: mrtt_planner assigns robots with actions to track targets; mrtt_world simulates them.</description>
  <maintainer email="mrtt@example.org">mrtt</maintainer>
  <license>BSD-3-Clause</license>
  <depend>roscpp</depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>visualization_msgs</depend>
</package>
