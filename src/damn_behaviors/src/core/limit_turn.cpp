#include "damn_behaviors/limit_turn.h"

#include <algorithm>
#include <cmath>

namespace damn_behaviors {

namespace {
// 0 below (1 - band) of the limit, `floor` at and beyond it, linear between.
double ramp(double ratio, double band, double floor) {
  if (!(ratio > 1.0 - band)) return 0.0;
  if (ratio >= 1.0) return floor;
  return floor * (ratio - (1.0 - band)) / band;
}
double finiteOr(double v, double fallback) { return std::isfinite(v) ? v : fallback; }
// m/s^2 across the path: v w (for a car |k| v^2).
double lateralAccel(const damn_common::DriveModel& d, double turn, double speed) {
  return std::abs(d.baseSpeed(turn, speed) * d.yawRate(turn, speed));
}
}  // namespace

std::string LimitTurnParams::check() const {
  if (!(max_lateral_accel > 0)) return "max_lateral_accel: must be > 0 m/s^2";
  if (!(max_curvature_rate > 0)) return "max_curvature_rate: must be > 0 1/m/s";
  if (!(reaction_time > 0)) return "reaction_time: must be > 0 s";
  if (!(soft_band > 0) || soft_band >= 1) return "soft_band: must be in (0, 1)";
  if (!(max_speed > 0)) return "max_speed: must be > 0 m/s";
  return "";
}

namespace {
double rateVote(const LimitTurnParams& p, double k, double k_now, const damn_common::DriveModel& drive) {
  // A differential drive has no steering to wait for.
  return drive.differential() ? 0.0
                              : ramp(std::abs(k - k_now) / (p.max_curvature_rate * p.reaction_time), p.soft_band, -0.5);
}
double lateralVote(const LimitTurnParams& p, double k, double v, const damn_common::DriveModel& drive) {
  return ramp(lateralAccel(drive, k, v) / p.max_lateral_accel, p.soft_band, -1.0);
}
}  // namespace

void limitTurnVotes(const LimitTurnParams& p, const std::vector<double>& turns, double speed, double turn_now,
                    std::vector<float>* votes, const damn_common::DriveModel& drive) {
  const double v = finiteOr(speed, 0.0), k_now = finiteOr(turn_now, 0.0);
  votes->resize(turns.size());
  for (std::size_t i = 0; i < turns.size(); ++i)
    (*votes)[i] = static_cast<float>(std::min(lateralVote(p, turns[i], v, drive), rateVote(p, turns[i], k_now, drive)));
}

void limitSpeedVotes(const LimitTurnParams& p, const std::vector<double>& speeds, double turn_now,
                     std::vector<float>* votes, const damn_common::DriveModel& drive) {
  const double k = finiteOr(turn_now, 0.0);
  votes->resize(speeds.size());
  for (std::size_t i = 0; i < speeds.size(); ++i) {
    const double v = speeds[i];
    double vote = lateralVote(p, k, v, drive);
    if (v > p.max_speed + 1e-9) vote = -1.0;
    (*votes)[i] = static_cast<float>(vote);
  }
}

void limitCoupledVotes(const LimitTurnParams& p, const std::vector<double>& turns, const std::vector<double>& speeds,
                       double turn_now, std::vector<float>* votes, const damn_common::DriveModel& drive) {
  const double k_now = finiteOr(turn_now, 0.0);
  votes->resize(turns.size() * speeds.size());
  for (std::size_t i = 0; i < turns.size(); ++i) {
    const double rate = rateVote(p, turns[i], k_now, drive);
    for (std::size_t j = 0; j < speeds.size(); ++j) {
      const double v = speeds[j];
      double vote = std::min(lateralVote(p, turns[i], v, drive), rate);
      if (v > p.max_speed + 1e-9) vote = -1.0;
      (*votes)[i * speeds.size() + j] = static_cast<float>(vote);
    }
  }
}

}  // namespace damn_behaviors
