#include "damn_arbiter/ros_params.h"

#include <xmlrpcpp/XmlRpcValue.h>

#include <cmath>
#include <set>
#include <stdexcept>

namespace damn_arbiter {

namespace {
[[noreturn]] void fail(const std::string& name, const std::string& why) {
  throw std::runtime_error("~" + name + ": " + why);
}

bool readNumber(const XmlRpc::XmlRpcValue& v, double* out) {
  if (v.getType() == XmlRpc::XmlRpcValue::TypeDouble) *out = static_cast<double>(const_cast<XmlRpc::XmlRpcValue&>(v));
  else if (v.getType() == XmlRpc::XmlRpcValue::TypeInt) *out = static_cast<int>(const_cast<XmlRpc::XmlRpcValue&>(v));
  else return false;
  return true;
}

void getDouble(const ros::NodeHandle& nh, const std::string& name, double* out) {
  XmlRpc::XmlRpcValue v;
  if (!nh.getParam(name, v)) return;
  if (!readNumber(v, out)) fail(name, "must be a number");
  if (!std::isfinite(*out)) fail(name, "must be finite");
}

void getInt(const ros::NodeHandle& nh, const std::string& name, int* out) {
  XmlRpc::XmlRpcValue v;
  if (!nh.getParam(name, v)) return;
  if (v.getType() != XmlRpc::XmlRpcValue::TypeInt) fail(name, "must be an integer");
  *out = static_cast<int>(v);
}

void getBool(const ros::NodeHandle& nh, const std::string& name, bool* out) {
  XmlRpc::XmlRpcValue v;
  if (!nh.getParam(name, v)) return;
  if (v.getType() != XmlRpc::XmlRpcValue::TypeBoolean) fail(name, "must be true or false");
  *out = static_cast<bool>(v);
}

void getString(const ros::NodeHandle& nh, const std::string& name, std::string* out) {
  XmlRpc::XmlRpcValue v;
  if (!nh.getParam(name, v)) return;
  if (v.getType() != XmlRpc::XmlRpcValue::TypeString) fail(name, "must be a string");
  *out = static_cast<std::string>(v);
}

// "~min: must be less than max" from ArbiterParams::check()'s "min: ...".
void checkOrFail(const std::string& err) {
  if (!err.empty()) throw std::runtime_error("~" + err);
}
}  // namespace

ArbiterParams loadArbiterParams(const ros::NodeHandle& pnh) {
  std::string space = "turn";
  getString(pnh, "space", &space);
  ArbiterParams p = ArbiterParams::defaultsFor(space);
  getDouble(pnh, "min", &p.min);
  getDouble(pnh, "max", &p.max);
  getInt(pnh, "count", &p.count);
  getDouble(pnh, "rate", &p.rate);
  getDouble(pnh, "smoothing_sigma", &p.smoothing_sigma);
  getDouble(pnh, "vote_timeout", &p.vote_timeout);
  getDouble(pnh, "fallback_command", &p.fallback_command);
  getBool(pnh, "cycle_on_vote", &p.cycle_on_vote);
  std::string mode = modeName(p.mode);
  getString(pnh, "mode", &mode);
  if (!parseMode(mode, &p.mode)) fail("mode", "'" + mode + "' is not one of damn, priority, average");

  XmlRpc::XmlRpcValue behaviors;
  if (!pnh.getParam("behaviors", behaviors)) fail("behaviors", "missing: list the behaviors allowed to vote");
  if (behaviors.getType() != XmlRpc::XmlRpcValue::TypeStruct)
    fail("behaviors", "must be a map of behavior name to {weight, veto, safety}");
  const std::set<std::string> known = {"weight", "veto", "safety"};
  for (auto& entry : behaviors) {
    const std::string base = "behaviors/" + entry.first;
    if (entry.second.getType() != XmlRpc::XmlRpcValue::TypeStruct) fail(base, "must be a map with a weight");
    BehaviorParams b;
    b.name = entry.first;
    for (auto& field : entry.second)
      if (!known.count(field.first)) fail(base + "/" + field.first, "unknown key (expected weight, veto, safety)");
    if (!entry.second.hasMember("weight")) fail(base + "/weight", "missing");
    getDouble(pnh, base + "/weight", &b.weight);
    getBool(pnh, base + "/veto", &b.veto);
    getBool(pnh, base + "/safety", &b.safety);
    p.behaviors.push_back(b);
  }
  checkOrFail(p.check());
  return p;
}

CommandMuxParams loadCommandMuxParams(const ros::NodeHandle& pnh) {
  CommandMuxParams p;
  getString(pnh, "turn_space", &p.turn_space);
  getString(pnh, "speed_space", &p.speed_space);
  getDouble(pnh, "state_timeout", &p.state_timeout);
  getDouble(pnh, "rate", &p.rate);
  getString(pnh, "frame_id", &p.frame_id);
  if (p.turn_space.empty() || p.speed_space.empty()) fail("turn_space", "space names must not be empty");
  if (p.state_timeout <= 0.0) fail("state_timeout", "must be > 0 s");
  if (p.rate <= 0.0 || p.rate > 1000.0) fail("rate", "must be in (0, 1000] Hz");
  return p;
}

}  // namespace damn_arbiter
