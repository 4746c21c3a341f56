#include "damn_arbiter/peak.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace damn_arbiter {

namespace {
double distanceInOptions(const CommandSpace& space, std::size_t flat, const std::vector<double>& previous) {
  double d2 = 0.0;
  for (std::size_t d = 0; d < space.dims() && d < previous.size(); ++d) {
    const double diff = (space.value(flat, d) - previous[d]) / space.axis(d).step();
    d2 += diff * diff;
  }
  return d2;
}
}  // namespace

long bestOption(const CommandSpace& space, const std::vector<double>& values, const std::vector<std::uint8_t>& vetoed,
                const std::vector<double>& previous) {
  long best = -1;
  double best_value = -std::numeric_limits<double>::infinity();
  double best_distance = -1.0;  // of `best`, computed at its first tie (most options never tie)
  const bool any_vetoed = !vetoed.empty();
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (any_vetoed && vetoed[i]) continue;
    const double v = values[i];
    if (best < 0 || v > best_value + kTieTolerance) {
      best = static_cast<long>(i);
      best_value = v;
      best_distance = -1.0;
      continue;
    }
    if (v < best_value - kTieTolerance) continue;
    if (best_distance < 0.0) best_distance = distanceInOptions(space, static_cast<std::size_t>(best), previous);
    const double dist = distanceInOptions(space, i, previous);
    if (dist >= best_distance) continue;
    best = static_cast<long>(i);
    best_value = std::max(v, best_value);
    best_distance = dist;
  }
  return best;
}

std::vector<double> refinePeak(const CommandSpace& space, const std::vector<double>& values,
                               const std::vector<std::uint8_t>& vetoed, long peak) {
  std::vector<double> command(space.dims(), 0.0);
  if (peak < 0) return command;
  const std::size_t p = static_cast<std::size_t>(peak);
  for (std::size_t d = 0; d < space.dims(); ++d) {
    const Axis& axis = space.axis(d);
    const int i = space.index(p, d);
    command[d] = axis.value(i);
    if (i == 0 || i == axis.count - 1) continue;
    const std::size_t s = space.stride(d);
    const double ym = values[p - s], y0 = values[p], yp = values[p + s];
    const double curvature = ym - 2.0 * y0 + yp;
    if (!(curvature < 0.0)) continue;  // flat or not a maximum: stay on the option
    double offset = 0.5 * (ym - yp) / curvature;
    offset = std::min(0.5, std::max(-0.5, offset));
    const bool toward_vetoed = !vetoed.empty() && ((offset < 0 && vetoed[p - s]) || (offset > 0 && vetoed[p + s]));
    if (toward_vetoed || !std::isfinite(offset)) offset = 0.0;
    command[d] += offset * axis.step();
  }
  return command;
}

}  // namespace damn_arbiter
