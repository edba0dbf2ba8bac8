<!-- Decentralized tracking from unlabelled detections: the world publishes every robot's scan on
     /<robot>/detections, the simulated radio carries the robots' broadcasts, and one mrtt_robot per
     robot tracks and plans on its own, publishing /<robot>/tracks (docs/ros.md). The scenario must
     track detections, have eight robots and a communication section (clutter.yaml with one: the
     ros_clutter_decentralized test writes such a copy):
     ROS_PACKAGE_PATH=<build>/ros roslaunch mrtt_ros clutter_decentralized.launch scenario:=<file> [rviz:=false]
     For another team size, copy this file and list one mrtt_robot per robot (roslaunch has no loops). -->
<launch>
  <arg name="scenario" doc="a scenario file that tracks detections, with eight robots and a communication section"/>
  <arg name="rviz" default="true"/>
  <node pkg="mrtt_ros" type="mrtt_world" name="mrtt_world" output="screen" required="true">
    <param name="scenario" value="$(arg scenario)"/>
  </node>
  <node pkg="mrtt_ros" type="mrtt_radio" name="mrtt_radio" output="screen" required="true">
    <param name="scenario" value="$(arg scenario)"/>
  </node>
  <node pkg="mrtt_ros" type="mrtt_robot" name="mrtt_robot0" output="screen" required="true">
    <param name="scenario" value="$(arg scenario)"/>
    <param name="robot" value="0"/>
  </node>
  <node pkg="mrtt_ros" type="mrtt_robot" name="mrtt_robot1" output="screen" required="true">
    <param name="scenario" value="$(arg scenario)"/>
    <param name="robot" value="1"/>
  </node>
  <node pkg="mrtt_ros" type="mrtt_robot" name="mrtt_robot2" output="screen" required="true">
    <param name="scenario" value="$(arg scenario)"/>
    <param name="robot" value="2"/>
  </node>
  <node pkg="mrtt_ros" type="mrtt_robot" name="mrtt_robot3" output="screen" required="true">
    <param name="scenario" value="$(arg scenario)"/>
    <param name="robot" value="3"/>
  </node>
  <node pkg="mrtt_ros" type="mrtt_robot" name="mrtt_robot4" output="screen" required="true">
    <param name="scenario" value="$(arg scenario)"/>
    <param name="robot" value="4"/>
  </node>
  <node pkg="mrtt_ros" type="mrtt_robot" name="mrtt_robot5" output="screen" required="true">
    <param name="scenario" value="$(arg scenario)"/>
    <param name="robot" value="5"/>
  </node>
  <node pkg="mrtt_ros" type="mrtt_robot" name="mrtt_robot6" output="screen" required="true">
    <param name="scenario" value="$(arg scenario)"/>
    <param name="robot" value="6"/>
  </node>
  <node pkg="mrtt_ros" type="mrtt_robot" name="mrtt_robot7" output="screen" required="true">
    <param name="scenario" value="$(arg scenario)"/>
    <param name="robot" value="7"/>
  </node>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find mrtt_ros)/rviz/decentralized.rviz"/>
</launch>
