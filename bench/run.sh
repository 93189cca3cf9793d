#!/usr/bin/env bash
# Benchmarks (not part of the test suite): real-time factor of the standard
# scenarios with recording on, and per-task compute time, as medians over
# several runs on this machine. Usage: bench/run.sh [BUILD_DIR] [RUNS]
set -euo pipefail
build=${1:-build/release}
runs=${2:-5}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
echo "machine: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), $(nproc) cores; runs per scenario: $runs"
scenarios=${SCENARIOS:-"scenarios/stand.yaml scenarios/stand_slope15.yaml scenarios/drop_settle.yaml scenarios/trot_flat.yaml scenarios/perceive_step.yaml"}
for scenario in $scenarios; do
  name=$(basename "$scenario" .yaml)
  for i in $(seq "$runs"); do
    "$build/terrace" run "$scenario" --record "$tmp/$name.mcap" --summary-json "$tmp/$name.$i.json" --quiet
  done
  python3 - "$tmp" "$name" "$runs" "$(stat -c %s "$tmp/$name.mcap")" <<'PY'
import json, statistics, sys
tmp, name, runs, size = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4])
s = [json.load(open(f"{tmp}/{name}.{i}.json")) for i in range(1, runs + 1)]
rtf = statistics.median(x["realtime_factor"] for x in s)
print(f"\n{name}: sim {s[0]['sim_time_s']:.1f} s, real-time factor (recording, zstd-3) median {rtf:.1f}x "
      f"[min {min(x['realtime_factor'] for x in s):.1f}, max {max(x['realtime_factor'] for x in s):.1f}], "
      f"log {size / 1e6:.2f} MB, {s[0]['message_count']} messages")
for key in ("mean_forward_velocity", "velocity_rms_error", "base_height_rms_error", "mpc_nonconverged_count"):
    if key in s[0] and s[0].get("mpc_nonconverged_count") is not None and "mpc" in s[0]["timing"]:
        print(f"  {key}: {statistics.median(x[key] for x in s):.4f}")
print(f"  {'task':<14}{'runs':>8}{'median ms':>12}{'p99 ms':>10}{'total ms':>10}")
for task in s[0]["timing"]:
    med = statistics.median(x["timing"][task]["median_ms"] for x in s)
    p99 = statistics.median(x["timing"][task]["p99_ms"] for x in s)
    tot = statistics.median(x["timing"][task]["total_ms"] for x in s)
    print(f"  {task:<14}{s[0]['timing'][task]['count']:>8}{med:>12.4f}{p99:>10.4f}{tot:>10.1f}")
PY
done

# The perceptive closed loop at each --concurrency level (the same log at each,
# checked here by hash), the levels interleaved so a drift of the machine's
# speed hits them alike.
echo
echo "== courses/flat (perceptive, 20 s) at each --concurrency level, $runs runs each"
for i in $(seq "$runs"); do
  for level in all loops none; do
    "$build/terrace" run scenarios/courses/flat.yaml --concurrency "$level" --record "$tmp/flat.mcap" \
      --summary-json "$tmp/flat.$level.$i.json" --quiet
  done
done
python3 - "$tmp" "$runs" <<'PY'
import json, statistics, sys
tmp, runs = sys.argv[1], int(sys.argv[2])
hashes = set()
print(f"  {'level':<8}{'RTF':>7}{'mpc ms':>9}{'mpc p99':>9}{'mpc_wait':>10}{'perception':>12}{'cameras':>9}")
for level in ("all", "loops", "none"):
    s = [json.load(open(f"{tmp}/flat.{level}.{i}.json")) for i in range(1, runs + 1)]
    hashes.update(x["log_hash"] for x in s)
    med = lambda f: statistics.median(f(x) for x in s)
    t = lambda task, k="median_ms": (lambda x: x["timing"].get(task, {}).get(k, 0.0))
    print(f"  {level:<8}{med(lambda x: x['realtime_factor']):>7.2f}{med(t('mpc')):>9.3f}{med(t('mpc', 'p99_ms')):>9.3f}"
          f"{med(t('mpc_wait')):>10.3f}{med(t('perception')):>12.3f}{med(t('cameras')):>9.3f}")
print("  log hash identical at every level:", "yes" if len(hashes) == 1 else f"NO ({len(hashes)} hashes)")
PY

echo
"$build/bench_mcap_writer"
for b in engine/dynamics/bench_dynamics engine/qp/bench_qp engine/wbc/bench_wbc engine/estimation/bench_estimation engine/camera/bench_camera engine/perception/bench_perception; do
  [ -x "$build/$b" ] && { echo; echo "== $b"; "$build/$b"; }
done
