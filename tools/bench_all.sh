#!/usr/bin/env bash
# Runs every benchmark of docs/PERFORMANCE.md, one after the other (so that they do not compete
# for the two cores), and prints their tables. Builds what it needs in ./build (Release).
# Usage: bash tools/bench_all.sh [--span TU] [--quick]
#   --span TU  simulated time of `bench propagate` with the odeint peer (default 1e5, the paper's
#              full run; the peer then takes minutes per tolerance). Our own runs are also timed
#              over the full 1e5 tu when a shorter span is given.
#   --quick    short spans everywhere (a smoke test of the suite, not for the tables).
set -euo pipefail
cd "$(dirname "$0")/.."

span=1e5
quick=0
while [ $# -gt 0 ]; do
  case "$1" in
    --span) span="$2"; shift 2 ;;
    --quick) quick=1; shift ;;
    *) echo "usage: bash tools/bench_all.sh [--span TU] [--quick]" >&2; exit 2 ;;
  esac
done

[ -f build/CMakeCache.txt ] || cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build --target formflight bench_gravity bench_forces odeint_peer -j2 >/dev/null

ff=./build/formflight
echo "== machine: $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg), $(date -u +%FT%TZ)"
if [ "$quick" = 1 ]; then
  ./build/bench/bench_gravity --benchmark_min_time=0.05
  ./build/bench/bench_forces --benchmark_min_time=0.05
  $ff bench propagate --span 300 --peer --peers bs:1e-12 rkf78:1e-12
  $ff bench scaling --span 20
  $ff bench memory --span 200 --render-duration 5
  $ff bench startup --repeat 3
  $ff bench render --frames 30 --peer
  exit 0
fi
echo "== gravity: ours vs GeographicLib (Google Benchmark)"
./build/bench/bench_gravity --benchmark_min_time=0.5
echo "== propagation, span $span tu, with the odeint peer"
$ff bench propagate --span "$span" --peer \
  --peers bs:1e-9 bs:1e-10 bs:1e-11 bs:1e-12 bs:1e-13 rkf78:1e-9 rkf78:1e-10 rkf78:1e-11 rkf78:1e-12 rkf78:1e-13
if [ "$span" != 1e5 ]; then
  echo "== propagation, the full 1e5 tu, formflight only"
  $ff bench propagate --span 1e5
fi
echo "== scaling"
$ff bench scaling
echo "== force models per evaluation (Google Benchmark)"
./build/bench/bench_forces --benchmark_min_time=0.5
echo "== memory"
$ff bench memory
echo "== start-up"
$ff bench startup
echo "== rendering and encoding"
$ff bench render --peer
