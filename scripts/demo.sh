#!/usr/bin/env bash
# `make demo`: run the default scenario with recording, verify the log against
# its golden log, print the log's path and the verdict.
set -uo pipefail
build=${1:-build/release}
scenario=${2:-scenarios/stand.yaml}
name=$(basename "$scenario" .yaml)
mkdir -p out
log="out/$name.mcap"
"$build/terrace" run "$scenario" --record "$log" --summary-json "out/$name.summary.json" || exit $?
echo "log: $log"
echo "summary: out/$name.summary.json"
"$build/terrace" verify "$log" --golden "golden/$name.mcap"
rc=$?
if [ $rc -eq 0 ]; then echo "verdict: PASS"; else echo "verdict: FAIL (exit $rc)"; fi
exit $rc
