// damn_behaviors/LimitTurn: votes against turns and speeds that violate the vehicle's
// dynamic constraints at its current speed and curvature (core: limit_turn.h).
#include <pluginlib/class_list_macros.hpp>

#include <cmath>

#include "damn_behaviors/behavior.h"
#include "damn_behaviors/limit_turn.h"
#include "damn_common/drive_model_ros.h"
#include "damn_common/params.h"
#include "damn_common/vehicle_state.h"

namespace damn_behaviors {

class LimitTurnNodelet : public Behavior {
  void setup(ros::NodeHandle& nh, ros::NodeHandle& pnh) override {
    using damn_common::readParam;
    readParam(pnh, "max_lateral_accel", &p_.max_lateral_accel);
    readParam(pnh, "max_curvature_rate", &p_.max_curvature_rate);
    readParam(pnh, "reaction_time", &p_.reaction_time);
    readParam(pnh, "soft_band", &p_.soft_band);
    readParam(pnh, "max_speed", &p_.max_speed);
    damn_common::checkOrFail(p_.check());
    drive_ = damn_common::readDriveModel(pnh);
    turn_ = &addSpace(drive_.turnSpace());
    // The whole speed space, reverse too: lateral acceleration grows with speed squared
    // whichever way the vehicle drives.
    speed_ = &addSpace(drive_.speedSpace());
    grid_ = addCoupledGrid(turn_, speed_);  // ~coupled_space
    vehicle_.subscribe(nh, reporter());
  }

  bool vote(const ros::Time&) override {
    if (!vehicle_.hasOdometry()) return false;
    const double turn_now = drive_.turnOf(vehicle_.commandedCurvature());
    // The speed in the speed space's units: a differential drive's is its faster wheel's.
    const double speed_now = drive_.differential()
                                 ? std::abs(vehicle_.speed()) + std::abs(vehicle_.yawRate()) * drive_.half_track
                                 : vehicle_.speed();
    if (grid_) {
      limitCoupledVotes(p_, turn_->values, speed_->values, turn_now, &grid_->votes, drive_);
      return true;
    }
    limitTurnVotes(p_, turn_->values, speed_now, turn_now, &turn_->votes, drive_);
    limitSpeedVotes(p_, speed_->values, turn_now, &speed_->votes, drive_);
    return true;
  }

  LimitTurnParams p_;
  damn_common::DriveModel drive_;  // ~drive/type, ~drive/half_track
  Space *turn_ = nullptr, *speed_ = nullptr;
  Grid* grid_ = nullptr;  // ~coupled_space set: the votes are this grid
  damn_common::VehicleState vehicle_;
};

}  // namespace damn_behaviors

PLUGINLIB_EXPORT_CLASS(damn_behaviors::LimitTurnNodelet, nodelet::Nodelet)
