<?xml version="1.0"?>
<package format="3">
  <name>damn_msgs</name>
  <version>0.1.0</version>
  <description>Messages and services of DAMN, the Distributed Architecture for Mobile Navigation: behavior votes, arbiter state and vehicle commands; field-of-regard ground and pan-tilt votes and state.</description>
  <maintainer email="maintainers@damn-navigation.org">DAMN maintainers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <exec_depend>message_runtime</exec_depend>
  <depend>geometry_msgs</depend>
  <depend>std_msgs</depend>
</package>
