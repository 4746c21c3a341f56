#pragma once
// Reading the arc evaluation and obstacle vote parameters (~half_width, ~front, ~rear,
// ~margin, ~horizon, ~step, ~resolution, ~max_overshoot, ~decel, ~min_distance,
// ~clear_distance, ~back_up/...), shared by the behaviors that vote on free arc length
// (ObstacleAvoidance, Geofence). Throws std::runtime_error("~<name>: why").
#include <ros/node_handle.h>

#include "damn_behaviors/arc_evaluator.h"
#include "damn_behaviors/back_up.h"
#include "damn_behaviors/obstacle_votes.h"

namespace damn_behaviors {

void readArcVoteParams(const ros::NodeHandle& pnh, ArcEvaluatorParams* arc, ObstacleVoteParams* votes,
                       BackUpParams* back_up);

}  // namespace damn_behaviors
