<!-- The decentralized team: the world, the simulated radio, one mrtt_robot per robot (no central
     planner) and RViz with every robot's own beliefs and the radio's links (docs/ros.md):
     ROS_PACKAGE_PATH=<build>/ros roslaunch mrtt_ros decentralized.launch [rviz:=false]
     The scenario must have twelve robots and a communication section; for another team size,
     copy this file and list one mrtt_robot per robot (roslaunch has no loops). -->
<launch>
  <arg name="scenario" default="decentralized" doc="a scenario file, or the name of a shipped one"/>
  <arg name="rviz" default="true"/>
  <arg name="respawn" default="false" doc="restart a robot node that stops"/>
  <node pkg="mrtt_ros" type="mrtt_world" name="mrtt_world" output="screen" required="true">
    <param name="scenario" value="$(arg scenario)"/>
  </node>
  <node pkg="mrtt_ros" type="mrtt_radio" name="mrtt_radio" output="screen" required="true">
    <param name="scenario" value="$(arg scenario)"/>
  </node>
  <node pkg="mrtt_ros" type="mrtt_robot" name="mrtt_robot0" output="screen" respawn="$(arg respawn)">
    <param name="scenario" value="$(arg scenario)"/>
    <param name="robot" value="0"/>
  </node>
  <node pkg="mrtt_ros" type="mrtt_robot" name="mrtt_robot1" output="screen" respawn="$(arg respawn)">
    <param name="scenario" value="$(arg scenario)"/>
    <param name="robot" value="1"/>
  </node>
  <node pkg="mrtt_ros" type="mrtt_robot" name="mrtt_robot2" output="screen" respawn="$(arg respawn)">
    <param name="scenario" value="$(arg scenario)"/>
    <param name="robot" value="2"/>
  </node>
  <node pkg="mrtt_ros" type="mrtt_robot" name="mrtt_robot3" output="screen" respawn="$(arg respawn)">
    <param name="scenario" value="$(arg scenario)"/>
    <param name="robot" value="3"/>
  </node>
  <node pkg="mrtt_ros" type="mrtt_robot" name="mrtt_robot4" output="screen" respawn="$(arg respawn)">
    <param name="scenario" value="$(arg scenario)"/>
    <param name="robot" value="4"/>
  </node>
  <node pkg="mrtt_ros" type="mrtt_robot" name="mrtt_robot5" output="screen" respawn="$(arg respawn)">
    <param name="scenario" value="$(arg scenario)"/>
    <param name="robot" value="5"/>
  </node>
  <node pkg="mrtt_ros" type="mrtt_robot" name="mrtt_robot6" output="screen" respawn="$(arg respawn)">
    <param name="scenario" value="$(arg scenario)"/>
    <param name="robot" value="6"/>
  </node>
  <node pkg="mrtt_ros" type="mrtt_robot" name="mrtt_robot7" output="screen" respawn="$(arg respawn)">
    <param name="scenario" value="$(arg scenario)"/>
    <param name="robot" value="7"/>
  </node>
  <node pkg="mrtt_ros" type="mrtt_robot" name="mrtt_robot8" output="screen" respawn="$(arg respawn)">
    <param name="scenario" value="$(arg scenario)"/>
    <param name="robot" value="8"/>
  </node>
  <node pkg="mrtt_ros" type="mrtt_robot" name="mrtt_robot9" output="screen" respawn="$(arg respawn)">
    <param name="scenario" value="$(arg scenario)"/>
    <param name="robot" value="9"/>
  </node>
  <node pkg="mrtt_ros" type="mrtt_robot" name="mrtt_robot10" output="screen" respawn="$(arg respawn)">
    <param name="scenario" value="$(arg scenario)"/>
    <param name="robot" value="10"/>
  </node>
  <node pkg="mrtt_ros" type="mrtt_robot" name="mrtt_robot11" output="screen" respawn="$(arg respawn)">
    <param name="scenario" value="$(arg scenario)"/>
    <param name="robot" value="11"/>
  </node>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find mrtt_ros)/rviz/decentralized.rviz"/>
</launch>
