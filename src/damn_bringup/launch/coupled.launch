<launch>
  <!-- The demo on one coupled arbiter (paper, sec. 2.4): obstacle avoidance and limit turn vote
       on turn x speed pairs (damn_msgs/VoteGrid), goal seeking on turn and speed apart; the
       coupled arbiter picks a curvature and a speed in one decision and the command mux drives
       them. config/coupled.yaml; headless like demo.launch (the scenario runner ends it). -->
  <arg name="world" default="$(find damn_sim)/worlds/slalom.yaml" doc="world YAML"/>
  <arg name="config" default="$(find damn_bringup)/config/coupled.yaml" doc="the coupled arbiter and the behaviors"/>
  <arg name="mode" default="damn" doc="arbitration mode: damn, priority, average"/>
  <arg name="weights" default="" doc="weight set from the config's mode_manager modes (oa75, oa90)"/>
  <arg name="result" default="" doc="result YAML ('' = print only)"/>
  <arg name="timeout" default="180" doc="s of sim time"/>
  <arg name="real_time_factor" default="1.0" doc="sim speed; 0 = as fast as possible"/>
  <arg name="rviz" default="false" doc="also start rviz with rviz/coupled.rviz"/>
  <include file="$(dirname)/scenario.launch">
    <arg name="world" value="$(arg world)"/>
    <arg name="driver" value="damn"/>
    <arg name="arbitration" value="coupled"/>
    <arg name="behaviors_config" value="$(arg config)"/>
    <arg name="mode" value="$(arg mode)"/>
    <arg name="weights" value="$(arg weights)"/>
    <arg name="result" value="$(arg result)"/>
    <arg name="timeout" value="$(arg timeout)"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
    <arg name="output" value="screen"/>
  </include>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find damn_bringup)/rviz/coupled.rviz"/>
</launch>
