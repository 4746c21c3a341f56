#include "damn_planners/dstar_lite.h"

#include <algorithm>
#include <cmath>

namespace damn_planners {

DStarLite::DStarLite(const CostGrid& grid) : grid_(grid) {
  const std::size_t n = static_cast<std::size_t>(grid.size());
  g_.assign(n, kInf);
  rhs_.assign(n, kInf);
  stamp_.assign(n, 0);
  open_.resize(grid.size());
}

void DStarLite::reset(int start, int goal) {
  std::fill(g_.begin(), g_.end(), kInf);
  std::fill(rhs_.begin(), rhs_.end(), kInf);
  open_.clear();
  start_ = last_ = start;
  goal_ = goal;
  km_ = 0.0;
  next_target_ = 0;
  rhs_[static_cast<std::size_t>(goal)] = 0.0;
  open_.push(goal, {grid_.heuristic(start, goal), 0.0});
  stats_ = {};
}

void DStarLite::moveStart(int start) { start_ = start; }

Key DStarLite::calculateKey(int s) const {
  const std::size_t i = static_cast<std::size_t>(s);
  const double m = std::min(g_[i], rhs_[i]);
  return {m + grid_.heuristic(start_, s) + km_, m};
}

double DStarLite::bestRhs(int s) const {
  double best = kInf;
  for (int d = 0; d < 8; ++d) {
    const int n = grid_.neighbour(s, d);
    if (n < 0) continue;
    const double gn = g_[static_cast<std::size_t>(n)];
    if (gn == kInf) continue;
    best = std::min(best, grid_.edgeCost(s, d, n) + gn);
  }
  return best;
}

void DStarLite::updateVertex(int s) {
  const std::size_t i = static_cast<std::size_t>(s);
  if (g_[i] != rhs_[i]) open_.push(s, calculateKey(s));
  else open_.remove(s);
}

void DStarLite::cellsChanged(const std::vector<int>& cells) {
  if (!initialized()) return;
  if (start_ != last_) {  // lazily, as in the paper: k_m grows when costs change
    km_ += grid_.heuristic(last_, start_);
    last_ = start_;
  }
  if (++stamp_now_ == 0) {  // wrapped: forget old stamps
    std::fill(stamp_.begin(), stamp_.end(), 0);
    stamp_now_ = 1;
  }
  for (const int c : cells) {
    for (int d = -1; d < 8; ++d) {
      const int u = d < 0 ? c : grid_.neighbour(c, d);
      if (u < 0) continue;
      std::uint32_t& st = stamp_[static_cast<std::size_t>(u)];
      if (st == stamp_now_) continue;
      st = stamp_now_;
      if (u != goal_) rhs_[static_cast<std::size_t>(u)] = bestRhs(u);
      updateVertex(u);
      ++stats_.updates;
    }
  }
}

namespace {
// A consistent cell's g is final once its key is below the queue's top key. Keys that tie
// in k1 are common (sums of sqrt(2) steps and octile heuristics) and rounding can flip
// them, or leave a queued key a hair above its true value after the start moved: a k1
// within rounding error of the top's counts as not yet below it, so the search expands
// the whole tie first.
bool keyBelow(const Key& a, const Key& top) {
  return a.k1 < top.k1 - 1e-9 * std::max(1.0, std::abs(top.k1));
}
}  // namespace

bool DStarLite::exact(int cell) const {
  const std::size_t i = static_cast<std::size_t>(cell);
  if (g_[i] != rhs_[i]) return false;
  return open_.empty() || keyBelow(calculateKey(cell), open_.topKey());
}

bool DStarLite::satisfied(int s) const {
  const std::size_t i = static_cast<std::size_t>(s);
  return g_[i] == rhs_[i] && keyBelow(calculateKey(s), open_.topKey());
}

bool DStarLite::needsWork() {
  if (!satisfied(start_)) return true;
  // Targets: resume at the first one not yet satisfied.
  for (; next_target_ < targets_.size(); ++next_target_) {
    const int t = targets_[next_target_];
    if (t < 0 || t >= grid_.size() || grid_.lethal(t)) continue;  // never consistent-finite: skip
    if (!satisfied(t)) return true;
  }
  return false;
}

bool DStarLite::plan() {
  if (!initialized()) return false;
  if (start_ != last_) {
    km_ += grid_.heuristic(last_, start_);
    last_ = start_;
  }
  stats_.expansions = 0;
  for (;;) {
    next_target_ = 0;
    while (!open_.empty() && needsWork()) {
      const int u = open_.top();
      const std::size_t ui = static_cast<std::size_t>(u);
      const Key k_old = open_.topKey(), k_new = calculateKey(u);
      ++stats_.expansions;
      if (k_old < k_new) {
        open_.push(u, k_new);
      } else if (g_[ui] > rhs_[ui]) {  // overconsistent: settle
        g_[ui] = rhs_[ui];
        open_.remove(u);
        const double gu = g_[ui];
        for (int d = 0; d < 8; ++d) {
          const int s = grid_.neighbour(u, d);
          if (s < 0 || s == goal_) continue;
          const double c = grid_.edgeCost(u, d, s);  // symmetric: c(s, u)
          const std::size_t si = static_cast<std::size_t>(s);
          if (c + gu < rhs_[si]) {
            rhs_[si] = c + gu;
            updateVertex(s);
          }
        }
      } else {  // underconsistent: raise
        const double g_old = g_[ui];
        g_[ui] = kInf;
        updateVertex(u);
        for (int d = 0; d < 8; ++d) {
          const int s = grid_.neighbour(u, d);
          if (s < 0 || s == goal_) continue;
          const std::size_t si = static_cast<std::size_t>(s);
          if (rhs_[si] == grid_.edgeCost(u, d, s) + g_old) {
            rhs_[si] = bestRhs(s);
            updateVertex(s);
          }
        }
      }
    }
    // Expanding for a later target cannot unsettle an earlier one, but check once more.
    next_target_ = 0;
    if (open_.empty() || !needsWork()) break;
  }
  total_expansions_ += stats_.expansions;
  stats_.updates = 0;
  return reachable();
}

bool DStarLite::path(std::vector<int>* cells) const {
  cells->clear();
  if (!initialized() || !reachable()) return false;
  int cur = start_;
  cells->push_back(cur);
  for (int steps = 0; cur != goal_; ++steps) {
    if (steps > grid_.size()) return false;
    double best = kInf;
    int next = -1;
    for (int d = 0; d < 8; ++d) {
      const int n = grid_.neighbour(cur, d);
      if (n < 0) continue;
      const double c = grid_.edgeCost(cur, d, n) + g_[static_cast<std::size_t>(n)];
      if (c < best) {
        best = c;
        next = n;
      }
    }
    if (next < 0) return false;
    cur = next;
    cells->push_back(cur);
  }
  return true;
}

std::size_t DStarLite::bytes() const {
  return (g_.capacity() + rhs_.capacity()) * sizeof(double) + stamp_.capacity() * sizeof(std::uint32_t) +
         open_.bytes() + targets_.capacity() * sizeof(int);
}

}  // namespace damn_planners

namespace damn_planners {

std::string DStarLite::checkInvariants() const {
  for (int s = 0; s < grid_.size(); ++s) {
    const std::size_t i = static_cast<std::size_t>(s);
    const double want = s == goal_ ? 0.0 : bestRhs(s);
    if (rhs_[i] != want) return "cell " + std::to_string(s) + ": rhs " + std::to_string(rhs_[i]) + " != " + std::to_string(want);
    if ((g_[i] != rhs_[i]) != open_.contains(s)) return "cell " + std::to_string(s) + ": queued iff inconsistent violated";
  }
  return "";
}

}  // namespace damn_planners
