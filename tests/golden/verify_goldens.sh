#!/usr/bin/env bash
# Every golden log in golden/MANIFEST.yaml: re-run its scenario with its seed
# (and the golden's duration) and require the same log hash as the manifest —
# bit for bit, whichever compiler built this terrace (the goldens are made by
# the gcc Release build; the clang sanitizer build runs this test too) — then
# verify the new log against the golden, which names the first divergent tick,
# channel and field when they differ. Also checks the manifest's hash against
# the golden file itself.
set -uo pipefail
. "$(dirname "$0")/lib.sh"
fail=0; n=0; passed=0
while IFS='|' read -r scenario log seed hash duration; do
  n=$((n + 1))
  out="$tmp/$(basename "$log")"
  dur=(); [ -n "$duration" ] && dur=(--duration "$duration")
  reproduce="terrace run $scenario --seed $seed ${dur[*]} --record x.mcap && terrace verify x.mcap --golden golden/$log"
  if ! "$terrace" run "$scenario" --seed "$seed" "${dur[@]}" --record "$out" --quiet; then
    echo "FAIL $scenario: run failed (reproduce: $reproduce)"; fail=1; continue
  fi
  got=$(log_hash "golden/$log")
  if [ "$got" != "$hash" ]; then
    echo "FAIL golden/$log: file hash $got != manifest hash $hash"; fail=1
  fi
  mine=$(log_hash "$out")
  if [ "$mine" != "$hash" ]; then
    echo "FAIL $scenario (seed $seed): log hash $mine != golden hash $hash — this build is not bit-identical to the golden's"
    "$terrace" verify "$out" --golden "golden/$log" --mode exact | sed 's/^/     /'
    echo "     reproduce: $reproduce"; fail=1; continue
  fi
  if "$terrace" verify "$out" --golden "golden/$log" >/dev/null; then
    echo "ok   $scenario (seed $seed${duration:+, ${duration} s}) reproduces golden/$log bit for bit (hash $hash)"
    passed=$((passed + 1))
  else
    echo "FAIL $scenario: verify rejects a log with the golden's hash (reproduce: $reproduce)"; fail=1
  fi
done < <(manifest_entries)
[ "$n" -ge 3 ] || { echo "FAIL: manifest lists $n goldens, expected at least 3"; fail=1; }
echo "$passed passed, $((n - passed)) failed"
exit $fail
