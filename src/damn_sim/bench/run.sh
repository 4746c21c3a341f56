#!/usr/bin/env bash
# damn_sim benchmark (run by `make bench`): real-time factor of the simulator core in the
# slalom world as fast as the machine allows (real_time_factor 0), physics only (baseline)
# and with the default lidar (16 x 900 rays at 10 Hz) on 1 and 2 ray-casting threads, and
# the time per lidar sweep. Target: >= 20x real time with the default lidar.
set -euo pipefail
export PATH=/usr/bin:/bin:/usr/sbin:/sbin:$PATH
pkg=$(cd "$(dirname "$0")/.." && pwd)
seconds=${SIM_BENCH_SECONDS:-60}
bin=$(catkin_find --first-only --libexec damn_sim sim_bench 2>/dev/null || true)
if [ -z "$bin" ] || [ ! -x "$bin" ]; then
  bin=$(ls "$pkg"/../../devel*/lib/damn_sim/sim_bench 2>/dev/null | head -1 || true)
fi
if [ -z "$bin" ] || [ ! -x "$bin" ]; then
  echo "damn_sim bench: sim_bench not built" >&2
  exit 1
fi
echo "damn_sim: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2- | sed 's/^ //')"
echo "command: sim_bench worlds/slalom.yaml $seconds   (target: >= 20x real time with the default lidar)"
"$bin" "$pkg/worlds/slalom.yaml" "$seconds"
