// damn_behaviors/ObstacleAvoidance (paper, sec. 2.2, Figure 4): obstacle points from any number of
// PointCloud2 (~clouds) and LaserScan (~scans) topics (any frame, via tf2, obstacle_sources.h), ground removed,
// remembered in the odom frame as the vehicle moves; each cycle every candidate arc is evaluated for free distance and
// voted on, and the vehicle backs out of dead ends (core: obstacle_memory.h, arc_voter.h). Each cloud or scan
// is voted on as it arrives (~vote_on_input), the ~rate timer fills in when none comes. With ~geofence: true the
// operating area's boundary (fence_input.h) counts as obstacles too: backing up must see the fence and the obstacles
// together, or it ends where the one it does not see blocks every arc.
#include <pluginlib/class_list_macros.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "damn_behaviors/arc_voter.h"
#include "damn_behaviors/behavior.h"
#include "damn_behaviors/fence_input.h"
#include "damn_behaviors/obstacle_memory.h"
#include "damn_behaviors/obstacle_sources.h"
#include "damn_behaviors/params_ros.h"
#include "damn_common/cycle_stats.h"
#include "damn_common/drive_model_ros.h"
#include "damn_common/params.h"
#include "damn_common/vehicle_state.h"

namespace damn_behaviors {

class ObstacleAvoidanceNodelet : public Behavior {
  void setup(ros::NodeHandle& nh, ros::NodeHandle& pnh) override {
    using damn_common::failParam;
    using damn_common::readParam;
    readArcVoteParams(pnh, &arc_, &votes_, &back_up_);
    memory_params_ = readObstacleMemoryParams(pnh);
    // ~clouds, ~scans: the topics that feed the one obstacle memory (e.g. the lidar and the
    // pan/tilt camera, or 2-D scanners); ~ground, ~scan_ground, ~voxel, ... (obstacle_sources.h).
    sources_.configure(pnh, "odom_frame", "odom");
    readParam(pnh, "geofence", &use_fence_);
    readParam(pnh, "vote_on_input", &vote_on_input_);
    readParam(pnh, "max_input_age", &max_input_age_);
    if (!std::isfinite(max_input_age_) || max_input_age_ < 0.0)
      failParam("max_input_age", "must be finite and >= 0 s (0 = no limit)");
    if (use_fence_) fence_.configure(nh, pnh, reporter());

    drive_ = damn_common::readDriveModel(pnh);
    turn_ = &addSpace(drive_.turnSpace());
    speed_ = &addSpace(drive_.speedSpace());
    // ~coupled_space: each arc's speeds judged by its own free distance (arc_voter.h).
    grid_ = addCoupledGrid(turn_, speed_);
    // The arcs of the turn options (a differential drive's ends are turns in place).
    drive_.curvatures(turn_->values, &curvatures_);
    voter_ = std::make_unique<ArcVoter>(arc_, votes_, back_up_);
    bool driven_arc_cap = true;  // ~coupled_driven_arc_cap: coupled votes only (arc_voter.h)
    readParam(pnh, "coupled_driven_arc_cap", &driven_arc_cap);
    voter_->setDrivenArcCap(driven_arc_cap);
    memory_ = std::make_unique<ObstacleMemory>(memory_params_);
    vehicle_.subscribe(nh, reporter());
    sources_.start(nh, tf(), reporter(), "behavior '" + behaviorName() + "'",
                   [this](const std::vector<Point2f>& points, const ros::Time& stamp) { onObstacles(points, stamp); });
  }

  // One cloud's or scan's obstacle points (odom frame).
  void onObstacles(const std::vector<Point2f>& points, const ros::Time& stamp) {
    memory_->insert(points, stamp.toSec());
    last_cloud_ = stamp;
    last_obstacles_ = points.size();
    if (vote_on_input_) voteOnInput(stamp);
  }

  bool vote(const ros::Time& now) override {
    if (last_cloud_.isZero() || !vehicle_.hasOdometry()) return false;
    const double input_age = (now - last_cloud_).toSec();
    if (max_input_age_ > 0.0 && input_age > max_input_age_) {
      // Its sensors are gone (a dead driver, a cut cable, a camera without its pan/tilt pose):
      // voting on the memory alone would drive into what nobody looks at. Silence instead makes
      // the arbiters, for which it is required and safety, stop the vehicle.
      ++stale_cycles_;
      NODELET_WARN_THROTTLE(2.0,
                            "obstacle_avoidance: no usable cloud or scan for %.1f s (~max_input_age %.1f s): "
                            "not voting, so the arbiters stop the vehicle (%llu cycles so far)",
                            input_age, max_input_age_, static_cast<unsigned long long>(stale_cycles_));
      return false;
    }
    const Pose2D& pose = vehicle_.pose();
    memory_->prune(now.toSec(), pose.x, pose.y);
    memory_->points(&odom_points_);
    base_points_.clear();
    appendToLocal(pose, odom_points_, &base_points_);
    if (use_fence_ && !fence_.empty()) {
      Pose2D map_pose;
      std::string error;
      if (fence_.lookupPose(tf(), sources_.baseFrame(), &map_pose, &error))
        fence_.local(map_pose, arc_, &base_points_);
      else
        NODELET_WARN_THROTTLE(5.0, "obstacle_avoidance: geofence left out, no %s -> %s transform: %s",
                              fence_.mapFrame().c_str(), sources_.baseFrame().c_str(), error.c_str());
    }
    const auto t0 = damn_common::CycleStats::Clock::now();
    voter_->vote(base_points_, now.toSec(), motion(), curvatures_, speed_->values, &turn_->votes, &speed_->votes,
                 grid_ ? &grid_->votes : nullptr);
    eval_ms_ = 1e-3 * std::chrono::duration<double, std::micro>(damn_common::CycleStats::Clock::now() - t0).count();
    return true;
  }

  // The motion in the odom frame, where the obstacles and dead ends are remembered.
  VehicleMotion motion() const {
    return {vehicle_.pose(), vehicle_.speed(), vehicle_.commandedCurvature(), vehicle_.measuredCurvature()};
  }

  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat) override {
    stat.add("remembered obstacle cells", memory_->size());
    if (use_fence_) stat.add("geofence points", fence_.size());
    stat.add("obstacle points in last cloud", last_obstacles_);  // or scan
    stat.addf("arc evaluation (ms)", "%.2f", eval_ms_);
    stat.addf("safe speed on current arc (m/s)", "%.2f", voter_->safeSpeed());
    stat.add("backing up", voter_->backingUp());
    stat.add("back-up manoeuvres", voter_->manoeuvres());
    stat.addf("cloud processing mean (ms)", "%.2f", 1e-3 * sources_.stats().meanUs());  // clouds and scans
    stat.add("clouds processed", sources_.messages());
    stat.add("cycles not voted: input older than max_input_age", stale_cycles_);
    sources_.diagnose(stat);
    sources_.stats().reset();
  }

  ArcEvaluatorParams arc_;
  ObstacleVoteParams votes_;
  BackUpParams back_up_;
  ObstacleMemoryParams memory_params_;
  ObstacleSources sources_;  // every topic in ~clouds and ~scans
  Space *turn_ = nullptr, *speed_ = nullptr;
  Grid* grid_ = nullptr;            // ~coupled_space set: the votes are this grid
  damn_common::DriveModel drive_;   // ~drive/type, ~drive/half_track
  std::vector<double> curvatures_;  // 1/m, of turn_'s options
  std::unique_ptr<ArcVoter> voter_;
  std::unique_ptr<ObstacleMemory> memory_;
  damn_common::VehicleState vehicle_;
  bool use_fence_ = false;  // ~geofence: the boundary counts as obstacles
  // ~vote_on_input: vote on each cloud or scan as it arrives, stamped with its stamp (the
  // timer only fills in when input stops), so the vehicle answers an obstacle within one
  // arbiter cycle instead of up to one timer period later.
  bool vote_on_input_ = true;
  FenceInput fence_;  // ~polygon, ~spacing, ~map_frame, `geofence` (fence_input.h)
  ros::Time last_cloud_;
  // ~max_input_age: s of sim time; with no usable cloud or scan for longer, no votes (0 = no limit).
  double max_input_age_ = 1.0;
  std::uint64_t stale_cycles_ = 0;
  std::size_t last_obstacles_ = 0;
  std::vector<Point2f> odom_points_, base_points_;
  double eval_ms_ = 0.0;
};

}  // namespace damn_behaviors

PLUGINLIB_EXPORT_CLASS(damn_behaviors::ObstacleAvoidanceNodelet, nodelet::Nodelet)
