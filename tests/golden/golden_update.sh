#!/usr/bin/env bash
# `terrace golden update` rewrites only goldens whose log hash changed: on a
# copy of golden/ with drop_settle, an update of unchanged behaviour keeps the
# file and its manifest entry byte for byte; a golden whose recorded hash no
# longer matches is rewritten with the new reason; bad input touches nothing.
# These run with --allow-dirty (a developer's tree, or this build, may hold
# uncommitted changes); in a throw-away repository with an uncommitted change,
# an update without it is refused and one with it records the diff's hash.
set -uo pipefail
. "$(dirname "$0")/lib.sh"
fail=0; checks=0
check() { checks=$((checks + 1)); if ! eval "$2"; then echo "FAIL: $1"; fail=1; else echo "ok   $1"; fi; }
mkdir "$tmp/g"
cp golden/drop_settle.mcap "$tmp/g/"
python3 - "$tmp/g/MANIFEST.yaml" <<'PY'
import sys
text = open("golden/MANIFEST.yaml").read()
head, *blocks = text.split("\n  - ")
keep = [b for b in blocks if "log: drop_settle.mcap" in b]
open(sys.argv[1], "w").write(head + "".join("\n  - " + b for b in keep) + ("" if text.endswith("\n") else ""))
PY
before=$(sha256sum "$tmp/g/drop_settle.mcap" "$tmp/g/MANIFEST.yaml")
out=$("$terrace" golden update --allow-dirty scenarios/drop_settle.yaml --dir "$tmp/g" --reason "nothing changed" 2>&1); rc=$?
check "unchanged behaviour: exit 0" '[ $rc -eq 0 ]'
check "unchanged behaviour: says unchanged ($out)" 'grep -q unchanged <<< "$out"'
check "unchanged behaviour: log and manifest byte for byte as they were" '[ "$before" = "$(sha256sum "$tmp/g/drop_settle.mcap" "$tmp/g/MANIFEST.yaml")" ]'

sed -i 's/^    hash: .*/    hash: "00000000000000000000000000000000"/' "$tmp/g/MANIFEST.yaml"
out=$("$terrace" golden update --allow-dirty scenarios/drop_settle.yaml --dir "$tmp/g" --reason "hash changed" --full 2>&1)
check "changed hash: rewritten ($out)" 'grep -q rewritten <<< "$out"'
check "changed hash: the new reason is in the manifest" 'grep -q "reason: \"hash changed\"" "$tmp/g/MANIFEST.yaml"'
check "changed hash: the manifest holds the log's real hash" \
  'grep -q "hash: \"$(log_hash "$tmp/g/drop_settle.mcap")\"" "$tmp/g/MANIFEST.yaml"'

# Thinning (the full log above, --full): the same hash, a smaller file whose joint states are window digests;
# the manifest keeps the list, so the next update without the flag keeps the file.
size=$(stat -c %s "$tmp/g/drop_settle.mcap"); hash=$(log_hash "$tmp/g/drop_settle.mcap")
out=$("$terrace" golden update --allow-dirty scenarios/drop_settle.yaml --dir "$tmp/g" --reason thinned --digest-only /sensors/joint_state 2>&1)
check "thinned: rewritten ($out)" 'grep -q rewritten <<< "$out"'
check "thinned: same log hash" '[ "$(log_hash "$tmp/g/drop_settle.mcap")" = "$hash" ]'
check "thinned: smaller file" '[ "$(stat -c %s "$tmp/g/drop_settle.mcap")" -lt "$size" ]'
check "thinned: the manifest lists its digest-only channels" 'grep -q "digest_only: \[/sensors/joint_state\]" "$tmp/g/MANIFEST.yaml"'
check "thinned: info says digest only" '"$terrace" info "$tmp/g/drop_settle.mcap" | grep -q "/sensors/joint_state .*digest only"'
out=$("$terrace" golden update --allow-dirty scenarios/drop_settle.yaml --dir "$tmp/g" --reason again 2>&1)
check "thinned: an update without the flag keeps it ($out)" 'grep -q unchanged <<< "$out"'

before=$(sha256sum "$tmp/g/drop_settle.mcap" "$tmp/g/MANIFEST.yaml")
"$terrace" golden update --allow-dirty scenarios/drop_settle.yaml --dir "$tmp/g" --reason x --duration -1 >/dev/null 2>&1; rc=$?
check "bad --duration: exit 2" '[ $rc -eq 2 ]'
printf 'name: x\nduration: nope\n' > "$tmp/bad.yaml"
"$terrace" golden update --allow-dirty scenarios/drop_settle.yaml "$tmp/bad.yaml" --dir "$tmp/g" --reason x >/dev/null 2>&1; rc=$?
check "bad scenario in the list: exit 2" '[ $rc -eq 2 ]'
check "bad input: nothing touched" '[ "$before" = "$(sha256sum "$tmp/g/drop_settle.mcap" "$tmp/g/MANIFEST.yaml")" ] && ! ls "$tmp/g" | grep -q tmp'
# A dirty tree: refused without --allow-dirty, recorded with it.
repo="$tmp/repo"
mkdir -p "$repo/scenarios/robots" "$repo/g"
cp scenarios/drop_settle.yaml "$repo/scenarios/"
cp scenarios/robots/quadruped.urdf "$repo/scenarios/robots/"
printf 'format: 1\ngoldens: []\n' > "$repo/g/MANIFEST.yaml"
(cd "$repo" && git init -q && git add -A && git -c user.name=t -c user.email=t@t commit -qm base) || echo "FAIL: could not make $repo"
echo "# an uncommitted change" >> "$repo/scenarios/drop_settle.yaml"
out=$(cd "$repo" && "$terrace" golden update scenarios/drop_settle.yaml --dir g --reason x --duration 0.2 2>&1); rc=$?
check "dirty tree: refused, exit 2 ($out)" '[ $rc -eq 2 ] && grep -q "uncommitted changes" <<< "$out" && grep -q "allow-dirty" <<< "$out"'
check "dirty tree: nothing written" '! ls "$repo/g" | grep -q mcap'
out=$(cd "$repo" && "$terrace" golden update --allow-dirty scenarios/drop_settle.yaml --dir g --reason x --duration 0.2 2>&1); rc=$?
check "--allow-dirty: written ($out)" '[ $rc -eq 0 ] && [ -f "$repo/g/drop_settle.mcap" ]'
check "--allow-dirty: the manifest names a dirty commit and the diff's hash" \
  'grep -q "commit: .*-dirty" "$repo/g/MANIFEST.yaml" && grep -qE "dirty_diff: \"[0-9a-f]{16}\"" "$repo/g/MANIFEST.yaml"'

echo "$((checks - fail)) passed, $fail failed"
[ $fail -eq 0 ]
