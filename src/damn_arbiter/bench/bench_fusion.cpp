// Fusion time of one arbitration cycle (ArbiterCore::arbitrate: freshness, weighted sum,
// smoothing, peak, parabola) for {2, 10, 50} behaviors x {41, 201, 1001} options, and on a
// coupled arbiter's turn x speed grid (81 x 61) for {2, 10} behaviors voting on the grid.
// Baseline in the same run: the bare weighted sum, the least work any arbiter must do.
#include <benchmark/benchmark.h>

#include <cmath>

#include "damn_arbiter/arbiter_core.h"

using namespace damn_arbiter;

namespace {
ArbiterCore makeCore(int behaviors, int options) {
  ArbiterParams p = ArbiterParams::defaultsFor("turn");
  p.count = options;
  for (int b = 0; b < behaviors; ++b) p.behaviors.push_back({"b" + std::to_string(b), 1.0 + b, b == 0, false});
  ArbiterCore core(p);
  for (int b = 0; b < behaviors; ++b) {
    Ballot ballot;
    ballot.behavior = "b" + std::to_string(b);
    ballot.min = -0.2;
    ballot.max = 0.2;
    for (int i = 0; i < options; ++i) {
      const double d = -0.2 + 0.4 * i / (options - 1) - 0.003 * b;
      ballot.votes.push_back(static_cast<float>(2 * std::exp(-d * d / 0.005) - 1));
    }
    core.submit(ballot, 0.0);
  }
  return core;
}

void BM_Arbitrate(benchmark::State& state) {
  ArbiterCore core = makeCore(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  for (auto _ : state) benchmark::DoNotOptimize(core.arbitrate(0.5).command);
  state.counters["behaviors"] = static_cast<double>(state.range(0));
  state.counters["options"] = static_cast<double>(state.range(1));
}

// The coupled grid: turn 81 x speed 61 (sigma 0.01 1/m and 0.1 m/s, the demo's), every
// behavior a VoteGrid with a peak somewhere else.
void BM_ArbitrateCoupled(benchmark::State& state) {
  const int behaviors = static_cast<int>(state.range(0));
  ArbiterParams p;
  p.space = "drive";
  p.axes = {ArbiterParams::axisDefaults("turn"), ArbiterParams::axisDefaults("speed")};
  for (int b = 0; b < behaviors; ++b) p.behaviors.push_back({"b" + std::to_string(b), 1.0 + b, b == 0, false});
  ArbiterCore core(p);
  for (int b = 0; b < behaviors; ++b) {
    Ballot ballot;
    ballot.behavior = "b" + std::to_string(b);
    ballot.axis_names = {"turn", "speed"};
    ballot.axes = {Axis{-0.2, 0.2, 81}, Axis{-1.0, 5.0, 61}};
    for (int i = 0; i < 81; ++i)
      for (int j = 0; j < 61; ++j) {
        const double dk = -0.2 + 0.005 * i - 0.003 * b, dv = -1.0 + 0.1 * j - 2.0 - 0.1 * b;
        ballot.votes.push_back(static_cast<float>(2 * std::exp(-dk * dk / 0.005 - dv * dv / 2.0) - 1));
      }
    core.submit(ballot, 0.0);
  }
  for (auto _ : state) benchmark::DoNotOptimize(core.arbitrate(0.5).command);
  state.counters["behaviors"] = static_cast<double>(behaviors);
  state.counters["options"] = 81 * 61;
}

void BM_WeightedSumOnly(benchmark::State& state) {
  const int behaviors = static_cast<int>(state.range(0)), options = static_cast<int>(state.range(1));
  std::vector<std::vector<float>> votes(behaviors, std::vector<float>(options, 0.5f));
  std::vector<double> sum(options);
  for (auto _ : state) {
    std::fill(sum.begin(), sum.end(), 0.0);
    for (int b = 0; b < behaviors; ++b)
      for (int i = 0; i < options; ++i) sum[i] += (1.0 + b) * votes[b][i];
    benchmark::DoNotOptimize(sum.data());
  }
}

void grid(benchmark::internal::Benchmark* b) {
  for (int behaviors : {2, 10, 50})
    for (int options : {41, 201, 1001}) b->Args({behaviors, options});
}
}  // namespace

BENCHMARK(BM_Arbitrate)->Apply(grid);
BENCHMARK(BM_ArbitrateCoupled)->Arg(2)->Arg(10);
BENCHMARK(BM_WeightedSumOnly)->Args({2, 81 * 61})->Args({10, 81 * 61});  // the coupled grid's baseline
BENCHMARK(BM_WeightedSumOnly)->Apply(grid);
BENCHMARK_MAIN();
