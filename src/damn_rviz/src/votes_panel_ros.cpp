#include "damn_rviz/votes_panel_ros.h"

#include "damn_rviz/histogram_geometry.h"

namespace damn_rviz {

std::string chartDataFromState(const damn_msgs::ArbiterState& s, VotesChartData* out) {
  const std::string error = validateState(s);
  if (!error.empty()) return error;
  VotesChartData& d = *out;
  d = VotesChartData();
  d.space = s.space;
  d.unit = unitOf(s.space);
  d.mode = s.mode;
  d.weight_set = s.weight_set;
  d.min = s.min;
  d.max = s.max;
  d.combined.assign(s.combined.begin(), s.combined.end());
  d.smoothed.assign(s.smoothed.begin(), s.smoothed.end());
  d.vetoed.reserve(s.vetoed.size());
  for (uint8_t v : s.vetoed) d.vetoed.push_back(v != 0);
  d.valid = s.valid;
  d.peak_index = s.peak_index;
  d.command = s.command;
  d.reason = s.reason;
  for (const damn_msgs::BehaviorState& b : s.behaviors) {
    ChartBehavior c;
    c.name = b.name;
    c.weight = b.weight;
    c.active = b.active;
    c.age = b.age;
    c.veto = b.veto;
    c.votes.assign(b.votes.begin(), b.votes.end());
    d.behaviors.push_back(std::move(c));
  }
  for (const damn_msgs::VoteAxis& a : s.axes)
    d.axes.push_back(ChartAxis{a.name, unitOf(a.name), a.min, a.max, a.count});
  d.commands.assign(s.commands.begin(), s.commands.end());
  return checkChartData(d);
}

damn_msgs::SetWeights::Request toServiceRequest(const WeightsRequest& r) {
  damn_msgs::SetWeights::Request req;
  req.behaviors = r.behaviors;
  req.weights = r.weights;
  req.name = r.name;
  return req;
}

}  // namespace damn_rviz
