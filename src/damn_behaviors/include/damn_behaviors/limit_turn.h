#pragma once
// LimitTurn (paper, sec. 2.2): votes against commands that violate the vehicle's dynamic
// constraints at its current state. It never votes for anything (0 = no opinion).
//   turn option k:  lateral acceleration |k| v^2 > max_lateral_accel        -> -1
//                   ... within the last `soft_band` fraction of the limit    -> ramps 0 .. -1
//                   |k - k_now| > max_curvature_rate * reaction_time         -> ramps 0 .. -0.5
//                   (soft: the steering gets there, only later)
//   speed option v: |k_now| v^2 > max_lateral_accel (same ramp), v > max_speed -> -1
//   coupled (turn k, speed v): the lateral acceleration ramp of |k| v^2, the steering rate term
//                   of k, and -1 above max_speed, the lowest of them (paper sec. 2.4: a turn
//                   is too sharp only at some speeds)
// On a differential drive (drive_model.h) the options are steer u and wheel speed s, the
// lateral acceleration is v w = s^2 (1 - |u|) |u| / h, and there is no steering rate term.
#include <string>
#include <vector>

#include "damn_common/drive_model.h"

namespace damn_behaviors {

struct LimitTurnParams {
  double max_lateral_accel = 2.0;   // m/s^2
  double max_curvature_rate = 0.1;  // 1/m per s, how fast the steering changes curvature
  double reaction_time = 0.5;       // s, curvature change that should be reachable within this
  double soft_band = 0.2;           // fraction of a limit over which votes ramp to the limit's vote
  double max_speed = 5.0;           // m/s

  std::string check() const;
};

// turns: the turn options; speed and turn_now: the present speed and turn in the same units.
void limitTurnVotes(const LimitTurnParams& p, const std::vector<double>& turns, double speed, double turn_now,
                    std::vector<float>* votes, const damn_common::DriveModel& drive = {});
void limitSpeedVotes(const LimitTurnParams& p, const std::vector<double>& speeds, double turn_now,
                     std::vector<float>* votes, const damn_common::DriveModel& drive = {});

// Row-major over turns x speeds (speed fastest).
void limitCoupledVotes(const LimitTurnParams& p, const std::vector<double>& turns, const std::vector<double>& speeds,
                       double turn_now, std::vector<float>* votes, const damn_common::DriveModel& drive = {});

}  // namespace damn_behaviors
