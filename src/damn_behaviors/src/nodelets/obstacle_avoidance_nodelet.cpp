// damn_behaviors/ObstacleAvoidance (paper, sec. 2.2, Figure 4): obstacle points from one or
// more PointCloud2 topics (~clouds, any frame, via tf2, cloud_obstacles.h), ground removed, remembered in the odom frame as the vehicle
// moves; each cycle every candidate arc is evaluated for free distance and voted on, and
// the vehicle backs out of dead ends (core: obstacle_memory.h, arc_voter.h). With
// ~geofence: true the operating area's boundary (fence_input.h) counts as obstacles too:
// backing up must see the fence and the obstacles together, or it ends where the one it
// does not see blocks every arc.
#include <pluginlib/class_list_macros.hpp>
#include <sensor_msgs/PointCloud2.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "damn_arbiter/ros_params.h"
#include "damn_behaviors/arc_params_ros.h"
#include "damn_behaviors/arc_voter.h"
#include "damn_behaviors/behavior.h"
#include "damn_behaviors/cloud_obstacles.h"
#include "damn_behaviors/fence_input.h"
#include "damn_behaviors/obstacle_memory.h"
#include "damn_behaviors/vehicle_state.h"

namespace damn_behaviors {

class ObstacleAvoidanceNodelet : public Behavior {
  void setup(ros::NodeHandle& nh, ros::NodeHandle& pnh) override {
    using damn_arbiter::failParam;
    using damn_arbiter::readParam;
    readArcVoteParams(pnh, &arc_, &votes_, &back_up_);
    readParam(pnh, "memory/resolution", &memory_params_.resolution);
    readParam(pnh, "memory/max_age", &memory_params_.max_age);
    readParam(pnh, "memory/radius", &memory_params_.radius);
    cloud_.configure(pnh, "odom_frame", "odom");  // ~ground, ~voxel, ~max_range, ... (cloud_obstacles.h)
    readCloudTopics(pnh);
    readParam(pnh, "geofence", &use_fence_);
    if (use_fence_)
      fence_.configure(nh, pnh, &mutex(), [this](const std::string& s, const std::string& r) { reportBadInput(s, r); });
    if (!(memory_params_.resolution > 0)) failParam("memory/resolution", "must be > 0 m");
    if (memory_params_.max_age < 0) failParam("memory/max_age", "must be >= 0 s");

    turn_ = &addSpace("turn", -0.2, 0.2, 81);
    speed_ = &addSpace("speed", -1.0, 5.0, 61);
    arc_.max_curvature = std::max(std::abs(turn_->min), std::abs(turn_->max));
    voter_ = std::make_unique<ArcVoter>(arc_, votes_, back_up_);
    memory_ = std::make_unique<ObstacleMemory>(memory_params_);
    cloud_.start(nh, [this](const std::string& s, const std::string& r) {
      std::lock_guard<std::mutex> lock(mutex());
      reportBadInput(s, r);
    });
    vehicle_.subscribe(nh, &mutex(), [this](const std::string& s, const std::string& r) { reportBadInput(s, r); });
    for (const std::string& topic : cloud_topics_)
      cloud_subs_.push_back(nh.subscribe(topic, 2, &ObstacleAvoidanceNodelet::onCloud, this));
  }

  // ~clouds: the PointCloud2 topics that feed the one obstacle memory (e.g. the lidar and
  // the pan/tilt camera); default ["points"].
  void readCloudTopics(const ros::NodeHandle& pnh) {
    using damn_arbiter::failParam;
    if (!pnh.hasParam("clouds")) return;
    XmlRpc::XmlRpcValue v;
    pnh.getParam("clouds", v);
    if (v.getType() != XmlRpc::XmlRpcValue::TypeArray || v.size() == 0)
      failParam("clouds", "must be a non-empty list of topic names");
    cloud_topics_.clear();
    for (int i = 0; i < v.size(); ++i) {
      if (v[i].getType() != XmlRpc::XmlRpcValue::TypeString || static_cast<std::string>(v[i]).empty())
        failParam("clouds", "entry " + std::to_string(i) + " must be a non-empty topic name");
      const std::string topic = static_cast<std::string>(v[i]);
      if (std::find(cloud_topics_.begin(), cloud_topics_.end(), topic) != cloud_topics_.end())
        failParam("clouds", "topic '" + topic + "' is listed twice");
      cloud_topics_.push_back(topic);
    }
  }

  void onCloud(const sensor_msgs::PointCloud2::ConstPtr& msg) {
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<Point2> obstacles;  // odom frame
    {
      std::lock_guard<std::mutex> cloud_lock(cloud_mutex_);  // several topics, one front end
      if (!cloud_.process(*msg, &obstacles)) return;
    }
    std::lock_guard<std::mutex> lock(mutex());
    memory_->insert(obstacles, msg->header.stamp.toSec());
    last_cloud_ = msg->header.stamp;
    last_obstacles_ = obstacles.size();
    cloud_ms_sum_ += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    ++clouds_;
  }

  bool vote(const ros::Time& now) override {
    if (last_cloud_.isZero() || !vehicle_.hasOdometry()) return false;
    const Pose2D& pose = vehicle_.pose();
    memory_->prune(now.toSec(), pose.x, pose.y);
    memory_->points(&odom_points_);
    base_points_.clear();
    appendToLocal(pose, odom_points_, &base_points_);
    if (use_fence_ && !fence_.empty()) {
      Pose2D map_pose;
      std::string error;
      if (fence_.lookupPose(cloud_.tf(), cloud_.baseFrame(), &map_pose, &error))
        fence_.local(map_pose, arc_, &base_points_);
      else
        NODELET_WARN_THROTTLE(5.0, "obstacle_avoidance: geofence left out, no %s -> %s transform: %s", fence_.mapFrame().c_str(),
                              cloud_.baseFrame().c_str(), error.c_str());
    }
    const auto t0 = std::chrono::steady_clock::now();
    voter_->vote(base_points_, now.toSec(), pose, vehicle_.speed(), vehicle_.curvature(), vehicle_.measuredCurvature(),
                 turn_->values,
                 speed_->values, &turn_->votes, &speed_->votes);
    eval_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    return true;
  }

  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat) override {
    stat.add("remembered obstacle cells", memory_->size());
    if (use_fence_) stat.add("geofence points", fence_.size());
    stat.add("obstacle points in last cloud", last_obstacles_);
    stat.addf("arc evaluation (ms)", "%.2f", eval_ms_);
    stat.addf("safe speed on current arc (m/s)", "%.2f", voter_->safeSpeed());
    stat.add("backing up", voter_->backingUp());
    stat.add("back-up manoeuvres", voter_->manoeuvres());
    stat.addf("cloud processing mean (ms)", "%.2f", clouds_ ? cloud_ms_sum_ / clouds_ : 0.0);
    stat.add("clouds processed", clouds_total_ += clouds_);
    clouds_ = 0;
    cloud_ms_sum_ = 0.0;
  }

  ArcEvaluatorParams arc_;
  ObstacleVoteParams votes_;
  BackUpParams back_up_;
  ObstacleMemoryParams memory_params_;
  CloudObstacles cloud_;  // only touched by onCloud (under cloud_mutex_) after setup
  std::mutex cloud_mutex_;
  std::vector<std::string> cloud_topics_{"points"};
  std::vector<ros::Subscriber> cloud_subs_;
  Space *turn_ = nullptr, *speed_ = nullptr;
  std::unique_ptr<ArcVoter> voter_;
  std::unique_ptr<ObstacleMemory> memory_;
  VehicleState vehicle_;
  bool use_fence_ = false;  // ~geofence: the boundary counts as obstacles
  FenceInput fence_;        // ~polygon, ~spacing, ~map_frame, `geofence` (fence_input.h)
  ros::Time last_cloud_;
  std::size_t last_obstacles_ = 0;
  std::vector<Point2> odom_points_, base_points_;
  double eval_ms_ = 0.0, cloud_ms_sum_ = 0.0;
  std::uint64_t clouds_ = 0, clouds_total_ = 0;
};

}  // namespace damn_behaviors

PLUGINLIB_EXPORT_CLASS(damn_behaviors::ObstacleAvoidanceNodelet, nodelet::Nodelet)
