#pragma once
// Test references: a from-scratch Dijkstra from the goal over the whole grid (the ground
// truth cost-to-goal of every cell) and a path-cost check.
#include <functional>
#include <queue>
#include <vector>

#include "damn_planners/cost_grid.h"

namespace damn_planners {

inline std::vector<double> dijkstra(const CostGrid& grid, int goal) {
  std::vector<double> d(static_cast<std::size_t>(grid.size()), kInf);
  using QE = std::pair<double, int>;
  std::priority_queue<QE, std::vector<QE>, std::greater<QE>> q;
  d[static_cast<std::size_t>(goal)] = 0.0;
  q.push({0.0, goal});
  while (!q.empty()) {
    const auto [du, u] = q.top();
    q.pop();
    if (du > d[static_cast<std::size_t>(u)]) continue;
    for (int dir = 0; dir < 8; ++dir) {
      const int n = grid.neighbour(u, dir);
      if (n < 0) continue;
      const double c = grid.edgeCost(u, dir, n);  // symmetric: the edge n -> u
      if (du + c < d[static_cast<std::size_t>(n)]) {
        d[static_cast<std::size_t>(n)] = du + c;
        q.push({du + c, n});
      }
    }
  }
  return d;
}

// Sum of edge costs along a path of 8-neighbours (kInf if two cells are not neighbours).
inline double pathCost(const CostGrid& grid, const std::vector<int>& path) {
  double sum = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    int dir = -1;
    for (int d = 0; d < 8; ++d)
      if (grid.neighbour(path[i - 1], d) == path[i]) dir = d;
    if (dir < 0) return kInf;
    sum += grid.edgeCost(path[i - 1], dir, path[i]);
  }
  return sum;
}

}  // namespace damn_planners
