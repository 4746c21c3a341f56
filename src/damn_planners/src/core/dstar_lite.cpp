#include "damn_planners/dstar_lite.h"

#include <algorithm>
#include <cmath>

namespace damn_planners {

DStarLite::DStarLite(const CostGrid& grid) : grid_(grid), tiles_(grid.width(), grid.height(), grid.tiles().bits()) {
  for (std::size_t d = 0; d < 8; ++d) off_[d] = (CostGrid::kDy[d] << tiles_.bits()) + CostGrid::kDx[d];
  // Slot 0: the default tile, read for cells of unallocated tiles and never written.
  const std::size_t n = static_cast<std::size_t>(tiles_.tileCells());
  node_.assign(n, {kInf, kInf});
  parent_.assign(n, kNoParent);
  on_path_.assign(n, 0);
  cells_.assign(n, kUnknown);
  open_.resize(static_cast<int>(n));
  // The copy of the costs: the grid's allocated tiles now (an unallocated one is unknown).
  const TileDirectory& g = grid.tiles();
  for (int s = 1; s < g.slots(); ++s) {
    const int a0 = ensure(g.originX(s), g.originY(s));
    const Cost* src = grid.tile(s);
    for (int l = 0; l < g.tileCells(); ++l)
      if (cells_[static_cast<std::size_t>(a0 + l)] != kLethal) cells_[static_cast<std::size_t>(a0 + l)] = src[l];
  }
}

int DStarLite::find(int cell) const {
  if (cell < 0 || cell >= grid_.size()) return 0;  // a default cell
  return find(grid_.cellX(cell), grid_.cellY(cell));
}

int DStarLite::ensure(int x, int y) {
  if (tiles_.slot(x, y) == 0) {
    const int slot = tiles_.allocate(x, y);
    const std::size_t n = static_cast<std::size_t>(tiles_.tileCells());
    node_.resize(node_.size() + n, {kInf, kInf});
    parent_.resize(parent_.size() + n, kNoParent);
    on_path_.resize(on_path_.size() + n, 0);
    cells_.resize(cells_.size() + n, kUnknown);  // not told of: unknown (as the grid then)
    open_.grow(static_cast<int>(n));
    // A tile reaching over the grid's edge: its cells outside are lethal, so that the
    // search's in-tile neighbour loop needs no bounds checks (lethal ends no edge, cuts no
    // corner: as outside).
    const int x0 = tiles_.originX(slot), y0 = tiles_.originY(slot), t = tiles_.tileSize();
    if (x0 + t > grid_.width() || y0 + t > grid_.height()) {
      for (int ly = 0; ly < t; ++ly)
        for (int lx = 0; lx < t; ++lx)
          if (!grid_.inside(x0 + lx, y0 + ly))
            cells_[static_cast<std::size_t>((slot << (2 * tiles_.bits())) | (ly << tiles_.bits()) | lx)] = kLethal;
    }
  }
  return tiles_.address(x, y);
}

template <class F>
inline void DStarLite::forEachEdge(int a, int x, int y, F&& f) const {
  const Cost* cells = cells_.data();
  const Cost ca = cells[a];
  if (ca == kLethal) return;
  const double ha = grid_.half(ca), da = grid_.diagHalf(ca);
  const bool interior = tiles_.tileInterior(a);
  // Orthogonal neighbours first: a lethal one also blocks the two diagonals beside it.
  bool open[8];
  for (int d = 0; d < 8; d += 2) {
    open[d] = false;
    const int n = interior ? a + off_[static_cast<std::size_t>(d)] : neighbour(a, x, y, d);
    if (n < 0) continue;
    const Cost b = cells[n];
    if (b == kLethal) continue;
    open[d] = true;
    f(d, n, ha + grid_.half(b));
  }
  for (int d = 1; d < 8; d += 2) {
    if (!open[d - 1] || !open[(d + 1) & 7]) continue;  // corner cell lethal or outside
    const int n = interior ? a + off_[static_cast<std::size_t>(d)] : neighbour(a, x, y, d);
    const Cost b = cells[n];
    if (b == kLethal) continue;
    f(d, n, da + grid_.diagHalf(b));
  }
}

double DStarLite::edgeCost(int a, int x, int y, int dir, int n) const {
  const Cost ca = cells_[static_cast<std::size_t>(a)], cb = cells_[static_cast<std::size_t>(n)];
  if (ca == kLethal || cb == kLethal) return kInf;
  if (!(dir & 1)) return grid_.half(ca) + grid_.half(cb);
  const int e = neighbour(a, x, y, (dir - 1) & 7), f = neighbour(a, x, y, (dir + 1) & 7);
  if (e < 0 || f < 0 || cells_[static_cast<std::size_t>(e)] == kLethal ||
      cells_[static_cast<std::size_t>(f)] == kLethal)
    return kInf;
  return grid_.diagHalf(ca) + grid_.diagHalf(cb);
}

void DStarLite::reset(int start, int goal) {
  // A cell's g, rhs and parent leave their defaults only once it has been queued (its rhs
  // became finite, or it was the goal): only those cells are reset, O(cells searched).
  open_.forget([this](int c) {
    node_[static_cast<std::size_t>(c)] = {kInf, kInf};
    parent_[static_cast<std::size_t>(c)] = kNoParent;
  });
  start_cell_ = start;
  goal_cell_ = goal;
  sx_ = grid_.cellX(start);
  sy_ = grid_.cellY(start);
  start_ = last_ = ensure(sx_, sy_);
  goal_ = ensureCell(goal);
  km_ = 0.0;
  next_target_ = 0;
  only_dearer_ = false;
  forgetPath();
  node_[static_cast<std::size_t>(goal_)].rhs = 0.0;
  open_.push(goal_, calculateKey(goal_, grid_.cellX(goal), grid_.cellY(goal)));
  stats_ = {};
}

void DStarLite::moveStart(int start) {
  start_cell_ = start;
  sx_ = grid_.cellX(start);
  sy_ = grid_.cellY(start);
  start_ = ensure(sx_, sy_);
}

void DStarLite::setTargets(const std::vector<int>& cells) {
  targets_.clear();
  for (const int c : cells) {
    if (c < 0 || c >= grid_.size()) continue;  // never consistent-finite: skip
    const int x = grid_.cellX(c), y = grid_.cellY(c);
    targets_.push_back({ensure(x, y), x, y});
  }
}

// Lazily, as in the paper: k_m grows when costs change or a plan starts.
inline void DStarLite::shiftKeys() {
  if (start_ == last_) return;
  km_ += grid_.heuristic(tiles_.x(last_), tiles_.y(last_), sx_, sy_);
  last_ = start_;
}

inline double DStarLite::bestRhs(int s, int x, int y, std::uint8_t* dir) const {
  double best = kInf;
  int best_d = kNoParent;
  forEachEdge(s, x, y, [&](int d, int n, double c) {
    const double v = c + node_[static_cast<std::size_t>(n)].g;
    if (v < best) {
      best = v;
      best_d = d;
    }
  });
  *dir = static_cast<std::uint8_t>(best_d);
  return best;
}

inline void DStarLite::updateVertex(int s, int x, int y) {
  const Node& n = node_[static_cast<std::size_t>(s)];
  if (n.g != n.rhs)
    open_.push(s, calculateKey(s, x, y));
  else
    open_.remove(s);
}

void DStarLite::cellsChanged(const std::vector<int>& cells) {
  if (!initialized()) {  // no search to repair: the copy of the costs only
    for (const int c : cells)
      if (c >= 0 && c < grid_.size()) {
        const int x = grid_.cellX(c), y = grid_.cellY(c);
        const Cost v = grid_.at(x, y);
        if (v != cells_[static_cast<std::size_t>(find(x, y))]) cells_[static_cast<std::size_t>(ensure(x, y))] = v;
      }
    return;
  }
  shiftKeys();
  open_.setSplit(calculateKey(start_, sx_, sy_));  // as in plan()
  const int n_cells = grid_.size();
  // All the new costs first: each edge is then tested on its final cost, and a vertex that
  // several changes touch is re-evaluated once (an obstacle appears as a block of cells).
  changes_.clear();
  for (const int cell : cells) {
    if (cell < 0 || cell >= n_cells) continue;
    const int x = grid_.cellX(cell), y = grid_.cellY(cell);
    const Cost new_c = grid_.at(x, y);
    int c = find(x, y);
    if (cells_[static_cast<std::size_t>(c)] == new_c) continue;  // a duplicate, or not changed
    // Every vertex the loops below may write is the cell or one of its neighbours.
    if (tiles_.slotOf(c) == 0) c = ensure(x, y);
    ensureAround(c, x, y);
    // The loops below read this cell's 3 x 3 block: prefetched now, since changed cells are
    // mostly new to the planner (a sensor's frontier) and cold in the cache (up to 13 % faster;
    // a later allocation may move the pools, which only wastes a prefetch).
    if (tiles_.tileInterior(c))
      for (const int r : {c - off_[2], c, c + off_[2]}) {
        __builtin_prefetch(&node_[static_cast<std::size_t>(r - 1)]);
        __builtin_prefetch(&node_[static_cast<std::size_t>(r + 1)]);
        __builtin_prefetch(&parent_[static_cast<std::size_t>(r)]);
        __builtin_prefetch(&cells_[static_cast<std::size_t>(r)]);
      }
    const std::size_t ci = static_cast<std::size_t>(c);
    const Cost old_c = cells_[ci];
    cells_[ci] = new_c;
    if (grid_.multiplier(old_c) != grid_.multiplier(new_c))
      changes_.push_back({c, old_c});  // else (unknown -> free) no edge changes
  }
  touched_.clear();
  const auto touch = [&](int u) {
    std::uint8_t& p = parent_[static_cast<std::size_t>(u)];
    if (p & kTouched) return;
    p |= kTouched;
    if (on_path_[static_cast<std::size_t>(u)]) path_changed_ = true;
    touched_.push_back({u, node_[static_cast<std::size_t>(u)].rhs});
  };
  for (const auto& change : changes_) {
    // A change moves every edge it touches the same way: those into and out of c, and if
    // c's lethality changes, the diagonals between its orthogonal neighbours that cut its
    // corner. Only edges whose head has a finite g can give their tail its rhs.
    const int c = change.first;
    const std::size_t ci = static_cast<std::size_t>(c);
    const Cost old_c = change.second, new_c = cells_[ci];
    const bool cheaper = grid_.multiplier(new_c) < grid_.multiplier(old_c);
    if (cheaper) only_dearer_ = false;
    const bool toggles = (old_c == kLethal) != (new_c == kLethal);
    // The changed edge u -> v (direction dir): re-evaluate u if its rhs came through it
    // (it may be dearer), else lower u's rhs if the edge got cheaper. Edge costs are > 0,
    // so the goal (rhs 0, no parent) is never touched.
    const auto edge = [&](int u, int dir, int v) {
      std::uint8_t& p = parent_[static_cast<std::size_t>(u)];
      if ((p & (kDirMask | kRecompute)) == dir) {
        touch(u);
        p |= kRecompute;
        return;
      }
      if (!cheaper || (p & kRecompute)) return;
      const double r = edgeCost(u, tiles_.x(u), tiles_.y(u), dir, v) + node_[static_cast<std::size_t>(v)].g;
      Node& nu = node_[static_cast<std::size_t>(u)];
      if (r < nu.rhs) {
        touch(u);
        nu.rhs = r;
        p = static_cast<std::uint8_t>((p & ~kDirMask) | dir);
      }
    };
    // The neighbours' addresses (-1 outside the grid): off_ inside a tile, else looked up.
    const bool in_tile = tiles_.tileInterior(c);
    int nb[8];
    bool interior = true;  // all eight inside the grid
    if (in_tile) {
      for (int d = 0; d < 8; ++d) nb[d] = c + off_[static_cast<std::size_t>(d)];
    } else {
      const int x = tiles_.x(c), y = tiles_.y(c);
      for (int d = 0; d < 8; ++d) {
        nb[d] = neighbour(c, x, y, d);
        interior = interior && nb[d] >= 0;
      }
    }
    const auto scan = [&]() {
      if (node_[ci].g < kInf) {  // c's g before the change (a new lethal cell is settled below)
        for (int d = 0; d < 8; ++d)
          if (nb[d] >= 0) edge(nb[d], (d + 4) & 7, c);
      }
      if (!toggles) return;
      for (int k = 0; k < 8; k += 2) {  // the orthogonal neighbours k and k + 2 (E-N, N-W, W-S, S-E)
        const int a = nb[k], b = nb[(k + 2) & 7];
        if (a < 0 || b < 0) continue;
        // a -> b is the diagonal k + 3 (E -> N is (-1, +1), direction 3), b -> a its opposite.
        const int dab = (k + 3) & 7;
        edge(a, dab, b);
        edge(b, (dab + 4) & 7, a);
      }
    };
    if (interior && !cheaper) {
      // The common case, as scan() but only the parent tests: a tail's rhs came through a
      // changed edge if its parent is c or, if c's lethality toggles, for an orthogonal
      // neighbour in direction d (from c), across c's corner: d + 3 or d + 5 (from it).
      // All eight tested at once: neighbour d's parent byte in byte d of a word, compared
      // bytewise (a marked byte, kRecompute, never matches).
      if (node_[ci].g < kInf || toggles) {
        const auto b = [](std::uint8_t v, int d) { return static_cast<std::uint64_t>(v) << (8 * d); };
        std::uint64_t word = 0;
        if (in_tile) {                                                                   // three rows of the tile
          const std::uint8_t* above = &parent_[ci + static_cast<std::size_t>(off_[2])];  // y + 1: directions 3 2 1
          const std::uint8_t* row = &parent_[ci];
          const std::uint8_t* below = &parent_[ci - static_cast<std::size_t>(off_[2])];  // y - 1: directions 5 6 7
          word = b(row[1], 0) | b(above[1], 1) | b(above[0], 2) | b(above[-1], 3) | b(row[-1], 4) | b(below[-1], 5) |
                 b(below[0], 6) | b(below[1], 7);
        } else {
          for (int d = 0; d < 8; ++d) word |= b(parent_[static_cast<std::size_t>(nb[d])], d);
        }
        constexpr std::uint64_t kMask = 0x0101010101010101ull * (kDirMask | kRecompute), kLow = 0x7f7f7f7f7f7f7f7full;
        const auto zeroBytes = [](std::uint64_t v) {
          return ~(((v & kLow) + kLow) | v | kLow);
        };                                                         // 0x80 where a byte is 0
        constexpr std::uint64_t kThrough = 0x0302010007060504ull;  // byte d: (d + 4) & 7, the parent "through c"
        constexpr std::uint64_t kCorner3 = 0x0001000700050003ull,
                                kCorner5 = 0x0003000100070005ull;  // even d: d + 3, d + 5
        constexpr std::uint64_t kEven = 0x0080008000800080ull;
        const std::uint64_t m = word & kMask;
        std::uint64_t hit = zeroBytes(m ^ kThrough);
        if (toggles) hit |= (zeroBytes(m ^ kCorner3) | zeroBytes(m ^ kCorner5)) & kEven;
        for (; hit; hit &= hit - 1) {
          const int u = nb[__builtin_ctzll(hit) >> 3];
          touch(u);
          parent_[static_cast<std::size_t>(u)] |= kRecompute;
        }
      }
    } else {
      scan();
    }
    // c's own rhs: dearer edges cannot lower an infinite one; a new lethal cell that a search
    // reached is settled.
    const bool reached = node_[ci].g < kInf || node_[ci].rhs < kInf;  // else a new lethal cell needs nothing
    if (c != goal_ && ((new_c == kLethal && reached) || cheaper || (parent_[ci] & kDirMask) != kNoParent)) {
      touch(c);
      parent_[ci] |= kRecompute;
    }
  }
  for (const Touched& t : touched_) {
    const int u = t.cell, ux = tiles_.x(u), uy = tiles_.y(u);
    const std::size_t ui = static_cast<std::size_t>(u);
    Node& nu = node_[ui];
    std::uint8_t& p = parent_[ui];
    ++stats_.updates;
    if (cells_[ui] == kLethal) {
      // Every edge into and out of a lethal cell is infinite, so its g is too and, its
      // dependents being re-evaluated here, no neighbour's rhs depends on it: settled here
      // rather than raised by an expansion in plan(), one per new obstacle cell.
      nu.g = nu.rhs = kInf;
      p = kNoParent;
      open_.remove(u);
      continue;
    }
    if (p & kRecompute)
      nu.rhs = bestRhs(u, ux, uy, &p);
    else
      p &= kDirMask;
    if (nu.rhs != t.rhs) updateVertex(u, ux, uy);
  }
}

namespace {
// A consistent cell's g is final once its key is not above the queue's top key (the costs
// and keys are exact, see CostGrid, so a tie is a tie).
bool keyNotAbove(const Key& a, const Key& top) { return !(top < a); }
}  // namespace

bool DStarLite::exact(int cell) const {
  const int a = find(cell);
  const Node& n = node_[static_cast<std::size_t>(a)];
  if (n.g != n.rhs) return false;
  return open_.empty() || keyNotAbove(calculateKey(a, grid_.cellX(cell), grid_.cellY(cell)), open_.topKey());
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

bool DStarLite::standsStill(int c) {
  const std::size_t ci = static_cast<std::size_t>(c);
  const Node& n = node_[ci];
  if (n.g == kInf || n.g != n.rhs) return false;
  const Key then{n.g + grid_.heuristic(searched_sx_, searched_sy_, tiles_.x(c), tiles_.y(c)) + searched_km_, n.g};
  if (searched_top_ < then) return false;
  const std::size_t first = walk_.size();
  const std::size_t max_steps = node_.size();
  for (int v = c, steps = 0;; v = neighbour(v, parent_[static_cast<std::size_t>(v)] & kDirMask)) {
    const std::size_t vi = static_cast<std::size_t>(v);
    if (parent_[vi] & kTouched || (!path_changed_ && on_path_[vi])) break;  // verified by an earlier walk
    const Node& nv = node_[vi];
    // Consistent (g == rhs) means not queued: checkInvariants() holds that.
    if (nv.g == kInf || nv.g != nv.rhs || (v != goal_ && (parent_[vi] & kDirMask) >= kNoParent) ||
        static_cast<std::size_t>(++steps) > max_steps) {
      for (std::size_t i = first; i < walk_.size(); ++i) parent_[static_cast<std::size_t>(walk_[i])] &= ~kTouched;
      walk_.resize(first);
      return false;
    }
    parent_[vi] |= kTouched;
    walk_.push_back(v);
    if (v == goal_) break;
  }
  return true;
}

void DStarLite::forgetPath() {
  for (const int v : path_) on_path_[static_cast<std::size_t>(v)] = 0;
  path_.clear();
  path_changed_ = true;
}

bool DStarLite::allStandStill() {
  if (!only_dearer_ || !reuse_standing_) return false;
  walk_.clear();
  // A start on the path that last stood, none of whose vertices changed since, stands (its
  // path is a part of that one). Else its own check, whose path is remembered if it stands.
  bool stand = !path_changed_ && on_path_[static_cast<std::size_t>(start_)];
  if (!stand) {
    forgetPath();
    stand = standsStill(start_);
    if (stand) {
      path_.assign(walk_.begin(), walk_.end());
      for (const int v : path_) on_path_[static_cast<std::size_t>(v)] = 1;
      path_changed_ = false;
    }
  }
  for (std::size_t i = 0; stand && i < targets_.size(); ++i)
    if (cells_[static_cast<std::size_t>(targets_[i].cell)] != kLethal) stand = standsStill(targets_[i].cell);
  for (const int v : walk_) parent_[static_cast<std::size_t>(v)] &= ~kTouched;
  return stand;
}

bool DStarLite::plan() {
  if (!initialized()) return false;
  shiftKeys();
  stats_.expansions = stats_.raised = stats_.rekeyed = 0;
  stats_.stood = allStandStill();
  if (stats_.stood) {
    stats_.updates = 0;
    return true;
  }
  forgetPath();  // a search may change it
  // What this replan expands has keys below the start's (about): the queue's hot part.
  open_.setSplit(calculateKey(start_, sx_, sy_));
  for (;;) {
    next_target_ = 0;
    while (!open_.empty() && needsWork()) {
      const int u = open_.top();
      const std::size_t ui = static_cast<std::size_t>(u);
      const int ux = tiles_.x(u), uy = tiles_.y(u);
      ensureAround(u, ux, uy);  // before any reference into the pools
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
        // Symmetric: c(s, u). Edge costs are > 0: the goal's rhs (0) is never lowered.
        forEachEdge(u, ux, uy, [&](int d, int s, double c) {
          Node& ns = node_[static_cast<std::size_t>(s)];
          if (c + gu < ns.rhs) {
            ns.rhs = c + gu;
            parent_[static_cast<std::size_t>(s)] = static_cast<std::uint8_t>((d + 4) & 7);
            updateVertex(s, ux + CostGrid::kDx[static_cast<std::size_t>(d)],
                         uy + CostGrid::kDy[static_cast<std::size_t>(d)]);
          }
        });
      } else {  // underconsistent: raise
        nu.g = kInf;
        ++stats_.raised;
        const bool interior = tiles_.tileInterior(u);
        updateVertex(u, ux, uy);
        // The neighbours whose rhs came through u (never the goal: it has no parent). A
        // parent's edge is finite: no edge costs needed to find them.
        for (int d = 0; d < 8; ++d) {
          const int x = ux + CostGrid::kDx[static_cast<std::size_t>(d)],
                    y = uy + CostGrid::kDy[static_cast<std::size_t>(d)];
          const int s = interior ? u + off_[static_cast<std::size_t>(d)] : neighbour(u, ux, uy, d);
          if (s < 0) continue;
          std::uint8_t& p = parent_[static_cast<std::size_t>(s)];
          if (p != ((d + 4) & 7)) continue;
          Node& ns = node_[static_cast<std::size_t>(s)];
          const double r = bestRhs(s, x, y, &p);
          if (r == ns.rhs) continue;  // a tie: another successor gives the same rhs
          ns.rhs = r;
          updateVertex(s, x, y);
        }
      }
    }
    // Expanding for a later target cannot unsettle an earlier one, but check once more.
    next_target_ = 0;
    if (open_.empty() || !needsWork()) break;
  }
  total_expansions_ += stats_.expansions;
  stats_.updates = 0;
  searched_sx_ = sx_;
  searched_sy_ = sy_;
  searched_km_ = km_;
  searched_top_ = open_.empty() ? Key{kInf, kInf} : open_.topKey();
  only_dearer_ = true;
  return reachable();
}

bool DStarLite::path(std::vector<int>* cells) const {
  cells->clear();
  if (!initialized() || !reachable()) return false;
  int cur = start_;
  cells->push_back(start_cell_);
  for (std::size_t steps = 0; cur != goal_; ++steps) {
    if (steps > node_.size()) return false;
    double best = kInf;
    int next = -1;
    const std::uint8_t parent = parent_[static_cast<std::size_t>(cur)];
    forEachEdge(cur, tiles_.x(cur), tiles_.y(cur), [&](int d, int n, double c) {
      const double v = c + node_[static_cast<std::size_t>(n)].g;
      if (v < best || (v == best && d == parent)) {  // a tie: the parent's (a path that stood is this one)
        best = v;
        next = n;
      }
    });
    if (next < 0) return false;
    cur = next;
    cells->push_back(cellOf(cur));
  }
  return true;
}

std::size_t DStarLite::bytes() const {
  return tiles_.bytes() + node_.bytes() + parent_.bytes() + on_path_.bytes() + cells_.bytes() + open_.bytes() +
         targets_.capacity() * sizeof(Target) + changes_.capacity() * sizeof(changes_[0]) +
         touched_.capacity() * sizeof(Touched);
}

std::string DStarLite::checkInvariants() const {
  const auto check = [&](int x, int y) -> std::string {
    const int cell = grid_.index(x, y), s = find(x, y);
    const Node& n = node_[static_cast<std::size_t>(s)];
    std::uint8_t dir = kNoParent;
    const double want = s == goal_ ? 0.0 : bestRhs(s, x, y, &dir);
    if (n.rhs != want)
      return "cell " + std::to_string(cell) + ": rhs " + std::to_string(n.rhs) + " != " + std::to_string(want);
    const std::uint8_t p = parent_[static_cast<std::size_t>(s)];
    const int succ = p < kNoParent ? neighbour(s, x, y, p) : -1;
    if (want == kInf || s == goal_
            ? p != kNoParent
            : succ < 0 || n.rhs != edgeCost(s, x, y, p, succ) + node_[static_cast<std::size_t>(succ)].g)
      return "cell " + std::to_string(cell) + ": rhs does not come through its parent direction";
    if ((n.g != n.rhs) != open_.contains(s))
      return "cell " + std::to_string(cell) + ": queued iff inconsistent violated";
    return "";
  };
  // Every cell of an allocated tile, and every cell of an unallocated one next to it (its
  // default state, rhs infinite, must hold: no allocated cell with a finite g borders it).
  // The other cells of unallocated tiles see only default cells.
  const int t = tiles_.tileSize();
  for (int slot = 1; slot < tiles_.slots(); ++slot) {
    const int x0 = tiles_.originX(slot), y0 = tiles_.originY(slot);
    for (int y = y0 - 1; y <= y0 + t; ++y)
      for (int x = x0 - 1; x <= x0 + t; ++x) {
        if (!grid_.inside(x, y)) continue;
        const bool own = x >= x0 && y >= y0 && x < x0 + t && y < y0 + t;
        if (!own && tiles_.slot(x, y) != 0) continue;  // checked with its own tile
        const std::string err = check(x, y);
        if (!err.empty()) return err;
      }
  }
  for (int l = 0; l < tiles_.tileCells(); ++l) {
    const std::size_t li = static_cast<std::size_t>(l);
    if (node_[li].g != kInf || node_[li].rhs != kInf || parent_[li] != kNoParent || cells_[li] != kUnknown ||
        on_path_[li] != 0 || open_.contains(l))
      return "the default tile was written at " + std::to_string(l);
  }
  return "";
}

}  // namespace damn_planners
