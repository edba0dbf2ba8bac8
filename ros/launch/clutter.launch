<!-- Tracking from unlabelled detections (scenarios/clutter.yaml): the world publishes every robot's
     scan on /<robot>/detections (misses, clutter), the planner runs the library's tracker on them
     and publishes /mrtt/tracks. ROS_PACKAGE_PATH=<build>/ros roslaunch mrtt_ros clutter.launch [rviz:=false] -->
<launch>
  <arg name="scenario" default="clutter" doc="a scenario file, or the name of a shipped one, that tracks detections"/>
  <arg name="rviz" default="true"/>
  <node pkg="mrtt_ros" type="mrtt_world" name="mrtt_world" output="screen" required="true">
    <param name="scenario" value="$(arg scenario)"/>
  </node>
  <node pkg="mrtt_ros" type="mrtt_planner" name="mrtt_planner" output="screen" required="true">
    <param name="scenario" value="$(arg scenario)"/>
  </node>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find mrtt_ros)/rviz/clutter.rviz"/>
</launch>
