#include "damn_arbiter/arbiter_core.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "damn_arbiter/resample.h"

namespace damn_arbiter {

namespace {
const ArbiterParams& checked(const ArbiterParams& p) {
  const std::string err = p.check();
  if (!err.empty()) throw std::invalid_argument(err);
  return p;
}

CommandSpace spaceOf(const std::vector<AxisParams>& axes) {
  std::vector<Axis> a;
  for (const AxisParams& x : axes) a.push_back(Axis{x.min, x.max, x.count});
  return CommandSpace(a);
}

std::vector<double> sigmasOf(const std::vector<AxisParams>& axes) {
  std::vector<double> s;
  for (const AxisParams& x : axes) s.push_back(x.smoothing_sigma);
  return s;
}
}  // namespace

ArbiterCore::ArbiterCore(const ArbiterParams& params)
    : params_(checked(params)),
      axes_(params_.effectiveAxes()),
      space_(spaceOf(axes_)),
      fusion_(space_, sigmasOf(axes_)) {
  const std::size_t parts = coupled() ? 1 + axes_.size() : 1;
  for (const BehaviorParams& b : params_.behaviors) {
    BehaviorStatus s;
    s.params = b;
    s.parts.resize(parts);
    s.votes.assign(space_.size(), 0.0f);
    table_.add(s);
  }
  // Before any command, ties go towards 0 (straight ahead / standing still) where possible.
  for (const AxisParams& a : axes_) {
    previous_.push_back(std::min(std::max(0.0, a.min), a.max));
    result_.commands.push_back(a.fallback_command);
  }
  result_.command = result_.commands[0];
}

RejectReason ArbiterCore::partOf(const Ballot& ballot, std::size_t* part) const {
  if (!ballot.axes.empty()) {  // a VoteGrid: on a coupled arbiter's axes, in its order
    if (!coupled() || ballot.axis_names.size() != axes_.size()) return RejectReason::kWrongAxes;
    for (std::size_t d = 0; d < axes_.size(); ++d)
      if (ballot.axis_names[d] != axes_[d].name) return RejectReason::kWrongAxes;
    *part = 0;
    return RejectReason::kNone;
  }
  if (!coupled()) {
    if (!ballot.axis.empty() && ballot.axis != params_.space) return RejectReason::kWrongAxes;
    *part = 0;
    return RejectReason::kNone;
  }
  for (std::size_t d = 0; d < axes_.size(); ++d)
    if (ballot.axis == axes_[d].name) {
      *part = 1 + d;
      return RejectReason::kNone;
    }
  return RejectReason::kWrongAxes;
}

RejectReason ArbiterCore::submit(const Ballot& ballot, double now) {
  BehaviorStatus* b = table_.find(ballot.behavior);
  if (!b) return RejectReason::kUnknownBehavior;
  if (table_.checkSender(b, ballot.sender) != RejectReason::kNone) return RejectReason::kWrongSender;
  RejectReason r = checkBallot(ballot);
  std::size_t part = 0;
  if (r == RejectReason::kNone) r = partOf(ballot, &part);
  if (r == RejectReason::kNone && ballot.lifetime > maxLifetime()) r = RejectReason::kLifetimeTooLong;
  if (r == RejectReason::kNone && ballot.stamp - now > params_.vote_timeout) r = RejectReason::kFutureStamp;
  if (r != RejectReason::kNone) return table_.reject(b, r);
  table_.accepted(b, ballot.sender);
  VotePart& p = b->parts[part];
  const int n = static_cast<int>(ballot.votes.size());
  if (!ballot.axes.empty()) {
    resample(CommandSpace(ballot.axes), ballot.votes, space_, &p.votes);
  } else if (part == 0) {
    resample(CommandSpace::line(ballot.min, ballot.max, n), ballot.votes, space_, &p.votes);
  } else {
    const std::size_t d = part - 1;
    resample(CommandSpace::line(ballot.min, ballot.max, n), ballot.votes, CommandSpace({space_.axis(d)}), &line_);
    broadcast(space_, d, line_, &p.votes);
  }
  p.has_votes = true;
  p.stamp = ballot.stamp;
  p.lifetime = ballot.lifetime > 0.0 ? ballot.lifetime : 0.0;
  b->stamp = b->has_votes ? std::max(b->stamp, ballot.stamp) : ballot.stamp;
  b->has_votes = true;
  ++b->accepted;
  if (!b->active) {  // shown as its newest votes until a cycle casts them
    b->votes = p.votes;
    b->cast_parts = 0;
  }
  if (b->last_receipt >= 0.0 && now > b->last_receipt) {
    const double inst = 1.0 / (now - b->last_receipt);
    b->rate_hz = b->rate_hz > 0.0 ? (1.0 - kRateSmoothing) * b->rate_hz + kRateSmoothing * inst : inst;
  }
  b->last_receipt = now;
  return RejectReason::kNone;
}

const std::vector<float>* ArbiterCore::castVotes(BehaviorStatus* b, double now) {
  fresh_.clear();
  std::uint32_t parts = 0;
  for (std::size_t k = 0; k < b->parts.size(); ++k) {
    const VotePart& p = b->parts[k];
    const double lifetime = p.lifetime > 0.0 ? p.lifetime : params_.vote_timeout;
    if (!p.has_votes || now - p.stamp > lifetime) continue;
    fresh_.push_back(&p);
    parts |= 1u << k;
  }
  if (fresh_.empty()) return nullptr;
  if (parts == b->cast_parts && b->accepted == b->cast_accepted) return &b->votes;  // nothing new
  b->cast_parts = parts;
  b->cast_accepted = b->accepted;
  if (fresh_.size() == 1) {
    b->votes = fresh_[0]->votes;
    return &b->votes;
  }
  // A veto behavior's -1 on one axis stays a veto whatever it votes on the other.
  const float n = static_cast<float>(fresh_.size());
  const bool veto_behavior = b->params.veto;
  for (std::size_t i = 0; i < b->votes.size(); ++i) {
    float sum = 0.0f;
    bool veto = false;
    for (const VotePart* p : fresh_) {
      sum += p->votes[i];
      veto = veto || p->votes[i] <= kVetoThreshold;
    }
    b->votes[i] = veto && veto_behavior ? -1.0f : sum / n;
  }
  return &b->votes;
}

const ArbitrationResult& ArbiterCore::arbitrate(double now) {
  inputs_.clear();
  bool any_safety = false, safety_fresh = false;
  const BehaviorStatus* missing = nullptr;  // the first required behavior without fresh votes
  for (BehaviorStatus& b : table_.rows()) {
    b.age = b.has_votes ? now - b.stamp : -1.0;
    const std::vector<float>* votes = castVotes(&b, now);
    b.active = votes != nullptr;
    any_safety |= b.params.safety;
    if (!b.active && b.params.required && !missing) missing = &b;
    if (!b.active) continue;
    safety_fresh |= b.params.safety;
    inputs_.push_back(Contribution{votes, b.params.weight, b.params.veto});
  }
  result_.stamp = now;
  fusion_.fuse(inputs_, params_.mode, previous_, &result_.fusion);
  FusionResult& f = result_.fusion;
  if (f.valid && any_safety && !safety_fresh) {
    f.valid = false;
    f.reason = "no safety behavior has fresh votes";
    f.peak_index = -1;
  }
  if (f.valid && missing) {
    f.valid = false;
    f.reason = "required behavior '" + missing->params.name + "' has no fresh votes";
    f.peak_index = -1;
  }
  if (f.valid) {
    result_.commands = f.command;
    previous_ = f.command;
  } else {
    for (std::size_t d = 0; d < axes_.size(); ++d) result_.commands[d] = axes_[d].fallback_command;
  }
  result_.command = result_.commands[0];
  return result_;
}

bool ArbiterCore::setWeights(const std::vector<std::string>& names, const std::vector<double>& weights,
                             const std::string& set_name, std::string* message) {
  if (!table_.setWeights(names, weights, message)) return false;
  weight_set_ = set_name;
  return true;
}

std::vector<double> ArbiterCore::smoothingSigmas() const { return sigmasOf(axes_); }

void ArbiterCore::setSmoothingSigma(double sigma) {
  std::vector<double> sigmas = smoothingSigmas();
  sigmas[0] = sigma;
  setSmoothingSigmas(sigmas);
}

void ArbiterCore::setSmoothingSigmas(const std::vector<double>& sigmas) {
  fusion_ = Fusion(space_, sigmas);  // throws before anything changes
  for (std::size_t d = 0; d < axes_.size(); ++d) axes_[d].smoothing_sigma = sigmas[d];
  if (coupled())
    for (std::size_t d = 0; d < axes_.size(); ++d) params_.axes[d].smoothing_sigma = sigmas[d];
  else
    params_.smoothing_sigma = sigmas[0];
}

void ArbiterCore::setVoteTimeout(double timeout) {
  if (!std::isfinite(timeout) || timeout <= 0.0) throw std::invalid_argument("vote_timeout: must be > 0 s");
  params_.vote_timeout = timeout;
}

}  // namespace damn_arbiter
