<!-- One headless scenario run: simulator + driver + damn_experiments' scenario_runner, which writes the
     YAML result and ends the launch (goal reached, first collision, or timeout).
     roslaunch launch/scenario.launch world:=FILE result:=FILE timeout:=S
     driver:=scripted (default): damn_sim/scripted_driver with curvature:= speed:=
     driver:=damn: arbiter.launch (config:=$(arg behaviors_config), mode:=) and
     behaviors.launch (weights:=) publish damn/command: the arbiters in the nodelet manager
     manager:=, the behaviors and planners in behaviors_manager:=, both respawned. -->
<launch>
  <arg name="world" default="$(find damn_sim)/worlds/open_field.yaml" doc="world YAML file"/>
  <arg name="result" default="" doc="result YAML path (relative to the current directory); empty = log only"/>
  <arg name="timeout" default="120" doc="s of sim time before the run ends as a timeout"/>
  <arg name="stop_on_collision" default="true" doc="end the run on the first collision"/>
  <arg name="real_time_factor" default="1.0" doc="0 = as fast as possible"/>
  <arg name="seed" default="-1" doc="sensor noise seed; -1 = the world's seed"/>
  <arg name="lidar" default="true" doc="simulate the lidar (lidar/points)"/>
  <arg name="sim_config" default="" doc="optional YAML of sim_node parameters"/>
  <arg name="commit" default="" doc="commit recorded in the result; empty = git HEAD"/>
  <arg name="driver" default="scripted" doc="scripted | damn"/>
  <!-- driver:=scripted -->
  <arg name="curvature" default="0.0" doc="scripted driver: 1/m, +left"/>
  <arg name="speed" default="3.0" doc="scripted driver: m/s"/>
  <!-- driver:=damn -->
  <arg name="behaviors_config" default="" doc="arbiter/behavior config YAML (arbiter.launch arg config)"/>
  <arg name="manager" default="damn_manager" doc="the arbiters' (safety core's) nodelet manager (arbiter.launch arg manager)"/>
  <arg name="behaviors_manager" default="damn_behaviors_manager" doc="the behaviors' and planners' nodelet manager (behaviors.launch arg manager; extra_launch gets it as its arg manager)"/>
  <arg name="respawn_delay" default="1.0" doc="s (wall) before a dead manager, loader or node of the driver is started again"/>
  <arg name="runner" default="true" doc="start the scenario runner, which writes the result and ends the launch (false: something else observes the run, e.g. a rostest)"/>
  <arg name="mode" default="damn" doc="arbitration mode of both arbiters: damn, priority, average"/>
  <arg name="arbitration" default="independent" doc="driver:=damn: independent (turn and speed arbiters) or coupled (one turn x speed arbiter: behaviors_config:=config/coupled.yaml)"/>
  <arg name="weights" default="" doc="mode_manager weight set to apply at start ('' = the config's weights)"/>
  <arg name="behaviors" default="true" doc="driver:=damn: start the behaviors of launch/behaviors.launch"/>
  <arg name="goal_seeking" default="true" doc="driver:=damn: start goal seeking with the other behaviors"/>
  <arg name="extra_launch" default="" doc="driver:=damn: one more launch file to include, e.g. a planner behavior ('' = none); it must declare the arg `manager`"/>
  <arg name="output" default="log" doc="node output: log or screen"/>
  <arg name="wait_for_odom_subscribers" default="1" doc="sim time starts once this many nodes subscribe to odom (the behaviors' nodelet manager, plus any observer that must see the start)"/>
  <arg name="max_command_lag" default="0.3" doc="lockstep: the simulator holds sim time while the last command is older than this (sim s; 3 arbiter cycles), so that a loaded machine slows the run down instead of changing its outcome; 0 = off"/>

  <include file="$(find damn_sim)/launch/sim.launch">
    <arg name="world" value="$(arg world)"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="lidar" value="$(arg lidar)"/>
    <arg name="config" value="$(arg sim_config)"/>
    <arg name="output" value="$(arg output)"/>
    <!-- sim time starts once the behaviors (and any other observer) listen and a driver publishes -->
    <arg name="wait_for_odom_subscribers" value="$(arg wait_for_odom_subscribers)"/>
    <arg name="wait_for_command_publishers" value="1"/>
    <arg name="max_command_lag" value="$(arg max_command_lag)"/>
  </include>

  <node if="$(eval driver == 'scripted')" pkg="damn_sim" type="scripted_driver" name="scripted_driver" output="$(arg output)">
    <param name="curvature" value="$(arg curvature)"/>
    <param name="speed" value="$(arg speed)"/>
  </node>
  <group if="$(eval driver == 'damn')">
    <include file="$(dirname)/arbiter.launch">
      <arg name="config" value="$(arg behaviors_config)"/>
      <arg name="manager" value="$(arg manager)"/>
      <arg name="mode" value="$(arg mode)"/>
      <arg name="respawn_delay" value="$(arg respawn_delay)"/>
      <arg name="arbitration" value="$(arg arbitration)"/>
    </include>
    <include if="$(arg behaviors)" file="$(dirname)/behaviors.launch">
      <arg name="manager" value="$(arg behaviors_manager)"/>
      <arg name="respawn_delay" value="$(arg respawn_delay)"/>
      <arg name="output" value="$(arg output)"/>
      <arg name="weights" value="$(arg weights)"/>
      <arg name="goal_seeking" value="$(arg goal_seeking)"/>
    </include>
    <include if="$(eval extra_launch != '')" file="$(arg extra_launch)">
      <arg name="manager" value="$(arg behaviors_manager)"/>
    </include>
  </group>

  <!-- The only required node: its result ends the run. The simulator (sim.launch) is the
       world itself, so its end ends the run too; every part of the driver is respawned. -->
  <node if="$(arg runner)" pkg="damn_experiments" type="scenario_runner" name="scenario_runner" output="screen" required="true">
    <param name="result" value="$(arg result)"/>
    <param name="timeout" value="$(arg timeout)"/>
    <param name="stop_on_collision" value="$(arg stop_on_collision)"/>
    <param name="commit" value="$(arg commit)"/>
  </node>
</launch>
