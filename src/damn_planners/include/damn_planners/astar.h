#pragma once
// AStar: a from-scratch A* on a CostGrid (octile heuristic, ties to the deeper node, a
// 4-ary heap with lazy deletion, flat per-cell arrays reset in O(1) by a generation stamp,
// the grid's bounds-check-free neighbour loop, as DStarLite's). The baseline the
// D* Lite benchmark compares against: it replans from nothing on every call.
// Plain C++, no ROS types.
#include <cstdint>
#include <vector>

#include "damn_planners/cost_grid.h"

namespace damn_planners {

class AStar {
 public:
  explicit AStar(const CostGrid& grid);

  // Cost (cells) of a cheapest path start -> goal, kInf if there is none; the path's cells
  // start .. goal if `path` is given.
  double search(int start, int goal, std::vector<int>* path = nullptr);
  std::uint64_t expansions() const { return expansions_; }  // of the last search
  std::size_t bytes() const;

 private:
  struct Entry {
    double f, g;
    int cell;
  };
  void pushEntry(const Entry& e);
  Entry popMin();
  const CostGrid& grid_;
  std::vector<Cost> cells_;              // flat copy of the grid's costs, brought up to date by each search
  std::vector<std::uint32_t> versions_;  // of cells_'s tiles (CostGrid::copyTo)
  std::vector<double> g_;
  std::vector<std::int32_t> parent_;
  std::vector<std::uint32_t> seen_, closed_;  // generation stamps
  std::uint32_t generation_ = 0;
  std::vector<Entry> heap_;
  std::uint64_t expansions_ = 0;
};

}  // namespace damn_planners
