// damn_planners/DStarBehavior (paper, sec. 2.2, Figure 6): a deliberative, goal-directed
// behavior. Obstacle points from PointCloud2 and LaserScan topics (damn_behaviors::ObstacleSources:
// tf2, voxel, ground removal) and a prior nav_msgs/OccupancyGrid (planner_input.h) build an inflated cost
// grid in the map frame (obstacle_grid.h); D* Lite keeps the cost-to-goal of the current goal up to date
// incrementally (dstar_lite.h); every cycle each turn option is voted on by the
// cost-to-goal `lookahead` m along its arc (arc_votes.h). Goals as GoalSeeking's.
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Path.h>
#include <pluginlib/class_list_macros.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "damn_behaviors/behavior.h"
#include "damn_behaviors/goal_input.h"
#include "damn_common/drive_model_ros.h"
#include "damn_common/params.h"
#include "damn_planners/arc_votes.h"
#include "damn_planners/dstar_lite.h"
#include "damn_planners/obstacle_grid.h"
#include "planner_input.h"

namespace damn_planners {

using damn_common::Pose2D;

class DStarBehaviorNodelet : public damn_behaviors::Behavior {
  double defaultRate() const override { return 2.0; }

  void setup(ros::NodeHandle& nh, ros::NodeHandle& pnh) override {
    using damn_common::failParam;
    using damn_common::readParam;
    double half_width = 1.0, margin = 0.3;
    input_.configure(pnh, "dstar", &grid_params_, &half_width, &margin);  // the grid, ~map_frame, the cloud front end
    readParam(pnh, "lookahead", &vote_params_.lookahead);
    vote_params_.step = 0.5 * grid_params_.resolution;
    readParam(pnh, "arc_step", &vote_params_.step);
    readParam(pnh, "min_cost_range", &vote_params_.min_cost_range);
    readParam(pnh, "publish_period", &publish_period_);
    if (!(half_width > 0)) failParam("half_width", "must be > 0 m");
    if (!(margin >= 0)) failParam("margin", "must be >= 0 m");
    if (!(publish_period_ >= 0)) failParam("publish_period", "must be >= 0 s");
    grid_params_.inflation = half_width + margin;
    for (const std::string& err : {grid_params_.check(), vote_params_.check()}) damn_common::checkOrFail(err);

    drive_ = damn_common::readDriveModel(pnh);
    turn_ = &addSpace(drive_.turnSpace());
    drive_.curvatures(turn_->values, &curvatures_);  // fixed with the space: a differential drive votes on steer
    grid_ = std::make_unique<ObstacleGrid>(grid_params_);
    planner_ = std::make_unique<DStarLite>(grid_->grid());
    NODELET_INFO("dstar: %d x %d cells of %.2f m in %s, lookahead %.1f m", grid_->grid().width(),
                 grid_->grid().height(), grid_params_.resolution, input_.frame().c_str(), vote_params_.lookahead);
    // Changed cells accumulate for D* Lite's cellsChanged.
    input_.start(nh, tf(), grid_.get(), reporter(), false);
    goals_.setup(nh, pnh, input_.frame(), kArrivalRadius, reporter());
    costmap_pub_ = pnh.advertise<nav_msgs::OccupancyGrid>("costmap", 1, true);
    path_pub_ = pnh.advertise<nav_msgs::Path>("path", 1, true);
  }

  bool vote(const ros::Time& now) override {
    Pose2D p;
    if (!input_.pose(&p)) return false;
    goals_.update(p);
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
      planner_->reset(start, goal);  // keeps the planner's copy of the costs: the changes go to cellsChanged below
      active_goal_ = goal_index;
      active_generation_ = goals_.generation();
      NODELET_INFO("dstar: planning to goal %d at (%.1f, %.1f)", goal_index, goals_.tracker().current().x,
                   goals_.tracker().current().y);
    }
    planner_->moveStart(start);
    const std::vector<int> changed = grid_->takeChanged();
    changed_total_ += changed.size();
    planner_->cellsChanged(changed);
    const std::vector<WorldPoint> points = lookaheadPoints(vote_params_, p, curvatures_);
    planner_->setTargets(lookaheadCells(*grid_, points));
    reachable_ = planner_->plan();
    const ArcVoteResult r = arcVotes(vote_params_, *grid_, *planner_, p, curvatures_);
    replan_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    replan_ms_max_ = std::max(replan_ms_max_, replan_ms_);
    expansions_ = planner_->stats().expansions;
    ++plans_;
    if (planner_->stats().stood) ++plans_stood_;
    cost_to_goal_ = grid_->resolution() * planner_->costToGoal(start);
    if (!r.any) {
      NODELET_WARN_THROTTLE(5.0, "dstar: no arc leads towards the goal (goal %s)",
                            reachable_ ? "reachable" : "unreachable");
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
      path.header.frame_id = input_.frame();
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
      m.header.frame_id = input_.frame();
      const CostGrid& g = grid_->grid();
      // The bounding box of the allocated tiles (a grid that follows the vehicle is 8 km
      // square, almost all of it unknown).
      const TileDirectory& t = g.tiles();
      int x0 = g.width(), y0 = g.height(), x1 = 0, y1 = 0;
      for (int s = 1; s < t.slots(); ++s) {
        x0 = std::min(x0, t.originX(s));
        y0 = std::min(y0, t.originY(s));
        x1 = std::max(x1, std::min(g.width(), t.originX(s) + t.tileSize()));
        y1 = std::max(y1, std::min(g.height(), t.originY(s) + t.tileSize()));
      }
      if (x1 <= x0 || y1 <= y0) x0 = y0 = 0, x1 = y1 = 1;  // nothing seen: one unknown cell
      m.info.resolution = static_cast<float>(grid_->resolution());
      m.info.width = static_cast<std::uint32_t>(x1 - x0);
      m.info.height = static_cast<std::uint32_t>(y1 - y0);
      m.info.origin.position.x = grid_->params().origin_x + x0 * grid_->resolution();
      m.info.origin.position.y = grid_->params().origin_y + y0 * grid_->resolution();
      m.info.origin.orientation.w = 1.0;
      m.data.resize(static_cast<std::size_t>(x1 - x0) * static_cast<std::size_t>(y1 - y0));
      std::size_t k = 0;
      for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) {
          const Cost c = g.at(x, y);
          m.data[k++] = c == kUnknown ? -1 : c == kLethal ? 100 : static_cast<std::int8_t>(c * 99 / kMaxWeighted);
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
    stat.addf("plans without a search (answer stood)", "%llu of %llu", static_cast<unsigned long long>(plans_stood_),
              static_cast<unsigned long long>(plans_));
    stat.addf("cost to goal (m)", "%.1f", cost_to_goal_);
    stat.add("obstacle cells", grid_->obstacleCells());
    stat.add("changed cells (total)", changed_total_);
    stat.add("clouds", input_.clouds());
    input_.diagnose(stat);
    stat.add("prior maps", input_.maps());
  }

  ObstacleGridParams grid_params_;
  ArcVoteParams vote_params_;
  static constexpr double kArrivalRadius = 3.0;  // m, default ~arrival_radius (grid cells are coarser)
  double publish_period_ = 1.0;
  PlannerInput input_;  // ~grid parameters, points, map, pose
  std::unique_ptr<ObstacleGrid> grid_;
  std::unique_ptr<DStarLite> planner_;
  damn_behaviors::GoalInput goals_;  // goal, goals, move_base_simple/goal, goal/append, ~goals
  int active_goal_ = -1;             // goal index and list generation being planned to
  std::uint64_t active_generation_ = 0;
  damn_common::DriveModel drive_;  // ~drive/type, ~drive/half_track: the turn space and its arcs
  Space* turn_ = nullptr;
  std::vector<double> curvatures_;  // of the turn options, from setup (1/m; +-inf = a turn in place)
  ros::Publisher costmap_pub_, path_pub_;
  ros::Time last_costmap_;
  bool reachable_ = false;
  double replan_ms_ = 0.0, replan_ms_max_ = 0.0, cost_to_goal_ = 0.0;
  std::uint64_t expansions_ = 0, changed_total_ = 0, plans_ = 0, plans_stood_ = 0;
};

}  // namespace damn_planners

PLUGINLIB_EXPORT_CLASS(damn_planners::DStarBehaviorNodelet, nodelet::Nodelet)
