#include "damn_arbiter/conversions.h"

#include <algorithm>
#include <cmath>

namespace damn_arbiter {

Ballot toBallot(const damn_msgs::VoteArray& msg) {
  Ballot b;
  b.behavior = msg.behavior;
  b.stamp = msg.header.stamp.toSec();
  b.lifetime = msg.lifetime.toSec();
  b.min = msg.min;
  b.max = msg.max;
  b.votes = msg.votes;
  return b;
}

Ballot toBallot(const damn_msgs::VoteGrid& msg) {
  Ballot b;
  b.behavior = msg.behavior;
  b.stamp = msg.header.stamp.toSec();
  b.lifetime = msg.lifetime.toSec();
  for (const damn_msgs::VoteAxis& a : msg.axes) {
    b.axis_names.push_back(a.name);
    b.axes.push_back(Axis{a.min, a.max, static_cast<int>(std::min<std::uint32_t>(a.count, kMaxVotes))});
  }
  if (b.axes.empty()) b.axis_names.push_back("");  // a grid without axes: refused as wrong_axes, not as a VoteArray
  b.votes = msg.votes;
  return b;
}

damn_msgs::BehaviorState toMsg(const BehaviorRecord& b, const std::vector<float>& votes, std::uint64_t rejected) {
  damn_msgs::BehaviorState out;
  out.name = b.params.name;
  out.weight = static_cast<float>(b.params.weight);
  out.active = b.active;
  out.age = b.age;
  out.votes = votes;
  out.rejected = static_cast<uint32_t>(rejected);
  out.veto = b.params.veto;
  return out;
}

void toMsg(const ArbiterCore& core, const ros::Time& stamp, damn_msgs::ArbiterState* out) {
  damn_msgs::ArbiterState& s = *out;
  const ArbiterParams& p = core.params();
  const ArbitrationResult& r = core.last();
  s.header.stamp = stamp;
  s.space = p.space;
  s.mode = modeName(p.mode);
  s.weight_set = core.weightSet();
  const std::vector<AxisParams>& axes = core.axes();
  s.min = static_cast<float>(axes[0].min);
  s.max = static_cast<float>(axes[0].max);
  s.smoothing_sigma = axes[0].smoothing_sigma;
  s.vote_timeout = p.vote_timeout;
  s.axes.clear();
  s.axis_sigmas.clear();
  s.commands.clear();
  bool finite = true;
  for (const double c : r.commands) finite = finite && std::isfinite(c);
  s.combined.assign(r.fusion.combined.begin(), r.fusion.combined.end());
  s.smoothed.assign(r.fusion.smoothed.begin(), r.fusion.smoothed.end());
  s.vetoed.assign(r.fusion.vetoed.begin(), r.fusion.vetoed.end());
  s.valid = r.fusion.valid && finite;
  s.command = s.valid ? r.command : axes[0].fallback_command;
  if (core.coupled())
    for (std::size_t d = 0; d < axes.size(); ++d) {
      damn_msgs::VoteAxis a;
      a.name = axes[d].name;
      a.min = static_cast<float>(axes[d].min);
      a.max = static_cast<float>(axes[d].max);
      a.count = static_cast<std::uint32_t>(axes[d].count);
      s.axes.push_back(a);
      s.axis_sigmas.push_back(axes[d].smoothing_sigma);
      s.commands.push_back(s.valid ? r.commands[d] : axes[d].fallback_command);
    }
  s.peak_index = s.valid ? static_cast<int32_t>(r.fusion.peak_index) : -1;
  s.reason = s.valid ? "" : (r.fusion.reason.empty() ? "command not finite" : r.fusion.reason);
  s.behaviors.clear();
  for (const BehaviorStatus& b : core.behaviors()) {
    s.behaviors.push_back(toMsg(b, b.votes, b.rejectedTotal()));
    s.behaviors.back().accepted = static_cast<uint32_t>(b.accepted);
  }
}

geometry_msgs::Point32 toPoint32(const Point2& p) {
  geometry_msgs::Point32 q;
  q.x = static_cast<float>(p.x);
  q.y = static_cast<float>(p.y);
  q.z = 0.0f;
  return q;
}

RejectReason toGroundBallot(const damn_msgs::GroundVotes& msg, GroundBallot* out) {
  GroundBallot& g = *out;
  g.behavior = msg.behavior;
  g.stamp = msg.header.stamp.toSec();
  g.clear = msg.clear;
  g.polygons.clear();
  for (const damn_msgs::GroundPolygon& poly : msg.polygons) {
    GroundPolygonVote v;
    v.vote = poly.vote;
    for (const auto& q : poly.polygon.points) v.polygon.push_back({q.x, q.y});
    g.polygons.push_back(std::move(v));
  }
  if (msg.patch_width == 0 && msg.patch_height == 0 && msg.patch_votes.empty()) return RejectReason::kNone;
  return patchToPolygons(msg.patch_origin.x, msg.patch_origin.y, msg.patch_resolution, msg.patch_width,
                         msg.patch_height, msg.patch_votes, &g.polygons);
}

PanTiltBallot toPanTiltBallot(const damn_msgs::PanTiltVotes& msg) {
  PanTiltBallot d;
  d.behavior = msg.behavior;
  d.stamp = msg.header.stamp.toSec();
  d.lifetime = msg.lifetime.toSec();
  // Counts are clamped before the int conversion; the core rejects a grid that does not
  // match the votes.
  d.pan = Axis{msg.pan_min, msg.pan_max, static_cast<int>(std::min<std::uint32_t>(msg.pan_count, kMaxVotes))};
  d.tilt = Axis{msg.tilt_min, msg.tilt_max, static_cast<int>(std::min<std::uint32_t>(msg.tilt_count, kMaxVotes))};
  d.votes = msg.votes;
  return d;
}

}  // namespace damn_arbiter
