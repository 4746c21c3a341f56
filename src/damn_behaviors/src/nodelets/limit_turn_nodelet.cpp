// damn_behaviors/LimitTurn: votes against turns and speeds that violate the vehicle's
// dynamic constraints at its current speed and curvature (core: limit_turn.h).
#include <pluginlib/class_list_macros.hpp>

#include "damn_arbiter/ros_params.h"
#include "damn_behaviors/behavior.h"
#include "damn_behaviors/limit_turn.h"
#include "damn_behaviors/vehicle_state.h"

namespace damn_behaviors {

class LimitTurnNodelet : public Behavior {
  void setup(ros::NodeHandle& nh, ros::NodeHandle& pnh) override {
    using damn_arbiter::readParam;
    readParam(pnh, "max_lateral_accel", &p_.max_lateral_accel);
    readParam(pnh, "max_curvature_rate", &p_.max_curvature_rate);
    readParam(pnh, "reaction_time", &p_.reaction_time);
    readParam(pnh, "soft_band", &p_.soft_band);
    readParam(pnh, "max_speed", &p_.max_speed);
    const std::string err = p_.check();
    if (!err.empty()) throw std::runtime_error("~" + err);
    turn_ = &addSpace("turn", -0.2, 0.2, 81);
    speed_ = &addSpace("speed", 0.0, 5.0, 51);
    vehicle_.subscribe(nh, &mutex(), [this](const std::string& s, const std::string& r) { reportBadInput(s, r); });
  }

  bool vote(const ros::Time&) override {
    if (!vehicle_.hasOdometry()) return false;
    limitTurnVotes(p_, turn_->values, vehicle_.speed(), vehicle_.curvature(), &turn_->votes);
    limitSpeedVotes(p_, speed_->values, vehicle_.curvature(), &speed_->votes);
    return true;
  }

  LimitTurnParams p_;
  Space *turn_ = nullptr, *speed_ = nullptr;
  VehicleState vehicle_;
};

}  // namespace damn_behaviors

PLUGINLIB_EXPORT_CLASS(damn_behaviors::LimitTurnNodelet, nodelet::Nodelet)
