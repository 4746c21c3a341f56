#include "damn_behaviors/goal_input.h"

#include <cmath>

#include "damn_arbiter/ros_params.h"

namespace damn_behaviors {

using damn_arbiter::failParam;

void GoalInput::setup(ros::NodeHandle& nh, ros::NodeHandle& pnh, const std::string& map_frame, std::mutex* mutex,
                      Reporter report) {
  map_frame_ = map_frame;
  mutex_ = mutex;
  report_ = std::move(report);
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
  replace(goals);
  goal_sub_ = nh.subscribe<geometry_msgs::PoseStamped>(
      "goal", 10, [this](const geometry_msgs::PoseStamped::ConstPtr& m) { onPose(m, "goal"); });
  rviz_sub_ = nh.subscribe<geometry_msgs::PoseStamped>(
      "move_base_simple/goal", 10, [this](const geometry_msgs::PoseStamped::ConstPtr& m) { onPose(m, "move_base_simple/goal"); });
  path_sub_ = nh.subscribe("goals", 1, &GoalInput::onPath, this);
  append_sub_ = nh.subscribe("goal/append", 10, &GoalInput::onPoint, this);
}

bool GoalInput::accept(const std::string& source, const std::string& frame, double x, double y) {
  if (!std::isfinite(x) || !std::isfinite(y)) {
    report_(source, "NaN or Inf position");
    return false;
  }
  if (!frame.empty() && frame != map_frame_) {
    report_(source, "frame '" + frame + "' is not " + map_frame_);
    return false;
  }
  return true;
}

void GoalInput::replace(const std::vector<Pose2D>& goals) {
  tracker_.setGoals(goals);
  ++generation_;
}

void GoalInput::onPose(const geometry_msgs::PoseStamped::ConstPtr& msg, const std::string& source) {
  std::lock_guard<std::mutex> lock(*mutex_);
  const auto& p = msg->pose.position;
  if (accept(source, msg->header.frame_id, p.x, p.y)) replace({{p.x, p.y, 0.0}});
}

void GoalInput::onPath(const nav_msgs::Path::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(*mutex_);
  std::vector<Pose2D> goals;
  for (const auto& pose : msg->poses) {
    const auto& p = pose.pose.position;
    if (!accept("goals", msg->header.frame_id, p.x, p.y)) return;
    goals.push_back({p.x, p.y, 0.0});
  }
  replace(goals);
  ROS_INFO("%zu goals on goals", goals.size());
}

void GoalInput::onPoint(const geometry_msgs::PointStamped::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(*mutex_);
  if (accept("goal/append", msg->header.frame_id, msg->point.x, msg->point.y))
    tracker_.append({msg->point.x, msg->point.y, 0.0});
}

}  // namespace damn_behaviors
