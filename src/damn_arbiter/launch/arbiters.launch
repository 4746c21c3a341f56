<launch>
  <!-- Turn and speed arbiters (or one coupled arbiter: arbitration:=coupled) and the command mux
       (the safety core) in one nodelet manager
       (package-level; the user-facing one is damn_bringup's arbiter.launch). Nothing here is
       required: a crashed manager or loader is respawned, and the loaders load again (a
       loader exits when its bond to the manager breaks). Meanwhile damn_sim's
       vehicle/command_timeout stops the vehicle (damn_bringup README, "Supervision"). -->
  <arg name="config" default="$(find damn_arbiter)/config/arbiters.yaml" doc="YAML with turn_arbiter, speed_arbiter, command_mux sections"/>
  <arg name="manager" default="damn_manager" doc="nodelet manager name"/>
  <arg name="start_manager" default="true" doc="false: load into an existing manager"/>
  <arg name="mode" default="" doc="arbitration mode for both arbiters: damn, priority, average ('' = the config's)"/>
  <arg name="respawn_delay" default="1.0" doc="s (wall) before a dead manager or loader is started again"/>
  <arg name="arbitration" default="independent" doc="independent: a turn and a speed arbiter (sections turn_arbiter, speed_arbiter); coupled: one coupled arbiter on turn x speed (section coupled_arbiter, its space `coupled_space`)"/>
  <arg name="coupled_space" default="drive" doc="arbitration:=coupled: the coupled arbiter's space (its ~space in the config); the command mux reads damn/COUPLED_SPACE/state"/>

  <node if="$(arg start_manager)" pkg="damn_arbiter" type="nodelet_manager" name="$(arg manager)" output="screen" respawn="true" respawn_delay="$(arg respawn_delay)"/>
  <rosparam command="load" file="$(arg config)"/>
  <group if="$(eval arbitration == 'independent')">
    <param if="$(eval mode != '')" name="turn_arbiter/mode" value="$(arg mode)"/>
    <param if="$(eval mode != '')" name="speed_arbiter/mode" value="$(arg mode)"/>
    <node pkg="nodelet" type="nodelet" name="turn_arbiter" args="load damn_arbiter/Arbiter $(arg manager)" output="screen" respawn="true" respawn_delay="$(arg respawn_delay)"/>
    <node pkg="nodelet" type="nodelet" name="speed_arbiter" args="load damn_arbiter/Arbiter $(arg manager)" output="screen" respawn="true" respawn_delay="$(arg respawn_delay)"/>
  </group>
  <group if="$(eval arbitration == 'coupled')">
    <param if="$(eval mode != '')" name="coupled_arbiter/mode" value="$(arg mode)"/>
    <param name="command_mux/coupled_space" value="$(arg coupled_space)"/>
    <node pkg="nodelet" type="nodelet" name="coupled_arbiter" args="load damn_arbiter/Arbiter $(arg manager)" output="screen" respawn="true" respawn_delay="$(arg respawn_delay)"/>
  </group>
  <node pkg="nodelet" type="nodelet" name="command_mux" args="load damn_arbiter/CommandMux $(arg manager)" output="screen" respawn="true" respawn_delay="$(arg respawn_delay)"/>
</launch>
