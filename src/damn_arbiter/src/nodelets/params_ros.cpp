#include "damn_arbiter/params_ros.h"

#include <xmlrpcpp/XmlRpcValue.h>

#include <algorithm>
#include <utility>
#include <vector>

#include "damn_common/drive_model_ros.h"
#include "damn_common/params.h"

namespace damn_arbiter {

using damn_common::checkOrFail;
using damn_common::failParam;
using damn_common::readParam;
using damn_common::readStringList;

namespace {
// ~behaviors/<name>/{<keys>}: the behaviors allowed to vote, each with a weight; a key not
// in `keys` (a misspelt one, or safety on an arbiter without safety behaviors) fails by name.
std::vector<BehaviorParams> loadBehaviorTable(const ros::NodeHandle& pnh, const std::vector<std::string>& keys) {
  std::string expected;
  for (const std::string& k : keys) expected += (expected.empty() ? "" : ", ") + k;
  XmlRpc::XmlRpcValue behaviors;
  if (!pnh.getParam("behaviors", behaviors)) failParam("behaviors", "missing: list the behaviors allowed to vote");
  if (behaviors.getType() != XmlRpc::XmlRpcValue::TypeStruct)
    failParam("behaviors", "must be a map of behavior name to {" + expected + "}");
  std::vector<BehaviorParams> out;
  for (auto& entry : behaviors) {
    const std::string base = "behaviors/" + entry.first;
    if (entry.second.getType() != XmlRpc::XmlRpcValue::TypeStruct) failParam(base, "must be a map with a weight");
    for (auto& field : entry.second)
      if (std::find(keys.begin(), keys.end(), field.first) == keys.end())
        failParam(base + "/" + field.first, "unknown key (expected " + expected + ")");
    if (!entry.second.hasMember("weight")) failParam(base + "/weight", "missing");
    BehaviorParams b;
    b.name = entry.first;
    readParam(pnh, base + "/weight", &b.weight);
    const std::pair<const char*, bool*> flags[] = {{"veto", &b.veto}, {"safety", &b.safety}, {"required", &b.required}};
    for (const auto& flag : flags)
      if (std::find(keys.begin(), keys.end(), flag.first) != keys.end())
        readParam(pnh, base + "/" + flag.first, flag.second);
    // node: one resolved node name or a list of them (every arbiter's table has it).
    const std::string node_key = base + "/node";
    if (!entry.second.hasMember("node")) {
      damn_common::markParamRead(pnh, node_key);
    } else if (entry.second["node"].getType() == XmlRpc::XmlRpcValue::TypeString) {
      std::string node;
      readParam(pnh, node_key, &node);
      b.nodes = {node};
    } else {
      readStringList(pnh, node_key, &b.nodes);
    }
    out.push_back(b);
  }
  return out;
}
}  // namespace

ArbiterParams loadArbiterParams(const ros::NodeHandle& pnh) {
  std::string space = "turn";
  readParam(pnh, "space", &space);
  ArbiterParams p = ArbiterParams::defaultsFor(space);
  // ~axes: a coupled arbiter, each axis under ~<name>/ (a 1-D arbiter's ~min, ... are then unknown).
  std::vector<std::string> axes;
  if (pnh.hasParam("axes"))
    readStringList(pnh, "axes", &axes);
  else
    damn_common::markParamRead(pnh, "axes");
  for (const std::string& name : axes) {
    AxisParams a = ArbiterParams::axisDefaults(name);
    readParam(pnh, name + "/min", &a.min);
    readParam(pnh, name + "/max", &a.max);
    readParam(pnh, name + "/count", &a.count);
    readParam(pnh, name + "/smoothing_sigma", &a.smoothing_sigma);
    readParam(pnh, name + "/fallback_command", &a.fallback_command);
    p.axes.push_back(a);
  }
  if (axes.empty()) {
    readParam(pnh, "min", &p.min);
    readParam(pnh, "max", &p.max);
    readParam(pnh, "count", &p.count);
    readParam(pnh, "smoothing_sigma", &p.smoothing_sigma);
    readParam(pnh, "fallback_command", &p.fallback_command);
  }
  readParam(pnh, "rate", &p.rate);
  readParam(pnh, "vote_timeout", &p.vote_timeout);
  readParam(pnh, "cycle_on_vote", &p.cycle_on_vote);
  readParam(pnh, "min_cycle_interval", &p.min_cycle_interval);
  readParam(pnh, "resubscribe_after", &p.resubscribe_after);
  std::string mode = modeName(p.mode);
  readParam(pnh, "mode", &mode);
  if (!parseMode(mode, &p.mode)) failParam("mode", "'" + mode + "' is not one of damn, priority, average");

  readParam(pnh, "max_lifetime", &p.max_lifetime);
  readParam(pnh, "max_options", &p.max_options);
  p.behaviors = loadBehaviorTable(pnh, {"weight", "veto", "safety", "required", "node"});
  checkOrFail(p.check());
  // dynamic_reconfigure keeps its values on the server: a reloaded (respawned) arbiter finds
  // ~smoothing_sigma_2, and a coupled one ~smoothing_sigma too (its sigmas start from
  // ~<axis>/smoothing_sigma).
  std::vector<std::string> reconfigure_copies{"smoothing_sigma_2"};
  if (!axes.empty()) reconfigure_copies.push_back("smoothing_sigma");
  damn_common::rejectUnreadParams(pnh, reconfigure_copies);
  return p;
}

CommandMuxParams loadCommandMuxParams(const ros::NodeHandle& pnh) {
  CommandMuxParams p;
  readParam(pnh, "turn_space", &p.turn_space);
  readParam(pnh, "speed_space", &p.speed_space);
  readParam(pnh, "coupled_space", &p.coupled_space);
  readParam(pnh, "state_timeout", &p.state_timeout);
  readParam(pnh, "rate", &p.rate);
  readParam(pnh, "frame_id", &p.frame_id);
  p.drive = damn_common::readDriveModel(pnh);
  readParam(pnh, "max_yaw_rate", &p.max_yaw_rate);
  checkOrFail(p.check());
  damn_common::rejectUnreadParams(pnh);
  return p;
}

FieldOfRegardParams loadFieldOfRegardParams(const ros::NodeHandle& pnh) {
  FieldOfRegardParams p;
  readParam(pnh, "pan_min", &p.pan_min);
  readParam(pnh, "pan_max", &p.pan_max);
  readParam(pnh, "pan_count", &p.pan_count);
  readParam(pnh, "tilt_min", &p.tilt_min);
  readParam(pnh, "tilt_max", &p.tilt_max);
  readParam(pnh, "tilt_count", &p.tilt_count);
  readParam(pnh, "mount_x", &p.camera.mount_x);
  readParam(pnh, "mount_y", &p.camera.mount_y);
  readParam(pnh, "mount_height", &p.camera.mount_height);
  readParam(pnh, "h_fov", &p.camera.h_fov);
  readParam(pnh, "v_fov", &p.camera.v_fov);
  readParam(pnh, "max_range", &p.camera.max_range);
  readParam(pnh, "map_resolution", &p.map_resolution);
  readParam(pnh, "map_size", &p.map_size);
  readParam(pnh, "sample_spacing", &p.sample_spacing);
  readParam(pnh, "vote_decay", &p.vote_decay);
  readParam(pnh, "max_vote_age", &p.max_vote_age);
  readParam(pnh, "vote_timeout", &p.vote_timeout);
  readParam(pnh, "smoothing_sigma_pan", &p.smoothing_sigma_pan);
  readParam(pnh, "smoothing_sigma_tilt", &p.smoothing_sigma_tilt);
  readParam(pnh, "rate", &p.rate);
  readParam(pnh, "fallback_pan", &p.fallback_pan);
  readParam(pnh, "fallback_tilt", &p.fallback_tilt);
  readParam(pnh, "odom_frame", &p.odom_frame);
  readParam(pnh, "base_frame", &p.base_frame);
  readParam(pnh, "pan_joint", &p.pan_joint);
  readParam(pnh, "tilt_joint", &p.tilt_joint);

  readParam(pnh, "max_lifetime", &p.max_lifetime);
  readParam(pnh, "max_options", &p.max_options);
  p.behaviors = loadBehaviorTable(pnh, {"weight", "veto", "node"});
  checkOrFail(p.check());
  damn_common::rejectUnreadParams(pnh);
  return p;
}

}  // namespace damn_arbiter
