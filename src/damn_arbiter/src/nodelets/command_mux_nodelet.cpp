// damn_arbiter/CommandMux: joins the turn and speed arbiters' states into one vehicle
// command (damn_msgs/Command and geometry_msgs/Twist). It is the last line of defence:
// an invalid or stale state, an emergency stop, or a non-finite value becomes speed 0.
#include <damn_msgs/ArbiterState.h>
#include <damn_msgs/Command.h>
#include <diagnostic_updater/diagnostic_updater.h>
#include <geometry_msgs/Twist.h>
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>
#include <ros/ros.h>
#include <std_msgs/Bool.h>

#include <cmath>
#include <memory>
#include <mutex>

#include "damn_arbiter/ros_params.h"

namespace damn_arbiter {

class CommandMuxNodelet : public nodelet::Nodelet {
 private:
  struct Input {
    damn_msgs::ArbiterState::ConstPtr state;
    ros::Time received;
    std::uint64_t count = 0;
  };

  void onInit() override {
    ros::NodeHandle& nh = getNodeHandle();
    try {
      params_ = loadCommandMuxParams(getPrivateNodeHandle());
    } catch (const std::exception& e) {
      NODELET_FATAL("bad parameter for command mux '%s': %s", getName().c_str(), e.what());
      throw;
    }
    command_pub_ = nh.advertise<damn_msgs::Command>("damn/command", 10);
    twist_pub_ = nh.advertise<geometry_msgs::Twist>("cmd_vel", 10);
    const auto hints = ros::TransportHints().tcpNoDelay();
    turn_sub_ = nh.subscribe<damn_msgs::ArbiterState>("damn/" + params_.turn_space + "/state", 10,
        [this](const damn_msgs::ArbiterState::ConstPtr& m) { onState(m, &turn_); }, ros::VoidConstPtr(), hints);
    speed_sub_ = nh.subscribe<damn_msgs::ArbiterState>("damn/" + params_.speed_space + "/state", 10,
        [this](const damn_msgs::ArbiterState::ConstPtr& m) { onState(m, &speed_); }, ros::VoidConstPtr(), hints);
    estop_sub_ = nh.subscribe("damn/estop", 10, &CommandMuxNodelet::onEstop, this);
    updater_ = std::make_unique<diagnostic_updater::Updater>(nh, getPrivateNodeHandle(), getName());
    updater_->setHardwareID("damn_command_mux");
    updater_->add("command mux", this, &CommandMuxNodelet::diagnose);
    watchdog_ = nh.createTimer(ros::Duration(1.0 / params_.rate), &CommandMuxNodelet::onWatchdog, this);
    diag_timer_ = nh.createTimer(ros::Duration(1.0), [this](const ros::TimerEvent&) { updater_->update(); });
  }

  void onState(const damn_msgs::ArbiterState::ConstPtr& msg, Input* input) {
    std::lock_guard<std::mutex> lock(mutex_);
    input->state = msg;
    input->received = ros::Time::now();
    ++input->count;
    publish();
  }

  void onEstop(const std_msgs::Bool::ConstPtr& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (msg->data != estop_) NODELET_WARN("emergency stop %s", msg->data ? "ENGAGED: speed forced to 0" : "released");
    estop_ = msg->data;
    publish();
  }

  void onWatchdog(const ros::TimerEvent&) {
    std::lock_guard<std::mutex> lock(mutex_);
    const ros::Time now = ros::Time::now();
    // States arrive every arbiter cycle; only step in when one is missing.
    if (stale(turn_, now) || stale(speed_, now)) publish();
  }

  bool stale(const Input& in, const ros::Time& now) const {
    return !in.state || (now - in.received).toSec() > params_.state_timeout;
  }

  // Must hold mutex_. Why the vehicle stops, or "" to drive.
  std::string stopReason(const ros::Time& now) const {
    if (estop_) return "emergency stop";
    if (stale(turn_, now)) return "turn arbiter state missing or stale";
    if (stale(speed_, now)) return "speed arbiter state missing or stale";
    if (!turn_.state->valid) return "turn arbiter invalid: " + turn_.state->reason;
    if (!speed_.state->valid) return "speed arbiter invalid: " + speed_.state->reason;
    if (!std::isfinite(turn_.state->command) || !std::isfinite(speed_.state->command)) return "non-finite command";
    return "";
  }

  void publish() {
    const ros::Time now = ros::Time::now();
    const std::string why = stopReason(now);
    damn_msgs::Command cmd;
    cmd.header.stamp = now;
    cmd.header.frame_id = params_.frame_id;
    cmd.valid = why.empty();
    const bool turn_ok = turn_.state && !stale(turn_, now) && turn_.state->valid && std::isfinite(turn_.state->command);
    cmd.curvature = turn_ok ? turn_.state->command : 0.0;
    cmd.speed = cmd.valid ? speed_.state->command : 0.0;
    if (!cmd.valid) {
      ++stops_;
      last_stop_reason_ = why;
      NODELET_WARN_THROTTLE(2.0, "command mux stops the vehicle: %s", why.c_str());
    }
    geometry_msgs::Twist twist;
    twist.linear.x = cmd.speed;
    twist.angular.z = cmd.speed * cmd.curvature;
    command_pub_.publish(cmd);
    twist_pub_.publish(twist);
  }

  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat) {
    std::lock_guard<std::mutex> lock(mutex_);
    const std::string why = stopReason(ros::Time::now());
    if (why.empty()) stat.summary(diagnostic_msgs::DiagnosticStatus::OK, "driving");
    else stat.summary(diagnostic_msgs::DiagnosticStatus::WARN, "stopped: " + why);
    stat.add("estop", estop_);
    stat.add("turn states received", turn_.count);
    stat.add("speed states received", speed_.count);
    stat.add("stop commands published", stops_);
    stat.add("last stop reason", last_stop_reason_);
  }

  std::mutex mutex_;
  CommandMuxParams params_;
  Input turn_, speed_;
  bool estop_ = false;
  std::uint64_t stops_ = 0;
  std::string last_stop_reason_;
  ros::Publisher command_pub_, twist_pub_;
  ros::Subscriber turn_sub_, speed_sub_, estop_sub_;
  ros::Timer watchdog_, diag_timer_;
  std::unique_ptr<diagnostic_updater::Updater> updater_;
};

}  // namespace damn_arbiter

PLUGINLIB_EXPORT_CLASS(damn_arbiter::CommandMuxNodelet, nodelet::Nodelet)
