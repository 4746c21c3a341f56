// D* Lite vs from-scratch A* on the identical update sequence (issue 5's benchmark):
// a 1000 x 1000 grid of 0.2 m cells, a robot driving from (25, 100) m to (175, 100) m
// through an unknown random obstacle field, sensing every cell within 20 m after each
// --step m of travel and replanning after each sensor update with both planners. The
// default step, 0.3 m, is one scan of damn_sim's lidar (10 Hz) at the demo's cruise speed
// (goal_seeking cruise_speed 3 m/s); 1.0 m is a sparser sensor (or a faster vehicle).
// Prints a markdown table. Usage: bench_replan [--seed N] [--density F] [--step M]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "damn_planners/astar.h"
#include "damn_planners/dstar_lite.h"

using namespace damn_planners;

namespace {

double ms(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t i = std::min(v.size() - 1, static_cast<std::size_t>(std::ceil(p * v.size())) - (p > 0 ? 1 : 0));
  return v[i];
}

}  // namespace

int main(int argc, char** argv) {
  unsigned seed = 1;
  double density = 0.10, step_m = 0.3;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--seed")) seed = static_cast<unsigned>(std::atoi(argv[i + 1]));
    else if (!std::strcmp(argv[i], "--density")) density = std::atof(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--step")) step_m = std::atof(argv[i + 1]);
    else {
      std::fprintf(stderr, "usage: %s [--seed N] [--density F] [--step M]\n", argv[0]);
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
    const int x0 = std::max(0, static_cast<int>((cx - outer) / res)), x1 = std::min(n - 1, static_cast<int>((cx + outer) / res));
    const int y0 = std::max(0, static_cast<int>((cy - outer) / res)), y1 = std::min(n - 1, static_cast<int>((cy + outer) / res));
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
  DStarLite dstar(known);
  AStar astar(known);
  const int goal = known.index(static_cast<int>(gx / res), static_cast<int>(gy / res));
  int robot = known.index(static_cast<int>(sx / res), static_cast<int>(sy / res));
  dstar.reset(robot, goal);

  std::vector<double> d_ms, a_ms, upd_ms, d_e, a_e, d_raised, d_rekeyed, d_upd;
  std::uint64_t d_exp = 0, a_exp = 0;
  double d_first = 0, a_first = 0, driven = 0.0;
  int mismatches = 0, replans = 0;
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
    auto t0 = std::chrono::steady_clock::now();
    dstar.moveStart(robot);
    dstar.cellsChanged(changed);
    d_upd.push_back(static_cast<double>(dstar.stats().updates));
    auto tc = std::chrono::steady_clock::now();
    const bool ok = dstar.plan();
    auto t1 = std::chrono::steady_clock::now();
    const double a_cost = astar.search(robot, goal);
    auto t2 = std::chrono::steady_clock::now();
    const double dc = dstar.costToGoal(robot);
    if (!((dc == kInf && a_cost == kInf) || std::abs(dc - a_cost) <= 1e-6 * std::max(1.0, a_cost))) ++mismatches;
    if (replans == 0) {
      d_first = ms(t0, t1);
      a_first = ms(t1, t2);
    } else {
      d_ms.push_back(ms(t0, t1));
      upd_ms.push_back(ms(t0, tc));
      a_ms.push_back(ms(t1, t2));
    }
    d_exp += dstar.stats().expansions;
    d_e.push_back(static_cast<double>(dstar.stats().expansions));
    d_raised.push_back(static_cast<double>(dstar.stats().raised));
    d_rekeyed.push_back(static_cast<double>(dstar.stats().rekeyed));
    a_e.push_back(static_cast<double>(astar.expansions()));
    a_exp += astar.expansions();
    ++replans;
    if (!ok) {
      std::printf("goal unreachable (seed %u, density %.2f): try another seed\n", seed, density);
      return 1;
    }
    dstar.path(&path);
    if (path.size() <= 1) break;
    // Along the path until step_m is driven (whole cells: 0.2 m straight, 0.28 m diagonal).
    std::size_t k = 0;
    for (double s = 0.0; k + 1 < path.size() && s < step_m - 1e-9; ++k) {
      const double ds = res * std::hypot(known.cellX(path[k + 1]) - known.cellX(path[k]), known.cellY(path[k + 1]) - known.cellY(path[k]));
      s += ds;
      driven += ds;
    }
    robot = path[k];
    arrived = robot == goal;
  }
  const double cells = static_cast<double>(known.size());
  std::printf("grid %d x %d cells of %.1f m, obstacle density %.2f (seed %u), sensing radius %.0f m, replan every %.1f m\n", n, n,
              res, density, seed, sense, step_m);
  std::printf("robot drove %.1f m (straight line 150 m) in %d replans; %zu cell updates; cost mismatches D* vs A*: %d\n\n", driven,
              replans, changed_total, mismatches);
  std::printf("median expansions per replan: D* Lite %.0f, A* %.0f (ratio %.1f)\n", percentile(d_e, 0.5), percentile(a_e, 0.5),
              percentile(a_e, 0.5) / std::max(1.0, percentile(d_e, 0.5)));
  {  // cost of one expansion over all replans after the first: time / expansions
    double d_sum = 0, u_sum = 0, a_sum = 0, de = 0, ae = 0;
    for (std::size_t i = 0; i < d_ms.size(); ++i) {
      d_sum += d_ms[i];
      u_sum += upd_ms[i];
      a_sum += a_ms[i];
      de += d_e[i + 1];
      ae += a_e[i + 1];
    }
    std::printf("ns per expansion (replans after the first): D* Lite %.0f (%.0f without cellsChanged), A* %.0f\n", 1e6 * d_sum / de,
                1e6 * (d_sum - u_sum) / de, 1e6 * a_sum / ae);
  }
  std::printf("D* Lite median per replan: cellsChanged %.3f ms, %.0f cells re-evaluated; of the expansions %.0f raised, %.0f re-keyed; queue %zu at the end\n",
              percentile(upd_ms, 0.5), percentile(d_upd, 0.5), percentile(d_raised, 0.5), percentile(d_rekeyed, 0.5), dstar.queueSize());
  std::printf("| planner | first plan (ms) | median replan (ms) | p99 replan (ms) | total expansions | bytes / cell |\n");
  std::printf("|---|---|---|---|---|---|\n");
  std::printf("| D* Lite | %.1f | %.3f | %.3f | %llu | %.1f |\n", d_first, percentile(d_ms, 0.5), percentile(d_ms, 0.99),
              static_cast<unsigned long long>(d_exp), (dstar.bytes() + known.size()) / cells);
  std::printf("| A* (from scratch) | %.1f | %.3f | %.3f | %llu | %.1f |\n", a_first, percentile(a_ms, 0.5), percentile(a_ms, 0.99),
              static_cast<unsigned long long>(a_exp), (astar.bytes() + known.size()) / cells);
  std::printf("| ratio A* / D* Lite | %.2f | %.1f | %.1f | %.1f | |\n\n", a_first / d_first, percentile(a_ms, 0.5) / percentile(d_ms, 0.5),
              percentile(a_ms, 0.99) / percentile(d_ms, 0.99), static_cast<double>(a_exp) / static_cast<double>(d_exp));
  const bool pass = percentile(a_ms, 0.5) >= 10 * percentile(d_ms, 0.5) && d_first <= 300 &&
                    (dstar.bytes() + known.size()) / cells <= 100 && mismatches == 0;
  std::printf("targets (D* Lite >= 10x faster in median, first plan <= 300 ms, <= 100 bytes/cell, costs equal): %s\n",
              pass ? "met" : "NOT met");
  return 0;
}
