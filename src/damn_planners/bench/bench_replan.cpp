// D* Lite vs from-scratch A* on the identical update sequence (the replanning benchmark):
// a 1000 x 1000 grid of 0.2 m cells, a robot driving from (25, 100) m to (175, 100) m
// through an unknown random obstacle field, sensing every cell within 20 m after each
// --step m of travel and replanning after each sensor update with both planners. The
// default step, 0.3 m, is one scan of damn_sim's lidar (10 Hz) at the demo's cruise speed
// (goal_seeking cruise_speed 3 m/s); 1.0 m is a sparser sensor (or a faster vehicle).
// --search-every-replan 1: D* Lite runs ComputeShortestPath even when its answer stood
// (DStarLite::setReuseStanding(false)). Prints a markdown table.
// Usage: bench_replan [--seed N] [--density F] [--step M] [--search-every-replan 0|1]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "bench_stats.h"
#include "damn_planners/astar.h"
#include "damn_planners/dstar_lite.h"

using namespace damn_planners;

using bench::ms;
using bench::percentile;

namespace {

// One D* Lite planner's replans (moveStart + cellsChanged + plan, timed together) and figures.
struct Run {
  Run(const char* n, const CostGrid& grid) : name(n), dstar(grid) {}
  bool replan(int robot, const std::vector<int>& changed, bool first_plan) {
    const auto t0 = std::chrono::steady_clock::now();
    dstar.moveStart(robot);
    dstar.cellsChanged(changed);
    const auto tc = std::chrono::steady_clock::now();
    const std::size_t updates = dstar.stats().updates;
    const bool ok = dstar.plan();
    const auto t1 = std::chrono::steady_clock::now();
    expansions += dstar.stats().expansions;
    if (first_plan) {
      first = ms(t0, t1);
      first_upd_ms = ms(t0, tc);
      first_e = dstar.stats().expansions;
      return ok;
    }
    times.push_back(ms(t0, t1));
    upd_ms.push_back(ms(t0, tc));
    upd.push_back(static_cast<double>(updates));
    e.push_back(static_cast<double>(dstar.stats().expansions));
    raised.push_back(static_cast<double>(dstar.stats().raised));
    if (dstar.stats().stood) {
      ++stood;
      stood_upd_ms.push_back(ms(t0, tc));
      stood_check_ms.push_back(ms(tc, t1));
    } else {
      searched_e.push_back(static_cast<double>(dstar.stats().expansions));
    }
    return ok;
  }
  void check(int robot, double a_cost) {
    const double c = dstar.costToGoal(robot);
    if (!((c == kInf && a_cost == kInf) || std::abs(c - a_cost) <= 1e-6 * std::max(1.0, a_cost))) ++mismatches;
  }
  const char* name;
  DStarLite dstar;
  double first = 0.0, first_upd_ms = 0.0;
  std::uint64_t first_e = 0;
  std::vector<double> times, upd_ms, upd, e, raised, searched_e, stood_upd_ms,
      stood_check_ms;  // per replan after the first (times in ms)
  std::uint64_t expansions = 0;
  int mismatches = 0, stood = 0;
};

}  // namespace

int main(int argc, char** argv) {
  unsigned seed = 1;
  double density = 0.10, step_m = 0.3;
  bool search_every = false;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--seed"))
      seed = static_cast<unsigned>(std::atoi(argv[i + 1]));
    else if (!std::strcmp(argv[i], "--density"))
      density = std::atof(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--step"))
      step_m = std::atof(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--search-every-replan"))
      search_every = std::atoi(argv[i + 1]) != 0;
    else {
      std::fprintf(stderr, "usage: %s [--seed N] [--density F] [--step M] [--search-every-replan 0|1]\n", argv[0]);
      return 2;
    }
  }
  if (!(step_m > 0)) {
    std::fprintf(stderr, "--step must be > 0 m\n");
    return 2;
  }
  const int n = 1000;
  const double res = 0.2, sense = 20.0, inflate = 1.0, band = 1.0;
  // Ground truth: discs (radius 0.3 .. 1.5 m) covering about `density` of the area,
  // inflated by the vehicle half-width (lethal) plus a 1 m cost band.
  CostGrid truth(n, n, {}, kFree);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> pos(0.0, n * res), rad(0.3, 1.5);
  const double area = n * res * n * res;
  double covered = 0.0;
  const double sx = 25.0, sy = 100.0, gx = 175.0, gy = 100.0;
  while (covered < density * area) {
    const double cx = pos(rng), cy = pos(rng), r = rad(rng);
    if (std::hypot(cx - sx, cy - sy) < r + inflate + 3 || std::hypot(cx - gx, cy - gy) < r + inflate + 3) continue;
    covered += M_PI * r * r;
    const double outer = r + inflate + band;
    const int x0 = std::max(0, static_cast<int>((cx - outer) / res)),
              x1 = std::min(n - 1, static_cast<int>((cx + outer) / res));
    const int y0 = std::max(0, static_cast<int>((cy - outer) / res)),
              y1 = std::min(n - 1, static_cast<int>((cy + outer) / res));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const double d = std::hypot((x + 0.5) * res - cx, (y + 0.5) * res - cy) - r - inflate;
        Cost c = d <= 0 ? kLethal : d < band ? static_cast<Cost>(kMaxWeighted * (1.0 - d / band)) : kFree;
        const int i = truth.index(x, y);
        if (truth.at(i) == kLethal || (c != kLethal && truth.at(i) >= c)) continue;
        truth.set(i, c);
      }
  }
  CostGrid known(n, n);  // unknown everywhere: optimistic
  // D* Lite as the planners use it or, with --search-every-replan, always running
  // ComputeShortestPath (setReuseStanding(false)): what the search itself costs.
  Run run(search_every ? "D* Lite, searching every replan" : "D* Lite", known);
  run.dstar.setReuseStanding(!search_every);
  AStar astar(known);
  const int goal = known.index(static_cast<int>(gx / res), static_cast<int>(gy / res));
  int robot = known.index(static_cast<int>(sx / res), static_cast<int>(sy / res));
  run.dstar.reset(robot, goal);

  std::vector<double> a_ms, a_e;
  std::uint64_t a_exp = 0, a_first_e = 0, a_back_e = 0;
  double a_first = 0, a_back_ms = 0, driven = 0.0;
  int replans = 0;
  std::size_t changed_total = 0;
  const int sense_cells = static_cast<int>(sense / res);
  std::vector<int> changed, path;
  bool arrived = false;
  while (!arrived && replans < 5000) {
    changed.clear();
    const int rx = known.cellX(robot), ry = known.cellY(robot);
    for (int y = std::max(0, ry - sense_cells); y <= std::min(n - 1, ry + sense_cells); ++y)
      for (int x = std::max(0, rx - sense_cells); x <= std::min(n - 1, rx + sense_cells); ++x) {
        if ((x - rx) * (x - rx) + (y - ry) * (y - ry) > sense_cells * sense_cells) continue;
        const int i = known.index(x, y);
        if (known.at(i) == truth.at(i)) continue;
        // Unknown -> free keeps the multiplier: not a cost change for the planners.
        if (known.multiplier(known.at(i)) != known.multiplier(truth.at(i))) changed.push_back(i);
        known.set(i, truth.at(i));
      }
    changed_total += changed.size();
    const bool ok = run.replan(robot, changed, replans == 0);
    auto t1 = std::chrono::steady_clock::now();
    const double a_cost = astar.search(robot, goal);
    auto t2 = std::chrono::steady_clock::now();
    run.check(robot, a_cost);
    a_exp += astar.expansions();
    if (replans == 0) {
      a_first = ms(t1, t2);
      a_first_e = astar.expansions();
      // The same first search in D* Lite's direction (from the goal): the start's sensed
      // clutter is then at the far end of the search, where it floods.
      const auto b0 = std::chrono::steady_clock::now();
      astar.search(goal, robot);
      a_back_ms = ms(b0, std::chrono::steady_clock::now());
      a_back_e = astar.expansions();
    } else {
      a_ms.push_back(ms(t1, t2));
      a_e.push_back(static_cast<double>(astar.expansions()));
    }
    ++replans;
    if (!ok) {
      std::printf("goal unreachable (seed %u, density %.2f): try another seed\n", seed, density);
      return 1;
    }
    run.dstar.path(&path);
    if (path.size() <= 1) break;
    // Along the path until step_m is driven (whole cells: 0.2 m straight, 0.28 m diagonal).
    std::size_t k = 0;
    for (double s = 0.0; k + 1 < path.size() && s < step_m - 1e-9; ++k) {
      const double ds = res * std::hypot(known.cellX(path[k + 1]) - known.cellX(path[k]),
                                         known.cellY(path[k + 1]) - known.cellY(path[k]));
      s += ds;
      driven += ds;
    }
    robot = path[k];
    arrived = robot == goal;
  }
  // After the drive: reset() (it forgets the whole drive's search) and a first plan from the
  // drive's start on the map as explored, against A* from the same start.
  const int start0 = known.index(static_cast<int>(sx / res), static_cast<int>(sy / res));
  const auto r0 = std::chrono::steady_clock::now();
  run.dstar.reset(start0, goal);
  const auto r1 = std::chrono::steady_clock::now();
  run.dstar.plan();
  const auto r2 = std::chrono::steady_clock::now();
  const double a_again = astar.search(start0, goal);
  const auto r3 = std::chrono::steady_clock::now();
  run.check(start0, a_again);
  const double reset_ms = ms(r0, r1), again_ms = ms(r1, r2), a_again_ms = ms(r2, r3);
  const std::uint64_t again_e = run.dstar.stats().expansions, a_again_e = astar.expansions();

  const double cells = static_cast<double>(known.size());
  // The tiles D* Lite allocated (searched, sensed or near either) and the grid's (sensed).
  const double explored = static_cast<double>(run.dstar.allocatedCells());
  std::printf(
      "grid %d x %d cells of %.1f m, obstacle density %.2f (seed %u), sensing radius %.0f m, replan every %.1f m\n", n,
      n, res, density, seed, sense, step_m);
  std::printf(
      "robot drove %.1f m (straight line 150 m) in %d replans; %zu cell updates; cost mismatches D* Lite vs A*: %d\n",
      driven, replans, changed_total, run.mismatches);
  std::printf(
      "D* Lite state: %d tiles of %d x %d cells allocated (%.0f %% of the grid's cells), %.1f bytes per allocated cell "
      "(planner %.1f + grid %.1f)\n\n",
      run.dstar.allocatedTiles(), known.tiles().tileSize(), known.tiles().tileSize(), 100.0 * explored / cells,
      (run.dstar.bytes() + known.bytes()) / explored, run.dstar.bytes() / explored, known.bytes() / explored);
  std::printf(
      "replans after the first whose answer stood (no search): %d of %d; median of those: cellsChanged %.3f ms, plan() "
      "(the check) %.3f ms\n",
      run.stood, replans - 1, percentile(run.stood_upd_ms, 0.5), percentile(run.stood_check_ms, 0.5));
  std::printf("median expansions per replan after the first: D* Lite %.0f (%.0f of those that searched), A* %.0f\n",
              percentile(run.e, 0.5), percentile(run.searched_e, 0.5), percentile(a_e, 0.5));
  std::printf(
      "D* Lite median per replan: cellsChanged %.3f ms, %.0f cells re-evaluated, %.0f of the expansions raised; queue "
      "%zu at the end\n",
      percentile(run.upd_ms, 0.5), percentile(run.upd, 0.5), percentile(run.raised, 0.5), run.dstar.queueSize());
  std::printf(
      "first plan: D* Lite %llu expansions (cellsChanged %.3f ms of its %.3f ms), A* %llu, A* from the goal %llu "
      "(%.3f ms); after the drive: reset %.3f ms, a first plan from the start on the explored map: D* Lite %llu "
      "expansions, A* %llu\n",
      static_cast<unsigned long long>(run.first_e), run.first_upd_ms, run.first,
      static_cast<unsigned long long>(a_first_e), static_cast<unsigned long long>(a_back_e), a_back_ms, reset_ms,
      static_cast<unsigned long long>(again_e), static_cast<unsigned long long>(a_again_e));
  // The slowest D* Lite replans (a new obstacle across the path), next to A*'s on the same update.
  std::vector<std::size_t> order(run.times.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return run.times[a] > run.times[b]; });
  std::printf("slowest D* Lite replans (ms, expansions, raised, cells re-evaluated | A* ms, expansions):");
  for (std::size_t k = 0; k < std::min<std::size_t>(3, order.size()); ++k) {
    const std::size_t i = order[k];
    std::printf(" [%.3f, %.0f, %.0f, %.0f | %.3f, %.0f]", run.times[i], run.e[i], run.raised[i], run.upd[i], a_ms[i],
                a_e[i]);
  }
  std::printf("\n");
  std::printf(
      "| planner | first plan (ms) | first plan, explored map (ms) | reset after the drive (ms) | median replan (ms) | "
      "p99 replan (ms) | total expansions | bytes / cell | bytes / explored cell |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  std::printf("| %s | %.2f | %.2f | %.3f | %.3f | %.3f | %llu | %.1f | %.1f |\n", run.name, run.first, again_ms,
              reset_ms, percentile(run.times, 0.5), percentile(run.times, 0.99),
              static_cast<unsigned long long>(run.expansions), (run.dstar.bytes() + known.bytes()) / cells,
              (run.dstar.bytes() + known.bytes()) / explored);
  std::printf("| A* (from scratch) | %.2f | %.2f | | %.3f | %.3f | %llu | %.1f | |\n", a_first, a_again_ms,
              percentile(a_ms, 0.5), percentile(a_ms, 0.99), static_cast<unsigned long long>(a_exp),
              (astar.bytes() + known.bytes()) / cells);
  std::printf("| ratio A* / D* Lite | %.2f | %.2f | | %.1f | %.2f | %.1f | | |\n\n", a_first / run.first,
              a_again_ms / again_ms, percentile(a_ms, 0.5) / percentile(run.times, 0.5),
              percentile(a_ms, 0.99) / percentile(run.times, 0.99),
              static_cast<double>(a_exp) / static_cast<double>(run.expansions));
  const bool pass = percentile(a_ms, 0.5) >= 10 * percentile(run.times, 0.5) &&
                    percentile(a_ms, 0.99) >= percentile(run.times, 0.99) && run.first <= 1.5 * a_first &&
                    (run.dstar.bytes() + known.bytes()) / cells <= 100 && run.mismatches == 0;
  std::printf(
      "targets (D* Lite >= 10x faster in median, p99 no slower than A*'s, first plan <= 1.5x A*'s, <= 100 bytes/cell, "
      "costs equal): %s\n",
      pass ? "met" : "NOT met");
  return 0;
}
