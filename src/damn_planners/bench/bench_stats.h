#pragma once
// The planner benchmarks' timing and percentile, one definition for bench_replan and
// bench_long_drive (their tables compare).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

namespace damn_planners {
namespace bench {

inline double ms(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

// The value at fraction p (0 .. 1) of the sorted values: the ceil(p n)-th (p = 0: the smallest).
inline double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t i = std::min(v.size() - 1, static_cast<std::size_t>(std::ceil(p * v.size())) - (p > 0 ? 1 : 0));
  return v[i];
}

}  // namespace bench
}  // namespace damn_planners
