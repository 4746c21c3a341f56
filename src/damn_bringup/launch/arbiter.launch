<launch>
  <!-- The DAMN arbiters (the safety core): a nodelet manager with the turn and speed arbiters
       and the command mux, apart from the behaviors' manager (behaviors.launch), all respawned,
       and nodelet_watchdog on that manager.
       Publishes damn/turn/state, damn/speed/state (or, arbitration:=coupled, damn/drive/state),
       damn/command and cmd_vel. -->
  <arg name="config" default="$(find damn_arbiter)/config/arbiters.yaml" doc="arbiter configuration (see damn_arbiter/README.md)"/>
  <arg name="manager" default="damn_manager" doc="nodelet manager name"/>
  <arg name="start_manager" default="true" doc="false: load the nodelets into an existing manager"/>
  <arg name="mode" default="" doc="arbitration mode for both arbiters: damn, priority, average ('' = the config's)"/>
  <arg name="respawn_delay" default="1.0" doc="s (wall) before a dead manager or loader is started again"/>
  <arg name="arbitration" default="independent" doc="independent (turn and speed arbiters) or coupled (one turn x speed arbiter, the config's coupled_arbiter; damn_arbiter README)"/>
  <arg name="watchdog" default="$(arg start_manager)" doc="start nodelet_watchdog on `manager` (damn_bringup README, Supervision)"/>
  <include file="$(find damn_arbiter)/launch/arbiters.launch">
    <arg name="config" value="$(arg config)"/>
    <arg name="manager" value="$(arg manager)"/>
    <arg name="start_manager" value="$(arg start_manager)"/>
    <arg name="mode" value="$(arg mode)"/>
    <arg name="respawn_delay" value="$(arg respawn_delay)"/>
    <arg name="arbitration" value="$(arg arbitration)"/>
  </include>
  <!-- Restarts a loader left alive with nothing loaded after its manager died, and the loaders of a manager that came back (scripts/nodelet_watchdog). -->
  <node if="$(arg watchdog)" pkg="damn_bringup" type="nodelet_watchdog" name="$(arg manager)_watchdog" respawn="true" respawn_delay="$(arg respawn_delay)">
    <rosparam subst_value="true">managers: [$(arg manager)]</rosparam>
  </node>
</launch>
