cmake_minimum_required(VERSION 3.10)
project(damn_arbiter)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED COMPONENTS
  damn_common damn_msgs diagnostic_updater dynamic_reconfigure geometry_msgs nodelet pluginlib roscpp sensor_msgs std_msgs std_srvs tf2 tf2_ros)

catkin_python_setup()
generate_dynamic_reconfigure_options(cfg/Arbiter.cfg)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES damn_arbiter_core damn_arbiter_ros damn_arbiter_nodelets
  CATKIN_DEPENDS damn_common damn_msgs diagnostic_updater dynamic_reconfigure geometry_msgs nodelet roscpp sensor_msgs std_msgs std_srvs tf2 tf2_ros
)
# Every target sees the package's and its catkin dependencies' headers (core libraries still use
# only the header-only, ROS-free parts and link nothing of ROS).
include_directories(include ${catkin_INCLUDE_DIRS})

# The arbitration algorithms: plain C++, no ROS types.
add_library(damn_arbiter_core
  src/core/arbiter_core.cpp
  src/core/arbiter_params.cpp
  src/core/arbitration_mode.cpp
  src/core/camera_footprint.cpp
  src/core/command_gate.cpp
  src/core/command_space.cpp
  src/core/field_of_regard.cpp
  src/core/field_of_regard_params.cpp
  src/core/fusion.cpp
  src/core/gaussian_smoother.cpp
  src/core/ground_vote_map.cpp
  src/core/peak.cpp
  src/core/resample.cpp
  src/core/vote_validation.cpp
)
# Plain C++ too: only damn_common's header-only parts (geometry, command spaces).
set_target_properties(damn_arbiter_core PROPERTIES POSITION_INDEPENDENT_CODE ON)

# Thin ROS wrappers.
# The ROS side shared by the nodelets and replay_bag: message conversions, parameter loaders.
add_library(damn_arbiter_ros
  src/nodelets/conversions.cpp
  src/nodelets/params_ros.cpp
)
target_link_libraries(damn_arbiter_ros damn_arbiter_core ${catkin_LIBRARIES})
add_dependencies(damn_arbiter_ros ${catkin_EXPORTED_TARGETS})

add_library(damn_arbiter_nodelets
  src/nodelets/arbiter_nodelet.cpp
  src/nodelets/command_mux_nodelet.cpp
  src/nodelets/field_of_regard_nodelet.cpp
)
target_link_libraries(damn_arbiter_nodelets damn_arbiter_ros damn_arbiter_core ${catkin_LIBRARIES})
add_dependencies(damn_arbiter_nodelets ${PROJECT_NAME}_gencfg ${catkin_EXPORTED_TARGETS})

# The nodelet manager of the launch files: nodelet's, with an orderly unload at shutdown.
add_executable(nodelet_manager src/nodelets/nodelet_manager.cpp)
target_link_libraries(nodelet_manager ${catkin_LIBRARIES})

catkin_install_python(PROGRAMS
  scripts/mode_manager
  scripts/command_monitor
  scripts/hostile_frames.py
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

install(TARGETS nodelet_manager RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(TARGETS damn_arbiter_core damn_arbiter_ros damn_arbiter_nodelets
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(DIRECTORY config launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  catkin_add_gtest(test_core
    test/test_fusion.cpp test/test_peak.cpp test/test_resample.cpp test/test_arbiter_core.cpp test/test_command_gate.cpp
    test/test_coupled_arbiter.cpp)
  target_link_libraries(test_core damn_arbiter_core gtest_main)
  catkin_add_gtest(test_field_of_regard test/test_field_of_regard.cpp)
  target_link_libraries(test_field_of_regard damn_arbiter_core gtest_main)
  # The bounded decoder is ROS serialization, not core: it links roscpp_serialization.
  catkin_add_gtest(test_bounded_message test/test_bounded_message.cpp)
  target_link_libraries(test_bounded_message ${catkin_LIBRARIES} gtest_main)
  add_dependencies(test_bounded_message ${catkin_EXPORTED_TARGETS})

  catkin_add_nosetests(test/test_weight_sets.py)

  add_rostest(test/arbiter.test)
  add_rostest(test/coupled.test)
  add_rostest(test/bad_config.test)
  add_rostest(test/coalesce.test)
  add_rostest(test/field_of_regard.test)
  # nodelet_manager: load/unload cycles and clean exits on SIGINT with nodelets loaded.
  add_rostest(test/manager_shutdown.test)
  add_rostest(test/hostile_frames.test)

  # Benchmarks are built with the tests and run by `make bench` (bench/run.sh), not by `make test`.
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_executable(bench_fusion bench/bench_fusion.cpp)
    target_link_libraries(bench_fusion damn_arbiter_core benchmark::benchmark)
    add_dependencies(tests bench_fusion)
    add_executable(bench_field_of_regard bench/bench_field_of_regard.cpp)
    target_link_libraries(bench_field_of_regard damn_arbiter_core benchmark::benchmark)
    add_dependencies(tests bench_field_of_regard)
    add_executable(bench_decode bench/bench_decode.cpp)
    target_link_libraries(bench_decode ${catkin_LIBRARIES} benchmark::benchmark)
    add_dependencies(bench_decode ${catkin_EXPORTED_TARGETS})
    add_dependencies(tests bench_decode)
    install(TARGETS bench_fusion bench_field_of_regard bench_decode RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
  endif()
  add_executable(bench_latency bench/bench_latency.cpp)
  target_link_libraries(bench_latency ${catkin_LIBRARIES})
  target_include_directories(bench_latency PRIVATE ${catkin_INCLUDE_DIRS})
  add_dependencies(bench_latency ${catkin_EXPORTED_TARGETS})
  add_dependencies(tests bench_latency)
  # The overload benchmark's publisher and probe (bench/vote_load.py; opt-in, not in make bench).
  add_executable(vote_load bench/vote_load.cpp)
  target_link_libraries(vote_load ${catkin_LIBRARIES})
  target_include_directories(vote_load PRIVATE ${catkin_INCLUDE_DIRS})
  add_dependencies(vote_load ${catkin_EXPORTED_TARGETS})
  add_dependencies(tests vote_load)
  # Installed too, with bench/run.sh (`make bench`), which finds them with catkin_find.
  install(TARGETS bench_latency vote_load RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
  install(PROGRAMS bench/run.sh bench/vote_load.py bench/link_loss.sh bench/link_probe.py
          DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION}/bench)
  install(FILES bench/bench_latency.yaml DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION}/bench)
endif()

# ---- replay_bag (damn_rviz bag tools): re-arbitrates a recorded bag with the core library.
find_package(rosbag REQUIRED)
add_executable(replay_bag tools/replay_bag.cpp)
target_include_directories(replay_bag PRIVATE include ${catkin_INCLUDE_DIRS} ${rosbag_INCLUDE_DIRS})
target_link_libraries(replay_bag damn_arbiter_ros damn_arbiter_core ${rosbag_LIBRARIES} ${catkin_LIBRARIES})
add_dependencies(replay_bag ${catkin_EXPORTED_TARGETS})
install(TARGETS replay_bag RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
if(CATKIN_ENABLE_TESTING)
  # replay_bag decodes a bag's messages bounded (recorded_message.h), through a real bag file.
  catkin_add_gtest(test_recorded_message test/test_recorded_message.cpp)
  target_include_directories(test_recorded_message PRIVATE include ${catkin_INCLUDE_DIRS} ${rosbag_INCLUDE_DIRS})
  target_link_libraries(test_recorded_message ${rosbag_LIBRARIES} ${catkin_LIBRARIES} gtest_main)
  add_dependencies(test_recorded_message ${catkin_EXPORTED_TARGETS})
endif()
# ---- end replay_bag
