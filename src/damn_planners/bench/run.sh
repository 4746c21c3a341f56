#!/usr/bin/env bash
# damn_planners benchmark (run by `make bench`): D* Lite vs from-scratch A* on the identical
# update sequence, 1000 x 1000 grid of 0.2 m cells, 150 m drive, 20 m sensing radius; then
# a 4 km drive on a 2^15 x 2^15 tiled map (memory: bytes per explored cell, peak RSS).
# Binary: built with the `tests` target. BENCH_BIN overrides its directory (e.g. devel_plan).
set -euo pipefail
bin="${BENCH_BIN:-$(dirname "$(catkin_find --first-only --libexec damn_planners bench_replan)")}"
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2- | sed 's/^ //')"
# D* Lite as used, then searching every replan (what the search alone costs).
for every in 0 1; do
  for step in 0.3 1.0; do
    for seed in 1 2 3; do
      echo "--- $bin/bench_replan --seed $seed --step $step --search-every-replan $every"
      "$bin/bench_replan" --seed "$seed" --step "$step" --search-every-replan "$every"
    done
  done
done
for seed in 1 2; do
  echo "--- $bin/bench_long_drive --seed $seed"
  "$bin/bench_long_drive" --seed "$seed"
done
