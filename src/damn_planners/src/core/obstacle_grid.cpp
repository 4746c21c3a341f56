#include "damn_planners/obstacle_grid.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace damn_planners {

std::string ObstacleGridParams::check() const {
  const auto finite = [](double v) { return std::isfinite(v); };
  if (!(resolution > 0) || !finite(resolution)) return "resolution: must be > 0 m";
  if (!finite(origin_x) && !centre_on_first_pose) return "origin_x: must be finite";
  if (!finite(origin_y) && !centre_on_first_pose) return "origin_y: must be finite";
  if (!(width >= resolution) || !finite(width)) return "width: must be >= resolution";
  if (!(height >= resolution) || !finite(height)) return "height: must be >= resolution";
  if (std::lround(width / resolution) * static_cast<double>(std::lround(height / resolution)) >= 2147483648.0)
    return "width: grid of 2^31 cells or more";
  if (!(inflation >= 0) || !finite(inflation)) return "inflation: must be >= 0 m";
  if (!(cost_radius >= 0) || !finite(cost_radius)) return "cost_radius: must be >= 0 m";
  if (min_hits < 1 || min_hits > 254) return "min_hits: must be 1 .. 254";
  return costs.check();
}

namespace {
ObstacleGridParams checked(const ObstacleGridParams& p) {
  const std::string err = p.check();
  if (!err.empty()) throw std::invalid_argument(err);
  return p;
}
}  // namespace

ObstacleGrid::ObstacleGrid(const ObstacleGridParams& params)
    : p_(checked(params)),
      grid_(static_cast<int>(std::lround(params.width / params.resolution)),
            static_cast<int>(std::lround(params.height / params.resolution)), params.costs),
      placed_(!params.centre_on_first_pose),
      tiles_(grid_.width(), grid_.height(), grid_.tiles().bits()) {
  hits_.assign(static_cast<std::size_t>(tiles_.tileCells()), 0);  // slot 0
  last_scan_.assign(static_cast<std::size_t>(tiles_.tileCells()), 0);
  const double outer = p_.inflation + p_.cost_radius;
  const int r = static_cast<int>(std::ceil(outer / p_.resolution));
  for (int dy = -r; dy <= r; ++dy)
    for (int dx = -r; dx <= r; ++dx) {
      const double d = std::hypot(dx, dy) * p_.resolution;
      if (d > outer) continue;
      Cost c = kLethal;
      if (d > p_.inflation)
        c = static_cast<Cost>(std::lround(kMaxWeighted * (1.0 - (d - p_.inflation) / p_.cost_radius)));
      if (c == 0) continue;
      disc_.push_back({dx, dy, c});
    }
}

bool ObstacleGrid::placeAround(double x, double y) {
  if (placed_) return true;
  if (!std::isfinite(x) || !std::isfinite(y)) return false;
  // On a whole cell of the map frame, so that cells line up with those of a fixed grid.
  p_.origin_x = std::floor((x - 0.5 * p_.width) / p_.resolution) * p_.resolution;
  p_.origin_y = std::floor((y - 0.5 * p_.height) / p_.resolution) * p_.resolution;
  placed_ = true;
  return true;
}

int ObstacleGrid::ensureHits(int cell) {
  const int x = grid_.cellX(cell), y = grid_.cellY(cell);
  if (tiles_.slot(x, y) == 0) {
    tiles_.allocate(x, y);
    hits_.resize(hits_.size() + static_cast<std::size_t>(tiles_.tileCells()), 0);
    last_scan_.resize(last_scan_.size() + static_cast<std::size_t>(tiles_.tileCells()), 0);
  }
  return tiles_.address(x, y);
}

int ObstacleGrid::cellAt(double x, double y) const {
  if (!placed_) return -1;
  const double fx = (x - p_.origin_x) / p_.resolution, fy = (y - p_.origin_y) / p_.resolution;
  if (!(fx >= 0 && fy >= 0 && fx < grid_.width() && fy < grid_.height())) return -1;
  return grid_.index(static_cast<int>(fx), static_cast<int>(fy));
}

WorldPoint ObstacleGrid::centre(int cell) const {
  return {p_.origin_x + (grid_.cellX(cell) + 0.5) * p_.resolution,
          p_.origin_y + (grid_.cellY(cell) + 0.5) * p_.resolution};
}

void ObstacleGrid::markObstacle(int cell) {
  hits_[static_cast<std::size_t>(ensureHits(cell))] = 255;
  ++obstacles_;
  const int cx = grid_.cellX(cell), cy = grid_.cellY(cell);
  for (const Offset& o : disc_) {
    const int x = cx + o.dx, y = cy + o.dy;
    if (!grid_.inside(x, y)) continue;
    const int i = grid_.index(x, y);
    const Cost old = grid_.at(i);
    if (old == kLethal) continue;
    if (old != kUnknown && old >= o.cost) continue;
    grid_.set(i, o.cost);
    changed_.push_back(i);
  }
}

void ObstacleGrid::addScan(const std::vector<WorldPoint>& points) {
  if (++scan_ == 0) {
    std::fill(last_scan_.data(), last_scan_.data() + last_scan_.size(), 0u);
    scan_ = 1;
  }
  for (const WorldPoint& p : points) {
    const int c = cellAt(p.x, p.y);
    if (c < 0) continue;
    const int a0 = hitsAddress(c);
    if (hits_[static_cast<std::size_t>(a0)] == 255 || last_scan_[static_cast<std::size_t>(a0)] == scan_) continue;
    const std::size_t a = static_cast<std::size_t>(ensureHits(c));
    last_scan_[a] = scan_;
    if (++hits_[a] >= p_.min_hits) markObstacle(c);
  }
}

void ObstacleGrid::addObstacles(const std::vector<WorldPoint>& points) {
  for (const WorldPoint& p : points) {
    const int c = cellAt(p.x, p.y);
    if (c >= 0 && hits_[static_cast<std::size_t>(hitsAddress(c))] != 255) markObstacle(c);
  }
}

std::vector<int> ObstacleGrid::takeChanged() {
  std::vector<int> out;
  out.swap(changed_);
  return out;
}

}  // namespace damn_planners
