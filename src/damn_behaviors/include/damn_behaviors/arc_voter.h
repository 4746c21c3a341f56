#pragma once
// The votes of a behavior that sees obstacles as points (ObstacleAvoidance, Geofence): the
// free length of every forward arc (arc_evaluator.h), turn and speed votes from it
// (obstacle_votes.h), and backing out of dead ends (back_up.h), which needs the arcs behind
// the vehicle too. While backing up, each backward arc is judged by where it leads: the
// longest forward free distance from its end (backUpPreference); afterwards an arc that
// ends at a remembered dead end gets kStronglyAgainst. One cycle = one vote() call; no ROS types.
#include <vector>

#include "damn_behaviors/arc_evaluator.h"
#include "damn_behaviors/back_up.h"
#include "damn_behaviors/geometry.h"
#include "damn_behaviors/obstacle_votes.h"

namespace damn_behaviors {

// How the vehicle moves, as the arc votes need it.
struct VehicleMotion {
  Pose2D pose;                       // odometry (odom frame): distance backed up, remembered dead ends
  double speed = 0.0;                // m/s, measured, < 0 backwards
  double commanded_curvature = 0.0;  // 1/m, where the steering is heading
  double measured_curvature = 0.0;   // 1/m, what is driven now (the steering lags the command)
};

// Appends `in` (points in the parent frame of `frame`) to `out`, expressed in `frame`.
void appendToLocal(const Pose2D& frame, const std::vector<Point2f>& in, std::vector<Point2f>* out);

class ArcVoter {
 public:
  ArcVoter(const ArcEvaluatorParams& arc, const ObstacleVoteParams& votes, const BackUpParams& back_up);

  // points: obstacles in base_link (m); t: s. The speed votes take the lower safe speed of
  // the commanded and the measured arc, as the steering moves from one to the other.
  // turn_votes is filled for `curvatures`; speed_votes (if not null) for `speeds`; grid (if
  // not null, and speed_votes too) with the coupled votes on curvatures x speeds, row-major
  // (speed fastest; obstacle_votes.h). While backing up, or backing under another behavior,
  // the grid is the lower of the two 1-D votes.
  void vote(const std::vector<Point2f>& points, double t, const VehicleMotion& motion,
            const std::vector<double>& curvatures, const std::vector<double>& speeds, std::vector<float>* turn_votes,
            std::vector<float>* speed_votes, std::vector<float>* grid = nullptr);

  // m kept between a probe's backward arc and the obstacle behind, as the free rear
  // distance is measured to the footprint's edge.
  static constexpr double kRearProbeClearance = 0.5;
  // m ahead of the front bumper that backing away cannot reach: the vehicle may have
  // stopped within the margin of an obstacle there.
  static constexpr double kBehindFrontBumper = 0.2;

  // Coupled votes: cap each arc's safe speed by the driven arc's (the steering leaves it only
  // gradually; the default), or judge each arc by its own free distance alone.
  void setDrivenArcCap(bool on) { driven_arc_cap_ = on; }

  const std::vector<double>& forwardFree() const { return forward_; }
  const std::vector<double>& rearFree() const { return rear_; }  // empty when not evaluated
  double safeSpeed() const { return safe_speed_; }               // m/s on the driven arcs
  bool backingUp() const { return back_up_.backingUp(); }
  int manoeuvres() const { return back_up_.manoeuvres(); }

 private:
  void backUpPreference(const std::vector<Point2f>& obstacles, const std::vector<double>& curvatures);

  ArcEvaluatorParams arc_;
  ObstacleVoteParams votes_;
  ArcEvaluator forward_eval_, rear_eval_, probe_eval_;
  BackUp back_up_;
  std::vector<Point2f> mirrored_, dead_ends_, with_dead_ends_;
  std::vector<double> forward_, rear_, probe_free_, without_dead_ends_;
  std::vector<double> progress_;  // forward_, with 0 for a turn in place
  std::vector<Point2f> probe_points_;
  std::vector<float> preference_;
  double safe_speed_ = 0.0;
  bool driven_arc_cap_ = true;
};

}  // namespace damn_behaviors
