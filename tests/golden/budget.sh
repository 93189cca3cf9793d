#!/usr/bin/env bash
# Golden logs are budgeted (every user's clone holds their history): each at
# most 2.5 MB, golden/ at most 40 MiB of logs in all; every log is listed in the
# manifest and every manifest entry has its log.
set -uo pipefail
cd "$1"
fail=0; n=0; total=0
for f in golden/*.mcap; do
  n=$((n + 1))
  size=$(stat -c %s "$f")
  total=$((total + size))
  if [ "$size" -gt 2500000 ]; then echo "FAIL $f: $size bytes > 2.5 MB"; fail=1; fi
  grep -q "log: $(basename "$f")\$" golden/MANIFEST.yaml || { echo "FAIL $f: not in golden/MANIFEST.yaml"; fail=1; }
done
for log in $(sed -n 's/^ *log: //p' golden/MANIFEST.yaml); do
  [ -f "golden/$log" ] || { echo "FAIL golden/$log: in the manifest, not on disk"; fail=1; }
done
if [ "$total" -gt $((40 * 1024 * 1024)) ]; then echo "FAIL golden/: $total bytes of logs > 40 MiB"; fail=1; fi
echo "golden/: $n logs, $total bytes (budget 41943040), largest $(ls -S golden/*.mcap | head -1)"
[ $fail -eq 0 ] && echo "1 passed, 0 failed" || echo "0 passed, 1 failed"
exit $fail
