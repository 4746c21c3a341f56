// D* Lite over a long drive on a tiled map (issue 19): a 2^15 x 2^15 grid of 0.25 m cells
// (8.2 km square, 1 G cells; only the tiles written or searched exist), a robot driving
// --length m (default 4000) east from near the grid's centre through an unknown random
// obstacle field (as bench_replan: discs of radius 0.3 .. 1.5 m covering --density of a
// band 200 m wide along the drive, inflated by 1 m, a 1 m cost band), sensing every cell
// within 20 m and replanning after each --step m (default 1.0) of travel. The goal is
// outside everything sensed until the end. Prints the replan times, the tiles allocated,
// bytes per explored (allocated) cell and the process's peak resident memory (VmHWM).
// Usage: bench_long_drive [--seed N] [--length M] [--step M] [--density F]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "bench_stats.h"
#include "damn_planners/dstar_lite.h"

using namespace damn_planners;

using bench::ms;
using bench::percentile;

namespace {

// kB of a /proc/self/status field (VmRSS, VmHWM).
long statusKb(const char* field) {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind(field, 0) == 0) return std::atol(line.c_str() + std::strlen(field) + 1);
  return -1;
}

}  // namespace

int main(int argc, char** argv) {
  unsigned seed = 1;
  double length = 4000.0, step_m = 1.0, density = 0.10;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--seed"))
      seed = static_cast<unsigned>(std::atoi(argv[i + 1]));
    else if (!std::strcmp(argv[i], "--length"))
      length = std::atof(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--step"))
      step_m = std::atof(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--density"))
      density = std::atof(argv[i + 1]);
    else {
      std::fprintf(stderr, "usage: %s [--seed N] [--length M] [--step M] [--density F]\n", argv[0]);
      return 2;
    }
  }
  const int n = 1 << 15;
  const double res = 0.25, sense = 20.0, inflate = 1.0, band = 1.0, half_band = 100.0;
  if (!(step_m > 0) || !(length > 0) || length > n * res - 2 * (sense + half_band)) {
    std::fprintf(stderr, "--step must be > 0 m, --length in (0, %.0f] m\n", n * res - 2 * (sense + half_band));
    return 2;
  }
  const double sx = 0.5 * (n * res - length), sy = 0.5 * n * res, gx = sx + length, gy = sy;
  const long rss0 = statusKb("VmRSS:");
  // Ground truth, in a tiled grid too: obstacle cells only (unknown there = free).
  CostGrid truth(n, n);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> px(sx - sense, gx + sense), py(sy - half_band, sy + half_band), rad(0.3, 1.5);
  const double area = (length + 2 * sense) * 2 * half_band;
  for (double covered = 0.0; covered < density * area;) {
    const double cx = px(rng), cy = py(rng), r = rad(rng);
    if (std::hypot(cx - sx, cy - sy) < r + inflate + 3 || std::hypot(cx - gx, cy - gy) < r + inflate + 3) continue;
    covered += M_PI * r * r;
    const double outer = r + inflate + band;
    for (int y = static_cast<int>((cy - outer) / res); y <= static_cast<int>((cy + outer) / res); ++y)
      for (int x = static_cast<int>((cx - outer) / res); x <= static_cast<int>((cx + outer) / res); ++x) {
        const double d = std::hypot((x + 0.5) * res - cx, (y + 0.5) * res - cy) - r - inflate;
        if (d >= band) continue;
        const Cost c = d <= 0 ? kLethal : static_cast<Cost>(kMaxWeighted * (1.0 - d / band));
        const Cost old = truth.at(x, y);
        if (old == kUnknown || (old != kLethal && (c == kLethal || c > old))) truth.set(x, y, c);
      }
  }
  const long rss_truth = statusKb("VmRSS:");
  CostGrid known(n, n);  // unknown everywhere: optimistic
  DStarLite dstar(known);
  const int goal = known.index(static_cast<int>(gx / res), static_cast<int>(gy / res));
  int robot = known.index(static_cast<int>(sx / res), static_cast<int>(sy / res));
  dstar.reset(robot, goal);

  std::vector<double> times;
  double first = 0.0, driven = 0.0;
  int replans = 0;
  std::size_t changed_total = 0;
  const int sense_cells = static_cast<int>(sense / res);
  std::vector<int> changed, path;
  const auto t_start = std::chrono::steady_clock::now();
  for (bool arrived = false; !arrived && replans < 100000;) {
    changed.clear();
    const int rx = known.cellX(robot), ry = known.cellY(robot);
    for (int y = ry - sense_cells; y <= ry + sense_cells; ++y)
      for (int x = rx - sense_cells; x <= rx + sense_cells; ++x) {
        if ((x - rx) * (x - rx) + (y - ry) * (y - ry) > sense_cells * sense_cells) continue;
        const Cost t = truth.at(x, y) == kUnknown ? kFree : truth.at(x, y), k = known.at(x, y);
        if (k == t) continue;
        if (known.multiplier(k) != known.multiplier(t)) changed.push_back(known.index(x, y));
        known.set(x, y, t);
      }
    changed_total += changed.size();
    const auto t0 = std::chrono::steady_clock::now();
    dstar.moveStart(robot);
    dstar.cellsChanged(changed);
    const bool ok = dstar.plan();
    const auto t1 = std::chrono::steady_clock::now();
    if (replans == 0)
      first = ms(t0, t1);
    else
      times.push_back(ms(t0, t1));
    ++replans;
    if (!ok) {
      std::printf("goal unreachable (seed %u): try another seed\n", seed);
      return 1;
    }
    dstar.path(&path);
    if (path.size() <= 1) break;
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
  const double total_s = ms(t_start, std::chrono::steady_clock::now()) / 1000.0;
  const double explored = static_cast<double>(dstar.allocatedCells());
  const int t = known.tiles().tileSize();
  std::printf(
      "grid %d x %d cells of %.2f m (%.1f km square), tiles of %d x %d cells; obstacle density %.2f (seed %u) "
      "in a band of %.0f m; sensing radius %.0f m, replan every %.1f m\n",
      n, n, res, n * res / 1000.0, t, t, density, seed, 2 * half_band, sense, step_m);
  std::printf("robot drove %.1f m (straight line %.0f m) in %d replans (%.1f s in all); %zu cell updates\n", driven,
              length, replans, total_s, changed_total);
  std::printf("replan: first %.2f ms, median %.3f ms, p99 %.3f ms, max %.3f ms; total expansions %llu\n", first,
              percentile(times, 0.5), percentile(times, 0.99), percentile(times, 1.0),
              static_cast<unsigned long long>(dstar.totalExpansions()));
  std::printf("D* Lite: %d tiles (%.1f M cells, %.2f km^2) allocated, %.1f MB; the known grid: %d tiles, %.1f MB\n",
              dstar.allocatedTiles(), explored / 1e6, explored * res * res / 1e6, dstar.bytes() / 1e6,
              known.tiles().allocatedTiles(), known.bytes() / 1e6);
  std::printf("bytes per explored (allocated) cell: %.1f (planner %.1f + known grid %.1f)\n",
              (dstar.bytes() + known.bytes()) / explored, dstar.bytes() / explored, known.bytes() / explored);
  std::printf("resident memory: peak (VmHWM) %.1f MB; at start %.1f MB, with the ground truth (%.1f MB) %.1f MB\n",
              statusKb("VmHWM:") / 1024.0, rss0 / 1024.0, truth.bytes() / 1e6, rss_truth / 1024.0);
  return 0;
}
