#include "damn_behaviors/arc_params_ros.h"

#include <stdexcept>

#include "damn_arbiter/ros_params.h"

namespace damn_behaviors {

void readArcVoteParams(const ros::NodeHandle& pnh, ArcEvaluatorParams* arc, ObstacleVoteParams* votes) {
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
  for (const std::string& err : {arc->check(), votes->check()})
    if (!err.empty()) throw std::runtime_error("~" + err);
}

}  // namespace damn_behaviors
