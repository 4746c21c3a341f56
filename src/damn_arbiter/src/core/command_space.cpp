#include "damn_arbiter/command_space.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace damn_arbiter {

int Axis::nearest(double v) const {
  if (!std::isfinite(v)) return 0;
  const long i = std::lround((v - min) / step());
  return static_cast<int>(std::min<long>(std::max<long>(i, 0), count - 1));
}

std::string Axis::check() const {
  if (!std::isfinite(min) || !std::isfinite(max)) return "min and max must be finite";
  if (!(min < max)) return "min must be less than max";
  if (count < 2) return "count must be at least 2";
  return "";
}

CommandSpace::CommandSpace(std::vector<Axis> axes) : axes_(std::move(axes)) {
  if (axes_.empty()) throw std::invalid_argument("command space needs at least one axis");
  strides_.assign(axes_.size(), 1);
  size_ = 1;
  for (std::size_t d = axes_.size(); d-- > 0;) {
    const std::string err = axes_[d].check();
    if (!err.empty()) throw std::invalid_argument("axis " + std::to_string(d) + ": " + err);
    strides_[d] = size_;
    size_ *= static_cast<std::size_t>(axes_[d].count);
  }
}

std::size_t CommandSpace::nearest(const std::vector<double>& point) const {
  std::size_t flat = 0;
  for (std::size_t d = 0; d < axes_.size() && d < point.size(); ++d)
    flat += strides_[d] * static_cast<std::size_t>(axes_[d].nearest(point[d]));
  return flat;
}

}  // namespace damn_arbiter
