#include "damn_behaviors/params_ros.h"

#include "damn_common/params.h"

namespace damn_behaviors {

void readArcVoteParams(const ros::NodeHandle& pnh, ArcEvaluatorParams* arc, ObstacleVoteParams* votes,
                       BackUpParams* back_up) {
  using damn_common::readParam;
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
  readParam(pnh, "latency", &votes->latency);
  readParam(pnh, "back_up/enabled", &back_up->enabled);
  readParam(pnh, "back_up/speed", &back_up->speed);
  readParam(pnh, "back_up/stuck_time", &back_up->stuck_time);
  readParam(pnh, "back_up/escape_distance", &back_up->escape_distance);
  readParam(pnh, "back_up/max_distance", &back_up->max_distance);
  readParam(pnh, "back_up/stopped_speed", &back_up->stopped_speed);
  readParam(pnh, "back_up/stuck_speed", &back_up->stuck_speed);
  readParam(pnh, "back_up/dead_end_memory", &back_up->dead_end_memory);
  readParam(pnh, "back_up/dead_end_width", &back_up->dead_end_width);
  for (const std::string& err : {arc->check(), votes->check(), back_up->check()}) damn_common::checkOrFail(err);
}

ObstacleMemoryParams readObstacleMemoryParams(const ros::NodeHandle& pnh) {
  using damn_common::readParam;
  ObstacleMemoryParams p;
  readParam(pnh, "memory/resolution", &p.resolution);
  readParam(pnh, "memory/max_age", &p.max_age);
  readParam(pnh, "memory/radius", &p.radius);
  damn_common::checkOrFail(p.check());
  return p;
}

}  // namespace damn_behaviors
