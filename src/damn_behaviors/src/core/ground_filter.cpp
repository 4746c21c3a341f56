#include "damn_behaviors/ground_filter.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>

namespace damn_behaviors {

std::string GroundFilterParams::check() const {
  if (model != "band" && model != "plane" && model != "local") return "ground: must be band, plane or local";
  if (!(max_height > min_height)) return "max_height: must be above min_height";
  if (!(cell > 0)) return "ground_cell: must be > 0 m";
  return "";
}

void obstaclePoints(const GroundFilterParams& p, const std::vector<Point3>& points, const double plane[4],
                    std::vector<Point3>* obstacles) {
  obstacles->clear();
  auto keep = [&](const Point3& q, double h) {
    if (h >= p.min_height && h <= p.max_height) obstacles->push_back(q);
  };
  if (p.model == "band") {
    for (const Point3& q : points) keep(q, q.z);
    return;
  }
  if (p.model == "plane") {
    for (const Point3& q : points) keep(q, plane[0] * q.x + plane[1] * q.y + plane[2] * q.z + plane[3]);
    return;
  }
  // local: lowest z per cell, then the minimum over the 3 x 3 neighbourhood.
  auto key = [](std::int64_t ix, std::int64_t iy) { return (ix << 32) ^ (iy & 0xffffffff); };
  std::unordered_map<std::int64_t, float> lowest;
  lowest.reserve(points.size() / 4 + 16);
  for (const Point3& q : points) {
    const std::int64_t k = key(static_cast<std::int64_t>(std::floor(q.x / p.cell)), static_cast<std::int64_t>(std::floor(q.y / p.cell)));
    auto it = lowest.find(k);
    if (it == lowest.end()) lowest.emplace(k, q.z);
    else it->second = std::min(it->second, q.z);
  }
  for (const Point3& q : points) {
    const auto ix = static_cast<std::int64_t>(std::floor(q.x / p.cell)), iy = static_cast<std::int64_t>(std::floor(q.y / p.cell));
    float ground = q.z;
    for (std::int64_t dx = -1; dx <= 1; ++dx)
      for (std::int64_t dy = -1; dy <= 1; ++dy) {
        auto it = lowest.find(key(ix + dx, iy + dy));
        if (it != lowest.end()) ground = std::min(ground, it->second);
      }
    keep(q, q.z - ground);
  }
}

}  // namespace damn_behaviors
