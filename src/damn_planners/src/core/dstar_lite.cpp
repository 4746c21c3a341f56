#include "damn_planners/dstar_lite.h"

#include <algorithm>
#include <cmath>

namespace damn_planners {

DStarLite::DStarLite(const CostGrid& grid) : grid_(grid), w_(grid.width()) {
  const std::size_t n = static_cast<std::size_t>(grid.size());
  node_.assign(n, {kInf, kInf});
  cells_ = grid.cells();
  open_.resize(grid.size());
}

void DStarLite::reset(int start, int goal) {
  std::fill(node_.begin(), node_.end(), Node{kInf, kInf});
  cells_ = grid_.cells();
  open_.clear();
  start_ = last_ = start;
  sx_ = grid_.cellX(start);
  sy_ = grid_.cellY(start);
  goal_ = goal;
  km_ = 0.0;
  next_target_ = 0;
  node_[static_cast<std::size_t>(goal)].rhs = 0.0;
  open_.push(goal, calculateKey(goal, grid_.cellX(goal), grid_.cellY(goal)));
  stats_ = {};
}

void DStarLite::moveStart(int start) {
  start_ = start;
  sx_ = grid_.cellX(start);
  sy_ = grid_.cellY(start);
}

void DStarLite::setTargets(const std::vector<int>& cells) {
  targets_.clear();
  for (const int c : cells) {
    if (c < 0 || c >= grid_.size()) continue;  // never consistent-finite: skip
    targets_.push_back({c, grid_.cellX(c), grid_.cellY(c)});
  }
}

// Lazily, as in the paper: k_m grows when costs change or a plan starts.
inline void DStarLite::shiftKeys() {
  if (start_ == last_) return;
  km_ += grid_.heuristic(last_, start_);
  last_ = start_;
}

inline double DStarLite::bestRhs(int s, int x, int y) const {
  double best = kInf;
  grid_.forEachEdge(cells_.data(), s, x, y, [&](int, int n, double c) {
    const double v = c + node_[static_cast<std::size_t>(n)].g;
    if (v < best) best = v;
  });
  return best;
}

inline void DStarLite::updateVertex(int s, int x, int y) {
  const Node& n = node_[static_cast<std::size_t>(s)];
  if (n.g != n.rhs) open_.push(s, calculateKey(s, x, y));
  else open_.remove(s);
}

void DStarLite::cellsChanged(const std::vector<int>& cells) {
  if (!initialized()) {
    cells_ = grid_.cells();
    return;
  }
  shiftKeys();
  const int h = grid_.height(), n_cells = grid_.size();
  int deps[16];  // tails whose rhs came through an edge that gets dearer
  for (const int c : cells) {
    if (c < 0 || c >= n_cells) continue;
    const std::size_t ci = static_cast<std::size_t>(c);
    const Cost old_c = cells_[ci], new_c = grid_.at(c);
    if (old_c == new_c) continue;  // a duplicate, or not changed
    if (grid_.multiplier(old_c) == grid_.multiplier(new_c)) {  // e.g. unknown -> free: no edge changes
      cells_[ci] = new_c;
      continue;
    }
    // A change moves every edge it touches the same way: those into and out of c, and if
    // c's lethality changes, the diagonals between its orthogonal neighbours that cut its
    // corner. Only edges whose head has a finite g can give their tail its rhs.
    Node& nc = node_[ci];
    const double gc = nc.g;  // c's g before the change (a new lethal cell is settled below)
    const bool dearer = grid_.multiplier(new_c) > grid_.multiplier(old_c);
    const bool toggles = (old_c == kLethal) != (new_c == kLethal);
    if (dearer && gc == kInf && nc.rhs == kInf && !toggles) {  // outside the search so far: nothing depends on c
      cells_[ci] = new_c;
      continue;
    }
    const int x = c % w_, y = c / w_;
    const bool interior = x > 0 && y > 0 && x < w_ - 1 && y < h - 1;
    // Calls f(tail, dir, head) for the changed edges whose head has a finite g, on the
    // costs in cells_ at the time of the call.
    const auto forChangedEdges = [&](auto&& f) {
      if (gc < kInf) {
        for (int d = 0; d < 8; ++d) {
          const std::size_t du = static_cast<std::size_t>(d);
          if (!interior && !grid_.inside(x + CostGrid::kDx[du], y + CostGrid::kDy[du])) continue;
          const int n = c + grid_.offset(d);
          if (n != goal_) f(n, (d + 4) & 7, c);
        }
      }
      if (!toggles) return;
      for (int k = 0; k < 8; k += 2) {  // the orthogonal neighbours k and k + 2 (E-N, N-W, W-S, S-E)
        const std::size_t ku = static_cast<std::size_t>(k), k2 = static_cast<std::size_t>((k + 2) & 7);
        if (!interior && (!grid_.inside(x + CostGrid::kDx[ku], y + CostGrid::kDy[ku]) ||
                          !grid_.inside(x + CostGrid::kDx[k2], y + CostGrid::kDy[k2])))
          continue;
        const int a = c + grid_.offset(k), b = c + grid_.offset(static_cast<int>(k2));
        // a -> b is the diagonal k + 3 (E -> N is (-1, +1), direction 3), b -> a its opposite.
        const int dab = (k + 3) & 7;
        if (a != goal_ && node_[static_cast<std::size_t>(b)].g < kInf) f(a, dab, b);
        if (b != goal_ && node_[static_cast<std::size_t>(a)].g < kInf) f(b, (dab + 4) & 7, a);
      }
    };
    int n_deps = 0;
    if (dearer) {  // matters only where the tail's rhs came through the edge: found on the old costs
      forChangedEdges([&](int u, int dir, int v) {
        const double old_cost = grid_.edgeCost(cells_.data(), u, dir, v);
        if (old_cost < kInf && node_[static_cast<std::size_t>(u)].rhs == old_cost + node_[static_cast<std::size_t>(v)].g)
          deps[n_deps++] = u;
      });
      cells_[ci] = new_c;
    } else {  // cheaper: can only lower the tail's rhs
      cells_[ci] = new_c;
      forChangedEdges([&](int u, int dir, int v) {
        const double r = grid_.edgeCost(cells_.data(), u, dir, v) + node_[static_cast<std::size_t>(v)].g;
        Node& nu = node_[static_cast<std::size_t>(u)];
        if (r < nu.rhs) {
          nu.rhs = r;
          updateVertex(u, u % w_, u / w_);
          ++stats_.updates;
        }
      });
    }
    const bool settle = new_c == kLethal && c != goal_;
    if (!settle && c != goal_ && !(dearer && nc.rhs == kInf)) {  // c's own rhs: dearer edges cannot lower an infinite one
      const double r = bestRhs(c, x, y);
      ++stats_.updates;
      if (r != nc.rhs) {
        nc.rhs = r;
        updateVertex(c, x, y);
      }
    }
    for (int e = 0; e < n_deps; ++e) {
      const int u = deps[e], ux = u % w_, uy = u / w_;
      Node& nu = node_[static_cast<std::size_t>(u)];
      const double r = bestRhs(u, ux, uy);
      ++stats_.updates;
      if (r != nu.rhs) {
        nu.rhs = r;
        updateVertex(u, ux, uy);
      }
    }
    if (settle) {
      // Every edge into and out of a lethal cell is infinite, so its g is too and, once the
      // edges above are updated (with its old g), no neighbour's rhs depends on it: settled
      // here rather than raised by an expansion in plan(), one per new obstacle cell.
      nc.g = nc.rhs = kInf;
      open_.remove(c);
      ++stats_.updates;
    }
  }
}

namespace {
// A consistent cell's g is final once its key is not above the queue's top key (the costs
// and keys are exact, see CostGrid, so a tie is a tie).
bool keyNotAbove(const Key& a, const Key& top) { return !(top < a); }
}  // namespace

bool DStarLite::exact(int cell) const {
  const Node& n = node_[static_cast<std::size_t>(cell)];
  if (n.g != n.rhs) return false;
  return open_.empty() || keyNotAbove(calculateKey(cell, grid_.cellX(cell), grid_.cellY(cell)), open_.topKey());
}

inline bool DStarLite::satisfied(int s, int x, int y) const {
  const Node& n = node_[static_cast<std::size_t>(s)];
  return n.g == n.rhs && keyNotAbove(calculateKey(s, x, y), open_.topKey());
}

inline bool DStarLite::needsWork() {
  if (!satisfied(start_, sx_, sy_)) return true;
  if (targets_.empty()) return false;
  // Targets: resume at the first one not yet satisfied.
  for (; next_target_ < targets_.size(); ++next_target_) {
    const Target& t = targets_[next_target_];
    if (cells_[static_cast<std::size_t>(t.cell)] == kLethal) continue;  // never consistent-finite: skip
    if (!satisfied(t.cell, t.x, t.y)) return true;
  }
  return false;
}

bool DStarLite::plan() {
  if (!initialized()) return false;
  shiftKeys();
  stats_.expansions = stats_.raised = stats_.rekeyed = 0;
  const Cost* cells = cells_.data();
  for (;;) {
    next_target_ = 0;
    while (!open_.empty() && needsWork()) {
      const int u = open_.top();
      const std::size_t ui = static_cast<std::size_t>(u);
      const int ux = u % w_, uy = u / w_;
      const Key k_old = open_.topKey(), k_new = calculateKey(u, ux, uy);
      ++stats_.expansions;
      Node& nu = node_[ui];
      if (k_old < k_new) {
        open_.push(u, k_new);
        ++stats_.rekeyed;
      } else if (nu.g > nu.rhs) {  // overconsistent: settle
        nu.g = nu.rhs;
        open_.pop();
        const double gu = nu.g;
        grid_.forEachEdge(cells, u, ux, uy, [&](int d, int s, double c) {  // symmetric: c(s, u)
          if (s == goal_) return;
          Node& ns = node_[static_cast<std::size_t>(s)];
          if (c + gu < ns.rhs) {
            ns.rhs = c + gu;
            updateVertex(s, ux + CostGrid::kDx[static_cast<std::size_t>(d)], uy + CostGrid::kDy[static_cast<std::size_t>(d)]);
          }
        });
      } else {  // underconsistent: raise
        const double g_old = nu.g;
        nu.g = kInf;
        ++stats_.raised;
        updateVertex(u, ux, uy);
        grid_.forEachEdge(cells, u, ux, uy, [&](int d, int s, double c) {
          if (s == goal_) return;
          Node& ns = node_[static_cast<std::size_t>(s)];
          if (ns.rhs == c + g_old) {
            const int x = ux + CostGrid::kDx[static_cast<std::size_t>(d)], y = uy + CostGrid::kDy[static_cast<std::size_t>(d)];
            ns.rhs = bestRhs(s, x, y);
            updateVertex(s, x, y);
          }
        });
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
    grid_.forEachEdge(cells_.data(), cur, cur % w_, cur / w_, [&](int, int n, double c) {
      const double v = c + node_[static_cast<std::size_t>(n)].g;
      if (v < best) {
        best = v;
        next = n;
      }
    });
    if (next < 0) return false;
    cur = next;
    cells->push_back(cur);
  }
  return true;
}

std::size_t DStarLite::bytes() const {
  return node_.capacity() * sizeof(Node) + cells_.capacity() * sizeof(Cost) + open_.bytes() + targets_.capacity() * sizeof(Target);
}

std::string DStarLite::checkInvariants() const {
  for (int s = 0; s < grid_.size(); ++s) {
    const Node& n = node_[static_cast<std::size_t>(s)];
    const double want = s == goal_ ? 0.0 : bestRhs(s, s % w_, s / w_);
    if (n.rhs != want) return "cell " + std::to_string(s) + ": rhs " + std::to_string(n.rhs) + " != " + std::to_string(want);
    if ((n.g != n.rhs) != open_.contains(s)) return "cell " + std::to_string(s) + ": queued iff inconsistent violated";
  }
  return "";
}

}  // namespace damn_planners
