#!/usr/bin/env bash
# Campaign benchmarks (issue 9): parallel efficiency with -j 2 and per-case
# overhead. Usage: bench/bench_campaign.sh [BUILD_DIR] [CAMPAIGN]
#   efficiency = (sum of case wall times / 2) / campaign wall time  (target >= 85 %)
#   overhead   = a case's process wall time - the run inside it     (target <= 50 ms)
set -euo pipefail
build=${1:-build/release}
campaign=${2:-scenarios/campaigns/standard.yaml}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
echo "machine: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), $(nproc) cores; campaign $campaign"
start=$(date +%s.%N)
"$build/terrace" campaign "$campaign" -o "$tmp/c" -j 2 --keep-logs none >"$tmp/out.txt" || true
end=$(date +%s.%N)
python3 - "$tmp/c/results.jsonl" "$start" "$end" <<'PY'
import json, statistics, sys
rs = [json.loads(l) for l in open(sys.argv[1])]
wall = float(sys.argv[3]) - float(sys.argv[2])
cases = sum(r["wall_time_s"] for r in rs)
over = [1e3 * (r["wall_time_s"] - r["run_wall_time_s"]) for r in rs if "run_wall_time_s" in r]
print(f"{len(rs)} cases, campaign wall {wall:.1f} s, sum of case wall times {cases:.1f} s")
print(f"parallel efficiency with -j 2: {cases / 2 / wall * 100:.1f} % (wall = {wall / (cases / 2):.3f} x the ideal)")
print(f"per-case overhead: median {statistics.median(over):.1f} ms, max {max(over):.1f} ms")
PY
