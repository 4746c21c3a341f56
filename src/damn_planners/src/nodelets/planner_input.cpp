#include "planner_input.h"

#include <tf2/utils.h>

#include <cmath>
#include <vector>

#include "damn_common/params.h"
#include "damn_common/tf_pose.h"

namespace damn_planners {

void PlannerInput::configure(ros::NodeHandle& pnh, const std::string& name, ObstacleGridParams* grid,
                             double* half_width, double* margin) {
  using damn_common::readParam;
  name_ = name;
  readParam(pnh, "resolution", &grid->resolution);
  // A fixed grid if any of its bounds is given (as before); else one that follows the
  // vehicle: ~extent m square (2^15 cells of the resolution by default, 8.2 km at 0.25 m)
  // centred on the first pose, stored in tiles where something was seen.
  grid->centre_on_first_pose =
      !pnh.hasParam("origin_x") && !pnh.hasParam("origin_y") && !pnh.hasParam("width") && !pnh.hasParam("height");
  if (grid->centre_on_first_pose) {
    double extent = (1 << 15) * grid->resolution;
    readParam(pnh, "extent", &extent);
    grid->width = grid->height = extent;
  }
  readParam(pnh, "origin_x", &grid->origin_x);
  readParam(pnh, "origin_y", &grid->origin_y);
  readParam(pnh, "width", &grid->width);
  readParam(pnh, "height", &grid->height);
  readParam(pnh, "half_width", half_width);
  readParam(pnh, "margin", margin);
  readParam(pnh, "cost_radius", &grid->cost_radius);
  readParam(pnh, "min_hits", &grid->min_hits);
  readParam(pnh, "cost_weight", &grid->costs.cost_weight);
  readParam(pnh, "unknown_cost", &grid->costs.unknown_cost);
  sources_.configure(pnh, "map_frame", "map");  // ~clouds, ~scans, ~ground, ... (damn_behaviors/obstacle_sources.h)
}

void PlannerInput::start(ros::NodeHandle& nh, const tf2_ros::Buffer& tf, ObstacleGrid* grid,
                         damn_common::ReportFn report, bool discard_changes) {
  tf_ = &tf;
  grid_ = grid;
  report_ = report;
  discard_changes_ = discard_changes;
  sources_.start(nh, tf, std::move(report), name_,
                 [this](const std::vector<damn_common::Point2f>& points, const ros::Time&) { onObstacles(points); });
  map_sub_ = nh.subscribe("map", 1, &PlannerInput::onMap, this);
}

bool PlannerInput::placeGrid() {
  if (grid_->placed()) return true;
  damn_common::Pose2D p;
  std::string why;
  if (!damn_common::lookupPose2D(*tf_, sources_.frame(), sources_.baseFrame(), &p, &why)) return false;
  grid_->placeAround(p.x, p.y);
  ROS_INFO("%s: grid of %.0f x %.0f m centred on the first pose (%.1f, %.1f) in %s", name_.c_str(),
           grid_->params().width, grid_->params().height, p.x, p.y, sources_.frame().c_str());
  if (pending_map_) {  // a prior map that came first
    const nav_msgs::OccupancyGrid::ConstPtr map = pending_map_;
    pending_map_.reset();
    onMap(map);
  }
  return true;
}

void PlannerInput::onObstacles(const std::vector<damn_common::Point2f>& points) {  // map frame
  if (!placeGrid()) return;  // no pose yet: nowhere to put the grid
  std::vector<WorldPoint> world(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) world[i] = {points[i].x, points[i].y};
  grid_->addScan(world);
  if (discard_changes_) grid_->takeChanged();
}

void PlannerInput::onMap(const nav_msgs::OccupancyGrid::ConstPtr& msg) {
  if (!placeGrid()) {  // kept until the first pose places the grid
    pending_map_ = msg;
    return;
  }
  const auto& info = msg->info;
  if (!msg->header.frame_id.empty() && msg->header.frame_id != sources_.frame())
    return report_("map", "frame '" + msg->header.frame_id + "' is not " + sources_.frame());
  if (!(info.resolution > 0) || msg->data.size() != static_cast<std::size_t>(info.width) * info.height)
    return report_("map", "resolution <= 0 or data size != width * height");
  const double yaw = tf2::getYaw(info.origin.orientation);
  if (!std::isfinite(yaw) || !std::isfinite(info.origin.position.x) || !std::isfinite(info.origin.position.y))
    return report_("map", "non-finite origin");
  const double c = std::cos(yaw), s = std::sin(yaw);
  std::vector<WorldPoint> obstacles;
  for (std::uint32_t y = 0; y < info.height; ++y)
    for (std::uint32_t x = 0; x < info.width; ++x) {
      if (msg->data[y * info.width + x] < 65) continue;  // occupied: >= 65 (map_server's default threshold)
      const double lx = (x + 0.5) * info.resolution, ly = (y + 0.5) * info.resolution;
      obstacles.push_back({info.origin.position.x + c * lx - s * ly, info.origin.position.y + s * lx + c * ly});
    }
  grid_->addObstacles(obstacles);
  if (discard_changes_) grid_->takeChanged();
  ++maps_;
  map_obstacles_ += obstacles.size();
}

bool PlannerInput::pose(damn_common::Pose2D* out) {
  std::string why;
  if (damn_common::lookupPose2D(*tf_, sources_.frame(), sources_.baseFrame(), out, &why)) {
    placeGrid();
    return true;
  }
  ROS_WARN_THROTTLE(5.0, "%s: no %s -> %s transform yet: %s", name_.c_str(), sources_.frame().c_str(),
                    sources_.baseFrame().c_str(), why.c_str());
  return false;
}

}  // namespace damn_planners
