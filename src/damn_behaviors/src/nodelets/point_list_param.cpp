#include "damn_behaviors/point_list_param.h"

#include <cmath>

#include "damn_arbiter/ros_params.h"

namespace damn_behaviors {

using damn_arbiter::failParam;

bool readPointList(const ros::NodeHandle& pnh, const std::string& name, std::vector<std::array<double, 2>>* out) {
  XmlRpc::XmlRpcValue list;
  if (!pnh.getParam(name, list)) return false;
  if (list.getType() != XmlRpc::XmlRpcValue::TypeArray) failParam(name, "must be a list of [x, y] in the map frame");
  out->clear();
  for (int i = 0; i < list.size(); ++i) {
    const std::string entry = name + "[" + std::to_string(i) + "]";
    if (list[i].getType() != XmlRpc::XmlRpcValue::TypeArray || list[i].size() != 2) failParam(entry, "must be [x, y]");
    std::array<double, 2> xy{};
    for (int j = 0; j < 2; ++j) {
      XmlRpc::XmlRpcValue& v = list[i][j];
      if (v.getType() == XmlRpc::XmlRpcValue::TypeDouble) xy[j] = static_cast<double>(v);
      else if (v.getType() == XmlRpc::XmlRpcValue::TypeInt) xy[j] = static_cast<int>(v);
      else failParam(entry, "must be two numbers");
      if (!std::isfinite(xy[j])) failParam(entry, "must be finite");
    }
    out->push_back(xy);
  }
  return true;
}

}  // namespace damn_behaviors
