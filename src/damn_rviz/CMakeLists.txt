cmake_minimum_required(VERSION 3.10)
project(damn_rviz)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED COMPONENTS damn_msgs pluginlib roscpp rviz)
find_package(Qt5 REQUIRED COMPONENTS Core Widgets)
set(CMAKE_AUTOMOC ON)
add_definitions(-DQT_NO_KEYWORDS)

catkin_package(CATKIN_DEPENDS damn_msgs roscpp rviz)

include_directories(include)
include_directories(SYSTEM ${catkin_INCLUDE_DIRS})

# Geometry and colours without OGRE (unit-tested).
add_library(damn_rviz_geometry STATIC src/histogram_geometry.cpp src/grid_fan_geometry.cpp src/palette.cpp src/field_of_regard_geometry.cpp
  src/votes_chart_data.cpp src/votes_panel_ros.cpp)
set_target_properties(damn_rviz_geometry PROPERTIES POSITION_INDEPENDENT_CODE ON)
add_dependencies(damn_rviz_geometry ${catkin_EXPORTED_TARGETS})

# The rviz plugin library (plugin_description.xml).
add_library(damn_rviz
  include/damn_rviz/vote_histogram_display.h
  src/vote_histogram_display.cpp
  src/vote_histogram_visual.cpp
  include/damn_rviz/votes_panel.h
  include/damn_rviz/votes_chart.h
  src/votes_panel.cpp
  src/votes_chart.cpp
  include/damn_rviz/field_of_regard_display.h
  src/field_of_regard_display.cpp
  src/field_of_regard_visual.cpp
  src/ogre_utils.cpp
  src/display_frame.cpp
)
target_link_libraries(damn_rviz damn_rviz_geometry ${catkin_LIBRARIES} Qt5::Widgets)
add_dependencies(damn_rviz ${catkin_EXPORTED_TARGETS})

catkin_install_python(PROGRAMS scripts/plot_bag
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

install(TARGETS damn_rviz
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION})
install(FILES plugin_description.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  catkin_add_gtest(test_geometry test/test_geometry.cpp)
  target_link_libraries(test_geometry damn_rviz_geometry gtest_main)
  catkin_add_gtest(test_grid_fan_geometry test/test_grid_fan_geometry.cpp)
  target_link_libraries(test_grid_fan_geometry damn_rviz_geometry gtest_main)
  catkin_add_gtest(test_votes_chart test/test_votes_chart.cpp)
  target_link_libraries(test_votes_chart damn_rviz_geometry gtest_main)
  catkin_add_gtest(test_field_of_regard_geometry test/test_field_of_regard_geometry.cpp)
  target_link_libraries(test_field_of_regard_geometry damn_rviz_geometry gtest_main)
  # The panel itself (offscreen Qt) against the Figure 2 arbiter's set_weights.
  add_rostest_gtest(test_votes_panel test/votes_panel.test test/test_votes_panel.cpp)
  target_link_libraries(test_votes_panel damn_rviz ${catkin_LIBRARIES} Qt5::Widgets)
  add_rostest(test/rviz_screenshot.test)
  add_rostest(test/field_of_regard_rviz.test)
  add_rostest(test/votes_panel_rviz.test)
  add_rostest(test/coupled_rviz.test)
  add_rostest(test/bag_tools.test)
endif()
