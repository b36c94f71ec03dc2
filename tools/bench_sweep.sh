#!/usr/bin/env bash
# The campaign benchmarks of docs/PERFORMANCE.md ("Campaigns"): overhead per run, --jobs 2
# against --jobs 1 on 100 short runs, Slurm runs per minute at chunk sizes 1, 10 and 50 (with
# the single-node test cluster of tools/slurm_test_cluster.sh; needs root), and plan building
# for 1e5 runs. Prints one line per measurement.
# Usage: bash tools/bench_sweep.sh [--no-slurm | --slurm-only]
set -euo pipefail
cd "$(dirname "$0")/.."
slurm=1
local_runs=1
[ "${1:-}" = --no-slurm ] && slurm=0
[ "${1:-}" = --slurm-only ] && local_runs=0
ff=$(pwd)/build/formflight
work=$(mktemp -d)
trap 'bash tools/slurm_test_cluster.sh stop "$work/cluster" >/dev/null 2>&1 || true; rm -rf "$work"' EXIT
base=$(pwd)/assets/scenarios/tandem.toml
echo "== machine: $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg)"

sweep() {  # sweep NAME RUNS DURATION_TU CHUNK
  cat > "$work/$1.toml" <<TOML
base = "$base"
samples = $2
chunk_size = $4
max_runs = 1000000
[[axis]]
key = "thrust.direction_noise"
uniform = [0.0, 0.1]
[[axis]]
key = "run.duration_tu"
values = [$3]
[[axis]]
key = "run.sample_tu"
values = [0.5]
TOML
}
seconds() { local t0 t1; t0=$(date +%s.%N); "$@" >/dev/null 2>&1 || true; t1=$(date +%s.%N); echo "$t1 - $t0" | bc -l; }
run_seconds() {  # the sum of the runs' own wall_seconds
  cat "$1"/runs/*/summary.json | sed -n 's/.*"wall_seconds": \(.*\),*/\1/p' | tr -d ',' | paste -sd+ | bc -l
}

if [ "$local_runs" = 1 ]; then
# Overhead: the marginal cost of a run, from campaigns of 100 and 200 runs of 1 tu (2 samples):
# the difference of their wall times minus the difference of the runs' own times, per extra run
# (the fixed costs, start-up and collect with its maps, cancel).
sweep tiny100 100 1.0 10
sweep tiny200 200 1.0 10
w100=$(seconds "$ff" sweep "$work/tiny100.toml" --out "$work/tiny100" --jobs 1 --quiet)
w200=$(seconds "$ff" sweep "$work/tiny200.toml" --out "$work/tiny200" --jobs 1 --quiet)
r100=$(run_seconds "$work/tiny100")
r200=$(run_seconds "$work/tiny200")
printf 'overhead: 100 / 200 runs of 1 tu, --jobs 1: wall %.2f / %.2f s, runs %.3f / %.3f s, %.1f ms per run\n' \
  "$w100" "$w200" "$r100" "$r200" "$(echo "(($w200 - $w100) - ($r200 - $r100)) * 10" | bc -l)"
wc1=$(seconds "$ff" sweep collect "$work/tiny100" --quiet)
printf 'collect: 100 runs %.2f s (results.csv, 6 maps as PNG and SVG, reports)\n' "$wc1"

# Scaling: 100 runs of 100 tu, --jobs 1 and --jobs 2.
sweep short 100 100.0 10
w1=$(seconds "$ff" sweep "$work/short.toml" --out "$work/j1" --jobs 1 --quiet)
w2=$(seconds "$ff" sweep "$work/short.toml" --out "$work/j2" --jobs 2 --quiet)
cmp -s "$work/j1/results.csv" "$work/j2/results.csv" && same=identical || same=DIFFERENT
printf 'jobs: 100 runs of 100 tu: --jobs 1 %.2f s, --jobs 2 %.2f s, ratio %.2f (results.csv %s)\n' \
  "$w1" "$w2" "$(echo "$w2 / $w1" | bc -l)" "$same"

# Plan for 1e5 runs: plan building and checking, plan.json and manifest header (the slurm
# engine without a cluster stops at sbatch, after the plan is written).
sweep big 100000 1.0 1000
wp=$(seconds env SLURM_CONF=/nonexistent "$ff" sweep "$work/big.toml" --out "$work/big" --engine slurm --no-wait --quiet)
printf 'plan: 1e5 runs: %.1f s to build, check and write; plan.json %s bytes\n' "$wp" "$(stat -c %s "$work/big/plan.json")"

fi

if [ "$slurm" = 1 ]; then
  chmod 0755 "$work"  # munged must reach the cluster's folders
  mkdir -p "$work/cluster"
  bash tools/slurm_test_cluster.sh start "$work/cluster" >/dev/null
  export SLURM_CONF="$work/cluster/slurm.conf"
  for chunk in 1 10 50; do
    sweep "s$chunk" 100 1.0 "$chunk"
    w=$(seconds "$ff" sweep "$work/s$chunk.toml" --out "$work/s$chunk" --engine slurm --quiet)
    cmp -s "$work/s$chunk/results.csv" "$work/s1/results.csv" && same=identical || same=DIFFERENT
    printf 'slurm: 100 runs of 1 tu, chunk %d: %.1f s, %.0f runs per minute (results.csv %s to chunk 1)\n' \
      "$chunk" "$w" "$(echo "6000 / $w" | bc -l)" "$same"
  done
fi
