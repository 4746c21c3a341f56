<!-- The field-of-regard experiment (paper sec. 2.1, Figure 3): one closed-loop scenario
     (scenario.launch, driver:=damn) in which the only obstacle sensor is damn_sim's depth camera on the pan/tilt
     unit (lidar off). field_of_regard:=true: the field-of-regard arbiter and its four
     behaviors point the camera; false: the camera stays fixed at (fixed_pan, fixed_tilt).
     Both: CameraCoverage maps what the camera saw, coverage_monitor logs the mapped area
     ahead of the vehicle to coverage_log. Configuration: config/field_of_regard.yaml.
       roslaunch launch/field_of_regard.launch [field_of_regard:=false]
     rosrun damn_experiments field_of_regard_experiment runs both and prints the table. -->
<launch>
  <arg name="world" default="$(find damn_sim)/worlds/camera_field.yaml" doc="world YAML"/>
  <arg name="field_of_regard" default="true" doc="true: the arbiter points the camera; false: fixed camera"/>
  <arg name="config" default="$(find damn_bringup)/config/field_of_regard.yaml" doc="arbiters and behaviors (config/field_of_regard.yaml)"/>
  <arg name="result" default="" doc="scenario result YAML ('' = log only)"/>
  <arg name="coverage_log" default="" doc="mapped-area time series YAML ('' = log only)"/>
  <arg name="timeout" default="90" doc="s of sim time"/>
  <arg name="runner" default="true" doc="start the scenario runner, which writes the result and ends the launch (false: something else observes the run, e.g. a rostest)"/>
  <arg name="real_time_factor" default="3.0" doc="sim speed; 0 = as fast as possible"/>
  <arg name="seed" default="-1" doc="sensor noise seed; -1 = the world's seed"/>
  <arg name="fixed_pan" default="0.0" doc="rad, the fixed camera (field_of_regard:=false)"/>
  <arg name="fixed_tilt" default="0.5" doc="rad, + down"/>
  <arg name="mount_x" default="2.0" doc="m, pan/tilt centre in base_link (as field_of_regard/mount_* in the config)"/>
  <arg name="mount_height" default="2.0" doc="m, pan/tilt centre above the ground"/>
  <arg name="manager" default="damn_manager" doc="the arbiters' nodelet manager (the field-of-regard arbiter joins it)"/>
  <arg name="behaviors_manager" default="damn_behaviors_manager" doc="the behaviors' nodelet manager (CameraCoverage and the field-of-regard behaviors join it)"/>
  <arg name="output" default="log" doc="node output: log or screen"/>
  <arg name="rviz" default="false" doc="also start rviz with rviz/field_of_regard.rviz"/>

  <include file="$(dirname)/scenario.launch">
    <arg name="world" value="$(arg world)"/>
    <arg name="result" value="$(arg result)"/>
    <arg name="timeout" value="$(arg timeout)"/>
    <arg name="runner" value="$(arg runner)"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="lidar" value="false"/>
    <arg name="driver" value="damn"/>
    <arg name="behaviors_config" value="$(arg config)"/>
    <arg name="manager" value="$(arg manager)"/>
    <arg name="behaviors_manager" value="$(arg behaviors_manager)"/>
    <arg name="output" value="$(arg output)"/>
    <!-- the behaviors' nodelet manager and the coverage_monitor: the monitor must see the start -->
    <arg name="wait_for_odom_subscribers" value="2"/>
  </include>
  <!-- The sim's camera at the pan/tilt unit's mount. -->
  <param name="damn_sim/camera/mount_x" value="$(arg mount_x)"/>
  <param name="damn_sim/camera/mount_height" value="$(arg mount_height)"/>

  <node pkg="damn_sim" type="pan_tilt_unit" name="pan_tilt_unit" output="$(arg output)" respawn="true" respawn_delay="1.0">
    <param name="mount_x" value="$(arg mount_x)"/>
    <param name="mount_height" value="$(arg mount_height)"/>
    <param name="initial_pan" value="$(arg fixed_pan)"/>
    <param name="initial_tilt" value="$(arg fixed_tilt)"/>
  </node>
  <node pkg="nodelet" type="nodelet" name="camera_coverage" args="load damn_mapping/CameraCoverage $(arg behaviors_manager)" respawn="true" respawn_delay="1.0">
    <remap from="points" to="camera/points"/>
  </node>
  <node pkg="damn_mapping" type="coverage_monitor" name="coverage_monitor" output="$(arg output)">
    <param name="output" value="$(arg coverage_log)"/>
    <param name="label" value="$(eval 'field_of_regard' if field_of_regard else 'fixed camera')"/>
    <param name="ahead_length" value="20.0"/>
    <param name="ahead_half_width" value="10.0"/>
  </node>

  <group if="$(arg field_of_regard)">
    <include file="$(find damn_arbiter)/launch/field_of_regard_arbiter.launch">
      <arg name="config" value="$(arg config)"/>
      <arg name="manager" value="$(arg manager)"/>
      <arg name="start_manager" value="false"/>
    </include>
    <node pkg="nodelet" type="nodelet" name="look_along_arc" args="load damn_behaviors/LookAlongArc $(arg behaviors_manager)" respawn="true" respawn_delay="1.0"/>
    <node pkg="nodelet" type="nodelet" name="look_at_frontier" args="load damn_behaviors/LookAtFrontier $(arg behaviors_manager)" respawn="true" respawn_delay="1.0"/>
    <node pkg="nodelet" type="nodelet" name="avoid_impassable" args="load damn_behaviors/AvoidLookingAtObstacles $(arg behaviors_manager)" respawn="true" respawn_delay="1.0">
      <remap from="points" to="camera/points"/>
    </node>
    <node pkg="nodelet" type="nodelet" name="look_at_goal" args="load damn_behaviors/LookAtGoal $(arg behaviors_manager)" respawn="true" respawn_delay="1.0"/>
  </group>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find damn_bringup)/rviz/field_of_regard.rviz"/>
</launch>
