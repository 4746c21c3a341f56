#include "damn_planners/astar.h"

#include <algorithm>

#include "damn_planners/heap4.h"

namespace damn_planners {

AStar::AStar(const CostGrid& grid) : grid_(grid) {
  const std::size_t n = static_cast<std::size_t>(grid.size());
  g_.assign(n, kInf);
  parent_.assign(n, -1);
  seen_.assign(n, 0);
  closed_.assign(n, 0);
  grid.copyTo(&cells_, &versions_);  // the first, whole copy; a search copies what changed since
}

double AStar::search(int start, int goal, std::vector<int>* path) {
  if (path) path->clear();
  expansions_ = 0;
  if (++generation_ == 0) {
    std::fill(seen_.begin(), seen_.end(), 0);
    std::fill(closed_.begin(), closed_.end(), 0);
    generation_ = 1;
  }
  heap_.clear();
  const std::size_t si = static_cast<std::size_t>(start);
  g_[si] = 0.0;
  parent_[si] = -1;
  seen_[si] = generation_;
  const int w = grid_.width(), gx = goal % w, gy = goal / w;
  grid_.copyTo(&cells_, &versions_);  // the tiles written since the last search
  const Cost* cells = cells_.data();
  heap_.push_back({grid_.heuristic(start, goal), 0.0, start});
  while (!heap_.empty()) {
    const Entry e = popMin();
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
    const int ux = e.cell % w, uy = e.cell / w;
    grid_.forEachEdge(cells, e.cell, ux, uy, [&](int d, int n, double c) {
      const std::size_t ni = static_cast<std::size_t>(n);
      if (closed_[ni] == generation_) return;
      const double g = e.g + c;
      if (seen_[ni] != generation_ || g < g_[ni]) {
        seen_[ni] = generation_;
        g_[ni] = g;
        parent_[ni] = e.cell;
        const double h = grid_.heuristic(ux + CostGrid::kDx[static_cast<std::size_t>(d)],
                                         uy + CostGrid::kDy[static_cast<std::size_t>(d)], gx, gy);
        pushEntry({g + h, g, n});
      }
    });
  }
  return kInf;
}

// A 4-ary min-heap on f, ties to the larger g (deeper first); stale entries stay in it
// (lazy deletion) and are skipped when popped.
namespace {
template <class E>
bool before(const E& a, const E& b) {
  return a.f < b.f || (a.f == b.f && a.g > b.g);
}
}  // namespace

void AStar::pushEntry(const Entry& e) {
  heap_.push_back(e);
  heap4::siftUp(
      heap_, heap_.size() - 1, e, [](const Entry& a, const Entry& b) { return before(a, b); },
      [this](std::size_t i, const Entry& x) { heap_[i] = x; });
}

AStar::Entry AStar::popMin() {
  const Entry top = heap_.front();
  const Entry e = heap_.back();
  heap_.pop_back();
  if (!heap_.empty())
    heap4::siftDown(
        heap_, 0, e, [](const Entry& a, const Entry& b) { return before(a, b); },
        [this](std::size_t i, const Entry& x) { heap_[i] = x; });
  return top;
}

std::size_t AStar::bytes() const {
  return cells_.capacity() + versions_.capacity() * sizeof(std::uint32_t) + g_.capacity() * sizeof(double) +
         parent_.capacity() * sizeof(std::int32_t) + (seen_.capacity() + closed_.capacity()) * sizeof(std::uint32_t) +
         heap_.capacity() * sizeof(Entry);
}

}  // namespace damn_planners
