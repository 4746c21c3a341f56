#pragma once
// The command mux's stop rule, the last line of defence before the vehicle: the turn and
// speed arbiters' outputs become one command, or a stop (speed 0) when an emergency stop is
// engaged, an arbiter's state is missing or stale, an arbiter has no valid command, or a
// command is not finite. Plain C++, no ROS types; CommandMux calls it for every output.
#include <string>

#include "damn_common/drive_model.h"

namespace damn_arbiter {

struct CommandMuxParams {
  std::string turn_space = "turn";    // reads damn/<turn_space>/state
  std::string speed_space = "speed";  // reads damn/<speed_space>/state
  // A coupled arbiter's space (e.g. "drive"): one state, damn/<coupled_space>/state, gives the
  // command on its turn_space and speed_space axes (one decision); "" = two 1-D arbiters.
  std::string coupled_space = "";
  double state_timeout = 0.5;          // s since the last state of an arbiter before it is stale
  double rate = 10.0;                  // Hz, watchdog: publish a stop when a state is missing
  std::string frame_id = "base_link";  // header.frame_id of damn/command
  damn_common::DriveModel drive;       // ~drive/type, ~drive/half_track: what the turn and speed options mean
  double max_yaw_rate = 0.0;           // rad/s, |yaw rate| limit of the output (both scaled down); 0 = none

  // "name: why" or "".
  std::string check() const;
};

// What the mux knows of one arbiter.
struct ArbiterOutput {
  bool received = false;  // a state has arrived
  double age = 0.0;       // s since it arrived
  bool valid = false;     // the arbiter had a command
  double command = 0.0;   // its command (SI units)
  std::string reason;     // why it had none
};

struct GatedCommand {
  bool valid = false;       // drive; false = stop
  double curvature = 0.0;   // 1/m: the turn arbiter's when it can be trusted, else 0
  double speed = 0.0;       // m/s: the speed arbiter's when valid, else 0
  std::string stop_reason;  // why the vehicle stops ("" when valid)
};

// What the vehicle is told (damn/command and cmd_vel), in base_link.
struct MotionCommand {
  double curvature = 0.0;  // 1/m; 0 in a turn in place
  double speed = 0.0;      // m/s, forward
  double yaw_rate = 0.0;   // rad/s
};

bool stale(const ArbiterOutput& out, double state_timeout);
GatedCommand gateCommand(const ArbiterOutput& turn, const ArbiterOutput& speed, bool estop, double state_timeout);
// The gated turn and speed options as motion under the drive model (drive_model.h): an
// Ackermann command passes through (yaw rate = curvature speed); a differential one's steer
// and wheel speed become speed and yaw rate. A stop (speed 0) never turns in place.
// max_yaw_rate > 0 scales speed and yaw rate down together, keeping the path.
MotionCommand toMotion(const GatedCommand& g, const damn_common::DriveModel& drive, double max_yaw_rate);

}  // namespace damn_arbiter
