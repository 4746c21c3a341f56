#pragma once
// How ObstacleAvoidance turns free arc lengths into votes.
//
// Turn, per arc with free distance d (m), at speed v (m/s):
//   stop  = v latency + v^2 / (2 decel) + min_distance
//   clear = max(clear_distance, stop + 1 m)
//   vote  = -1                                 if d <= stop   (a collision inside the stopping distance)
//         = -1 + 2 min(1, (d - stop) / (clear - stop))         (rising to +1 for an arc clear for `clear` m)
// Every arc free for at least `clear` m gets +1: obstacle avoidance does not prefer the
// most open direction over one that is merely safe, and leaves that choice to the others.
// Speed, for the free distance d_c of the arc being driven:
//   v_safe = the speed whose stop is d_c (sqrt(2 decel max(0, d_c - min_distance)) at latency 0)
//   vote(v) = +1 for v <= 0.5 v_safe, falling linearly to -1 at v_safe, -1 above.
// Coupled (turn x speed, paper sec. 2.4), per arc i and forward speed v > 0: the lower of the
// arc's turn vote at v and the speed vote at v for the arc's own v_safe (capped by the driven
// arc's, which the steering leaves only gradually); v <= 0: the lower of the two 1-D votes.
#include <string>
#include <vector>

namespace damn_behaviors {

// Strongly against, but not a veto (an arbiter vetoes a -1 of a veto behavior): for arcs that
// lead back into a remembered dead end, which must stay choosable if nothing else is.
constexpr float kStronglyAgainst = -0.999f;

struct ObstacleVoteParams {
  double decel = 2.0;           // m/s^2, braking deceleration assumed for the stopping distance
  double min_distance = 1.0;    // m, free distance that counts as a collision even when stopped
  double clear_distance = 8.0;  // m, free distance that earns +1 (at least stop + 1 m)
  double latency = 0.0;         // s from a vote to the brakes acting: v latency is driven before braking

  std::string check() const;
};

float turnVote(const ObstacleVoteParams& p, double free_distance, double speed);
void turnVotes(const ObstacleVoteParams& p, const std::vector<double>& free_distances, double speed,
               std::vector<float>* votes);
double stoppingDistance(const ObstacleVoteParams& p, double speed);
double safeSpeed(const ObstacleVoteParams& p, double free_distance);
float speedVote(double speed, double safe_speed);
void speedVotes(const std::vector<double>& speeds, double safe_speed, std::vector<float>* votes);

}  // namespace damn_behaviors
