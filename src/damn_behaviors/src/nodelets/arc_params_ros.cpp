#include "damn_behaviors/arc_params_ros.h"

#include <stdexcept>

#include "damn_arbiter/ros_params.h"

namespace damn_behaviors {

void readArcVoteParams(const ros::NodeHandle& pnh, ArcEvaluatorParams* arc, ObstacleVoteParams* votes,
                       BackUpParams* back_up) {
  using damn_arbiter::readParam;
  readParam(pnh, "half_width", &arc->half_width);
  readParam(pnh, "front", &arc->front);
  readParam(pnh, "rear", &arc->rear);
  readParam(pnh, "margin", &arc->margin);
  readParam(pnh, "horizon", &arc->horizon);
  readParam(pnh, "step", &arc->step);
  readParam(pnh, "resolution", &arc->resolution);
  readParam(pnh, "max_overshoot", &arc->max_overshoot);
  readParam(pnh, "decel", &votes->decel);
  readParam(pnh, "min_distance", &votes->min_distance);
  readParam(pnh, "clear_distance", &votes->clear_distance);
  readParam(pnh, "back_up/enabled", &back_up->enabled);
  readParam(pnh, "back_up/speed", &back_up->speed);
  readParam(pnh, "back_up/stuck_time", &back_up->stuck_time);
  readParam(pnh, "back_up/escape_distance", &back_up->escape_distance);
  readParam(pnh, "back_up/max_distance", &back_up->max_distance);
  readParam(pnh, "back_up/stopped_speed", &back_up->stopped_speed);
  readParam(pnh, "back_up/stuck_speed", &back_up->stuck_speed);
  readParam(pnh, "back_up/dead_end_memory", &back_up->dead_end_memory);
  readParam(pnh, "back_up/dead_end_width", &back_up->dead_end_width);
  for (const std::string& err : {arc->check(), votes->check(), back_up->check()})
    if (!err.empty()) throw std::runtime_error("~" + err);
}

}  // namespace damn_behaviors
