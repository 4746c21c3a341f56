#pragma once
// Reading the nodelets' parameters from the ROS parameter server, in one place. Every
// function throws std::runtime_error("~<name>: <reason>") for a missing-but-required,
// wrongly typed or invalid parameter, so that a bad file fails at start-up by name.
#include <ros/node_handle.h>

#include <string>

#include "damn_arbiter/arbiter_params.h"
#include "damn_arbiter/field_of_regard_params.h"

namespace damn_arbiter {

// Typed reads of one optional parameter: leave *out alone if it is not set, throw
// std::runtime_error("~<name>: must be ...") if it has the wrong type (a YAML int is
// accepted for a double) or is not finite. Shared by every DAMN nodelet.
void readParam(const ros::NodeHandle& nh, const std::string& name, double* out);
void readParam(const ros::NodeHandle& nh, const std::string& name, int* out);
void readParam(const ros::NodeHandle& nh, const std::string& name, bool* out);
void readParam(const ros::NodeHandle& nh, const std::string& name, std::string* out);
// Throws std::runtime_error("~<name>: <why>").
[[noreturn]] void failParam(const std::string& name, const std::string& why);

// ~space, ~min, ~max, ~count, ~rate, ~smoothing_sigma, ~vote_timeout, ~mode,
// ~fallback_command, ~cycle_on_vote, ~behaviors/<name>/{weight, veto, safety, required}.
ArbiterParams loadArbiterParams(const ros::NodeHandle& pnh);

struct CommandMuxParams {
  std::string turn_space = "turn";    // reads damn/<turn_space>/state
  std::string speed_space = "speed";  // reads damn/<speed_space>/state
  double state_timeout = 0.5;         // s since the last state of an arbiter before it is stale
  double rate = 10.0;                 // Hz, watchdog: publish a stop when a state is missing
  std::string frame_id = "base_link"; // header.frame_id of damn/command
};
CommandMuxParams loadCommandMuxParams(const ros::NodeHandle& pnh);

// The field-of-regard arbiter: every FieldOfRegardParams field under its own name (~pan_min,
// ~h_fov, ~mount_height, ~map_size, ...), ~behaviors/<name>/{weight, veto}.
FieldOfRegardParams loadFieldOfRegardParams(const ros::NodeHandle& pnh);

}  // namespace damn_arbiter
