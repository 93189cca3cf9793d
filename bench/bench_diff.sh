#!/usr/bin/env bash
# Bench: locate the first divergence of two 60 s perceptive logs
# (the flat course; b has a 40 N push from 45 s) — `terrace diff --first`, by
# seeking through the hash checkpoints — and, for comparison, the full diff
# with its per-channel summary (which reads both logs whole). Medians of RUNS.
# Usage: bench/bench_diff.sh [BUILD_DIR] [RUNS]   (the logs are kept in BUILD_DIR/bench_diff/)
set -euo pipefail
build=${1:-build/release}
runs=${2:-7}
dir=$build/bench_diff
mkdir -p "$dir"
if [ ! -s "$dir/b.mcap" ]; then
  echo "recording two 60 s perceptive runs (once) ..."
  # 60 s of a 20 s course: past its goal's deadline the run fails its criteria (exit 1); the log is what counts.
  "$build/terrace" run scenarios/courses/flat.yaml --duration 60 --quiet --record "$dir/a.mcap" || [ $? -eq 1 ]
  "$build/terrace" run scenarios/courses/flat.yaml --duration 60 --quiet --record "$dir/b.mcap" \
    --fault '{type: push, start: 45, duration: 0.1, parameters: {force: [0, 40, 0]}}' || [ $? -eq 1 ]
fi
echo "logs: $(stat -c %s "$dir/a.mcap" | awk '{printf "%.1f MB", $1/1e6}') and $(stat -c %s "$dir/b.mcap" | awk '{printf "%.1f MB", $1/1e6}')"
"$build/terrace" diff "$dir/a.mcap" "$dir/b.mcap" --first || true
median() { sort -n | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
time_it() {
  for _ in $(seq "$runs"); do
    local t0 t1
    t0=$(date +%s%N)
    "$build/terrace" "$@" >/dev/null || true
    t1=$(date +%s%N)
    awk -v ns=$((t1 - t0)) 'BEGIN {printf "%.3f\n", ns / 1e9}'
  done | median
}
echo "locate the first divergence (diff --first, seeking): median $(time_it diff "$dir/a.mcap" "$dir/b.mcap" --first) s over $runs runs"
echo "full diff with the per-channel summary:              median $(time_it diff "$dir/a.mcap" "$dir/b.mcap") s over $runs runs"
