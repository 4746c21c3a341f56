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
void DStarLite::shiftKeys() {
  if (start_ == last_) return;
  km_ += grid_.heuristic(last_, start_);
  last_ = start_;
}

double DStarLite::bestRhs(int s, int x, int y) const {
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
  struct Edge {
    int u, v, dir;  // u -> v in direction dir; u's rhs may depend on it
    double old_cost;
  };
  Edge edges[16];
  const int h = grid_.height(), n_cells = grid_.size();
  for (const int c : cells) {
    if (c < 0 || c >= n_cells) continue;
    const std::size_t ci = static_cast<std::size_t>(c);
    const Cost old_c = cells_[ci], new_c = grid_.at(c);
    if (old_c == new_c) continue;  // a duplicate, or not changed
    if (grid_.multiplier(old_c) == grid_.multiplier(new_c)) {  // e.g. unknown -> free: no edge changes
      cells_[ci] = new_c;
      continue;
    }
    const int x = c % w_, y = c / w_;
    const bool dearer = grid_.multiplier(new_c) > grid_.multiplier(old_c);
    // The edges into c (their tails are c's neighbours; c's own edges: its rhs is recomputed),
    // and if c's lethality changes, the diagonals between its orthogonal neighbours that
    // cut c's corner; only those whose head has a finite g (the others gave and give their
    // tail nothing), with their old costs.
    int n_edges = 0;
    if (node_[ci].g < kInf) {
      for (int d = 0; d < 8; ++d) {
        const int nx = x + CostGrid::kDx[static_cast<std::size_t>(d)], ny = y + CostGrid::kDy[static_cast<std::size_t>(d)];
        if (nx < 0 || ny < 0 || nx >= w_ || ny >= h) continue;
        const int n = c + grid_.offset(d);
        if (n == goal_) continue;
        const int dir = (d + 4) & 7;
        edges[n_edges++] = {n, c, dir, grid_.edgeCost(cells_.data(), n, dir, c)};
      }
    }
    if ((old_c == kLethal) != (new_c == kLethal)) {
      for (int k = 0; k < 8; k += 2) {  // the orthogonal neighbours k and k + 2 (E-N, N-W, W-S, S-E)
        const int k2 = (k + 2) & 7;
        const int ax = x + CostGrid::kDx[static_cast<std::size_t>(k)], ay = y + CostGrid::kDy[static_cast<std::size_t>(k)];
        const int bx = x + CostGrid::kDx[static_cast<std::size_t>(k2)], by = y + CostGrid::kDy[static_cast<std::size_t>(k2)];
        if (!grid_.inside(ax, ay) || !grid_.inside(bx, by)) continue;
        const int a = c + grid_.offset(k), b = c + grid_.offset(k2);
        // a -> b is the diagonal k + 3 (E -> N is (-1, +1), direction 3), b -> a its opposite.
        const int dab = (k + 3) & 7, dba = (dab + 4) & 7;
        if (a != goal_ && node_[static_cast<std::size_t>(b)].g < kInf)
          edges[n_edges++] = {a, b, dab, grid_.edgeCost(cells_.data(), a, dab, b)};
        if (b != goal_ && node_[static_cast<std::size_t>(a)].g < kInf)
          edges[n_edges++] = {b, a, dba, grid_.edgeCost(cells_.data(), b, dba, a)};
      }
    }
    cells_[ci] = new_c;
    Node& nc = node_[ci];
    const bool settle = new_c == kLethal && c != goal_;
    if (!settle && c != goal_ && !(dearer && nc.rhs == kInf)) {  // c's own rhs: dearer edges cannot lower an infinite one
      const double r = bestRhs(c, x, y);
      ++stats_.updates;
      if (r != nc.rhs) {
        nc.rhs = r;
        updateVertex(c, x, y);
      }
    }
    for (int e = 0; e < n_edges; ++e) {
      const Edge& ed = edges[e];
      const double gv = node_[static_cast<std::size_t>(ed.v)].g;
      const double new_cost = grid_.edgeCost(cells_.data(), ed.u, ed.dir, ed.v);
      if (new_cost == ed.old_cost) continue;
      Node& nu = node_[static_cast<std::size_t>(ed.u)];
      if (new_cost < ed.old_cost) {
        if (new_cost + gv < nu.rhs) {
          nu.rhs = new_cost + gv;
          updateVertex(ed.u, ed.u % w_, ed.u / w_);
          ++stats_.updates;
        }
      } else if (nu.rhs == ed.old_cost + gv) {  // u's rhs came through this edge
        const int ux = ed.u % w_, uy = ed.u / w_;
        nu.rhs = bestRhs(ed.u, ux, uy);
        updateVertex(ed.u, ux, uy);
        ++stats_.updates;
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

bool DStarLite::satisfied(int s, int x, int y) const {
  const Node& n = node_[static_cast<std::size_t>(s)];
  return n.g == n.rhs && keyNotAbove(calculateKey(s, x, y), open_.topKey());
}

bool DStarLite::needsWork() {
  if (!satisfied(start_, sx_, sy_)) return true;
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
