#pragma once
// Why a behavior's message (vote array, ground votes, pan-tilt votes) is rejected, for every
// arbiter. A rejected message is dropped whole; the behavior's last good votes stay until
// they expire.
#include <cstddef>
#include <string>
#include <vector>

#include "damn_arbiter/command_space.h"

namespace damn_arbiter {

enum class RejectReason {
  kNone = 0,
  kUnknownBehavior,  // name not configured on this arbiter
  kEmpty,            // no votes
  kTooFewVotes,      // one vote: its grid spacing is undefined
  kTooManyVotes,     // more than kMaxVotes
  kNonFinite,        // NaN or Inf in votes, min or max
  kBadRange,         // min >= max
  kOutOfRange,       // a vote outside [-1, 1]
  kBadLifetime,      // negative or non-finite lifetime
  kFutureStamp,      // stamped more than vote_timeout after the arbiter's clock
  kBadPolygon,       // ground votes: a polygon with fewer than 3 vertices
  kBadPatch,         // ground votes: patch resolution <= 0 or width * height != number of votes
  kBadGrid,          // pan-tilt votes: min >= max, count < 2 or count product != votes; a VoteGrid:
                     // count < 2 or count product != votes (its min >= max is kBadRange, as a VoteArray's)
  kTransform,        // ground votes: no transform from the message's frame into odom
  kLifetimeTooLong,  // lifetime above the arbiter's max_lifetime: a vote must not outlive its sender
  kWrongSender,      // sent by a node other than the one(s) the behavior is bound to
  kWrongAxes,        // a VoteGrid whose axes are not the arbiter's (names, order, number), or a
                     // VoteArray on an axis the arbiter does not have
  kCount
};

constexpr std::size_t kRejectReasonCount = static_cast<std::size_t>(RejectReason::kCount);
constexpr std::size_t kMaxVotes = 100000;

// Short machine-friendly name, e.g. "non_finite".
const char* reasonName(RejectReason r);
// A sentence for log messages, e.g. "votes contain NaN or Inf".
const char* reasonText(RejectReason r);

// A behavior's vote message, without ROS types: a VoteArray (one axis, min .. max) or a
// VoteGrid (`axes`, votes row-major with the last axis fastest).
struct Ballot {
  std::string behavior;
  double stamp = 0.0;           // s, when the votes were computed
  double lifetime = 0.0;        // s, 0 = the arbiter's vote_timeout
  double min = 0.0, max = 0.0;  // a VoteArray's range
  std::vector<float> votes;
  std::string sender{};  // resolved name of the publishing node (callerid); "" = unknown, not checked
  // A VoteArray: the space it votes on (its topic's, e.g. "speed"); "" = the arbiter's own.
  std::string axis{};
  // A VoteGrid: its axes and their names; empty = a VoteArray.
  std::vector<Axis> axes{};
  std::vector<std::string> axis_names{};
};

// Checks everything that does not depend on the arbiter's configuration (behavior names
// and the clock are checked by the arbiter).
RejectReason checkBallot(const Ballot& ballot);

}  // namespace damn_arbiter
