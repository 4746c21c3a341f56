#include "damn_behaviors/obstacle_votes.h"

#include <algorithm>
#include <cmath>

namespace damn_behaviors {

std::string ObstacleVoteParams::check() const {
  if (!(decel > 0)) return "decel: must be > 0 m/s^2";
  if (!(min_distance >= 0)) return "min_distance: must be >= 0 m";
  if (!(clear_distance > min_distance)) return "clear_distance: must be > min_distance";
  if (!(latency >= 0) || !std::isfinite(latency)) return "latency: must be finite and >= 0 s";
  return "";
}

float turnVote(const ObstacleVoteParams& p, double d, double speed) {
  const double stop = stoppingDistance(p, speed);
  if (!(d > stop)) return -1.0f;
  const double clear = std::max(p.clear_distance, stop + 1.0);
  const double t = std::min(1.0, (d - stop) / (clear - stop));
  return static_cast<float>(-1.0 + 2.0 * t);
}

void turnVotes(const ObstacleVoteParams& p, const std::vector<double>& free, double speed, std::vector<float>* votes) {
  votes->resize(free.size());
  for (std::size_t i = 0; i < free.size(); ++i) (*votes)[i] = turnVote(p, free[i], speed);
}

double stoppingDistance(const ObstacleVoteParams& p, double speed) {
  const double v = std::isfinite(speed) ? std::abs(speed) : 0.0;
  return v * p.latency + v * v / (2.0 * p.decel) + p.min_distance;
}

double safeSpeed(const ObstacleVoteParams& p, double d) {
  const double room = std::max(0.0, d - p.min_distance);
  if (p.latency <= 0.0) return std::sqrt(2.0 * p.decel * room);
  // v L + v^2 / 2a = room
  const double a = p.decel, L = p.latency;
  return a * (std::sqrt(L * L + 2.0 * room / a) - L);
}

float speedVote(double v, double safe) {
  double vote;
  if (safe <= 0.0)
    vote = v <= 0.0 ? 1.0 : -1.0;
  else if (v <= 0.5 * safe)
    vote = 1.0;
  else if (v >= safe)
    vote = -1.0;
  else
    vote = 1.0 - 2.0 * (v - 0.5 * safe) / (0.5 * safe);
  return static_cast<float>(vote);
}

void speedVotes(const std::vector<double>& speeds, double safe, std::vector<float>* votes) {
  votes->resize(speeds.size());
  for (std::size_t i = 0; i < speeds.size(); ++i) (*votes)[i] = speedVote(speeds[i], safe);
}

}  // namespace damn_behaviors
