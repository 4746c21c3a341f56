#include "damn_arbiter/arbiter_params.h"

#include <cmath>
#include <set>

#include "damn_common/command_spaces.h"
#include "damn_common/drive_model.h"

namespace damn_arbiter {

ArbiterParams ArbiterParams::defaultsFor(const std::string& space) {
  ArbiterParams p;
  p.space = space;
  const damn_common::CommandSpace& s = space == "speed"   ? damn_common::kSpeedSpace
                                       : space == "steer" ? damn_common::kSteerSpace
                                                          : damn_common::kTurnSpace;
  p.min = s.min;
  p.max = s.max;
  p.count = s.count;
  if (space == "speed") p.smoothing_sigma = 0.1;
  return p;
}

AxisParams ArbiterParams::axisDefaults(const std::string& name) {
  const ArbiterParams d = defaultsFor(name);
  return {name, d.min, d.max, d.count, d.smoothing_sigma, d.fallback_command};
}

std::vector<AxisParams> ArbiterParams::effectiveAxes() const {
  if (!axes.empty()) return axes;
  return {AxisParams{space, min, max, count, smoothing_sigma, fallback_command}};
}

std::string ArbiterParams::check() const {
  const auto finite = [](double v) { return std::isfinite(v); };
  if (space.empty() || space.find_first_of("/ ") != std::string::npos)
    return "space: must be a non-empty name without '/' or spaces";
  if (!axes.empty()) {
    if (axes.size() < 2 || axes.size() > 4) return "axes: a coupled arbiter has 2 to 4 axes";
    std::set<std::string> names;
    double options = 1.0;
    for (const AxisParams& a : axes) {
      const std::string n = a.name + "/";
      if (a.name.empty() || a.name.find_first_of("/ ") != std::string::npos || a.name == space)
        return "axes: '" + a.name + "' must be a non-empty name without '/' or spaces, not the arbiter's space";
      if (!names.insert(a.name).second) return "axes: '" + a.name + "' listed twice";
      if (!finite(a.min) || !finite(a.max)) return n + "min/max: must be finite";
      if (!(a.min < a.max)) return n + "min: must be less than max";
      if (a.count < 2) return n + "count: must be at least 2";
      if (!finite(a.smoothing_sigma) || a.smoothing_sigma < 0.0) return n + "smoothing_sigma: must be finite and >= 0";
      if (!finite(a.fallback_command)) return n + "fallback_command: must be finite";
      options *= a.count;
    }
    if (options > max_options)
      return "axes: the grid has more options than max_options (" + std::to_string(max_options) + ")";
  }
  if (!finite(min) || !finite(max)) return "min/max: must be finite";
  if (!(min < max)) return "min: must be less than max";
  if (count < 2 || count > 100000) return "count: must be between 2 and 100000";
  if (!finite(rate) || rate <= 0.0 || rate > 1000.0) return "rate: must be in (0, 1000] Hz";
  if (!finite(smoothing_sigma) || smoothing_sigma < 0.0) return "smoothing_sigma: must be finite and >= 0";
  if (!finite(vote_timeout) || vote_timeout <= 0.0) return "vote_timeout: must be > 0 s";
  if (!finite(max_lifetime) || max_lifetime < 0.0) return "max_lifetime: must be finite and >= 0 s (0 = vote_timeout)";
  if (max_options < 2 || max_options > 100000) return "max_options: must be between 2 and 100000";
  if (!finite(fallback_command)) return "fallback_command: must be finite";
  if (!finite(min_cycle_interval) || min_cycle_interval < 0.0 || min_cycle_interval > 1.0)
    return "min_cycle_interval: must be in [0, 1] s";
  if (!finite(resubscribe_after) || resubscribe_after < 0.0 || resubscribe_after > 60.0)
    return "resubscribe_after: must be in [0, 60] s";
  return checkBehaviors(behaviors);
}

std::string checkBehaviors(const std::vector<BehaviorParams>& behaviors) {
  if (behaviors.empty()) return "behaviors: at least one behavior must be allowed to vote";
  std::set<std::string> names;
  for (const BehaviorParams& b : behaviors) {
    if (b.name.empty()) return "behaviors: a behavior has an empty name";
    if (!names.insert(b.name).second) return "behaviors/" + b.name + ": listed twice";
    if (!std::isfinite(b.weight) || b.weight < 0.0) return "behaviors/" + b.name + "/weight: must be finite and >= 0";
    for (const std::string& n : b.nodes)
      if (n.empty() || n[0] != '/')
        return "behaviors/" + b.name + "/node: '" + n + "' is not a resolved node name (e.g. /obstacle_avoidance)";
  }
  return "";
}

}  // namespace damn_arbiter
