cmake_minimum_required(VERSION 3.10)
project(damn_behaviors)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED COMPONENTS
  damn_common damn_mapping damn_msgs diagnostic_updater geometry_msgs laser_geometry nav_msgs nodelet pcl_conversions
  pluginlib roscpp sensor_msgs std_msgs tf2 tf2_ros tf2_geometry_msgs)
find_package(PCL REQUIRED COMPONENTS common filters sample_consensus segmentation)

catkin_python_setup()

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES damn_behaviors_core damn_behaviors_nodelets
  CATKIN_DEPENDS damn_common damn_mapping damn_msgs diagnostic_updater geometry_msgs laser_geometry nav_msgs nodelet roscpp
                 sensor_msgs std_msgs tf2 tf2_ros
)
# Every target sees the package's and its catkin dependencies' headers (core libraries still use
# only the header-only, ROS-free parts and link nothing of ROS).
include_directories(include ${catkin_INCLUDE_DIRS})

# Behavior algorithms: plain C++, no ROS types.
add_library(damn_behaviors_core
  src/core/arc_evaluator.cpp
  src/core/arc_voter.cpp
  src/core/back_up.cpp
  src/core/clearance_grid.cpp
  src/core/field_of_regard_votes.cpp
  src/core/goal_seeking.cpp
  src/core/ground_filter.cpp
  src/core/ground_watch.cpp
  src/core/limit_turn.cpp
  src/core/obstacle_memory.cpp
  src/core/obstacle_votes.cpp
  src/core/scan_geometry.cpp
  src/core/unit_resampling.cpp
)
# Plain C++ too: damn_common's geometry and damn_mapping's CoverageView, header-only, no ROS types.
set_target_properties(damn_behaviors_core PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The ROS side: the two behavior bases, the input front ends, one nodelet per file.
add_library(damn_behaviors_nodelets
  src/nodelets/voter_nodelet.cpp
  src/nodelets/behavior.cpp
  src/nodelets/ground_behavior.cpp
  src/nodelets/params_ros.cpp
  src/nodelets/cloud_obstacles.cpp
  src/nodelets/obstacle_sources.cpp
  src/nodelets/fence_input.cpp
  src/nodelets/goal_input.cpp
  src/nodelets/obstacle_avoidance_nodelet.cpp
  src/nodelets/geofence_nodelet.cpp
  src/nodelets/limit_turn_nodelet.cpp
  src/nodelets/goal_seeking_nodelet.cpp
  src/nodelets/road_following_nodelet.cpp
  src/nodelets/look_at_goal_nodelet.cpp
  src/nodelets/avoid_looking_at_obstacles_nodelet.cpp
  src/nodelets/look_at_frontier_nodelet.cpp
  src/nodelets/look_along_arc_nodelet.cpp
)
target_include_directories(damn_behaviors_nodelets PRIVATE ${PCL_INCLUDE_DIRS})  # no header of ours includes PCL
target_link_libraries(damn_behaviors_nodelets damn_behaviors_core ${catkin_LIBRARIES} ${PCL_LIBRARIES})
add_dependencies(damn_behaviors_nodelets ${catkin_EXPORTED_TARGETS})

catkin_install_python(PROGRAMS scripts/teleoperation scripts/annotated_map scripts/scripted_behavior scripts/move_base_server
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(TARGETS damn_behaviors_core damn_behaviors_nodelets
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  catkin_add_gtest(test_behaviors_core
    test/test_arc_evaluator.cpp test/test_votes.cpp test/test_coupled_votes.cpp test/test_goal_seeking.cpp test/test_obstacle_memory.cpp test/test_ground_filter.cpp test/test_unit_resampling.cpp
    test/test_field_of_regard_votes.cpp test/test_frontier_arc.cpp test/test_back_up.cpp test/test_ground_watch.cpp
    test/test_scan_geometry.cpp)
  target_link_libraries(test_behaviors_core damn_behaviors_core ${damn_mapping_LIBRARIES} gtest_main)
  # The sensor front end on real messages (laser_geometry, tf2, PCL); the master holds its parameters.
  add_rostest_gtest(test_cloud_obstacles test/cloud_obstacles.test test/test_cloud_obstacles.cpp)
  target_link_libraries(test_cloud_obstacles damn_behaviors_nodelets ${GTEST_LIBRARIES})
  catkin_add_nosetests(test/test_regions.py)
  catkin_add_nosetests(test/test_move_base_goal.py)
  catkin_add_nosetests(test/test_drive_model.py)
  # teleoperation fed a recorded Joy stream (rosbag play)
  add_rostest(test/joy_teleop.test)
  add_rostest(test/field_of_regard_behaviors.test DEPENDENCIES damn_behaviors_nodelets)
  add_rostest(test/frontier_arc_behaviors.test DEPENDENCIES damn_behaviors_nodelets)
  add_rostest(test/obstacle_avoidance_fence.test DEPENDENCIES damn_behaviors_nodelets)
  add_rostest(test/bad_params.test DEPENDENCIES damn_behaviors_nodelets)
  # The real simulator's 2-D laser (and lidar) into the real ObstacleAvoidance.
  add_rostest(test/laser_obstacles.test DEPENDENCIES damn_behaviors_nodelets)
  add_rostest(test/vote_on_input.test DEPENDENCIES damn_behaviors_nodelets)
  add_rostest(test/laser_and_lidar.test DEPENDENCIES damn_behaviors_nodelets)
  add_rostest(test/all_ground_warning.test DEPENDENCIES damn_behaviors_nodelets)

  # Benchmarks: built with the tests, run by `make bench` (bench/run.sh).
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_executable(bench_arc bench/bench_arc.cpp)
    target_link_libraries(bench_arc damn_behaviors_core benchmark::benchmark)
    add_dependencies(tests bench_arc)
    install(TARGETS bench_arc RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
  endif()
  # Installed too, like the benchmark they run (bench/run.sh finds it with catkin_find).
  install(PROGRAMS bench/run.sh DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION}/bench)
  catkin_install_python(PROGRAMS bench/behavior_cpu.py DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION}/bench)
endif()
