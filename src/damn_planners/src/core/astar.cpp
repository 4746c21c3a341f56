#include "damn_planners/astar.h"

#include <algorithm>

namespace damn_planners {

AStar::AStar(const CostGrid& grid) : grid_(grid) {
  const std::size_t n = static_cast<std::size_t>(grid.size());
  g_.assign(n, kInf);
  parent_.assign(n, -1);
  seen_.assign(n, 0);
  closed_.assign(n, 0);
}

double AStar::search(int start, int goal, std::vector<int>* path) {
  if (path) path->clear();
  expansions_ = 0;
  if (++generation_ == 0) {
    std::fill(seen_.begin(), seen_.end(), 0);
    std::fill(closed_.begin(), closed_.end(), 0);
    generation_ = 1;
  }
  // Min-heap on f, ties to the larger g (deeper first).
  const auto worse = [](const Entry& a, const Entry& b) { return a.f > b.f || (a.f == b.f && a.g < b.g); };
  heap_.clear();
  const std::size_t si = static_cast<std::size_t>(start);
  g_[si] = 0.0;
  parent_[si] = -1;
  seen_[si] = generation_;
  heap_.push_back({grid_.heuristic(start, goal), 0.0, start});
  while (!heap_.empty()) {
    std::pop_heap(heap_.begin(), heap_.end(), worse);
    const Entry e = heap_.back();
    heap_.pop_back();
    const std::size_t ui = static_cast<std::size_t>(e.cell);
    if (closed_[ui] == generation_ || e.g > g_[ui]) continue;  // stale entry
    closed_[ui] = generation_;
    ++expansions_;
    if (e.cell == goal) {
      if (path) {
        for (int c = goal; c >= 0; c = parent_[static_cast<std::size_t>(c)]) path->push_back(c);
        std::reverse(path->begin(), path->end());
      }
      return e.g;
    }
    for (int d = 0; d < 8; ++d) {
      const int n = grid_.neighbour(e.cell, d);
      if (n < 0) continue;
      const std::size_t ni = static_cast<std::size_t>(n);
      if (closed_[ni] == generation_) continue;
      const double c = grid_.edgeCost(e.cell, d, n);
      if (c == kInf) continue;
      const double g = e.g + c;
      if (seen_[ni] != generation_ || g < g_[ni]) {
        seen_[ni] = generation_;
        g_[ni] = g;
        parent_[ni] = e.cell;
        heap_.push_back({g + grid_.heuristic(n, goal), g, n});
        std::push_heap(heap_.begin(), heap_.end(), worse);
      }
    }
  }
  return kInf;
}

std::size_t AStar::bytes() const {
  return g_.capacity() * sizeof(double) + parent_.capacity() * sizeof(std::int32_t) +
         (seen_.capacity() + closed_.capacity()) * sizeof(std::uint32_t) + heap_.capacity() * sizeof(Entry);
}

}  // namespace damn_planners
