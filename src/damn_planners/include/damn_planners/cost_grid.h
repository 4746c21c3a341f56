#pragma once
// CostGrid: an 8-connected grid of traversal costs, the map every planner here searches.
// One byte per cell:
//   0 .. 253  known, cost-weighted (0 = free); the cell's multiplier is 1 + cost_weight * c / 253
//   254       lethal (no edge enters or leaves it)
//   255       unknown: optimistic, multiplier 1 + unknown_cost (0 = as free; the paper's
//             "unknown environment": assume traversable until sensed)
// The edge between 8-neighbours a and b costs len * (m(a) + m(b)) / 2 in cells (len = 1 or
// sqrt 2), infinite if either end is lethal or, for a diagonal, if either corner cell it
// cuts is lethal. Edges are symmetric, so a search from the goal gives cost-to-goal.
// Each end's half of an edge cost is rounded to a multiple of kCostQuantum (2^-24 cell, an
// error below 1e-7 cell per edge): sums of such costs below 2^29 cells (any path on a
// 25 M cell grid) are exact in a double, so equal path costs and equal D* Lite keys
// compare equal whatever the order of the additions (ties can be broken deliberately).
// Storage: tiles (tile_directory.h) allocated on the first write of a known cost, so memory
// grows with the known area, not with the grid: a cell of an unallocated tile is unknown.
// The grid can be a large virtual one (width * height < 2^31 cells, e.g. 2^15 x 2^15).
// Plain C++, no ROS types.
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "damn_planners/pod_array.h"
#include "damn_planners/tile_directory.h"

namespace damn_planners {

using Cost = std::uint8_t;
constexpr Cost kFree = 0;
constexpr Cost kMaxWeighted = 253;
constexpr Cost kLethal = 254;
constexpr Cost kUnknown = 255;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kCostQuantum = 1.0 / (1 << 24);  // cells

struct CostGridParams {
  double cost_weight = 4.0;   // multiplier of a cell at cost 253 is 1 + cost_weight (>= 0)
  double unknown_cost = 0.0;  // extra multiplier of unknown cells (>= 0; 0 = optimistic, as free)

  // "" if usable, else "<field>: <reason>".
  std::string check() const;
};

class CostGrid {
 public:
  // Neighbour offsets, directions 0..7; dir and (dir + 4) % 8 are opposite.
  static constexpr std::array<int, 8> kDx{1, 1, 0, -1, -1, -1, 0, 1};
  static constexpr std::array<int, 8> kDy{0, 1, 1, 1, 0, -1, -1, -1};

  // Tiles of 2^tile_bits x 2^tile_bits cells. A fill other than kUnknown allocates them all.
  CostGrid(int width, int height, const CostGridParams& params = {}, Cost fill = kUnknown, int tile_bits = 6);

  int width() const { return w_; }
  int height() const { return h_; }
  int size() const { return w_ * h_; }
  int index(int x, int y) const { return y * w_ + x; }
  // i / width by a multiply and a shift (exact for 0 <= i < 2^31: Granlund & Montgomery).
  int cellY(int i) const { return static_cast<int>((static_cast<std::uint64_t>(i) * div_mul_) >> div_shift_); }
  int cellX(int i) const { return i - cellY(i) * w_; }
  bool inside(int x, int y) const { return x >= 0 && y >= 0 && x < w_ && y < h_; }
  // Not on the border: all eight neighbours are inside (as unsigned, x - 1 < w - 2 is 0 < x < w - 1).
  bool interior(int x, int y) const {
    return static_cast<unsigned>(x - 1) < static_cast<unsigned>(w_ - 2) &&
           static_cast<unsigned>(y - 1) < static_cast<unsigned>(h_ - 2);
  }

  Cost at(int i) const { return at(cellX(i), cellY(i)); }
  Cost at(int x, int y) const { return cells_[static_cast<std::size_t>(tiles_.address(x, y))]; }
  // Changes one cell (allocating its tile unless c is unknown). Planners that keep state must
  // be told (DStarLite::cellsChanged).
  void set(int i, Cost c) { set(cellX(i), cellY(i), c); }
  void set(int x, int y, Cost c) {
    if (tiles_.slot(x, y) == 0) {
      if (c == kUnknown) return;
      allocate(x, y);
    }
    const int a = tiles_.address(x, y);
    cells_[static_cast<std::size_t>(a)] = c;
    ++version_[static_cast<std::size_t>(tiles_.slotOf(a))];
  }
  bool lethal(int i) const { return at(i) == kLethal; }
  const TileDirectory& tiles() const { return tiles_; }
  // The tile of `slot` (tiles().slot(x, y)): tileCells() costs, row by row; slot 0 is unknown.
  const Cost* tile(int slot) const { return &cells_[static_cast<std::size_t>(slot) << (2 * tiles_.bits())]; }
  // The whole grid as a flat row-major array (index(x, y)), for a planner that searches one
  // (AStar): copies the tiles written since `versions` (one per tile slot, updated) were
  // taken; empty versions: a first copy, O(size()).
  void copyTo(std::vector<Cost>* cells, std::vector<std::uint32_t>* versions) const;
  // Bytes of the costs and the tile directory.
  std::size_t bytes() const { return cells_.bytes() + version_.capacity() * sizeof(std::uint32_t) + tiles_.bytes(); }

  // Multiplier of a cell (infinite for lethal), and the smallest one any cell can have
  // (scales the admissible octile heuristic).
  double multiplier(Cost c) const { return mult_[c]; }
  double minMultiplier() const { return min_mult_; }
  // Half the straight / diagonal cost of an edge contributed by an end of cost c (kInf lethal).
  double half(Cost c) const { return half_[c]; }
  double diagHalf(Cost c) const { return diag_half_[c]; }
  // Flat-index offset of the neighbour in direction dir (no bounds check).
  int offset(int dir) const { return off_[static_cast<std::size_t>(dir)]; }
  // Neighbour of cell i in direction dir, or -1 outside the grid.
  int neighbour(int i, int dir) const {
    const int x = cellX(i) + kDx[static_cast<std::size_t>(dir)], y = cellY(i) + kDy[static_cast<std::size_t>(dir)];
    return inside(x, y) ? index(x, y) : -1;
  }
  // Cost (in cells) of the edge from i to its neighbour n = neighbour(i, dir) >= 0.
  double edgeCost(int i, int dir, int n) const {
    const Cost a = at(i), b = at(n);
    if (a == kLethal || b == kLethal) return kInf;
    if (dir & 1) {
      const int x = cellX(i), y = cellY(i);
      if (at(x + kDx[static_cast<std::size_t>(dir)], y) == kLethal ||
          at(x, y + kDy[static_cast<std::size_t>(dir)]) == kLethal)
        return kInf;
      return diag_half_[a] + diag_half_[b];
    }
    return half_[a] + half_[b];
  }
  // The same on a flat row-major cell array of this grid's shape (copyTo).
  double edgeCost(const Cost* cells, int i, int dir, int n) const {
    const Cost a = cells[i], b = cells[n];
    if (a == kLethal || b == kLethal) return kInf;
    if (dir & 1) {  // diagonal: no cutting a lethal corner
      if (cells[i + kDx[static_cast<std::size_t>(dir)]] == kLethal ||
          cells[i + kDy[static_cast<std::size_t>(dir)] * w_] == kLethal)
        return kInf;
      return diag_half_[a] + diag_half_[b];
    }
    return half_[a] + half_[b];
  }
  // Calls f(dir, n, cost) for every finite-cost edge from cell i = index(x, y) on `cells`
  // (a flat row-major array of this grid's shape, copyTo): AStar's inner loop. Interior cells (all but the
  // border) take a path without bounds checks, divisions or multiplications.
  template <class F>
  void forEachEdge(const Cost* cells, int i, int x, int y, F&& f) const {
    const Cost a = cells[i];
    if (a == kLethal) return;
    const double ha = half_[a], da = diag_half_[a];
    const bool interior = this->interior(x, y);
    // Orthogonal neighbours first: a lethal one also blocks the two diagonals beside it.
    bool open[8];
    for (int d = 0; d < 8; d += 2) {
      const std::size_t du = static_cast<std::size_t>(d);
      open[d] = false;
      if (!interior && !inside(x + kDx[du], y + kDy[du])) continue;
      const int n = i + off_[du];
      const Cost b = cells[n];
      if (b == kLethal) continue;
      open[d] = true;
      f(d, n, ha + half_[b]);
    }
    for (int d = 1; d < 8; d += 2) {
      if (!open[d - 1] || !open[(d + 1) & 7]) continue;  // corner cell lethal or outside
      const int n = i + off_[static_cast<std::size_t>(d)];
      const Cost b = cells[n];
      if (b == kLethal) continue;
      f(d, n, da + diag_half_[b]);
    }
  }
  // Octile distance between two cells with the cheapest straight and diagonal edge costs
  // (about minMultiplier() times the octile distance): a consistent heuristic, exact (a
  // multiple of kCostQuantum) like the edge costs.
  double heuristic(int a, int b) const { return heuristic(cellX(a), cellY(a), cellX(b), cellY(b)); }
  double heuristic(int ax, int ay, int bx, int by) const {
    const int dx = ax > bx ? ax - bx : bx - ax, dy = ay > by ? ay - by : by - ay;
    return dx < dy ? h_diag_ * dx + h_straight_ * (dy - dx) : h_diag_ * dy + h_straight_ * (dx - dy);
  }

 private:
  void allocate(int x, int y);
  int w_, h_;
  TileDirectory tiles_;
  PodArray<Cost> cells_;                // the tiles, slot by slot (slot 0: unknown)
  std::vector<std::uint32_t> version_;  // per slot, bumped by every set()
  std::uint64_t div_mul_ = 1;
  int div_shift_ = 0;
  std::array<double, 256> mult_{};
  // Half the orthogonal / diagonal edge cost contributed by a cell of each cost (kInf for
  // lethal): an edge costs the sum of its two ends' halves, the same sum in both directions.
  std::array<double, 256> half_{}, diag_half_{};
  std::array<int, 8> off_{};
  double min_mult_ = 1.0, h_straight_ = 1.0, h_diag_ = M_SQRT2;
};

}  // namespace damn_planners
