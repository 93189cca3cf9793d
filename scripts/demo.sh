#!/usr/bin/env bash
# `make demo`: run the default scenario (a perceptive trot that loses its
# cameras) with recording, verify the log against its golden log, check its
# requirements and write the report; print each file's path and the verdict.
set -uo pipefail
build=${1:-build/release}
scenario=${2:-scenarios/faults/camera_dropout.yaml}
# The golden is named after the scenario's `name:`.
name=$(sed -n 's/^name:[[:space:]]*\([^[:space:]#]*\).*/\1/p' "$scenario" | head -1)
[ -n "$name" ] || name=$(basename "$scenario" .yaml)
mkdir -p out
log="out/$name.mcap"
"$build/terrace" run "$scenario" --record "$log" --summary-json "out/$name.summary.json" || exit $?
echo "log: $log"
echo "summary: out/$name.summary.json"
rc=0
if [ -f "golden/$name.mcap" ]; then
  "$build/terrace" verify "$log" --golden "golden/$name.mcap" || rc=$?
else
  echo "verify: no golden/$name.mcap for this scenario"
fi
"$build/terrace" check "$log" --requirements scenarios/requirements.yaml >"out/$name.check.txt" || rc=1
tail -1 "out/$name.check.txt"
"$build/terrace" report "$log" --requirements scenarios/requirements.yaml -o "out/$name.html" || rc=$?
echo "open the report: $(pwd)/out/$name.html"
if [ $rc -eq 0 ]; then echo "verdict: PASS"; else echo "verdict: FAIL (exit $rc)"; fi
exit $rc
