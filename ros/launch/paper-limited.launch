<!-- The paper's Figs. 6-7: six range-only robots track three targets in pairs. -->
<launch>
  <arg name="algorithm" default="greedy"/>
  <arg name="rviz" default="true"/>
  <include file="$(dirname)/mrtt.launch">
    <arg name="scenario" value="paper-limited"/>
    <arg name="algorithm" value="$(arg algorithm)"/>
    <arg name="rviz" value="$(arg rviz)"/>
  </include>
</launch>
