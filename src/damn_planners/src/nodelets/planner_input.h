#pragma once
// PlannerInput: what the two planner behaviors (DStarBehavior, OmplBehavior) share on the
// ROS side: the obstacle grid's parameters, its inputs (obstacle points from any number of
// PointCloud2 and LaserScan topics through damn_behaviors::ObstacleSources, and an optional
// prior map, nav_msgs/OccupancyGrid on `map`, cells >= 65 obstacles) and the vehicle pose from tf (map_frame ->
// base_frame). The grid itself stays the nodelet's (obstacle_grid.h); the callbacks share the nodelet's single-threaded
// queue with its vote().
#include <nav_msgs/OccupancyGrid.h>
#include <ros/ros.h>
#include <tf2_ros/buffer.h>

#include <cstdint>
#include <string>

#include "damn_behaviors/obstacle_sources.h"
#include "damn_common/bad_input.h"
#include "damn_common/geometry.h"
#include "damn_planners/obstacle_grid.h"

namespace damn_planners {

class PlannerInput {
 public:
  // Reads ~resolution, ~origin_x, ~origin_y, ~width, ~height (none of them: a grid of
  // ~extent m square centred on the first pose), ~cost_radius, ~min_hits,
  // ~cost_weight, ~unknown_cost into *grid and ~half_width, ~margin into the two doubles
  // (unchanged where not set; the caller validates), then the sensor inputs' parameters
  // (~clouds, ~scans, ~map_frame = map, ~base_frame, ~max_range, ~voxel, ~ground,
  // ~scan_ground, ...; throws std::runtime_error naming a bad one).
  // `name` prefixes the warnings (the behavior's name).
  void configure(ros::NodeHandle& pnh, const std::string& name, ObstacleGridParams* grid, double* half_width,
                 double* margin);
  // Subscribes the sensors (~clouds, default `points`; ~scans) and `map` on nh; all add
  // obstacles to *grid. Transforms come from
  // `tf` (the behavior's). With `discard_changes`, the grid's changed-cell list is emptied
  // after each input (for a planner that reads the grid itself); otherwise it accumulates
  // for takeChanged().
  void start(ros::NodeHandle& nh, const tf2_ros::Buffer& tf, ObstacleGrid* grid, damn_common::ReportFn report,
             bool discard_changes);
  // The vehicle pose in the map frame from tf; false (a throttled warning) if unknown. The
  // first one places a grid that follows the vehicle.
  bool pose(damn_common::Pose2D* out);
  const std::string& frame() const { return sources_.frame(); }
  std::uint64_t clouds() const { return sources_.messages(); }  // clouds and scans
  // The sensors' diagnostics (per source; WARN naming a source whose points are all ground).
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat) const { sources_.diagnose(stat); }
  std::uint64_t maps() const { return maps_; }
  std::uint64_t mapObstacles() const { return map_obstacles_; }

 private:
  void onObstacles(const std::vector<damn_common::Point2f>& points);
  void onMap(const nav_msgs::OccupancyGrid::ConstPtr& msg);
  // Places a grid without an origin on the vehicle's pose (tf); true if placed.
  bool placeGrid();

  damn_behaviors::ObstacleSources sources_;
  std::string name_;
  ObstacleGrid* grid_ = nullptr;
  const tf2_ros::Buffer* tf_ = nullptr;
  damn_common::ReportFn report_;
  bool discard_changes_ = false;
  ros::Subscriber map_sub_;
  nav_msgs::OccupancyGrid::ConstPtr pending_map_;  // arrived before the grid was placed
  std::uint64_t maps_ = 0, map_obstacles_ = 0;
};

}  // namespace damn_planners
