// damn_arbiter/CommandMux: joins the turn and speed arbiters' states into one vehicle
// command (damn_msgs/Command and geometry_msgs/Twist), or takes both from one coupled
// arbiter's state (~coupled_space). It is the last line of defence: its
// stop rule (core: command_gate.h) turns an invalid or stale state, an emergency stop, or a
// non-finite value into speed 0. Callbacks run on the single-threaded node handle.
#include <damn_msgs/ArbiterState.h>
#include <damn_msgs/Command.h>
#include <geometry_msgs/Twist.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <std_msgs/Bool.h>
#include <pluginlib/class_list_macros.hpp>

#include <algorithm>
#include <map>
#include <string>

#include "damn_arbiter/command_gate.h"
#include "damn_arbiter/params_ros.h"
#include "damn_common/nodelet_diagnostics.h"

namespace damn_arbiter {

class CommandMuxNodelet : public nodelet::Nodelet {
 private:
  struct Input {
    damn_msgs::ArbiterState::ConstPtr state;
    ros::Time received;
    std::uint64_t count = 0;
    // The newest votes_stamp of each behavior whose votes ran a cycle: a state holds every
    // behavior's last votes, so it answers them all, whichever vote ran it.
    std::map<std::string, ros::Time> answered;
    std::string axis;  // a coupled state's axis this input reads; "" = a 1-D state's command

    ArbiterOutput output(const ros::Time& now) const {
      ArbiterOutput o;
      o.received = static_cast<bool>(state);
      if (!state) return o;
      o.age = (now - received).toSec();
      o.valid = state->valid;
      o.command = state->command;
      o.reason = state->reason;
      if (axis.empty()) return o;
      for (std::size_t d = 0; d < state->axes.size(); ++d)
        if (state->axes[d].name == axis && d < state->commands.size()) {
          o.command = state->commands[d];
          return o;
        }
      o.valid = false;
      o.reason = "the coupled state has no command on axis '" + axis + "'";
      return o;
    }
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
    if (!params_.coupled_space.empty()) {
      turn_.axis = params_.turn_space;
      speed_.axis = params_.speed_space;
      turn_sub_ = nh.subscribe<damn_msgs::ArbiterState>(
          "damn/" + params_.coupled_space + "/state", 10,
          [this](const damn_msgs::ArbiterState::ConstPtr& m) { onCoupledState(m); }, ros::VoidConstPtr(), hints);
    } else {
      subscribeStates(nh, hints);
    }
    estop_sub_ = nh.subscribe("damn/estop", 10, &CommandMuxNodelet::onEstop, this);
    diagnostics_.start(nh, getPrivateNodeHandle(), getName(), "damn_command_mux", "command mux",
                       [this](diagnostic_updater::DiagnosticStatusWrapper& stat) { diagnose(stat); });
    watchdog_ = nh.createTimer(ros::Duration(1.0 / params_.rate), &CommandMuxNodelet::onWatchdog, this);
  }

  void subscribeStates(ros::NodeHandle& nh, const ros::TransportHints& hints) {
    turn_sub_ = nh.subscribe<damn_msgs::ArbiterState>(
        "damn/" + params_.turn_space + "/state", 10,
        [this](const damn_msgs::ArbiterState::ConstPtr& m) { onState(m, &turn_); }, ros::VoidConstPtr(), hints);
    speed_sub_ = nh.subscribe<damn_msgs::ArbiterState>(
        "damn/" + params_.speed_space + "/state", 10,
        [this](const damn_msgs::ArbiterState::ConstPtr& m) { onState(m, &speed_); }, ros::VoidConstPtr(), hints);
  }

  // One decision for both: the same state is the turn and the speed input.
  void onCoupledState(const damn_msgs::ArbiterState::ConstPtr& msg) {
    record(msg, &turn_);
    record(msg, &speed_);
    publish();
  }

  void onState(const damn_msgs::ArbiterState::ConstPtr& msg, Input* input) {
    record(msg, input);
    publish();
  }

  void record(const damn_msgs::ArbiterState::ConstPtr& msg, Input* input) {
    input->state = msg;
    input->received = ros::Time::now();
    ++input->count;
    if (!msg->votes_behavior.empty()) {
      ros::Time& t = input->answered[msg->votes_behavior];  // configured behaviors only: bounded
      t = std::max(t, msg->votes_stamp);
      last_trigger_ = msg->votes_behavior;
    }
  }

  void onEstop(const std_msgs::Bool::ConstPtr& msg) {
    if (msg->data != estop_) NODELET_WARN("emergency stop %s", msg->data ? "ENGAGED: speed forced to 0" : "released");
    estop_ = msg->data;
    publish();
  }

  void onWatchdog(const ros::TimerEvent&) {
    const ros::Time now = ros::Time::now();
    // States arrive every arbiter cycle; only step in when one is missing.
    if (stale(turn_.output(now), params_.state_timeout) || stale(speed_.output(now), params_.state_timeout)) publish();
  }

  GatedCommand gate(const ros::Time& now) const {
    return gateCommand(turn_.output(now), speed_.output(now), estop_, params_.state_timeout);
  }

  void publish() {
    const ros::Time now = ros::Time::now();
    const GatedCommand g = gate(now);
    damn_msgs::Command cmd;
    cmd.header.stamp = now;
    cmd.header.frame_id = params_.frame_id;
    cmd.valid = g.valid;
    const MotionCommand m = toMotion(g, params_.drive, params_.max_yaw_rate);
    cmd.curvature = m.curvature;
    cmd.speed = m.speed;
    cmd.yaw_rate = m.yaw_rate;
    traceVotes(&cmd);
    if (!g.valid) {
      ++stops_;
      last_stop_reason_ = g.stop_reason;
      NODELET_WARN_THROTTLE(2.0, "command mux stops the vehicle: %s", g.stop_reason.c_str());
    }
    geometry_msgs::Twist twist;
    twist.linear.x = cmd.speed;
    twist.angular.z = cmd.yaw_rate;
    command_pub_.publish(cmd);
    twist_pub_.publish(twist);
  }

  // The newest votes of the behavior that last ran a cycle that both states answer (e.g.
  // obstacle avoidance's on one cloud): what a latency benchmark matches a command against.
  void traceVotes(damn_msgs::Command* cmd) const {
    const auto t = turn_.answered.find(last_trigger_), s = speed_.answered.find(last_trigger_);
    if (t == turn_.answered.end() || s == speed_.answered.end()) return;
    cmd->votes_behavior = last_trigger_;
    cmd->votes_stamp = std::min(t->second, s->second);
  }

  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat) {
    const std::string why = gate(ros::Time::now()).stop_reason;
    if (why.empty())
      stat.summary(diagnostic_msgs::DiagnosticStatus::OK, "driving");
    else
      stat.summary(diagnostic_msgs::DiagnosticStatus::WARN, "stopped: " + why);
    stat.add("estop", estop_);
    stat.add("turn states received", turn_.count);
    stat.add("speed states received", speed_.count);
    stat.add("stop commands published", stops_);
    stat.add("last stop reason", last_stop_reason_);
  }

  CommandMuxParams params_;
  Input turn_, speed_;
  bool estop_ = false;
  std::string last_trigger_;  // votes_behavior of the last state run by a vote
  std::uint64_t stops_ = 0;
  std::string last_stop_reason_;
  ros::Publisher command_pub_, twist_pub_;
  ros::Subscriber turn_sub_, speed_sub_, estop_sub_;
  ros::Timer watchdog_;
  damn_common::NodeletDiagnostics diagnostics_;
};

}  // namespace damn_arbiter

PLUGINLIB_EXPORT_CLASS(damn_arbiter::CommandMuxNodelet, nodelet::Nodelet)
