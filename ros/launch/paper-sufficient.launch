<!-- The paper's Figs. 4-5: four range-and-bearing robots, one per target. -->
<launch>
  <arg name="algorithm" default="greedy"/>
  <arg name="rviz" default="true"/>
  <include file="$(dirname)/mrtt.launch">
    <arg name="scenario" value="paper-sufficient"/>
    <arg name="algorithm" value="$(arg algorithm)"/>
    <arg name="rviz" value="$(arg rviz)"/>
  </include>
</launch>
