#pragma once
// DStarLite: Koenig & Likhachev's D* Lite (optimized version, Fig. 4 of "Fast Replanning
// for Navigation in Unknown Terrain", 2005) on a CostGrid. It searches backwards from the
// goal, so g(s) is the cost-to-goal of cell s: the grid of "how best to reach the goal
// from any location" that the paper's D* behavior votes from (sec. 2.2, Figure 6).
//   - moveStart(): the robot moved; keys are shifted by k_m += h(s_last, s_start) instead
//     of re-keying the queue.
//   - cellsChanged(): only the edges a changed cell touches are re-evaluated, and a vertex's
//     rhs only where such an edge can change it (Fig. 4).
//   - plan(): ComputeShortestPath until the start and every target cell (setTargets: e.g.
//     the cells the behavior will query) have exact costs; only as much of the grid as
//     that needs is expanded. No search at all while the answer stands: if no cost fell
//     since the last search, a cell that was exact then and whose path (parent directions)
//     still reaches the goal through consistent vertices is exact now (standsStill()).
// Per-cell state in tiles (the grid's tile layout, tile_directory.h), allocated when a cell
// of the tile is first changed, searched or queried as start, goal or target, and when a
// searched cell on a tile's border reaches into the tile next to it (an expanded vertex's
// neighbours are always allocated): memory grows with the searched area. A cell of an
// unallocated tile reads as g = rhs = infinity, unknown cost. Inside a tile, flat arrays
// indexed by the cell's tile address (g and rhs side by side, the direction rhs came
// through, the heap position, the planner's own copy of the cell costs); across a tile's
// border, the directory. The heap and every internal loop work on addresses; the public
// interface on the grid's cell indices.
// Costs are in cells (multiply by the resolution for metres). Plain C++, no ROS types.
#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "damn_planners/cost_grid.h"
#include "damn_planners/indexed_heap.h"
#include "damn_planners/pod_array.h"
#include "damn_planners/tile_directory.h"

namespace damn_planners {

struct PlanStats {
  std::uint64_t expansions = 0;  // vertices popped by the last plan(): settled + raised + re-keyed
  std::uint64_t raised = 0;      // of which underconsistent (g raised to infinity)
  std::uint64_t rekeyed = 0;     // of which only re-queued with their current key (k_m shift)
  std::uint64_t updates = 0;     // vertices re-evaluated by cellsChanged() since the last plan()
  bool stood = false;            // the last plan() searched nothing: the start's and targets' costs stood
};

class DStarLite {
 public:
  // The grid must outlive the planner; its size must not change.
  explicit DStarLite(const CostGrid& grid);

  // A new search towards `goal` from `start` (cell indices): forgets every search result,
  // in O(cells the last search queued), not O(grid). Keeps the copy of the costs.
  void reset(int start, int goal);
  // The robot is now at `start`.
  void moveStart(int start);
  // The grid's cost changed at these cells (duplicates and unchanged cells are fine). The
  // planner plans on its own copy of the costs, taken at construction and updated only
  // here (also before the first reset() and across resets): a changed cell it is not told
  // of stays at its old cost. Fig. 4's edge-cost update: an edge that got cheaper can only
  // lower its tail's rhs; one that got dearer matters only if the tail's rhs came through
  // it. Each vertex is re-evaluated once per call.
  void cellsChanged(const std::vector<int>& cells);
  // Cells whose cost-to-goal must be exact after plan() (in addition to the start).
  void setTargets(const std::vector<int>& cells);
  // ComputeShortestPath. Returns true if the goal is reachable from the start.
  bool plan();
  // On (the default), plan() returns without a search when the start's and the targets'
  // costs stood (see standsStill()); off, it always runs ComputeShortestPath (comparisons).
  void setReuseStanding(bool on) { reuse_standing_ = on; }

  bool initialized() const { return goal_ >= 0; }
  int start() const { return start_cell_; }
  int goal() const { return goal_cell_; }
  // Cost-to-goal of a cell (cells); exact for the start and the targets after plan(),
  // and for every cell exact() says; kInf if unreachable.
  double costToGoal(int cell) const { return node_[static_cast<std::size_t>(find(cell))].g; }
  double rhs(int cell) const { return node_[static_cast<std::size_t>(find(cell))].rhs; }
  // Locally consistent and not above the queue's top key: the g-value is the true cost.
  bool exact(int cell) const;
  bool reachable() const { return node_[static_cast<std::size_t>(start_)].g < kInf; }
  // The path start .. goal following the cheapest edge + g; false if unreachable.
  bool path(std::vector<int>* cells) const;
  const PlanStats& stats() const { return stats_; }
  std::uint64_t totalExpansions() const { return total_expansions_; }
  std::size_t queueSize() const { return open_.size(); }
  // Bytes of planner state (excluding the grid itself), allocated tiles included.
  std::size_t bytes() const;
  int allocatedTiles() const { return tiles_.allocatedTiles(); }
  // Cells of the tiles allocated so far (the searched area, rounded up to whole tiles).
  std::size_t allocatedCells() const {
    return static_cast<std::size_t>(tiles_.allocatedTiles()) * static_cast<std::size_t>(tiles_.tileCells());
  }
  // For tests: "" if every rhs equals its one-step lookahead and every inconsistent cell
  // is queued with its current key, else the first violation. O(allocated cells).
  std::string checkInvariants() const;

 private:
  struct Node {
    double g, rhs;
  };
  struct Target {
    int cell, x, y;
  };
  struct Touched {  // a vertex cellsChanged() re-evaluates, and its rhs before
    int cell;
    double rhs;
  };
  // Addresses (tile_directory.h). find(): the cell's address, in the default tile (slot 0,
  // never written) if its tile is not allocated; ensure(): allocates it first.
  int find(int cell) const;
  int find(int x, int y) const { return tiles_.address(x, y); }
  int ensure(int x, int y);
  int ensureCell(int cell) { return ensure(grid_.cellX(cell), grid_.cellY(cell)); }
  // Allocates the tiles of cell a's eight neighbours (a at x, y): before a is expanded or
  // re-evaluated, whose neighbours it may write (pools may move: no references across it).
  void ensureAround(int a, int x, int y) {
    if (tiles_.tileInterior(a)) return;
    for (int d = 0; d < 8; ++d) {
      const int nx = x + CostGrid::kDx[static_cast<std::size_t>(d)],
                ny = y + CostGrid::kDy[static_cast<std::size_t>(d)];
      if (grid_.inside(nx, ny) && tiles_.slot(nx, ny) == 0) ensure(nx, ny);
    }
  }
  // The neighbour of a (at x, y) in direction d, -1 outside the grid.
  int neighbour(int a, int x, int y, int d) const {
    const std::size_t du = static_cast<std::size_t>(d);
    if (tiles_.tileInterior(a)) return a + off_[du];
    const int nx = x + CostGrid::kDx[du], ny = y + CostGrid::kDy[du];
    return grid_.inside(nx, ny) ? find(nx, ny) : -1;
  }
  int neighbour(int a, int d) const { return neighbour(a, tiles_.x(a), tiles_.y(a), d); }
  int cellOf(int a) const { return grid_.index(tiles_.x(a), tiles_.y(a)); }
  // CostGrid::forEachEdge on the planner's copy of the costs: f(dir, neighbour's address,
  // cost) for every finite edge from a (at x, y).
  template <class F>
  void forEachEdge(int a, int x, int y, F&& f) const;
  double edgeCost(int a, int x, int y, int dir, int n) const;

  // parent_: the direction of the successor rhs came through (rhs = c(s, succ) + g(succ)),
  // kNoParent where rhs is infinite or s is the goal; so a raised or dearer successor finds
  // its dependents without comparing costs. cellsChanged() marks vertices in the high bits.
  static constexpr std::uint8_t kNoParent = 8, kDirMask = 15, kTouched = 16, kRecompute = 32;
  // [min(g, rhs) + h(start, s) + k_m; min(g, rhs)], as in the paper. Exact (see CostGrid):
  // ties are ties, no rounding tolerance is needed. (Breaking k1 ties deeper first among
  // overconsistent vertices, as A* does, was tried: the same median expansions here.)
  Key calculateKey(int s, int x, int y) const {
    const Node& n = node_[static_cast<std::size_t>(s)];
    const double m = n.g < n.rhs ? n.g : n.rhs;
    return {m + grid_.heuristic(sx_, sy_, x, y) + km_, m};
  }
  // min over the successors of c(s, succ) + g(succ), and that successor's direction.
  double bestRhs(int s, int x, int y, std::uint8_t* dir) const;
  void updateVertex(int s, int x, int y);
  bool satisfied(int s, int x, int y) const;
  bool needsWork();
  void shiftKeys();
  // Is cell c's g still exact without a search? Costs only rose since the last search (so no
  // cost-to-goal fell), c was exact at its end (consistent, its key then not above the top
  // key then) and its g is unchanged (a g changes only in a search, or to infinity), and it
  // still has a path of that cost: its parent directions reach the goal through consistent
  // vertices. Then g*(c) <= g(c) (a path) = g*(c) then <= g*(c) now. Verified vertices are
  // marked (kTouched) in walk_; the caller clears them.
  bool standsStill(int c);
  bool allStandStill();
  void forgetPath();

  const CostGrid& grid_;
  TileDirectory tiles_;
  std::array<int, 8> off_{};  // address offset of the neighbour in each direction, inside a tile
  PodArray<Node> node_;
  PodArray<std::uint8_t> parent_;
  PodArray<Cost> cells_;  // the costs planned on (reset / cellsChanged)
  IndexedHeap open_;
  std::vector<Target> targets_;
  std::vector<std::pair<int, Cost>> changes_;  // cellsChanged(): (cell, old cost)
  std::vector<Touched> touched_;
  std::size_t next_target_ = 0;
  int start_ = -1, goal_ = -1, last_ = -1, sx_ = 0, sy_ = 0;  // addresses; the start's cell
  int start_cell_ = -1, goal_cell_ = -1;
  double km_ = 0.0;
  // The end of the last search: the start (cell x, y), k_m and the top key; and whether every
  // cost change since then was a rise (standsStill()).
  int searched_sx_ = 0, searched_sy_ = 0;
  double searched_km_ = 0.0;
  Key searched_top_{kInf, kInf};
  bool only_dearer_ = false, reuse_standing_ = true;
  std::vector<int> walk_;
  // The start's path when it last stood (on_path_: 1 on its cells), and whether a search or
  // cellsChanged() may have changed a vertex on it since: while not, a start on it stands
  // without a walk.
  std::vector<int> path_;
  PodArray<std::uint8_t> on_path_;
  bool path_changed_ = true;
  PlanStats stats_;
  std::uint64_t total_expansions_ = 0;
};

}  // namespace damn_planners
