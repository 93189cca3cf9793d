#!/usr/bin/env bash
# Every golden log in golden/MANIFEST.yaml, as the bit-exact regression
# campaign `terrace campaign --goldens`: each golden's scenario re-run with its
# seed (and the golden's duration) in its own process, then verified against
# the golden (verify names the first divergent tick, channel and field). Here
# each case must pass and give the manifest's log hash — bit for bit, whichever
# compiler built this terrace (the goldens are made by the gcc Release build;
# the clang sanitizer build runs this test too). Also checks the manifest's
# hash against the golden file itself.
set -uo pipefail
. "$(dirname "$0")/lib.sh"
fail=0; n=0; passed=0
"$terrace" campaign --goldens -o "$tmp/campaign" -j "${TERRACE_TEST_JOBS:-2}" --keep-logs all >"$tmp/campaign.out" 2>&1
rc=$?
if [ "$rc" -gt 1 ]; then
  echo "FAIL: terrace campaign --goldens exited $rc:"; sed 's/^/     /' "$tmp/campaign.out"; exit 1
fi
while IFS='|' read -r scenario log seed hash duration; do
  n=$((n + 1))
  id="golden.${log%.mcap}"
  got=$(log_hash "golden/$log")
  if [ "$got" != "$hash" ]; then
    echo "FAIL golden/$log: file hash $got != manifest hash $hash"; fail=1
  fi
  line=$(python3 - "$tmp/campaign/results.jsonl" "$id" <<'PY'
import json, sys
for l in open(sys.argv[1]):
    r = json.loads(l)
    if r["id"] == sys.argv[2]:
        print("%s|%s|%s|%s" % (r["status"], r.get("log_hash") or "none", r.get("verify", r.get("error", "")) + ((" — stderr: " + r["stderr_tail"][-600:].replace("\n", " / ")) if r.get("stderr_tail") else ""), r["reproduce"]))
PY
)
  IFS='|' read -r status mine verify reproduce <<<"$line"
  if [ -z "$line" ]; then
    echo "FAIL $scenario: no result for case $id in the golden campaign"; fail=1; continue
  fi
  if [ "$mine" != "$hash" ]; then
    echo "FAIL $scenario (seed $seed): log hash $mine != golden hash $hash — this build is not bit-identical to the golden's ($status${verify:+: $verify})"
    [ -f "$tmp/campaign/logs/$id.mcap" ] && "$terrace" verify "$tmp/campaign/logs/$id.mcap" --golden "golden/$log" --mode exact | sed 's/^/     /'
    echo "     reproduce: $reproduce"; fail=1; continue
  fi
  if [ "$status" = passed ]; then
    echo "ok   $scenario (seed $seed${duration:+, ${duration} s}) reproduces golden/$log bit for bit (hash $hash): $verify"
    passed=$((passed + 1))
  else
    echo "FAIL $scenario: the golden campaign case is $status with the golden's hash: $verify (reproduce: $reproduce)"; fail=1
  fi
done < <(manifest_entries)
[ "$n" -ge 3 ] || { echo "FAIL: manifest lists $n goldens, expected at least 3"; fail=1; }
echo "$passed passed, $((n - passed)) failed"
exit $fail
