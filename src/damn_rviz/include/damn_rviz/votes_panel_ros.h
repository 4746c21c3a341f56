#pragma once
// The VotesPanel's conversions between ROS messages and its plain structs.
#include <damn_msgs/ArbiterState.h>
#include <damn_msgs/SetWeights.h>

#include <string>

#include "damn_rviz/votes_chart_data.h"

namespace damn_rviz {

// Fills `out` from a state; returns "" or why the state cannot be shown (validateState(),
// then checkChartData()). `out` is only meaningful when "" is returned.
std::string chartDataFromState(const damn_msgs::ArbiterState& state, VotesChartData* out);

damn_msgs::SetWeights::Request toServiceRequest(const WeightsRequest& r);

}  // namespace damn_rviz
