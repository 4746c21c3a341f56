// D* Lite and A* against a from-scratch Dijkstra on random grids and random update
// sequences: after every update batch, the cost-to-goal of the start, of every cell on the
// path, of every target and of every cell exact() vouches for equals Dijkstra's.
#include <gtest/gtest.h>

#include <random>

#include "damn_planners/astar.h"
#include "damn_planners/dstar_lite.h"
#include "reference.h"

namespace damn_planners {
namespace {

Cost randomCost(std::mt19937& rng, double lethal, double weighted, double unknown) {
  const double r = std::uniform_real_distribution<double>(0, 1)(rng);
  if (r < lethal) return kLethal;
  if (r < lethal + weighted) return static_cast<Cost>(std::uniform_int_distribution<int>(1, kMaxWeighted)(rng));
  if (r < lethal + weighted + unknown) return kUnknown;
  return kFree;
}

bool same(double a, double b) {
  return (a == kInf && b == kInf) || std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(b));
}

// Checks the planner against Dijkstra; returns the number of cells checked.
int checkAgainstDijkstra(const CostGrid& grid, const DStarLite& planner, const std::vector<int>& targets,
                         const std::string& where) {
  const std::vector<double> d = dijkstra(grid, planner.goal());
  int checked = 0;
  const int s = planner.start();
  EXPECT_EQ(planner.reachable(), d[static_cast<std::size_t>(s)] < kInf) << where;
  EXPECT_PRED2(same, planner.costToGoal(s), d[static_cast<std::size_t>(s)]) << where << " start " << s;
  std::vector<int> path;
  if (planner.path(&path)) {
    EXPECT_EQ(path.back(), planner.goal()) << where;
    EXPECT_PRED2(same, pathCost(grid, path), d[static_cast<std::size_t>(s)]) << where << " path cost";
    for (const int c : path) {
      EXPECT_PRED2(same, planner.costToGoal(c), d[static_cast<std::size_t>(c)]) << where << " path cell " << c;
      ++checked;
    }
  } else {
    EXPECT_FALSE(planner.reachable()) << where << ": reachable but no path";
  }
  for (const int t : targets) {
    if (grid.lethal(t)) continue;
    EXPECT_PRED2(same, planner.costToGoal(t), d[static_cast<std::size_t>(t)]) << where << " target " << t;
    ++checked;
  }
  for (int c = 0; c < grid.size(); ++c) {
    if (!planner.exact(c)) continue;
    EXPECT_PRED2(same, planner.costToGoal(c), d[static_cast<std::size_t>(c)]) << where << " exact cell " << c;
    ++checked;
  }
  return checked;
}

// A random grid and 25 update batches; after each plan() the planner must match Dijkstra.
// only_dearer: every change raises a cost (as a robot that only adds obstacles), and half
// the plans have no targets, so plan() may find its answer standing (stats().stood); the
// number of such plans is returned. tile_bits: the grid's (and planner's) tiles are
// 2^tile_bits cells square; small ones put tile seams everywhere.
int randomReplans(int seed, bool only_dearer, int tile_bits = 6) {
  std::mt19937 rng(static_cast<unsigned>(seed));
  const int w = std::uniform_int_distribution<int>(8, 40)(rng), h = std::uniform_int_distribution<int>(8, 40)(rng);
  CostGridParams params;
  params.cost_weight = std::uniform_real_distribution<double>(0, 6)(rng);
  params.unknown_cost = seed % 3 == 0 ? 0.5 : 0.0;
  CostGrid grid(w, h, params, kUnknown, tile_bits);
  for (int i = 0; i < grid.size(); ++i) grid.set(i, randomCost(rng, 0.2, 0.2, 0.3));
  std::uniform_int_distribution<int> cell(0, grid.size() - 1);
  int start = cell(rng), goal = cell(rng);
  grid.set(start, kFree);
  grid.set(goal, kFree);
  DStarLite planner(grid);
  AStar astar(grid);
  // Changes before the first reset() reach the planner's copy of the costs (and only them).
  std::vector<int> early;
  for (int i = 0; i < 5; ++i) {
    const int c = cell(rng);
    if (c == start || c == goal) continue;
    grid.set(c, randomCost(rng, 0.3, 0.3, 0.1));
    early.push_back(c);
  }
  planner.cellsChanged(early);
  planner.reset(start, goal);
  std::vector<int> targets;
  int stood = 0;
  for (int batch = 0; batch < 25; ++batch) {
    const std::string where = "seed " + std::to_string(seed) + (only_dearer ? " only dearer" : "") + " tiles " +
                              std::to_string(1 << tile_bits) + " batch " + std::to_string(batch);
    if (batch == 12) {
      // A new search (a new goal) on the state the earlier batches left: reset() forgets
      // only the cells those searches queued, and must forget all of it.
      goal = cell(rng);
      if (grid.lethal(goal)) {
        grid.set(goal, kFree);
        planner.cellsChanged({goal});
      }
      planner.reset(planner.start(), goal);
      EXPECT_EQ(planner.checkInvariants(), "") << where << " after reset";
    }
    targets.clear();
    if (!only_dearer || batch % 2 == 0)
      for (int i = 0; i < 4; ++i) targets.push_back(cell(rng));
    planner.setTargets(targets);
    planner.plan();
    if (planner.stats().stood) ++stood;
    EXPECT_TRUE(!planner.stats().stood || planner.stats().expansions == 0) << where;
    EXPECT_EQ(planner.checkInvariants(), "") << where;
    checkAgainstDijkstra(grid, planner, targets, where);
    // A* from scratch finds the same cost.
    EXPECT_PRED2(same, astar.search(planner.start(), goal), planner.costToGoal(planner.start())) << where << " A*";
    if (testing::Test::HasFailure()) return stood;
    // The robot moves a few cells along the path (or jumps somewhere if there is none).
    std::vector<int> path;
    if (planner.path(&path) && path.size() > 1) {
      start = path[std::min(path.size() - 1, static_cast<std::size_t>(std::uniform_int_distribution<int>(1, 4)(rng)))];
    } else {
      start = cell(rng);
    }
    planner.moveStart(start);
    // A batch of changes: costs up and down (or only up), near the robot and anywhere, sometimes none.
    std::vector<int> changed;
    const int n = batch % 5 == 4 ? 0 : std::uniform_int_distribution<int>(1, 20)(rng);
    for (int i = 0; i < n; ++i) {
      int c = cell(rng);
      if (i % 2 == 0) {  // near the robot
        const int x = grid.cellX(start) + std::uniform_int_distribution<int>(-3, 3)(rng);
        const int y = grid.cellY(start) + std::uniform_int_distribution<int>(-3, 3)(rng);
        if (grid.inside(x, y)) c = grid.index(x, y);
      }
      const Cost to = randomCost(rng, 0.35, 0.3, 0.1);
      if (only_dearer && !(grid.multiplier(to) > grid.multiplier(grid.at(c)))) continue;
      grid.set(c, to);
      changed.push_back(c);
    }
    planner.cellsChanged(changed);
    EXPECT_EQ(planner.checkInvariants(), "") << where << " after cellsChanged";
    if (testing::Test::HasFailure()) return stood;
  }
  return stood;
}

class RandomGrids : public ::testing::TestWithParam<int> {};

TEST_P(RandomGrids, MatchesDijkstraAfterEveryUpdateBatch) { randomReplans(GetParam(), false); }

// Costs that only rise: answers that stood are checked like searched ones, and they occur.
TEST(RandomGridsOnlyDearer, MatchesDijkstraAndOftenNeedsNoSearch) {
  int stood = 0, plans = 0;
  for (int seed = 0; seed < 300 && !testing::Test::HasFailure(); ++seed, plans += 25)
    stood += randomReplans(seed, true);
  RecordProperty("plans_stood", std::to_string(stood) + " of " + std::to_string(plans));
  EXPECT_GT(stood, plans / 10) << stood << " of " << plans << " plans stood";
}

INSTANTIATE_TEST_SUITE_P(Seeds, RandomGrids, ::testing::Range(0, 500));

// The same on tiles of 4 x 4 and 8 x 8 cells: every search and update crosses tile seams.
class RandomTiledGrids : public ::testing::TestWithParam<int> {};

TEST_P(RandomTiledGrids, MatchesDijkstraAcrossTileSeams) { randomReplans(GetParam(), false, 2 + GetParam() % 2); }

INSTANTIATE_TEST_SUITE_P(Seeds, RandomTiledGrids, ::testing::Range(0, 500));

TEST(RandomGridsOnlyDearer, TiledMatchesDijkstraAndOftenNeedsNoSearch) {
  int stood = 0, plans = 0;
  for (int seed = 0; seed < 300 && !testing::Test::HasFailure(); ++seed, plans += 25)
    stood += randomReplans(seed, true, 3);
  EXPECT_GT(stood, plans / 10) << stood << " of " << plans << " plans stood";
}

TEST(DStarLite, OpenGridCostIsOctileDistance) {
  CostGrid grid(50, 30);
  DStarLite planner(grid);
  planner.reset(grid.index(2, 3), grid.index(40, 20));
  ASSERT_TRUE(planner.plan());
  EXPECT_NEAR(planner.costToGoal(grid.index(2, 3)), 17 * M_SQRT2 + 21, 1e-6);  // edge costs are rounded to 2^-24 cell
  std::vector<int> path;
  ASSERT_TRUE(planner.path(&path));
  EXPECT_EQ(path.size(), 39u);  // max(dx, dy) + 1 cells
}

TEST(DStarLite, ReplanningExpandsFarLessThanTheFirstPlan) {
  CostGrid grid(200, 200);
  DStarLite planner(grid);
  planner.reset(grid.index(10, 100), grid.index(190, 100));
  ASSERT_TRUE(planner.plan());
  // A wall across the straight line, then a small change far behind the robot.
  std::vector<int> wall;
  for (int y = 80; y < 120; ++y) {
    grid.set(grid.index(100, y), kLethal);
    wall.push_back(grid.index(100, y));
  }
  planner.cellsChanged(wall);
  ASSERT_TRUE(planner.plan());
  const auto d = dijkstra(grid, grid.index(190, 100));
  EXPECT_NEAR(planner.costToGoal(grid.index(10, 100)), d[static_cast<std::size_t>(grid.index(10, 100))], 1e-9);
  planner.moveStart(grid.index(11, 100));
  grid.set(grid.index(180, 10), kLethal);
  planner.cellsChanged({grid.index(180, 10)});
  ASSERT_TRUE(planner.plan());
  EXPECT_LT(planner.stats().expansions, 50u);
}

// plan() searches nothing while the answer stands, and searches again when a change can
// touch it: any cost that fell (a cheaper way elsewhere), or an obstacle on the path.
TEST(DStarLite, SearchesOnlyWhenTheAnswerCanHaveChanged) {
  CostGrid grid(60, 40, {}, kFree);
  for (int y = 0; y < 35; ++y) grid.set(grid.index(30, y), kLethal);  // a wall with a gap at the top
  const int goal = grid.index(55, 5);
  DStarLite planner(grid);
  planner.reset(grid.index(5, 5), goal);
  ASSERT_TRUE(planner.plan());
  EXPECT_FALSE(planner.stats().stood);
  const auto expectDijkstra = [&](const std::string& where) {
    const auto d = dijkstra(grid, goal);
    EXPECT_PRED2(same, planner.costToGoal(planner.start()), d[static_cast<std::size_t>(planner.start())]) << where;
    std::vector<int> path;
    ASSERT_TRUE(planner.path(&path)) << where;
    for (const int c : path)
      EXPECT_PRED2(same, planner.costToGoal(c), d[static_cast<std::size_t>(c)]) << where << " cell " << c;
  };
  std::vector<int> path;
  ASSERT_TRUE(planner.path(&path));
  planner.moveStart(path[3]);
  // An obstacle far from the path: nothing to search.
  grid.set(grid.index(10, 30), kLethal);
  planner.cellsChanged({grid.index(10, 30)});
  ASSERT_TRUE(planner.plan());
  EXPECT_TRUE(planner.stats().stood);
  EXPECT_EQ(planner.stats().expansions, 0u);
  expectDijkstra("off the path");
  ASSERT_TRUE(planner.plan());  // nothing changed: stands again
  EXPECT_TRUE(planner.stats().stood);
  // A gap opens low in the wall, a shorter way; the old path (over the top) is untouched and
  // consistent, but a cost fell: a search, which finds the shorter way.
  ASSERT_TRUE(planner.path(&path));
  const int old_way = path[path.size() / 4];  // a cell of the old path, on the way up to the top gap
  const double before = planner.costToGoal(planner.start());
  std::vector<int> gap;
  for (int y = 3; y < 8; ++y) {
    grid.set(grid.index(30, y), kFree);
    gap.push_back(grid.index(30, y));
  }
  planner.cellsChanged(gap);
  ASSERT_TRUE(planner.plan());
  EXPECT_FALSE(planner.stats().stood);
  EXPECT_LT(planner.costToGoal(planner.start()), before - 10);
  expectDijkstra("after a cost fell");
  // On the old way, whose cells that search need not have updated: checked, not trusted.
  planner.moveStart(old_way);
  ASSERT_TRUE(planner.plan());
  expectDijkstra("back on the old way");
  // The low gap closes again, under the path from there: a search, for a dearer way.
  planner.moveStart(grid.index(20, 5));
  ASSERT_TRUE(planner.plan());
  const double low = planner.costToGoal(planner.start());
  for (const int c : gap) grid.set(c, kLethal);
  planner.cellsChanged(gap);
  ASSERT_TRUE(planner.plan());
  EXPECT_FALSE(planner.stats().stood);
  EXPECT_GT(planner.stats().expansions, 0u);
  EXPECT_GT(planner.costToGoal(planner.start()), low);
  expectDijkstra("the gap closed");
}

TEST(DStarLite, UnreachableGoalAndRecovery) {
  CostGrid grid(20, 20, {}, kFree);
  std::vector<int> ring;
  for (int x = 5; x <= 15; ++x)
    for (int y = 5; y <= 15; ++y)
      if (x == 5 || x == 15 || y == 5 || y == 15) ring.push_back(grid.index(x, y));
  for (int c : ring) grid.set(c, kLethal);
  DStarLite planner(grid);
  planner.reset(grid.index(1, 1), grid.index(10, 10));
  EXPECT_FALSE(planner.plan());
  EXPECT_FALSE(planner.reachable());
  std::vector<int> path;
  EXPECT_FALSE(planner.path(&path));
  grid.set(grid.index(10, 5), kFree);  // a door
  planner.cellsChanged({grid.index(10, 5)});
  EXPECT_TRUE(planner.plan());
  const auto d = dijkstra(grid, grid.index(10, 10));
  EXPECT_NEAR(planner.costToGoal(grid.index(1, 1)), d[static_cast<std::size_t>(grid.index(1, 1))], 1e-9);
}

TEST(DStarLite, NoCornerCutting) {
  CostGrid grid(3, 3, {}, kFree);
  grid.set(grid.index(1, 0), kLethal);
  grid.set(grid.index(0, 1), kLethal);
  EXPECT_EQ(grid.edgeCost(grid.index(0, 0), 1, grid.index(1, 1)), kInf);
  DStarLite planner(grid);
  planner.reset(grid.index(0, 0), grid.index(2, 2));
  EXPECT_FALSE(planner.plan());
}

TEST(AStar, PathIsOptimalOnWeightedGrid) {
  std::mt19937 rng(3);
  CostGrid grid(60, 60, {}, kFree);
  for (int i = 0; i < grid.size(); ++i) grid.set(i, randomCost(rng, 0.25, 0.3, 0.1));
  const int s = grid.index(0, 0), g = grid.index(59, 59);
  grid.set(s, kFree);
  grid.set(g, kFree);
  AStar astar(grid);
  std::vector<int> path;
  const double cost = astar.search(s, g, &path);
  const auto d = dijkstra(grid, g);
  EXPECT_PRED2(same, cost, d[static_cast<std::size_t>(s)]);
  if (cost < kInf) {
    EXPECT_PRED2(same, pathCost(grid, path), cost);
  }
}

TEST(CostGridParams, RejectsBadValues) {
  CostGridParams p;
  EXPECT_EQ(p.check(), "");
  p.cost_weight = -1;
  EXPECT_NE(p.check().find("cost_weight"), std::string::npos);
  p = {};
  p.unknown_cost = std::nan("");
  EXPECT_NE(p.check().find("unknown_cost"), std::string::npos);
}

}  // namespace
}  // namespace damn_planners
