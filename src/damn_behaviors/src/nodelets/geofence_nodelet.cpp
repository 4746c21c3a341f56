// damn_behaviors/Geofence: keeps the vehicle inside its operating area. The area's boundary
// (fence_input.h) is treated as a wall no sensor sees: its points go through the same arc
// evaluation, turn and speed votes and backing up as obstacle avoidance's (arc_voter.h).
#include <pluginlib/class_list_macros.hpp>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <cmath>

#include "damn_arbiter/ros_params.h"
#include "damn_behaviors/arc_params_ros.h"
#include "damn_behaviors/arc_voter.h"
#include "damn_behaviors/behavior.h"
#include "damn_behaviors/fence_input.h"
#include "damn_behaviors/vehicle_state.h"

namespace damn_behaviors {

class GeofenceNodelet : public Behavior {
  void setup(ros::NodeHandle& nh, ros::NodeHandle& pnh) override {
    using damn_arbiter::readParam;
    readArcVoteParams(pnh, &arc_, &votes_, &back_up_);
    readParam(pnh, "base_frame", &base_frame_);
    fence_.configure(nh, pnh, &mutex(), [this](const std::string& s, const std::string& r) { reportBadInput(s, r); });
    turn_ = &addSpace("turn", -0.2, 0.2, 81);
    speed_ = &addSpace("speed", -1.0, 5.0, 61);
    arc_.max_curvature = std::max(std::abs(turn_->min), std::abs(turn_->max));
    voter_ = std::make_unique<ArcVoter>(arc_, votes_, back_up_);
    tf_ = std::make_unique<tf2_ros::Buffer>();
    listener_ = std::make_unique<tf2_ros::TransformListener>(*tf_, nh);
    vehicle_.subscribe(nh, &mutex(), [this](const std::string& s, const std::string& r) { reportBadInput(s, r); });
  }

  bool vote(const ros::Time& now) override {
    if (fence_.empty()) return false;
    Pose2D pose;
    std::string error;
    if (!fence_.lookupPose(*tf_, base_frame_, &pose, &error)) {
      NODELET_WARN_THROTTLE(5.0, "geofence: no %s -> %s transform yet: %s", fence_.mapFrame().c_str(), base_frame_.c_str(), error.c_str());
      return false;
    }
    local_.clear();
    fence_.local(pose, arc_, &local_);
    voter_->vote(local_, now.toSec(), pose, vehicle_.speed(), vehicle_.curvature(), vehicle_.measuredCurvature(),
                 turn_->values, speed_->values,
                 &turn_->votes, &speed_->votes);
    return true;
  }

  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat) override {
    stat.add("boundary points", fence_.size());
    stat.add("backing up", voter_->backingUp());
    stat.add("back-up manoeuvres", voter_->manoeuvres());
  }

  ArcEvaluatorParams arc_;
  ObstacleVoteParams votes_;
  BackUpParams back_up_;
  FenceInput fence_;  // ~polygon, ~spacing, ~map_frame, `geofence` (fence_input.h)
  std::string base_frame_ = "base_link";
  std::vector<Point2> local_;
  Space *turn_ = nullptr, *speed_ = nullptr;
  std::unique_ptr<ArcVoter> voter_;
  std::unique_ptr<tf2_ros::Buffer> tf_;
  std::unique_ptr<tf2_ros::TransformListener> listener_;
  VehicleState vehicle_;
};

}  // namespace damn_behaviors

PLUGINLIB_EXPORT_CLASS(damn_behaviors::GeofenceNodelet, nodelet::Nodelet)
