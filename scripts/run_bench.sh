#!/usr/bin/env bash
# `make bench`: runs every package's benchmark script (src/*/bench/run.sh) in turn.
# Each prints its own table; numbers depend on the machine, so each also prints `nproc`/CPU.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
export PATH=/usr/bin:/bin:/usr/sbin:/sbin:$PATH
set +u; source devel/setup.bash; set -u
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2- | sed 's/^ //')"
catkin_make -DPYTHON_EXECUTABLE=/usr/bin/python3 -DCATKIN_WHITELIST_PACKAGES= -DCATKIN_BLACKLIST_PACKAGES= "${1:--j2}" tests >/dev/null
for b in src/*/bench/run.sh; do
  [ -x "$b" ] || continue
  echo "=== $b"
  "$b"
done
