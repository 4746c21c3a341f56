// damn_planners/DStarBehavior (paper, sec. 2.2, Figure 6): a deliberative, goal-directed
// behavior. Obstacle points from a PointCloud2 (damn_behaviors::CloudObstacles: tf2, voxel,
// ground removal) or a nav_msgs/OccupancyGrid build an inflated cost grid in the map frame
// (obstacle_grid.h); D* Lite keeps the cost-to-goal of the current goal up to date
// incrementally (dstar_lite.h); every cycle each turn option is voted on by the
// cost-to-goal `lookahead` m along its arc (arc_votes.h). Goals as GoalSeeking's.
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Path.h>
#include <pluginlib/class_list_macros.hpp>
#include <sensor_msgs/PointCloud2.h>
#include <tf2/utils.h>
#include <tf2_geometry_msgs/tf2_geometry_msgs.h>

#include <chrono>
#include <cmath>

#include "damn_arbiter/ros_params.h"
#include "damn_behaviors/behavior.h"
#include "damn_behaviors/cloud_obstacles.h"
#include "damn_behaviors/goal_input.h"
#include "damn_planners/arc_votes.h"
#include "damn_planners/dstar_lite.h"
#include "damn_planners/obstacle_grid.h"

namespace damn_planners {

using damn_behaviors::Pose2D;

class DStarBehaviorNodelet : public damn_behaviors::Behavior {
  double defaultRate() const override { return 2.0; }

  void setup(ros::NodeHandle& nh, ros::NodeHandle& pnh) override {
    using damn_arbiter::failParam;
    using damn_arbiter::readParam;
    double half_width = 1.0, margin = 0.3;
    readParam(pnh, "resolution", &grid_params_.resolution);
    readParam(pnh, "origin_x", &grid_params_.origin_x);
    readParam(pnh, "origin_y", &grid_params_.origin_y);
    readParam(pnh, "width", &grid_params_.width);
    readParam(pnh, "height", &grid_params_.height);
    readParam(pnh, "half_width", &half_width);
    readParam(pnh, "margin", &margin);
    readParam(pnh, "cost_radius", &grid_params_.cost_radius);
    readParam(pnh, "min_hits", &grid_params_.min_hits);
    readParam(pnh, "cost_weight", &grid_params_.costs.cost_weight);
    readParam(pnh, "unknown_cost", &grid_params_.costs.unknown_cost);
    readParam(pnh, "lookahead", &vote_params_.lookahead);
    vote_params_.step = 0.5 * grid_params_.resolution;
    readParam(pnh, "arc_step", &vote_params_.step);
    readParam(pnh, "min_cost_range", &vote_params_.min_cost_range);
    readParam(pnh, "arrival_radius", &arrival_radius_);
    readParam(pnh, "publish_period", &publish_period_);
    if (!(half_width > 0)) failParam("half_width", "must be > 0 m");
    if (!(margin >= 0)) failParam("margin", "must be >= 0 m");
    if (!(arrival_radius_ > 0)) failParam("arrival_radius", "must be > 0 m");
    if (!(publish_period_ >= 0)) failParam("publish_period", "must be >= 0 s");
    grid_params_.inflation = half_width + margin;
    for (const std::string& err : {grid_params_.check(), vote_params_.check()})
      if (!err.empty()) throw std::runtime_error("~" + err);
    cloud_.configure(pnh, "map_frame", "map");  // ~ground, ~voxel, ~max_range, ... (damn_behaviors/cloud_obstacles.h)

    turn_ = &addSpace("turn", -0.2, 0.2, 81);
    grid_ = std::make_unique<ObstacleGrid>(grid_params_);
    planner_ = std::make_unique<DStarLite>(grid_->grid());
    NODELET_INFO("dstar: %d x %d cells of %.2f m in %s, lookahead %.1f m", grid_->grid().width(), grid_->grid().height(),
                 grid_params_.resolution, cloud_.frame().c_str(), vote_params_.lookahead);
    cloud_.start(nh, [this](const std::string& s, const std::string& r) {
      std::lock_guard<std::mutex> lock(mutex());
      reportBadInput(s, r);
    });
    cloud_sub_ = nh.subscribe("points", 2, &DStarBehaviorNodelet::onCloud, this);
    goals_.setup(nh, pnh, cloud_.frame(), &mutex(), [this](const std::string& s, const std::string& r) { reportBadInput(s, r); });
    map_sub_ = nh.subscribe("map", 1, &DStarBehaviorNodelet::onMap, this);
    costmap_pub_ = pnh.advertise<nav_msgs::OccupancyGrid>("costmap", 1, true);
    path_pub_ = pnh.advertise<nav_msgs::Path>("path", 1, true);
  }

  void onCloud(const sensor_msgs::PointCloud2::ConstPtr& msg) {
    std::vector<damn_behaviors::Point2> points;  // map frame
    if (!cloud_.process(*msg, &points)) return;
    std::vector<WorldPoint> world(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) world[i] = {points[i].x, points[i].y};
    std::lock_guard<std::mutex> lock(mutex());
    grid_->addScan(world);
    ++clouds_;
  }

  void onMap(const nav_msgs::OccupancyGrid::ConstPtr& msg) {
    std::lock_guard<std::mutex> lock(mutex());
    const auto& info = msg->info;
    if (!msg->header.frame_id.empty() && msg->header.frame_id != cloud_.frame())
      return reportBadInput("map", "frame '" + msg->header.frame_id + "' is not " + cloud_.frame());
    if (!(info.resolution > 0) || msg->data.size() != static_cast<std::size_t>(info.width) * info.height)
      return reportBadInput("map", "resolution <= 0 or data size != width * height");
    const double yaw = tf2::getYaw(info.origin.orientation);
    const double c = std::cos(yaw), s = std::sin(yaw);
    std::vector<WorldPoint> obstacles;
    for (std::uint32_t y = 0; y < info.height; ++y)
      for (std::uint32_t x = 0; x < info.width; ++x) {
        if (msg->data[y * info.width + x] < 65) continue;  // occupied: >= 65 (map_server's default threshold)
        const double lx = (x + 0.5) * info.resolution, ly = (y + 0.5) * info.resolution;
        obstacles.push_back({info.origin.position.x + c * lx - s * ly, info.origin.position.y + s * lx + c * ly});
      }
    grid_->addObstacles(obstacles);
  }

  bool pose(Pose2D* out) {
    try {
      const auto t = cloud_.tf().lookupTransform(cloud_.frame(), cloud_.baseFrame(), ros::Time(0));
      tf2::Quaternion q;
      tf2::fromMsg(t.transform.rotation, q);
      *out = {t.transform.translation.x, t.transform.translation.y, tf2::getYaw(q)};
      return true;
    } catch (const tf2::TransformException& e) {
      NODELET_WARN_THROTTLE(5.0, "dstar: no %s -> %s transform yet: %s", cloud_.frame().c_str(), cloud_.baseFrame().c_str(), e.what());
      return false;
    }
  }

  bool vote(const ros::Time& now) override {
    Pose2D p;
    if (!pose(&p)) return false;
    goals_.tracker().update(p, arrival_radius_);
    if (!goals_.tracker().hasGoal()) {
      turn_->enabled = false;  // arrived or no goal: no opinion
      return goals_.tracker().count() > 0;
    }
    const int start = grid_->cellAt(p.x, p.y);
    if (start < 0) {
      reportBadInput("pose", "vehicle outside the planning grid");
      return false;
    }
    const auto t0 = std::chrono::steady_clock::now();
    const int goal_index = static_cast<int>(goals_.tracker().index());
    if (goal_index != active_goal_ || goals_.generation() != active_generation_ || !planner_->initialized()) {
      const int goal = grid_->cellAt(goals_.tracker().current().x, goals_.tracker().current().y);
      if (goal < 0) {
        reportBadInput("goal", "goal outside the planning grid");
        return false;
      }
      grid_->takeChanged();  // a fresh search sees the whole grid as it is
      planner_->reset(start, goal);
      active_goal_ = goal_index;
      active_generation_ = goals_.generation();
      NODELET_INFO("dstar: planning to goal %d at (%.1f, %.1f)", goal_index, goals_.tracker().current().x, goals_.tracker().current().y);
    }
    planner_->moveStart(start);
    const std::vector<int> changed = grid_->takeChanged();
    changed_total_ += changed.size();
    planner_->cellsChanged(changed);
    const std::vector<WorldPoint> points = lookaheadPoints(vote_params_, p, turn_->values);
    planner_->setTargets(lookaheadCells(*grid_, points));
    reachable_ = planner_->plan();
    const ArcVoteResult r = arcVotes(vote_params_, *grid_, *planner_, p, turn_->values);
    replan_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    replan_ms_max_ = std::max(replan_ms_max_, replan_ms_);
    expansions_ = planner_->stats().expansions;
    cost_to_goal_ = grid_->resolution() * planner_->costToGoal(start);
    if (!r.any) {
      NODELET_WARN_THROTTLE(5.0, "dstar: no arc leads towards the goal (goal %s)", reachable_ ? "reachable" : "unreachable");
      return false;
    }
    turn_->votes = r.votes;
    turn_->enabled = true;
    publish(now);
    return true;
  }

  void publish(const ros::Time& now) {
    if (path_pub_.getNumSubscribers() > 0) {
      nav_msgs::Path path;
      path.header.stamp = now;
      path.header.frame_id = cloud_.frame();
      std::vector<int> cells;
      planner_->path(&cells);
      for (std::size_t i = 0; i < cells.size(); i += 2) {
        geometry_msgs::PoseStamped ps;
        ps.header = path.header;
        const WorldPoint w = grid_->centre(cells[i]);
        ps.pose.position.x = w.x;
        ps.pose.position.y = w.y;
        ps.pose.orientation.w = 1.0;
        path.poses.push_back(ps);
      }
      path_pub_.publish(path);
    }
    if (costmap_pub_.getNumSubscribers() > 0 && (now - last_costmap_).toSec() >= publish_period_) {
      last_costmap_ = now;
      nav_msgs::OccupancyGrid m;
      m.header.stamp = now;
      m.header.frame_id = cloud_.frame();
      const CostGrid& g = grid_->grid();
      m.info.resolution = static_cast<float>(grid_->resolution());
      m.info.width = static_cast<std::uint32_t>(g.width());
      m.info.height = static_cast<std::uint32_t>(g.height());
      m.info.origin.position.x = grid_params_.origin_x;
      m.info.origin.position.y = grid_params_.origin_y;
      m.info.origin.orientation.w = 1.0;
      m.data.resize(static_cast<std::size_t>(g.size()));
      for (int i = 0; i < g.size(); ++i) {
        const Cost c = g.at(i);
        m.data[static_cast<std::size_t>(i)] =
            c == kUnknown ? -1 : c == kLethal ? 100 : static_cast<std::int8_t>(c * 99 / kMaxWeighted);
      }
      costmap_pub_.publish(m);
    }
  }

  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat) override {
    stat.addf("goal", "%zu of %zu", goals_.tracker().index(), goals_.tracker().count());
    stat.add("goal reachable", reachable_);
    stat.addf("replan (ms)", "%.2f", replan_ms_);
    stat.addf("replan max (ms)", "%.2f", replan_ms_max_);
    stat.add("expansions in last replan", expansions_);
    stat.addf("cost to goal (m)", "%.1f", cost_to_goal_);
    stat.add("obstacle cells", grid_->obstacleCells());
    stat.add("changed cells (total)", changed_total_);
    stat.add("clouds", clouds_);
  }

  ObstacleGridParams grid_params_;
  ArcVoteParams vote_params_;
  double arrival_radius_ = 3.0, publish_period_ = 1.0;
  damn_behaviors::CloudObstacles cloud_;
  std::unique_ptr<ObstacleGrid> grid_;
  std::unique_ptr<DStarLite> planner_;
  damn_behaviors::GoalInput goals_;  // goal, goals, move_base_simple/goal, goal/append, ~goals
  int active_goal_ = -1;                 // goal index and list generation being planned to
  std::uint64_t active_generation_ = 0;
  Space* turn_ = nullptr;
  ros::Subscriber cloud_sub_, map_sub_;
  ros::Publisher costmap_pub_, path_pub_;
  ros::Time last_costmap_;
  bool reachable_ = false;
  double replan_ms_ = 0.0, replan_ms_max_ = 0.0, cost_to_goal_ = 0.0;
  std::uint64_t expansions_ = 0, changed_total_ = 0, clouds_ = 0;
};

}  // namespace damn_planners

PLUGINLIB_EXPORT_CLASS(damn_planners::DStarBehaviorNodelet, nodelet::Nodelet)
