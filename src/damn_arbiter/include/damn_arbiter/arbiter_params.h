#pragma once
// Every parameter of one arbiter (1-D, or coupled on a grid of several axes: ~axes), with its
// unit and default, validated in one place.
// The nodelet reads them from the private namespace (~min, ~behaviors/<name>/weight, ...);
// see damn_arbiter/README.md for the ROS names.
#include <string>
#include <vector>

#include "damn_arbiter/arbitration_mode.h"

namespace damn_arbiter {

struct BehaviorParams {
  std::string name;
  double weight = 1.0;    // >= 0; relative voting strength (normalized by the sum of fresh weights)
  bool veto = false;      // options it votes -1 on can never be chosen
  bool safety = false;    // a safety behavior: if every safety behavior is stale, the result is invalid
  bool required = false;  // while its votes are missing or stale, the result is invalid: the vehicle
                          // never moves on votes that lack it (e.g. obstacle avoidance, blind otherwise)
  // Resolved names of the nodes allowed to publish it (e.g. /obstacle_avoidance); empty =
  // the first node whose votes are accepted is bound. Callerids are not authenticated (README).
  std::vector<std::string> nodes{};
};

// The longest lifetime a message may ask for: max_lifetime, or vote_timeout when it is 0.
inline double effectiveMaxLifetime(double max_lifetime, double vote_timeout) {
  return max_lifetime > 0.0 ? max_lifetime : vote_timeout;
}

// Every arbiter's table of behaviors: at least one, distinct non-empty names, weights finite
// and >= 0; "behaviors[/name/weight]: why" or "".
std::string checkBehaviors(const std::vector<BehaviorParams>& behaviors);

// One axis of a coupled arbiter (~axes, ~<name>/...): a 1-D space whose VoteArrays it also takes.
struct AxisParams {
  std::string name;               // e.g. "turn", "speed": its 1-D voters publish on damn/<name>/votes
  double min = 0.0;               // command value of the first option
  double max = 1.0;               // command value of the last option
  int count = 2;                  // number of options, >= 2
  double smoothing_sigma = 0.0;   // Gaussian sigma along this axis, axis units; 0 = off
  double fallback_command = 0.0;  // command on this axis reported when the result is invalid
};

struct ArbiterParams {
  std::string space = "turn";     // command space name; topics are damn/<space>/votes and /state
  double min = -0.2;              // command value of the first option (turn: curvature 1/m)
  double max = 0.2;               // command value of the last option
  int count = 81;                 // number of options, >= 2
  double rate = 10.0;             // Hz, arbitration cycles (paper: 10 Hz)
  double smoothing_sigma = 0.01;  // Gaussian sigma in command units; 0 = off
  double vote_timeout = 1.0;      // s, votes older than this (or their own lifetime) are stale
  double max_lifetime = 0.0;      // s, longer message lifetimes are rejected; 0 = vote_timeout (follows it)
  ArbitrationMode mode = ArbitrationMode::kDamn;
  double fallback_command = 0.0;  // command reported when the result is invalid
  bool cycle_on_vote = true;      // also run a cycle as soon as a vote arrives (low latency)
  int max_options = 10000;        // votes per message the decoder accepts; longer arrays are dropped
                                  // before anything is allocated (bounded_message.h); 2 .. 100000
  // s of wall time, [0, 1]: vote-triggered cycles coalesce to at most one per interval; a vote
  // inside it is stored and counted by one cycle at the interval's end (overload costs latency
  // <= the interval instead of a growing queue and dropped votes). 0 = one cycle per vote.
  double min_cycle_interval = 0.001;
  // s of wall time, [0, 60]: when the accepted votes of a publisher node have stopped this long
  // while the node is still registered on the votes topic, the arbiter subscribes again (a silent
  // link loss leaves TCP retrying with backoff; a new connection resumes at once). 0 = never.
  double resubscribe_after = 0.5;
  std::vector<BehaviorParams> behaviors;
  // A coupled arbiter (paper, sec. 2.4: votes on a combination of turn and speed): its axes,
  // 2 .. 4, the last fastest in the grid (e.g. turn, speed); min, max, count, smoothing_sigma
  // and fallback_command above are then unused. Empty = a 1-D arbiter.
  std::vector<AxisParams> axes{};

  // The axes the arbiter fuses on: `axes`, or the one axis of a 1-D arbiter (space, min, ...).
  std::vector<AxisParams> effectiveAxes() const;
  // An axis' defaults: the named space's (defaultsFor).
  static AxisParams axisDefaults(const std::string& name);

  // Defaults of the named space, the behaviors' (damn_common/command_spaces.h): turn =
  // [-0.2, 0.2] 1/m x 81, sigma 0.01; speed = [-1, 5] m/s x 61, sigma 0.1; any other name
  // gets the turn defaults.
  static ArbiterParams defaultsFor(const std::string& space);

  // "" if usable, else "<parameter>: <what is wrong>" for the first problem found.
  std::string check() const;
};

}  // namespace damn_arbiter
