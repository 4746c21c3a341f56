#pragma once
// The field-of-regard (FoR) arbiter without ROS (paper, sec. 2.1 and Figure 3): behaviors
// vote for or against places on the ground (polygons or cell patches, odom frame) and,
// optionally, directly on pan-tilt options. Each behavior's ground votes go into its own
// GroundVoteMap, kept in odom as the vehicle moves and decayed with age. Every cycle, each
// pan-tilt option's footprint (CameraFootprint, fixed in the vehicle frame) is placed at
// the vehicle's pose and the behavior's vote for that option is the mean decayed map value
// under it (unvoted ground counts 0); a behavior's direct votes, resampled to the
// arbiter's grid, are added (sum clamped to [-1, 1]). The per-behavior pan-tilt votes
// then go through the ordinary Fusion (weighted sum, 2-D Gaussian smoothing, best option,
// per-axis parabolic refinement) that the 1-D arbiters use.
//
// Not thread-safe: the caller serializes every call.
#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "damn_arbiter/camera_footprint.h"
#include "damn_arbiter/command_space.h"
#include "damn_arbiter/field_of_regard_params.h"
#include "damn_arbiter/fusion.h"
#include "damn_arbiter/ground_vote_map.h"

namespace damn_arbiter {

// The vehicle (base frame) in the odom frame.
struct Pose2 {
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;  // rad, REP 103: counter-clockwise from +x
};

enum class ForReject {
  kNone = 0,
  kUnknownBehavior,  // name not configured
  kEmpty,            // no polygon / no patch cell / no vote
  kNonFinite,        // NaN or Inf in a coordinate, vote, range or stamp
  kOutOfRange,       // a vote outside [-1, 1]
  kBadPolygon,       // fewer than 3 vertices
  kBadPatch,         // patch resolution <= 0 or width*height != number of votes
  kBadGrid,          // direct votes: min >= max, count < 2 or count product != votes
  kBadLifetime,      // negative lifetime
  kFutureStamp,      // stamped more than vote_timeout after the arbiter's clock
  kTransform,        // (nodelet) no transform from the message's frame into odom
  kCount
};
constexpr std::size_t kForRejectCount = static_cast<std::size_t>(ForReject::kCount);
const char* forRejectName(ForReject r);  // e.g. "bad_polygon"

struct GroundPolygonVote {
  std::vector<Point2> polygon;  // odom frame
  float vote = 0.0f;            // [-1, 1]
};

// One ground-vote message, already in the odom frame.
struct GroundBallot {
  std::string behavior;
  double stamp = 0.0;   // s, when voted: the votes' age counts from here
  bool clear = false;   // forget this behavior's earlier ground votes first
  std::vector<GroundPolygonVote> polygons;
};

// A cell patch (its own frame): cell (i, j) is the square of side `resolution` centred on
// (origin_x + i*resolution, origin_y + j*resolution); votes row-major, i fastest; NaN = no
// vote. Appends one square polygon per voted cell to *out (in the patch's frame). Returns
// why the patch is unusable, or kNone.
ForReject patchToPolygons(double origin_x, double origin_y, double resolution, std::uint32_t width,
                          std::uint32_t height, const std::vector<float>& votes,
                          std::vector<GroundPolygonVote>* out);

// Direct votes on a pan x tilt grid (pan-major, tilt fastest), resampled to the arbiter's.
struct PanTiltBallot {
  std::string behavior;
  double stamp = 0.0;
  double lifetime = 0.0;  // s, 0 = vote_timeout
  Axis pan{-1.0, 1.0, 2};
  Axis tilt{0.0, 1.0, 2};
  std::vector<float> votes;
};

struct ForBehaviorStatus {
  BehaviorParams params;
  GroundVoteMap map;                 // its ground votes
  std::vector<float> direct;         // last direct votes on the arbiter's grid
  bool has_direct = false;
  double direct_stamp = 0.0, direct_lifetime = 0.0;
  std::vector<float> votes;          // its pan-tilt votes in the last cycle
  bool active = false;               // contributed to the last cycle
  double age = -1.0;                 // s since its newest accepted message; -1 = none yet
  double last_stamp = -1.0;
  std::uint64_t accepted_ground = 0, accepted_direct = 0;
  std::array<std::uint64_t, kForRejectCount> rejected{};
  std::uint64_t rejectedTotal() const;
};

struct ForResult {
  double stamp = 0.0;
  Pose2 pose;                 // vehicle pose used
  FusionResult fusion;        // combined / smoothed over the pan x tilt grid
  double pan = 0.0, tilt = 0.0;  // rad, the command (fallback if not valid)
  bool valid = false;
  std::string reason;
};

class FieldOfRegard {
 public:
  // Throws std::invalid_argument with FieldOfRegardParams::check()'s message.
  explicit FieldOfRegard(const FieldOfRegardParams& params);

  // The vehicle's pose in odom: every map scrolls to stay centred on it.
  void setVehiclePose(const Pose2& pose);
  ForReject submitGround(const GroundBallot& ballot, double now);
  ForReject submitPanTilt(const PanTiltBallot& ballot, double now);
  const ForResult& arbitrate(double now);

  // Each option's mean decayed vote of `map` under its footprint at the current pose.
  void evaluate(const GroundVoteMap& map, double now, std::vector<float>* out);
  // Footprint of option `flat` (base frame), and of any pan/tilt in odom at the current pose.
  const std::vector<Point2>& footprint(std::size_t flat) const { return footprints_[flat]; }
  std::vector<Point2> footprintInOdom(double pan, double tilt) const;

  const FieldOfRegardParams& params() const { return params_; }
  const CommandSpace& space() const { return space_; }
  const Pose2& pose() const { return pose_; }
  const std::vector<ForBehaviorStatus>& behaviors() const { return behaviors_; }
  const std::map<std::string, std::uint64_t>& unknownBehaviors() const { return unknown_; }
  const ForResult& last() const { return result_; }

 private:
  ForBehaviorStatus* find(const std::string& name);
  ForReject reject(ForBehaviorStatus* b, ForReject r);

  FieldOfRegardParams params_;
  CommandSpace space_;
  Fusion fusion_;
  std::vector<std::vector<Point2>> footprints_;  // per option, base frame
  std::vector<float> sample_x_, sample_y_;        // per option's sample points, base frame
  std::vector<std::size_t> sample_begin_;         // option i: [begin[i], begin[i+1])
  std::vector<ForBehaviorStatus> behaviors_;
  std::map<std::string, std::uint64_t> unknown_;
  std::vector<Contribution> inputs_;
  std::vector<float> dense_;
  std::vector<double> previous_;
  Pose2 pose_;
  ForResult result_;
};

}  // namespace damn_arbiter
