<!-- A scenario's simulated world, the planner, and RViz:
     ROS_PACKAGE_PATH=<build>/ros roslaunch mrtt_ros mrtt.launch scenario:=my.yaml [rviz:=false] [algorithm:=optimal] -->
<launch>
  <arg name="scenario" doc="a scenario file, or the name of a shipped one"/>
  <arg name="algorithm" default="greedy"/>
  <arg name="rviz" default="true"/>
  <node pkg="mrtt_ros" type="mrtt_world" name="mrtt_world" output="screen" required="true">
    <param name="scenario" value="$(arg scenario)"/>
  </node>
  <node pkg="mrtt_ros" type="mrtt_planner" name="mrtt_planner" output="screen" required="true">
    <param name="scenario" value="$(arg scenario)"/>
    <param name="algorithm" value="$(arg algorithm)"/>
  </node>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find mrtt_ros)/rviz/mrtt.rviz"/>
</launch>
