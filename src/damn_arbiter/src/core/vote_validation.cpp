#include "damn_arbiter/vote_validation.h"

#include <cmath>

namespace damn_arbiter {

const char* reasonName(RejectReason r) {
  switch (r) {
    case RejectReason::kNone: return "none";
    case RejectReason::kUnknownBehavior: return "unknown_behavior";
    case RejectReason::kEmpty: return "empty";
    case RejectReason::kTooFewVotes: return "too_few_votes";
    case RejectReason::kTooManyVotes: return "too_many_votes";
    case RejectReason::kNonFinite: return "non_finite";
    case RejectReason::kBadRange: return "bad_range";
    case RejectReason::kOutOfRange: return "out_of_range";
    case RejectReason::kBadLifetime: return "bad_lifetime";
    case RejectReason::kFutureStamp: return "future_stamp";
    case RejectReason::kBadPolygon: return "bad_polygon";
    case RejectReason::kBadPatch: return "bad_patch";
    case RejectReason::kBadGrid: return "bad_grid";
    case RejectReason::kTransform: return "transform";
    case RejectReason::kLifetimeTooLong: return "lifetime_too_long";
    case RejectReason::kWrongSender: return "wrong_sender";
    case RejectReason::kWrongAxes: return "wrong_axes";
    case RejectReason::kCount: break;
  }
  return "unknown";
}

const char* reasonText(RejectReason r) {
  switch (r) {
    case RejectReason::kNone: return "accepted";
    case RejectReason::kUnknownBehavior: return "behavior is not configured on this arbiter";
    case RejectReason::kEmpty: return "message has no votes";
    case RejectReason::kTooFewVotes: return "a single vote has no grid spacing (need at least 2)";
    case RejectReason::kTooManyVotes: return "more than 100000 votes";
    case RejectReason::kNonFinite: return "votes, min or max contain NaN or Inf";
    case RejectReason::kBadRange: return "min must be less than max";
    case RejectReason::kOutOfRange: return "a vote is outside [-1, 1]";
    case RejectReason::kBadLifetime: return "lifetime is negative";
    case RejectReason::kFutureStamp: return "stamp is further in the future than vote_timeout";
    case RejectReason::kBadPolygon: return "a polygon has fewer than 3 vertices";
    case RejectReason::kBadPatch: return "patch resolution <= 0 or width * height != number of votes";
    case RejectReason::kBadGrid: return "grid: min >= max, count < 2 or counts do not match the votes";
    case RejectReason::kTransform: return "no transform from the message's frame into odom";
    case RejectReason::kLifetimeTooLong: return "lifetime is longer than the arbiter's max_lifetime";
    case RejectReason::kWrongSender: return "sent by a node that may not publish this behavior";
    case RejectReason::kWrongAxes: return "votes on axes this arbiter does not have (names, order or number)";
    case RejectReason::kCount: break;
  }
  return "unknown reason";
}

RejectReason checkBallot(const Ballot& b) {
  if (b.votes.empty()) return RejectReason::kEmpty;
  if (b.votes.size() < 2) return RejectReason::kTooFewVotes;
  if (b.votes.size() > kMaxVotes) return RejectReason::kTooManyVotes;
  const bool grid = !b.axes.empty() || !b.axis_names.empty();  // a VoteGrid (with or without axes)
  if (grid) {
    if (b.axis_names.size() != b.axes.size()) return RejectReason::kWrongAxes;
    std::size_t product = 1;
    for (const Axis& a : b.axes) {
      if (!std::isfinite(a.min) || !std::isfinite(a.max)) return RejectReason::kNonFinite;
      if (!(a.min < a.max)) return RejectReason::kBadRange;
      if (a.count < 2 || static_cast<std::size_t>(a.count) > kMaxVotes) return RejectReason::kBadGrid;
      product *= static_cast<std::size_t>(a.count);
      if (product > kMaxVotes) return RejectReason::kBadGrid;
    }
    if (product != b.votes.size()) return RejectReason::kBadGrid;
  } else if (!std::isfinite(b.min) || !std::isfinite(b.max)) {
    return RejectReason::kNonFinite;
  }
  bool out_of_range = false;
  for (float v : b.votes) {
    if (!std::isfinite(v)) return RejectReason::kNonFinite;
    if (v < -1.0f || v > 1.0f) out_of_range = true;
  }
  if (!grid && !(b.min < b.max)) return RejectReason::kBadRange;
  if (out_of_range) return RejectReason::kOutOfRange;
  if (!std::isfinite(b.lifetime) || b.lifetime < 0.0) return RejectReason::kBadLifetime;
  return RejectReason::kNone;
}

}  // namespace damn_arbiter
