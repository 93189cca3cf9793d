#!/usr/bin/env bash
# cli_integrity: every command that judges a log recomputes its hash chain.
#   integrity.sh TERRACE_BINARY SOURCE_DIR
# Logs rewritten by another MCAP writer (the reference @mcap/core record builder,
# tests/js/rewrite.mjs; every record well formed, no CRC wrong):
#   - a faithful copy verifies, diffs and fscks clean (the control);
#   - one flipped payload byte, one dropped message, two messages swapped: info,
#     verify (both ways), diff, check, replay, report and fsck exit 3 and name the
#     window, the channel and (for a channel's messages) the first message's time;
#   - a thinned log with one checkpoint digest changed: exit 3;
#   - a golden folder holding a tampered golden: fsck exits 3 naming the file;
#   - signed evidence: keygen, run --sign, sign; verify, info, fsck and report
#     show the signer; a signed log whose run metadata, fingerprint or messages
#     changed after signing exits 3 with the reason; bad key files exit 2.
# Set KEEP_WORK=1 to keep the scratch folder.
set -u -o pipefail
T=${1:-} SRC=${2:-}
source "$(dirname "$0")/lib.sh"
cd "$WORK" || exit 1
need_js_packages || finish
REWRITE="node $JS/rewrite.mjs"
REQ=$SRC/scenarios/requirements.yaml

section "logs: a blind trot (full), the same run thinned"
"$T" run "$SRC/scenarios/trot_flat.yaml" --duration 1.2 --quiet --record full.mcap >/dev/null
"$T" run "$SRC/scenarios/trot_flat.yaml" --duration 1.2 --quiet --record thin.mcap --digest-only '/sensors/*' --digest-only '/mpc/*' >/dev/null
[ -s full.mcap ] && [ -s thin.mcap ] && pass "recorded" || { fail "could not record the logs"; finish; }
MAKE="terrace run scenarios/trot_flat.yaml --duration 1.2 --record full.mcap"

section "a faithful rewrite by @mcap/core is the same log"
$REWRITE full.mcap copy.mcap || fail "rewrite.mjs could not copy full.mcap"
for args in "verify copy.mcap --golden full.mcap" "diff copy.mcap full.mcap" "fsck copy.mcap"; do
  run_cmd out.txt err.txt "$T" $args
  [ "$RC" -eq 0 ] && pass "$args -> 0" || fail "$args: exit $RC: $(head -c 300 err.txt out.txt)" "$MAKE; node tests/js/rewrite.mjs full.mcap copy.mcap; terrace $args"
done

# judged TAMPERED WANT_REGEX REPRO: every judging command exits 3 with the place named.
judged() {
  local bad=$1 want=$2 repro=$3
  local cmds=("info $bad" "verify $bad --golden full.mcap" "verify full.mcap --golden $bad" "diff $bad full.mcap"
              "diff full.mcap $bad --first" "check $bad --requirements $REQ" "replay $bad" "report $bad -o r.html --no-images"
              "fsck $bad")
  for c in "${cmds[@]}"; do
    run_cmd out.txt err.txt "$T" $c
    if [ -n "$CRASH" ]; then
      fail "$c: $CRASH" "$repro; terrace $c"
    elif [ "$RC" -ne 3 ]; then
      fail "$c: exit $RC, want 3: $(head -c 300 err.txt out.txt)" "$repro; terrace $c"
    elif ! grep -qE -- "$want" err.txt out.txt; then
      fail "$c: the message does not match /$want/: $(head -c 400 err.txt out.txt)" "$repro; terrace $c"
    else
      pass "$c -> 3"
    fi
  done
  echo "      e.g. $(head -c 330 err.txt out.txt | head -1)"
}

section "one flipped byte in the 30th joint command (every record well formed)"
$REWRITE full.mcap flip.mcap flip /control/joint_command 30 20 || fail "rewrite.mjs flip"
# The 30th command (0-based) of a 400 Hz task whose first is at 1.5 ms: 76.5 ms, in the first window.
judged flip.mcap "hash chain does not recompute: window 0\.000000-0\.100000 s, channel /control/joint_command \(first message at 0\.00(1[0-9]*|2000*) s\): its messages recompute to 40 messages, digest [0-9a-f]+; the checkpoint stores 40 messages" \
  "$MAKE; node tests/js/rewrite.mjs full.mcap flip.mcap flip /control/joint_command 30 20"

section "one dropped IMU reading"
$REWRITE full.mcap drop.mcap drop /sensors/imu 200 || fail "rewrite.mjs drop"
judged drop.mcap "window 0\.500000-0\.600000 s, channel /sensors/imu \(first message at 0\.50[0-9]* s\): its messages recompute to 39 messages.*stores 40 messages" \
  "$MAKE; node tests/js/rewrite.mjs full.mcap drop.mcap drop /sensors/imu 200"

section "two messages of one instant swapped (channels and times unchanged)"
read -r k ta tb t0 < <($REWRITE full.mcap x find-swap)
[ -n "${k:-}" ] && pass "messages $k and $((k + 1)): $ta and $tb at $t0 ns" || fail "find-swap found no pair"
$REWRITE full.mcap swap.mcap swap "$k" || fail "rewrite.mjs swap"
judged swap.mcap "window [0-9.]+-[0-9.]+ s: the window's messages are not in the order the log recorded them" \
  "$MAKE; node tests/js/rewrite.mjs full.mcap swap.mcap swap $k"

section "a thinned log: it verifies against the full one; one checkpoint digest changed does not"
run_cmd out.txt err.txt "$T" verify thin.mcap --golden full.mcap
[ "$RC" -eq 0 ] && pass "thin.mcap verifies against full.mcap" || fail "thin vs full: exit $RC: $(cat out.txt err.txt)"
# The last byte of the 5th checkpoint is the digest of the last channel with messages in its window.
$REWRITE thin.mcap thin-bad.mcap flip /terrace/hash 4 -1 || fail "rewrite.mjs flip /terrace/hash"
run_cmd out.txt err.txt "$T" verify thin-bad.mcap --golden full.mcap
[ "$RC" -eq 3 ] && grep -q "window 0.400000-0.500000 s" err.txt && pass "verify -> 3, window 0.4-0.5 s: $(head -c 200 err.txt)" ||
  fail "a changed checkpoint digest: exit $RC: $(cat out.txt err.txt)" "node tests/js/rewrite.mjs thin.mcap thin-bad.mcap flip /terrace/hash 4 -1"
run_cmd out.txt err.txt "$T" fsck thin-bad.mcap
[ "$RC" -eq 3 ] && pass "fsck -> 3" || fail "fsck of thin-bad.mcap: exit $RC"

section "a golden folder with a tampered golden"
mkdir -p g
cp "$SRC/golden/MANIFEST.yaml" "$SRC/golden/"*.mcap g/
run_cmd out.txt err.txt "$T" fsck g
[ "$RC" -eq 0 ] && pass "fsck of a copy of golden/ -> 0" || fail "fsck golden copy: exit $RC: $(grep FAIL out.txt | head -3)"
$REWRITE "$SRC/golden/fault_push.mcap" g/fault_push.mcap flip /supervisor/state 3 5 || fail "rewrite.mjs flip the golden"
run_cmd out.txt err.txt "$T" fsck g
[ "$RC" -eq 3 ] && grep -q "^FAIL g/fault_push.mcap: corrupt: its hash chain does not recompute: .*channel /supervisor/state" out.txt &&
  pass "fsck -> 3, naming g/fault_push.mcap and /supervisor/state" || fail "fsck of a tampered golden: exit $RC: $(grep FAIL out.txt | head -3)"
cp "$SRC/golden/fault_push.mcap" g/
echo "{}" > g/stray.mcap
run_cmd out.txt err.txt "$T" fsck g
[ "$RC" -eq 3 ] && grep -q "g/stray.mcap: a golden log that .* does not list" out.txt && pass "fsck names a log the manifest does not list" ||
  fail "stray golden: exit $RC: $(grep FAIL out.txt | head -3)"

section "signed evidence"
expect() { # WANT CMD...: the exit code, and the output kept in out.txt/err.txt
  local want=$1; shift
  run_cmd out.txt err.txt "$T" "$@"
  [ "$RC" -eq "$want" ] && [ -z "$CRASH" ] && pass "$* -> $want" || fail "$*: exit $RC $CRASH, want $want: $(head -c 300 err.txt out.txt)"
}
expect 0 keygen -o key --name "Ada Tester <ada@example.org>"
[ "$(stat -c %a key)" = 600 ] && [ -s key.pub ] && pass "key (mode 600) and key.pub" || fail "key files: $(ls -l key*)"
expect 2 keygen -o key --name again
grep -q "exists" err.txt && pass "keygen does not overwrite a key" || fail "keygen over a key: $(cat err.txt)"
expect 0 sign full.mcap --key key -o signed.mcap
expect 0 verify signed.mcap --golden full.mcap
grep -q "signed by 'Ada Tester <ada@example.org>' (ed25519:[0-9a-f]\{16\}): holds" out.txt && pass "verify names the signer and says it holds" ||
  fail "verify's signature line: $(cat out.txt)"
expect 0 info signed.mcap
grep -q "^signature:  signed by 'Ada Tester" out.txt && pass "info shows the signature" || fail "info: $(grep signature out.txt)"
expect 0 fsck signed.mcap
expect 0 report signed.mcap -o signed.html --no-images
grep -q "signed by Ada Tester &lt;ada@example.org&gt;" signed.html && pass "the report shows who signed" || fail "the report has no signature row"
expect 1 run "$SRC/scenarios/drop_settle.yaml" --duration 1.5 --set "criteria[1].limit=1e-6" --record run-signed.mcap --sign key --quiet
expect 0 info run-signed.mcap
grep -q "^signature:  signed by 'Ada Tester" out.txt && pass "run --sign signs the log it records (a failing run too)" || fail "run --sign: $(grep signature out.txt)"
for change in "meta terrace.run seed 4|run" "meta terrace.fingerprint compiler Clang-99|fingerprint" "meta terrace.result criteria []|result"; do
  op=${change%|*} part=${change#*|}
  $REWRITE signed.mcap changed.mcap $op || fail "rewrite.mjs $op"
  for c in "verify changed.mcap --golden full.mcap" "info changed.mcap" "fsck changed.mcap"; do
    expect 3 $c
    grep -q "signature (Ada Tester <ada@example.org>, ed25519:[0-9a-f]*) does not hold: the log's $part changed after it was signed" err.txt out.txt ||
      fail "$c after '$op': no reason naming the $part: $(head -c 300 err.txt out.txt)" "node tests/js/rewrite.mjs signed.mcap changed.mcap $op; terrace $c"
  done
done
$REWRITE signed.mcap changed.mcap flip /control/joint_command 3 7 || fail "rewrite.mjs flip"
expect 3 verify changed.mcap --golden full.mcap
grep -q "hash chain does not recompute" err.txt && pass "one payload byte of a signed log: its chain names the place" || fail "flipped signed log: $(cat err.txt)"
expect 2 sign full.mcap --key key.pub
expect 2 run "$SRC/scenarios/drop_settle.yaml" --duration 0.1 --record x.mcap --sign no-such-key
[ ! -e x.mcap ] && pass "run --sign with a missing key file runs nothing" || fail "run --sign no-such-key wrote x.mcap"
expect 3 sign flip.mcap --key key


finish
