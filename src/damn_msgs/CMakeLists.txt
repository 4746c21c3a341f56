cmake_minimum_required(VERSION 3.10)
project(damn_msgs)

find_package(catkin REQUIRED COMPONENTS geometry_msgs message_generation std_msgs)

add_message_files(FILES
  VoteArray.msg
  BehaviorState.msg
  ArbiterState.msg
  Command.msg
  RoadUnits.msg
  GroundPolygon.msg
  GroundVotes.msg
  PanTiltVotes.msg
  FieldOfRegardState.msg
  VoteAxis.msg
  VoteGrid.msg
)
add_service_files(FILES SetWeights.srv)
generate_messages(DEPENDENCIES geometry_msgs std_msgs)

catkin_package(CATKIN_DEPENDS geometry_msgs message_runtime std_msgs)
