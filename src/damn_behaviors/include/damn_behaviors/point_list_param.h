#pragma once
// Reading a list of [x, y] points from a parameter (~goals, ~polygon). Throws
// std::runtime_error("~<name>[i]: why") for a malformed or non-finite entry.
#include <ros/node_handle.h>

#include <array>
#include <string>
#include <vector>

namespace damn_behaviors {

// false (and *out untouched) if the parameter is not set.
bool readPointList(const ros::NodeHandle& pnh, const std::string& name, std::vector<std::array<double, 2>>* out);

}  // namespace damn_behaviors
