<library path="lib/libdamn_arbiter_nodelets">
  <class name="damn_arbiter/Arbiter" type="damn_arbiter::ArbiterNodelet" base_class_type="nodelet::Nodelet">
    <description>A DAMN command arbiter for one 1-D command space (~space: turn, speed, ...).</description>
  </class>
  <class name="damn_arbiter/CommandMux" type="damn_arbiter::CommandMuxNodelet" base_class_type="nodelet::Nodelet">
    <description>Joins the turn and speed arbiter states into damn/command and cmd_vel; stops on estop or invalid input.</description>
  </class>
  <class name="damn_arbiter/FieldOfRegardArbiter" type="damn_arbiter::FieldOfRegardNodelet" base_class_type="nodelet::Nodelet">
    <description>Field-of-regard arbiter (paper sec. 2.1, Figure 3): behaviors' ground votes kept in an odom-frame map, evaluated under every pan-tilt footprint, fused; commands the pan/tilt unit.</description>
  </class>
</library>
