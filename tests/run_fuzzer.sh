#!/usr/bin/env bash
# Runs one libFuzzer target for a fixed number of inputs from seed files, with
# a fixed fuzzer seed so a failure reproduces ("reproduce with -seed=1").
set -uo pipefail
bin=$1; runs=$2; shift 2
[ -x "$bin" ] || { echo "FAIL: fuzzer $bin not built (make test builds it with clang)"; exit 1; }
corpus=$(mktemp -d)
trap 'rm -rf "$corpus"' EXIT
seeds=$(IFS=,; echo "$*")
"$bin" -runs="$runs" -seed=1 -max_len=65536 -timeout=10 -rss_limit_mb=4096 -print_final_stats=1 \
  -seed_inputs="$seeds" "$corpus" 2>&1 | tail -n 15
rc=${PIPESTATUS[0]}
[ $rc -eq 0 ] && echo "1 passed, 0 failed" || echo "FAIL: $bin found a crash (reproduce: $bin -runs=$runs -seed=1)"
exit $rc
