#include "damn_behaviors/vehicle_state.h"

#include <tf2/utils.h>
#include <tf2_geometry_msgs/tf2_geometry_msgs.h>

#include <cmath>

namespace damn_behaviors {

void VehicleState::subscribe(ros::NodeHandle& nh, std::mutex* mutex, Reporter report) {
  mutex_ = mutex;
  report_ = std::move(report);
  odom_sub_ = nh.subscribe("odom", 10, &VehicleState::onOdom, this, ros::TransportHints().tcpNoDelay());
  command_sub_ = nh.subscribe("damn/command", 10, &VehicleState::onCommand, this, ros::TransportHints().tcpNoDelay());
}

void VehicleState::onOdom(const nav_msgs::Odometry::ConstPtr& msg) {
  const auto& p = msg->pose.pose;
  const auto& t = msg->twist.twist;
  const double q2 = p.orientation.x * p.orientation.x + p.orientation.y * p.orientation.y +
                    p.orientation.z * p.orientation.z + p.orientation.w * p.orientation.w;
  const bool finite = std::isfinite(p.position.x) && std::isfinite(p.position.y) && std::isfinite(q2) &&
                      std::isfinite(t.linear.x) && std::isfinite(t.angular.z);
  std::lock_guard<std::mutex> lock(*mutex_);
  if (!finite || q2 < 1e-6) {
    report_("odom", finite ? "orientation quaternion is zero" : "NaN or Inf in pose or twist");
    return;
  }
  tf2::Quaternion q;
  tf2::fromMsg(p.orientation, q);
  pose_ = {p.position.x, p.position.y, tf2::getYaw(q)};
  speed_ = t.linear.x;
  yaw_rate_ = t.angular.z;
  stamp_ = msg->header.stamp;
  has_odom_ = true;
}

void VehicleState::onCommand(const damn_msgs::Command::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(*mutex_);
  if (!std::isfinite(msg->curvature)) {
    report_("damn/command", "curvature is NaN or Inf");
    return;
  }
  command_curvature_ = msg->curvature;
  has_command_ = true;
}

double VehicleState::curvature() const {
  if (has_command_) return command_curvature_;
  return measuredCurvature();
}

double VehicleState::measuredCurvature() const {
  if (std::abs(speed_) > 0.1) return yaw_rate_ / speed_;
  return has_command_ ? command_curvature_ : 0.0;
}

}  // namespace damn_behaviors
