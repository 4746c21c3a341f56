#pragma once
// A DAMN arbiter without ROS: it keeps each configured behavior's last good votes
// (resampled to the arbiter's grid when they arrive), decides which are fresh, and runs
// Fusion on them. The nodelet (arbiter_nodelet.cpp) only converts messages and times cycles.
// A coupled arbiter (ArbiterParams::axes, e.g. turn x speed) fuses on the grid of its axes:
// a behavior votes on it with a VoteGrid, or with VoteArrays on single axes, each the same
// for every option of the other axes. A behavior that sends several of these votes, in a
// cycle, the mean of its fresh ones; a veto behavior -1 where any of them is -1 (so that a
// veto stays one).
//
// Not thread-safe: the caller serializes submit(), arbitrate() and the setters.
#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "damn_arbiter/arbiter_params.h"
#include "damn_arbiter/behavior_table.h"
#include "damn_arbiter/command_space.h"
#include "damn_arbiter/fusion.h"
#include "damn_arbiter/vote_validation.h"

namespace damn_arbiter {

// One kind of votes of a behavior: on the whole grid, or (coupled arbiter) on one axis.
struct VotePart {
  bool has_votes = false;
  double stamp = 0.0;        // s, stamp of the last accepted votes
  double lifetime = 0.0;     // s, their own lifetime; 0 = the arbiter's vote_timeout
  std::vector<float> votes;  // on the arbiter's grid (one axis' votes broadcast across the others)
};

struct BehaviorStatus : BehaviorRecord {
  // parts[0]: its votes on the whole grid (a VoteArray on a 1-D arbiter, a VoteGrid on a
  // coupled one); parts[1 + d]: a coupled arbiter's, its VoteArray on axis d.
  std::vector<VotePart> parts;
  bool has_votes = false;  // any part has votes
  double stamp = 0.0;      // s, stamp of its newest accepted votes
  // What it voted, on the arbiter's grid: in the last cycle it was fresh (its one fresh part,
  // or their mean), else its newest accepted votes.
  std::vector<float> votes;
  std::uint64_t accepted = 0;
  // What `votes` was cast from: the fresh parts (bit k = parts[k]) and `accepted` then; a cycle
  // with the same ones skips the copy.
  std::uint32_t cast_parts = 0;
  std::uint64_t cast_accepted = 0;
  double rate_hz = 0.0;  // smoothed rate of accepted messages
  double last_receipt = -1.0;
};

struct ArbitrationResult {
  double stamp = 0.0;
  FusionResult fusion;
  double command = 0.0;          // commands[0]
  std::vector<double> commands;  // one per axis; the fallback commands if not valid
};

class ArbiterCore {
 public:
  // Throws std::invalid_argument with ArbiterParams::check()'s message if params are bad.
  explicit ArbiterCore(const ArbiterParams& params);

  // Validates and stores a ballot received at `now` (s). Returns why it was rejected, or kNone.
  RejectReason submit(const Ballot& ballot, double now);
  // One arbitration cycle at time `now` (s).
  const ArbitrationResult& arbitrate(double now);

  // All-or-nothing weight change; false and *message says why if a name is unknown or a
  // weight is negative / not finite.
  bool setWeights(const std::vector<std::string>& names, const std::vector<double>& weights,
                  const std::string& set_name, std::string* message);
  // Run-time changes (dynamic_reconfigure). Throws std::invalid_argument on bad values.
  void setSmoothingSigma(double sigma);                        // on the first axis
  void setSmoothingSigmas(const std::vector<double>& sigmas);  // one per axis
  std::vector<double> smoothingSigmas() const;                 // in force, one per axis
  void setVoteTimeout(double timeout);
  void setMode(ArbitrationMode mode) { params_.mode = mode; }

  // Start-up parameters, with run-time sigma, timeout and mode; the weights in force are in behaviors().
  const ArbiterParams& params() const { return params_; }
  const CommandSpace& space() const { return space_; }
  // The axes it fuses on (one for a 1-D arbiter), with the run-time sigmas.
  const std::vector<AxisParams>& axes() const { return axes_; }
  bool coupled() const { return !params_.axes.empty(); }
  const std::vector<BehaviorStatus>& behaviors() const { return table_.rows(); }
  const std::string& weightSet() const { return weight_set_; }
  // Rejections of messages whose behavior name is not configured, by that name.
  const std::map<std::string, std::uint64_t>& unknownBehaviors() const { return table_.unknownBehaviors(); }
  std::uint64_t unknownOther() const { return table_.unknownOther(); }
  bool tracksUnknown(const std::string& name) const { return table_.tracksUnknown(name); }
  // s, the longest lifetime a ballot may carry (follows setVoteTimeout when max_lifetime is 0).
  double maxLifetime() const { return effectiveMaxLifetime(params_.max_lifetime, params_.vote_timeout); }

  // Weight of the newest interval in the smoothed message rate (BehaviorStatus::rate_hz).
  static constexpr double kRateSmoothing = 0.2;
  const ArbitrationResult& last() const { return result_; }
  double previousCommand() const { return previous_[0]; }

 private:
  // The part a ballot goes to, or why it has none.
  RejectReason partOf(const Ballot& ballot, std::size_t* part) const;
  // Which of b's parts are fresh at `now`; the votes it casts (nullptr if none is).
  const std::vector<float>* castVotes(BehaviorStatus* b, double now);

  ArbiterParams params_;
  std::vector<AxisParams> axes_;
  CommandSpace space_;
  Fusion fusion_;
  BehaviorTable<BehaviorStatus> table_;
  std::string weight_set_;
  std::vector<Contribution> inputs_;
  std::vector<const VotePart*> fresh_;
  std::vector<float> line_;
  std::vector<double> previous_;
  ArbitrationResult result_;
};

}  // namespace damn_arbiter
