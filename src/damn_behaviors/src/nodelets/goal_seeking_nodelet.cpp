// damn_behaviors/GoalSeeking: pure pursuit towards a list of goal points in the map frame
// (core: goal_seeking.h), as Gaussian turn votes and speed votes that slow down at the end.
#include <geometry_msgs/PointStamped.h>
#include <geometry_msgs/PoseStamped.h>
#include <nav_msgs/Path.h>
#include <pluginlib/class_list_macros.hpp>
#include <std_msgs/UInt32.h>
#include <tf2/utils.h>
#include <tf2_geometry_msgs/tf2_geometry_msgs.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <cmath>

#include "damn_arbiter/ros_params.h"
#include "damn_behaviors/behavior.h"
#include "damn_behaviors/gaussian_votes.h"
#include "damn_behaviors/goal_seeking.h"

namespace damn_behaviors {

class GoalSeekingNodelet : public Behavior {
  double defaultRate() const override { return 5.0; }

  void setup(ros::NodeHandle& nh, ros::NodeHandle& pnh) override {
    using damn_arbiter::failParam;
    using damn_arbiter::readParam;
    readParam(pnh, "arrival_radius", &p_.arrival_radius);
    readParam(pnh, "turn_width", &p_.turn_width);
    readParam(pnh, "max_curvature", &p_.max_curvature);
    readParam(pnh, "cruise_speed", &p_.cruise_speed);
    readParam(pnh, "approach_decel", &p_.approach_decel);
    readParam(pnh, "speed_width", &p_.speed_width);
    readParam(pnh, "map_frame", &map_frame_);
    readParam(pnh, "base_frame", &base_frame_);
    const std::string err = p_.check();
    if (!err.empty()) throw std::runtime_error("~" + err);
    std::vector<Pose2D> goals;
    XmlRpc::XmlRpcValue list;
    if (pnh.getParam("goals", list)) {
      if (list.getType() != XmlRpc::XmlRpcValue::TypeArray) failParam("goals", "must be a list of [x, y] in the map frame");
      for (int i = 0; i < list.size(); ++i) {
        const std::string name = "goals[" + std::to_string(i) + "]";
        if (list[i].getType() != XmlRpc::XmlRpcValue::TypeArray || list[i].size() != 2) failParam(name, "must be [x, y]");
        double xy[2];
        for (int j = 0; j < 2; ++j) {
          XmlRpc::XmlRpcValue& v = list[i][j];
          if (v.getType() == XmlRpc::XmlRpcValue::TypeDouble) xy[j] = static_cast<double>(v);
          else if (v.getType() == XmlRpc::XmlRpcValue::TypeInt) xy[j] = static_cast<int>(v);
          else failParam(name, "must be two numbers");
          if (!std::isfinite(xy[j])) failParam(name, "must be finite");
        }
        goals.push_back({xy[0], xy[1], 0.0});
      }
    }
    tracker_.setGoals(goals);
    turn_ = &addSpace("turn", -0.2, 0.2, 81);
    speed_ = &addSpace("speed", 0.0, 5.0, 51);
    tf_ = std::make_unique<tf2_ros::Buffer>();
    listener_ = std::make_unique<tf2_ros::TransformListener>(*tf_, nh);
    goal_sub_ = nh.subscribe("goal", 10, &GoalSeekingNodelet::onGoal, this);               // replaces the list
    rviz_sub_ = nh.subscribe("move_base_simple/goal", 10, &GoalSeekingNodelet::onGoal, this);  // rviz 2D Nav Goal
    waypoint_sub_ = nh.subscribe("goal/append", 10, &GoalSeekingNodelet::onWaypoint, this);
    path_sub_ = nh.subscribe("goals", 1, &GoalSeekingNodelet::onGoals, this);  // a whole list (latched)
    progress_pub_ = nh.advertise<std_msgs::UInt32>("damn/goal_seeking/reached", 1, true);
  }

  bool finite(const geometry_msgs::Point& p) { return std::isfinite(p.x) && std::isfinite(p.y); }

  void onGoal(const geometry_msgs::PoseStamped::ConstPtr& msg) {
    std::lock_guard<std::mutex> lock(mutex());
    if (!finite(msg->pose.position)) return reportBadInput("goal", "NaN or Inf position");
    if (!msg->header.frame_id.empty() && msg->header.frame_id != map_frame_)
      return reportBadInput("goal", "frame '" + msg->header.frame_id + "' is not " + map_frame_);
    tracker_.setGoals({{msg->pose.position.x, msg->pose.position.y, 0.0}});
  }

  void onGoals(const nav_msgs::Path::ConstPtr& msg) {
    std::lock_guard<std::mutex> lock(mutex());
    std::vector<Pose2D> goals;
    for (const auto& p : msg->poses) {
      if (!finite(p.pose.position)) return reportBadInput("goals", "NaN or Inf position");
      goals.push_back({p.pose.position.x, p.pose.position.y, 0.0});
    }
    if (!msg->header.frame_id.empty() && msg->header.frame_id != map_frame_)
      return reportBadInput("goals", "frame '" + msg->header.frame_id + "' is not " + map_frame_);
    tracker_.setGoals(goals);
    NODELET_INFO("goal seeking: %zu goals", goals.size());
  }

  void onWaypoint(const geometry_msgs::PointStamped::ConstPtr& msg) {
    std::lock_guard<std::mutex> lock(mutex());
    if (!finite(msg->point)) return reportBadInput("goal/append", "NaN or Inf point");
    tracker_.append({msg->point.x, msg->point.y, 0.0});
  }

  bool vote(const ros::Time&) override {
    geometry_msgs::TransformStamped t;
    try {
      t = tf_->lookupTransform(map_frame_, base_frame_, ros::Time(0));
    } catch (const tf2::TransformException& e) {
      NODELET_WARN_THROTTLE(5.0, "goal seeking: no %s -> %s transform yet: %s", map_frame_.c_str(), base_frame_.c_str(), e.what());
      return false;
    }
    tf2::Quaternion q;
    tf2::fromMsg(t.transform.rotation, q);
    const Pose2D pose{t.transform.translation.x, t.transform.translation.y, tf2::getYaw(q)};
    if (tracker_.update(pose, p_.arrival_radius)) {
      std_msgs::UInt32 reached;
      reached.data = static_cast<uint32_t>(tracker_.index());
      progress_pub_.publish(reached);
      NODELET_INFO("goal seeking: reached goal %zu of %zu", tracker_.index(), tracker_.count());
    }
    if (!tracker_.hasGoal()) {
      // Arrived (or no goal): ask to stop, no opinion on steering.
      gaussianVotes(speed_->values, 0.0, p_.speed_width, &speed_->votes);
      turn_->enabled = false;
      return tracker_.count() > 0;
    }
    double gx, gy;
    toLocal(pose, tracker_.current().x, tracker_.current().y, &gx, &gy);
    desired_curvature_ = purePursuitCurvature(gx, gy, p_.max_curvature);
    gaussianVotes(turn_->values, desired_curvature_, p_.turn_width, &turn_->votes);
    desired_speed_ = std::min(p_.cruise_speed, std::sqrt(2.0 * p_.approach_decel * tracker_.remaining(pose)));
    gaussianVotes(speed_->values, desired_speed_, p_.speed_width, &speed_->votes);
    return true;
  }

  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat) override {
    stat.addf("goal", "%zu of %zu", tracker_.index(), tracker_.count());
    stat.addf("desired curvature (1/m)", "%.4f", desired_curvature_);
    stat.addf("desired speed (m/s)", "%.2f", desired_speed_);
  }

  GoalSeekingParams p_;
  std::string map_frame_ = "map", base_frame_ = "base_link";
  GoalTracker tracker_;
  Space *turn_ = nullptr, *speed_ = nullptr;
  std::unique_ptr<tf2_ros::Buffer> tf_;
  std::unique_ptr<tf2_ros::TransformListener> listener_;
  ros::Subscriber goal_sub_, rviz_sub_, waypoint_sub_, path_sub_;
  ros::Publisher progress_pub_;
  double desired_curvature_ = 0.0, desired_speed_ = 0.0;
};

}  // namespace damn_behaviors

PLUGINLIB_EXPORT_CLASS(damn_behaviors::GoalSeekingNodelet, nodelet::Nodelet)
