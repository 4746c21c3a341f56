#include "damn_behaviors/arc_voter.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace damn_behaviors {

ArcVoter::ArcVoter(const ArcEvaluatorParams& arc, const ObstacleVoteParams& votes, const BackUpParams& back_up)
    : arc_(arc),
      votes_(votes),
      forward_eval_(arc),
      rear_eval_(mirroredForBackingUp(arc)),
      probe_eval_(arc),
      back_up_(back_up, votes) {}

void appendToLocal(const Pose2D& frame, const std::vector<Point2f>& in, std::vector<Point2f>* out) {
  out->reserve(out->size() + in.size());
  for (const Point2f& p : in) {
    double x, y;
    toLocal(frame, p.x, p.y, &x, &y);
    out->push_back({static_cast<float>(x), static_cast<float>(y)});
  }
}

void ArcVoter::backUpPreference(const std::vector<Point2f>& obstacles, const std::vector<double>& curvatures) {
  // Nine backward arcs across the range; each backs up as far as its rear allows (at most
  // max_distance), and scores the longest forward free distance from where it ends.
  const std::size_t n = curvatures.size();
  constexpr int kProbes = 9;
  std::vector<double> probe_k(kProbes), score(kProbes);
  for (int j = 0; j < kProbes; ++j) {
    const std::size_t i = (n - 1) * j / (kProbes - 1);
    probe_k[j] = curvatures[i];
    const double back = std::max(0.0, std::min(rear_[i] - kRearProbeClearance, back_up_.params().max_distance));
    // Backwards along k: the mirror image of the forward arc; the nose swings towards -k.
    // (A turn in place, k = +-infinity, backs up nowhere.)
    const Pose2D f = std::isfinite(probe_k[j]) ? arcPose(probe_k[j], back) : Pose2D{};
    const Pose2D end{-f.x, f.y, -f.yaw};
    probe_points_.clear();
    appendToLocal(end, obstacles, &probe_points_);
    probe_eval_.setObstacles(probe_points_);
    probe_eval_.freeDistances(probe_k, &probe_free_);
    score[j] = *std::max_element(probe_free_.begin(), probe_free_.end());
  }
  // Interpolated onto every curvature; +1 for a place with an arc free to the horizon.
  preference_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double u = static_cast<double>(i) * (kProbes - 1) / static_cast<double>(n - 1);
    const int j = std::min(kProbes - 2, static_cast<int>(u));
    const double s = score[j] + (score[j + 1] - score[j]) * (u - j);
    preference_[i] = static_cast<float>(-1.0 + 2.0 * std::min(1.0, s / arc_.horizon));
  }
}

void ArcVoter::vote(const std::vector<Point2f>& points, double t, const VehicleMotion& motion,
                    const std::vector<double>& curvatures, const std::vector<double>& speeds,
                    std::vector<float>* turn_votes, std::vector<float>* speed_votes, std::vector<float>* grid) {
  const Pose2D& pose = motion.pose;
  const double speed = motion.speed;
  // The remembered dead ends are obstacles too (back_up.h).
  back_up_.deadEnds(t, &dead_ends_);
  const std::vector<Point2f>* obstacles = &points;
  forward_eval_.setObstacles(points);
  if (!dead_ends_.empty()) {
    forward_eval_.freeDistances(curvatures, &without_dead_ends_);
    with_dead_ends_ = points;
    appendToLocal(pose, dead_ends_, &with_dead_ends_);
    obstacles = &with_dead_ends_;
    forward_eval_.setObstacles(*obstacles);
  }
  forward_eval_.freeDistances(curvatures, &forward_);
  // The arcs being driven (commanded and measured) and the lower of their safe speeds.
  // (The curvatures ascend; +-infinity, a turn in place, is the last or the first.)
  auto nearestTo = [&curvatures](double k) {
    if (std::isinf(k)) return k > 0 ? curvatures.size() - 1 : std::size_t{0};
    return static_cast<std::size_t>(
        std::min_element(curvatures.begin(), curvatures.end(),
                         [k](double a, double b) { return std::abs(a - k) < std::abs(b - k); }) -
        curvatures.begin());
  };
  const std::size_t nearest = nearestTo(motion.commanded_curvature), driven = nearestTo(motion.measured_curvature);
  safe_speed_ = std::min(damn_behaviors::safeSpeed(votes_, forward_[nearest]),
                         damn_behaviors::safeSpeed(votes_, forward_[driven]));
  rear_.clear();
  // Backing up judges the arcs by the progress they make: a turn in place (a differential
  // drive's, curvature +-infinity) makes none, and an arc whose quarter turn is shorter than
  // min_distance no more than that, however clear it is. So a vehicle that can only turn on
  // the spot is at a dead end and backs out of it (and remembers it) like a car, and backing
  // up never turns in place. (A car's arcs are never that tight: nothing changes for it.)
  progress_ = forward_;
  for (std::size_t i = 0; i < curvatures.size(); ++i) {
    const double quarter_turn = std::isinf(curvatures[i]) ? 0.0 : M_PI / 2.0 / std::abs(curvatures[i]);
    if (quarter_turn < votes_.min_distance) progress_[i] = std::min(progress_[i], quarter_turn);
  }
  if (back_up_.needsRear(progress_, speed, safe_speed_)) {
    // Backing away cannot hit what is ahead of the front bumper (the vehicle may have
    // stopped within the margin of it), so those points are left out.
    mirrorPoints(*obstacles, arc_.front + kBehindFrontBumper, &mirrored_);
    rear_eval_.setObstacles(mirrored_);
    rear_eval_.freeDistances(curvatures, &rear_);
    for (std::size_t i = 0; i < curvatures.size(); ++i)
      if (std::isinf(curvatures[i])) rear_[i] = 0.0;  // backing up is not turning in place
  }
  // The dead-end wall goes just beyond the footprint's clearance zone (circles + margin).
  const double reach = arc_.front + forward_eval_.circleRadius() + arc_.margin;
  const bool backing = back_up_.update(t, progress_, rear_, speed, safe_speed_, pose, reach);
  bool forward = false;  // the votes are on the arcs ahead
  if (backing) {
    backUpPreference(*obstacles, curvatures);
    back_up_.backingTurnVotes(rear_, speed, preference_, turn_votes);
  } else if (!rear_.empty() && speed < -back_up_.params().stopped_speed) {
    // Another behavior backs the vehicle up: what matters now is behind it.
    turnVotes(votes_, rear_, speed, turn_votes);
  } else {
    forward = true;
    turnVotes(votes_, forward_, speed, turn_votes);
    // An arc that ends at a remembered dead end leads back into it: strongly against (not a
    // veto, which could leave nothing to choose).
    if (!dead_ends_.empty())
      for (std::size_t i = 0; i < forward_.size(); ++i)
        if (forward_[i] < without_dead_ends_[i] - 1e-9) (*turn_votes)[i] = std::min((*turn_votes)[i], kStronglyAgainst);
  }
  if (!speed_votes) return;
  // Speed: the free distance of the arc being driven, ahead and (if evaluated) behind.
  const double rear_safe = rear_.empty() ? -1.0
                                         : std::min(damn_behaviors::safeSpeed(votes_, rear_[nearest]),
                                                    damn_behaviors::safeSpeed(votes_, rear_[driven]));
  back_up_.speedVotes(speeds, safe_speed_, rear_safe, speed_votes);
  if (!grid) return;
  const std::size_t nk = curvatures.size(), nv = speeds.size();
  grid->resize(nk * nv);
  const double driven_safe =
      driven_arc_cap_ ? damn_behaviors::safeSpeed(votes_, forward_[driven]) : std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < nk; ++i) {
    float* row = grid->data() + i * nv;
    // Arc i at speed v: its own stopping distance and safe speed, and no faster than the driven
    // arc allows (the steering leaves it only gradually), as the 1-D speed votes.
    const double safe = std::min(damn_behaviors::safeSpeed(votes_, forward_[i]), driven_safe);
    const bool dead_end = !dead_ends_.empty() && forward_[i] < without_dead_ends_[i] - 1e-9;
    for (std::size_t j = 0; j < nv; ++j) {
      if (!forward || speeds[j] <= 0.0) {  // backing, or standing: the two 1-D votes
        row[j] = std::min((*turn_votes)[i], (*speed_votes)[j]);
        continue;
      }
      float v = std::min(turnVote(votes_, forward_[i], speeds[j]), speedVote(speeds[j], safe));
      if (dead_end) v = std::min(v, kStronglyAgainst);
      row[j] = v;
    }
  }
}

}  // namespace damn_behaviors
