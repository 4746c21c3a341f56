#include "damn_planners/cost_grid.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace damn_planners {

constexpr std::array<int, 8> CostGrid::kDx;
constexpr std::array<int, 8> CostGrid::kDy;

std::string CostGridParams::check() const {
  if (!(cost_weight >= 0) || !std::isfinite(cost_weight)) return "cost_weight: must be a finite number >= 0";
  if (!(unknown_cost >= 0) || !std::isfinite(unknown_cost)) return "unknown_cost: must be a finite number >= 0";
  return "";
}

CostGrid::CostGrid(int width, int height, const CostGridParams& params, Cost fill) : w_(width), h_(height) {
  if (width <= 0 || height <= 0) throw std::invalid_argument("CostGrid: width and height must be > 0");
  const std::string err = params.check();
  if (!err.empty()) throw std::invalid_argument("CostGrid: " + err);
  cells_.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), fill);
  for (int c = 0; c <= kMaxWeighted; ++c) mult_[static_cast<std::size_t>(c)] = 1.0 + params.cost_weight * c / kMaxWeighted;
  mult_[kLethal] = kInf;
  mult_[kUnknown] = 1.0 + params.unknown_cost;
  min_mult_ = std::min(1.0, mult_[kUnknown]);
}

double CostGrid::edgeCost(int i, int dir, int n) const {
  const double mi = mult_[at(i)], mn = mult_[at(n)];
  if (std::isinf(mi) || std::isinf(mn)) return kInf;
  if (dir & 1) {  // diagonal: no cutting a lethal corner
    const int x = cellX(i), y = cellY(i);
    if (lethal(index(x + kDx[static_cast<std::size_t>(dir)], y)) || lethal(index(x, y + kDy[static_cast<std::size_t>(dir)])))
      return kInf;
    return M_SQRT2 * 0.5 * (mi + mn);
  }
  return 0.5 * (mi + mn);
}

double CostGrid::heuristic(int a, int b) const {
  const int dx = std::abs(cellX(a) - cellX(b)), dy = std::abs(cellY(a) - cellY(b));
  const int lo = std::min(dx, dy), hi = std::max(dx, dy);
  return min_mult_ * ((M_SQRT2 - 1.0) * lo + hi);
}

}  // namespace damn_planners
