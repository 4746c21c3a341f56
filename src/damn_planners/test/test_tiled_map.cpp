// D* Lite on a large, mostly unwritten tiled map: memory grows with the written and searched
// area only, and a goal may lie in space nothing has written (unknown: optimistic). Checked
// against Dijkstra on a flat window that holds every written cell, the start and the goal
// with a margin: outside the written cells everything is unknown, so clamping any path into
// that window makes no step longer or dearer, and the window's optimum is the map's.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "damn_planners/astar.h"
#include "damn_planners/dstar_lite.h"
#include "damn_planners/obstacle_grid.h"
#include "reference.h"

namespace damn_planners {
namespace {

bool same(double a, double b) {
  return (a == kInf && b == kInf) || std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(b));
}

// A flat copy of the window [x0, x0 + w) x [y0, y0 + h) of `grid`.
CostGrid window(const CostGrid& grid, int x0, int y0, int w, int h, const CostGridParams& params) {
  CostGrid win(w, h, params);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) win.set(x, y, grid.at(x0 + x, y0 + y));
  return win;
}

// Random costs in a small patch at a random place of a 4096 x 4096 map of 8 x 8 tiles, a
// start in the patch and a goal up to 80 cells outside it, in never-written space; replans
// as the robot moves and the patch changes. After every plan: the start's, the path's and
// every exact patch cell's cost-to-goal equal Dijkstra's on the window.
void tiledReplans(int seed) {
  std::mt19937 rng(static_cast<unsigned>(seed));
  const auto uniform = [&](int a, int b) { return std::uniform_int_distribution<int>(a, b)(rng); };
  CostGridParams params;
  params.cost_weight = std::uniform_real_distribution<double>(0, 6)(rng);
  params.unknown_cost = seed % 3 == 0 ? 0.5 : 0.0;
  const int n = 4096;
  CostGrid grid(n, n, params, kUnknown, 3);
  const int pw = uniform(8, 30), ph = uniform(8, 30), px = uniform(100, n - 200), py = uniform(100, n - 200);
  const auto randomCost = [&]() -> Cost {
    const int r = uniform(0, 9);
    return r < 2 ? kLethal : r < 4 ? static_cast<Cost>(uniform(1, kMaxWeighted)) : r < 6 ? kUnknown : kFree;
  };
  for (int y = py; y < py + ph; ++y)
    for (int x = px; x < px + pw; ++x) grid.set(x, y, randomCost());
  int start = grid.index(px + uniform(0, pw - 1), py + uniform(0, ph - 1));
  // The goal: outside the patch, in unknown space (a side chosen at random).
  int gx = px + uniform(-80, pw + 80), gy = py + uniform(-80, ph + 80);
  if (gx >= px - 1 && gx <= px + pw && gy >= py - 1 && gy <= py + ph) gx = px + pw + uniform(2, 80);
  const int goal = grid.index(gx, gy);
  grid.set(start, kFree);
  ASSERT_EQ(grid.at(goal), kUnknown);
  // The window: the patch, the goal and a margin of 2 cells.
  const int wx0 = std::min(px, gx) - 2, wy0 = std::min(py, gy) - 2;
  const int ww = std::max(px + pw, gx + 1) + 2 - wx0, wh = std::max(py + ph, gy + 1) + 2 - wy0;
  const auto toWin = [&](int c) { return (grid.cellY(c) - wy0) * ww + (grid.cellX(c) - wx0); };

  DStarLite planner(grid);
  planner.reset(start, goal);
  for (int batch = 0; batch < 15; ++batch) {
    const std::string where = "seed " + std::to_string(seed) + " batch " + std::to_string(batch);
    ASSERT_TRUE(planner.plan()) << where;  // the unknown space around connects everything
    EXPECT_EQ(planner.checkInvariants(), "") << where;
    const CostGrid win = window(grid, wx0, wy0, ww, wh, params);
    const std::vector<double> d = dijkstra(win, toWin(goal));
    EXPECT_PRED2(same, planner.costToGoal(start), d[static_cast<std::size_t>(toWin(start))]) << where << " start";
    std::vector<int> path;
    ASSERT_TRUE(planner.path(&path)) << where;
    EXPECT_EQ(path.back(), goal) << where;
    EXPECT_PRED2(same, pathCost(grid, path), d[static_cast<std::size_t>(toWin(start))]) << where << " path cost";
    for (const int c : path) {
      const int x = grid.cellX(c), y = grid.cellY(c);
      ASSERT_TRUE(x >= wx0 && y >= wy0 && x < wx0 + ww && y < wy0 + wh) << where << " path leaves the window";
      EXPECT_PRED2(same, planner.costToGoal(c), d[static_cast<std::size_t>(toWin(c))]) << where << " path cell";
    }
    for (int y = py; y < py + ph; ++y)
      for (int x = px; x < px + pw; ++x) {
        const int c = grid.index(x, y);
        if (planner.exact(c)) {
          EXPECT_PRED2(same, planner.costToGoal(c), d[static_cast<std::size_t>(toWin(c))]) << where << " exact cell";
        }
      }
    if (testing::Test::HasFailure()) return;
    // Only the tiles near the patch, the path and the search exist: a few hundred at most
    // of the map's 262 144.
    EXPECT_LT(planner.allocatedCells(), 64u * 600u) << where;
    start = path[std::min<std::size_t>(path.size() - 1, static_cast<std::size_t>(uniform(1, 4)))];
    if (grid.cellX(start) < px || grid.cellY(start) < py || grid.cellX(start) >= px + pw ||
        grid.cellY(start) >= py + ph)
      start = grid.index(px + uniform(0, pw - 1), py + uniform(0, ph - 1));  // back into the patch
    grid.set(start, kFree);
    std::vector<int> changed{start};
    for (int i = uniform(0, 15); i > 0; --i) {
      const int c = grid.index(px + uniform(0, pw - 1), py + uniform(0, ph - 1));
      if (c == start) continue;
      grid.set(c, randomCost());
      changed.push_back(c);
    }
    planner.moveStart(start);
    planner.cellsChanged(changed);
    EXPECT_EQ(planner.checkInvariants(), "") << where << " after cellsChanged";
  }
}

class RandomTiledMaps : public ::testing::TestWithParam<int> {};

TEST_P(RandomTiledMaps, GoalInUnknownSpaceMatchesDijkstra) { tiledReplans(GetParam()); }

INSTANTIATE_TEST_SUITE_P(Seeds, RandomTiledMaps, ::testing::Range(0, 100));

// Cells written far apart on a 2^15 x 2^15 map (1 G cells; 8 km square at 0.25 m): only
// their tiles exist, in the grid and in the planner, and a plan between two of them grows
// the planner's state by the searched tiles only.
TEST(TiledMap, MemoryGrowsWithTheWrittenAndSearchedArea) {
  const int n = 1 << 15;
  CostGrid grid(n, n);
  const std::size_t dir_bytes = (n / 64) * (n / 64) * sizeof(std::int32_t);  // 1 MB
  EXPECT_EQ(grid.tiles().allocatedTiles(), 0);
  EXPECT_LE(grid.bytes(), dir_bytes + 8192);
  grid.set(grid.index(10, 10), kLethal);
  grid.set(grid.index(n - 1, n - 1), kLethal);
  grid.set(grid.index(20000, 300), 100);
  grid.set(grid.index(20001, 300), kUnknown);  // unknown: no tile of its own needed, but one exists
  grid.set(grid.index(5000, 5000), kUnknown);  // unknown in an unallocated tile: none allocated
  EXPECT_EQ(grid.tiles().allocatedTiles(), 3);
  EXPECT_EQ(grid.at(10, 10), kLethal);
  EXPECT_EQ(grid.at(n - 1, n - 1), kLethal);
  EXPECT_EQ(grid.at(20000, 300), 100);
  EXPECT_EQ(grid.at(5000, 5000), kUnknown);
  EXPECT_EQ(grid.at(n - 1, 0), kUnknown);
  EXPECT_LE(grid.bytes(), dir_bytes + 4 * 4096 + 8192);

  DStarLite planner(grid);
  EXPECT_EQ(planner.allocatedCells(), 3u * 4096u);  // the grid's tiles, copied
  // 1000 cells straight through unknown space: 1000 x 1 cell, a corridor of tiles.
  const int start = grid.index(16000, 16000), goal = grid.index(17000, 16000);
  planner.reset(start, goal);
  ASSERT_TRUE(planner.plan());
  EXPECT_DOUBLE_EQ(planner.costToGoal(start), 1000.0);
  std::vector<int> path;
  ASSERT_TRUE(planner.path(&path));
  EXPECT_EQ(path.size(), 1001u);
  // A* would search a corridor; D* Lite's g-ordered search from the goal a disc of radius
  // ~1000 cells around it... with the heuristic towards the start, a band along the line.
  const std::size_t cells = planner.allocatedCells();
  EXPECT_LE(cells, 3u * 4096u + 3u * 18u * 4096u) << planner.stats().expansions << " expansions";
  // State per allocated cell: g and rhs (16), parent (1), cost (1), on-path flag (1), heap
  // position (4); the directory besides.
  const std::size_t per_cell = 16 + 1 + 1 + 1 + 4;
  EXPECT_LE(planner.bytes(), dir_bytes + cells * per_cell + planner.queueSize() * 48 + 65536);
  // Far from everything allocated, a cell reads as not searched.
  EXPECT_EQ(planner.costToGoal(grid.index(30000, 30000)), kInf);
  EXPECT_FALSE(planner.exact(grid.index(30000, 30000)));
}

// The goal 3000 cells away in never-written space, behind a wall the robot has seen: the
// path goes around the wall's end and on through unknown space.
TEST(TiledMap, GoalFarInUnknownSpace) {
  const int n = 1 << 15;
  CostGrid grid(n, n);
  const int sx = 10000, sy = 10000;
  for (int y = sy - 50; y <= sy + 20; ++y) grid.set(grid.index(sx + 5, y), kLethal);  // a wall east of the start
  DStarLite planner(grid);
  const int start = grid.index(sx, sy), goal = grid.index(sx + 3000, sy);
  planner.reset(start, goal);
  ASSERT_TRUE(planner.plan());
  // Dijkstra on the window of the wall, the start and the goal with a margin of 2 cells.
  const int wx0 = sx - 2, wy0 = sy - 52, ww = 3000 + 5, wh = 20 + 52 + 3;
  const CostGrid win = window(grid, wx0, wy0, ww, wh, {});
  const std::vector<double> d = dijkstra(win, win.index(sx + 3000 - wx0, sy - wy0));
  const double want = d[static_cast<std::size_t>(win.index(sx - wx0, sy - wy0))];
  EXPECT_PRED2(same, planner.costToGoal(start), want);
  EXPECT_GT(want, 3000.0 + 2 * 20 * (M_SQRT2 - 1));  // dearer than straight: around the wall
  std::vector<int> path;
  ASSERT_TRUE(planner.path(&path));
  EXPECT_PRED2(same, pathCost(grid, path), want);
  for (const int c : path) EXPECT_FALSE(grid.lethal(c));
  EXPECT_LE(grid.tiles().allocatedTiles(), 2);  // the wall's: the search wrote only the planner's
}

// An obstacle grid with no origin (the nodelets' default): 8.2 km square of 0.25 m cells,
// nothing until placed on the first pose, then centred there; points far apart allocate only
// their tiles, and the cells line up with the map frame's 0.25 m lattice.
TEST(TiledMap, ObstacleGridCentredOnTheFirstPose) {
  ObstacleGridParams p;
  p.centre_on_first_pose = true;
  p.width = p.height = (1 << 15) * p.resolution;
  p.origin_x = p.origin_y = std::nan("");
  p.min_hits = 1;
  ASSERT_EQ(p.check(), "");
  ObstacleGrid grid(p);
  EXPECT_FALSE(grid.placed());
  EXPECT_EQ(grid.cellAt(0, 0), -1);
  grid.addScan({{1.0, 1.0}});  // before the first pose: ignored
  EXPECT_EQ(grid.obstacleCells(), 0u);
  ASSERT_TRUE(grid.placeAround(1234.56, -789.01));
  EXPECT_TRUE(grid.placed());
  EXPECT_TRUE(grid.placeAround(0, 0));  // placed once: unchanged
  const int centre = grid.cellAt(1234.56, -789.01);
  ASSERT_GE(centre, 0);
  EXPECT_NEAR(grid.grid().cellX(centre), 1 << 14, 1);
  EXPECT_NEAR(grid.grid().cellY(centre), 1 << 14, 1);
  const WorldPoint c = grid.centre(centre);
  EXPECT_NEAR(std::fmod(c.x - 0.125 + 1e6, 0.25), 0.0, 1e-6);  // a cell of the 0.25 m lattice
  // 4 km east and 4 km west of the first pose: both in the grid; only their tiles exist.
  grid.addScan({{1234.56 + 4000, -789.01}, {1234.56 - 4000, -789.01}});
  EXPECT_EQ(grid.obstacleCells(), 2u);
  EXPECT_TRUE(grid.grid().lethal(grid.cellAt(1234.56 + 4000, -789.01)));
  EXPECT_GE(grid.grid().tiles().allocatedTiles(), 2);
  EXPECT_LE(grid.grid().tiles().allocatedTiles(), 8);   // the inflation discs may cross a seam
  EXPECT_EQ(grid.cellAt(1234.56 + 4200, -789.01), -1);  // beyond 4096 m: outside
  // A copy (the OMPL behavior's snapshot) keeps the placement and the cells.
  ObstacleGrid copy = grid;
  EXPECT_TRUE(copy.placed());
  EXPECT_EQ(copy.cellAt(1234.56, -789.01), centre);
  EXPECT_TRUE(copy.grid().lethal(copy.cellAt(1234.56 + 4000, -789.01)));
  EXPECT_LT(grid.grid().bytes(), 2u * 1024 * 1024);
}

}  // namespace
}  // namespace damn_planners
