cmake_minimum_required(VERSION 3.10)
project(damn_planners)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED COMPONENTS
  damn_behaviors damn_common damn_msgs diagnostic_updater geometry_msgs laser_geometry nav_msgs nodelet pluginlib roscpp
  sensor_msgs tf2 tf2_ros tf2_geometry_msgs)
find_package(ompl REQUIRED)  # OMPL_INCLUDE_DIRS, OMPL_LIBRARIES

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES damn_planners_core damn_planners_ompl damn_planners_nodelets
  CATKIN_DEPENDS damn_behaviors damn_common damn_msgs diagnostic_updater geometry_msgs nav_msgs nodelet roscpp
                 sensor_msgs tf2 tf2_ros
  DEPENDS OMPL
)
# Every target sees the package's and its catkin dependencies' headers (core libraries still use
# only the header-only, ROS-free parts and link nothing of ROS), and OMPL's (its planner, its
# behavior's console handler and its test).
include_directories(include ${catkin_INCLUDE_DIRS} ${OMPL_INCLUDE_DIRS})

# Planning algorithms: plain C++, no ROS types.
add_library(damn_planners_core
  src/core/cost_grid.cpp
  src/core/dstar_lite.cpp
  src/core/astar.cpp
  src/core/obstacle_grid.cpp
  src/core/arc_votes.cpp
)
# damn_common's geometry and damn_behaviors' vote shapes (gaussian_votes.h): header-only, no ROS types.
set_target_properties(damn_planners_core PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The OMPL planner (ompl_planner.h): its own library so that only it links OMPL.
add_library(damn_planners_ompl src/core/ompl_planner.cpp)
target_link_libraries(damn_planners_ompl damn_planners_core ${OMPL_LIBRARIES})
set_target_properties(damn_planners_ompl PROPERTIES POSITION_INDEPENDENT_CODE ON)

# Thin ROS wrappers.
add_library(damn_planners_nodelets src/nodelets/planner_input.cpp src/nodelets/dstar_behavior_nodelet.cpp
  src/nodelets/ompl_behavior_nodelet.cpp)
target_link_libraries(damn_planners_nodelets damn_planners_core damn_planners_ompl ${catkin_LIBRARIES})
add_dependencies(damn_planners_nodelets ${catkin_EXPORTED_TARGETS})

install(TARGETS damn_planners_core damn_planners_ompl damn_planners_nodelets
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(DIRECTORY launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(PNG REQUIRED)
  catkin_add_gtest(test_planners_core
    test/test_dstar_lite.cpp test/test_tiled_map.cpp test/test_map_suite.cpp test/test_arc_votes.cpp test/png_map.cpp)
  target_include_directories(test_planners_core PRIVATE test ${PNG_INCLUDE_DIRS})
  target_compile_definitions(test_planners_core PRIVATE MAPS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/test/maps")
  target_link_libraries(test_planners_core damn_planners_core ${PNG_LIBRARIES} gtest_main)

  catkin_add_gtest(test_ompl_planner test/test_ompl_planner.cpp)
  target_link_libraries(test_ompl_planner damn_planners_ompl gtest_main)

  # Both planner nodelets with a prior map (no simulator).
  find_package(rostest REQUIRED)
  add_rostest(test/planner_map.test DEPENDENCIES damn_planners_nodelets)
  add_rostest(test/planner_scan.test DEPENDENCIES damn_planners_nodelets)
  add_rostest(test/bad_params.test DEPENDENCIES damn_planners_nodelets)

  # The benchmark is built with the tests and run by `make bench` (bench/run.sh), not by `make test`.
  add_executable(bench_replan bench/bench_replan.cpp)
  target_link_libraries(bench_replan damn_planners_core)
  add_dependencies(tests bench_replan)
  # A 4 km drive on the tiled map: replan times, bytes per explored cell, peak RSS.
  add_executable(bench_long_drive bench/bench_long_drive.cpp)
  target_link_libraries(bench_long_drive damn_planners_core)
  add_dependencies(tests bench_long_drive)
  # Installed too, with bench/run.sh, which finds them with catkin_find.
  install(TARGETS bench_replan bench_long_drive RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
  install(PROGRAMS bench/run.sh DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION}/bench)
endif()
