#!/usr/bin/env bash
# The cost of the trajectory files: a scenario run alternately without and with
# --oem FILE --czml FILE, RUNS pairs (default 7), each timed by /usr/bin/time; prints the median
# wall and CPU seconds of each and the median of the pairwise ratios (docs/PERFORMANCE.md,
# "Trajectory files"). Usage: tools/bench_trajectory_files.sh FORMFLIGHT SCENARIO [RUNS]
set -euo pipefail
formflight=${1:?usage: $0 FORMFLIGHT SCENARIO [RUNS]}
scenario=${2:?usage: $0 FORMFLIGHT SCENARIO [RUNS]}
runs=${3:-7}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
timed() {  # prints "wall cpu"
  /usr/bin/time -f "%e %U %S" -o "$work/time" "$@" >/dev/null 2>&1
  awk '{printf "%s %.3f\n", $1, $2 + $3}' "$work/time"
}
for ((n = 0; n <= runs; ++n)); do  # pair 0 warms the caches and is not counted
  alone=$(timed "$formflight" run "$scenario" --out "$work/alone" --quiet --force)
  files=$(timed "$formflight" run "$scenario" --out "$work/files" --quiet --force \
    --oem "$work/run.oem" --czml "$work/run.czml")
  ((n > 0)) && echo "$alone $files"
done | python3 -c '
import statistics, sys
rows = [list(map(float, line.split())) for line in sys.stdin]
median = lambda k: statistics.median(r[k] for r in rows)
ratio = lambda a, b: statistics.median(r[a] / r[b] for r in rows)
print(f"pairs {len(rows)}")
print(f"run alone        wall {median(0):.3f} s  cpu {median(1):.3f} s")
print(f"run + OEM + CZML wall {median(2):.3f} s  cpu {median(3):.3f} s")
print(f"cost of the files: wall {100 * (ratio(2, 0) - 1):.0f} %  cpu {100 * (ratio(3, 1) - 1):.0f} %")
'
