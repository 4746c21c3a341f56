#pragma once
// The map suite's PNG format (test/maps/make_maps.py): RGB or grey, top row = +y edge.
// black (grey < 64) = lethal, white = free, grey 64..254 = cost-weighted, red = start,
// green = goal, blue = unknown.
#include <string>

#include "damn_planners/cost_grid.h"

namespace damn_planners {

struct PngMap {
  int width = 0, height = 0;
  std::vector<Cost> cells;  // row 0 = y 0 (bottom)
  int start = -1, goal = -1;
};

// Throws std::runtime_error naming the file on any problem.
PngMap loadPngMap(const std::string& path);

}  // namespace damn_planners
