cmake_minimum_required(VERSION 3.10)
project(damn_bringup)

# Launch files, their configs and rviz configs, the launch files' nodelet watchdog and one benchmark
# script: nothing to build.
find_package(catkin REQUIRED)
catkin_package()

install(DIRECTORY launch config rviz DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
# The watchdog, the kill/respawn table and the reaction-time benchmark (opt-in: not a test).
catkin_install_python(PROGRAMS scripts/nodelet_watchdog scripts/kill_respawn_table scripts/reaction_latency.py
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  # Every behavior of the launch files through damn_behaviors' conformance test node.
  add_rostest(test/conformance.test)
  # record.launch, replay.launch, the rviz configs and every $(find damn_bringup) reference.
  add_rostest(test/launch_files.test)
  # The move_base action server in closed loop through actionlib's SimpleActionClient.
  add_rostest(test/move_base_action.test)
  # The joystick at full stick towards a wall: obstacle avoidance keeps the vehicle off it.
  add_rostest(test/teleop_joy.test)
  # Each part of the driver killed in turn in closed loop: stop, respawn, drive on, goal.
  add_rostest(test/supervision.test)
  # The same with the D* Lite planner, and with the field of regard (arbiter, behavior, pan/tilt unit).
  add_rostest(test/supervision_planner.test)
  add_rostest(test/supervision_field_of_regard.test)
  # scripts/nodelet_watchdog restarts a loader with nothing loaded, and only that one.
  add_rostest(test/nodelet_watchdog.test)
  catkin_add_nosetests(test/test_diff_drive.py TIMEOUT 900)
  # cross_country.launch in the cul-de-sac (paper Figure 6), about a minute per planner.
  catkin_add_nosetests(test/test_cross_country.py)
endif()
