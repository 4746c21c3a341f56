#pragma once
// The vehicle's state as behaviors see it: odometry (pose in the odom frame, speed) and the
// curvature last commanded (damn/command). Non-finite input is reported and ignored.
#include <damn_msgs/Command.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>

#include <functional>
#include <mutex>
#include <string>

#include "damn_behaviors/arc.h"

namespace damn_behaviors {

class VehicleState {
 public:
  using Reporter = std::function<void(const std::string& source, const std::string& reason)>;

  // Subscribes to `odom` and `damn/command` (relative to nh). `mutex` guards the state;
  // `report` is called for bad messages.
  void subscribe(ros::NodeHandle& nh, std::mutex* mutex, Reporter report);

  bool hasOdometry() const { return has_odom_; }
  const Pose2D& pose() const { return pose_; }  // odom frame
  double speed() const { return speed_; }       // m/s, forward
  // The commanded curvature if a command was seen, else the odometry's yaw rate / speed.
  double curvature() const;
  // The curvature actually driven (odometry yaw rate / speed; the commanded one when nearly
  // stopped): steering is rate-limited, so it lags the command.
  double measuredCurvature() const;
  ros::Time stamp() const { return stamp_; }

 private:
  void onOdom(const nav_msgs::Odometry::ConstPtr& msg);
  void onCommand(const damn_msgs::Command::ConstPtr& msg);

  std::mutex* mutex_ = nullptr;
  Reporter report_;
  ros::Subscriber odom_sub_, command_sub_;
  bool has_odom_ = false, has_command_ = false;
  Pose2D pose_;
  double speed_ = 0.0, yaw_rate_ = 0.0, command_curvature_ = 0.0;
  ros::Time stamp_;
};

}  // namespace damn_behaviors
