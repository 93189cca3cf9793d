#!/usr/bin/env bash
# Every golden log in golden/MANIFEST.yaml: re-run its scenario with its seed
# and verify the new log against the golden (bit for bit on the same build
# fingerprint, within the manifest's tolerances otherwise). Also checks the
# manifest's hash against the golden file itself.
set -uo pipefail
terrace=$1
src=$2
cd "$src"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0; n=0
while IFS='|' read -r scenario log seed hash; do
  n=$((n + 1))
  out="$tmp/$(basename "$log")"
  if ! "$terrace" run "$scenario" --seed "$seed" --record "$out" --quiet; then
    echo "FAIL $scenario: run failed (reproduce: terrace run $scenario --seed $seed)"; fail=1; continue
  fi
  got=$("$terrace" info "golden/$log" --json | sed -n 's/.*"hash":"\([0-9a-f]*\)".*/\1/p')
  if [ "$got" != "$hash" ]; then
    echo "FAIL golden/$log: file hash $got != manifest hash $hash"; fail=1
  fi
  if "$terrace" verify "$out" --golden "golden/$log"; then
    echo "ok   $scenario (seed $seed) matches golden/$log"
  else
    echo "FAIL $scenario: differs from golden/$log (reproduce: terrace run $scenario --seed $seed --record x.mcap && terrace verify x.mcap --golden golden/$log)"; fail=1
  fi
done < <(python3 - <<'PY'
import re
text = open("golden/MANIFEST.yaml").read()
for block in text.split("\n  - ")[1:]:
    get = lambda k: re.search(r"^\s*%s: \"?([^\"\n]*)\"?" % k, block, re.M).group(1)
    print("|".join([get("scenario"), get("log"), get("seed"), get("hash")]))
PY
)
[ "$n" -ge 3 ] || { echo "FAIL: manifest lists $n goldens, expected at least 3"; fail=1; }
if [ $fail -eq 0 ]; then echo "$n passed, 0 failed"; fi
exit $fail
