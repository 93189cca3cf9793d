#!/usr/bin/env bash
# terrace check: a faulted run's requirement verdicts with their measured
# detection latencies, a violated bound (exit 1), a requirement the run does not
# exercise, a latency budget broken by an injected overrun, and bad files
# (exit 2, file:line: key) and bad logs (exit 3).
T=$1 SRC=$2
source "$(dirname "$0")/lib.sh"
REQ=$SRC/scenarios/requirements.yaml

section "camera loss on the perceptive flat course"
"$T" run "$SRC/scenarios/courses/flat.yaml" --duration 6 --quiet --record "$WORK/cam.mcap" \
  --fault '{type: camera_dropout, target: all, start: 3, duration: 2}' >/dev/null; [ $? -le 1 ] || fail "run with camera_dropout"
"$T" check "$WORK/cam.mcap" --requirements "$REQ" >"$WORK/cam.out" 2>&1
rc=$?
# Every exercised requirement passes, the end-to-end budget too (38.5-44.5 ms by the schedule:
# engine/scenario/scenario.hpp, Timing), so the exit is 0.
[ "$rc" -eq 0 ] && [ "$(grep -c '  fail  ' "$WORK/cam.out")" -eq 0 ] && grep -qE '^REQ-LAT-END-TO-END  pass  [0-9]+ images to the joint command, worst 4[0-4](\.[0-9]+)? ms' "$WORK/cam.out" &&
  pass "exit 0: every exercised requirement passes, REQ-LAT-END-TO-END within 44.5 ms" || fail "exit $rc: $(grep -E '  fail  |END-TO-END' "$WORK/cam.out")" "$T check $WORK/cam.mcap --requirements $REQ"
grep -qE '^REQ-CAM-LOSS  pass  1 fault window\(s\), worst detection 0\.45[0-9]* s \(bound 0\.6 s\)' "$WORK/cam.out" &&
  pass "REQ-CAM-LOSS passes, MAP_FROZEN 0.45 s after the loss (0.5 s after the last image)" || fail "REQ-CAM-LOSS: $(grep CAM-LOSS "$WORK/cam.out")"
grep -qE '^REQ-MAP-STALE  pass .*worst detection 0\.9[56][0-9]* s' "$WORK/cam.out" && pass "REQ-MAP-STALE: BLIND 0.96 s after the loss (1 s after the update at 2.958 s that fused the last image)" || fail "REQ-MAP-STALE: $(grep MAP-STALE "$WORK/cam.out")"
grep -q '^REQ-MPC-LATE  not exercised' "$WORK/cam.out" && pass "an MPC requirement is not exercised by a camera fault" || fail "REQ-MPC-LATE verdict"

section "MPC overrun on the blind trot: detected in time; the measured speed judged; the budget not judged under the fault"
"$T" run "$SRC/scenarios/trot_flat.yaml" --duration 6 --quiet --record "$WORK/mpc.mcap" \
  --fault '{type: mpc_overrun, start: 3, duration: 1.5, parameters: {latency_ms: 30}}' >/dev/null; [ $? -le 1 ] || fail "run with mpc_overrun"
"$T" check --json "$WORK/mpc.mcap" --requirements "$REQ" >"$WORK/mpc.json" 2>&1
rc=$?
# The detection clause passes; the speed clause judges the trunk's measured speed
# (the stack's answer, whichever it is: docs/FAULTS.md lists what it finds), and
# the exit code is 1 exactly when a verdict fails.
late=$(python3 -c "
import json, sys
rs = {r['id']: r for r in json.load(open(sys.argv[1]))}
r = rs['REQ-MPC-LATE']
c = {x['clause']: x for x in r['clauses']}
assert r['measured'] < 0.05 and c['detection']['robustness'] > 0, r
assert 'speed' in c and c['speed']['unit'] == 'm/s', r
assert (r['verdict'] == 'fail') == (min(x['robustness'] for x in r['clauses']) < 0), r
failed = any(q['verdict'] == 'fail' for q in rs.values())
assert int(sys.argv[2]) == (1 if failed else 0), (sys.argv[2], failed)
print('detected after %.3f s; speed margin %+.3f m/s; %s; exit %s' % (r['measured'], c['speed']['robustness'], r['verdict'], sys.argv[2]))
" "$WORK/mpc.json" $rc 2>&1) && pass "REQ-MPC-LATE: $late" || fail "REQ-MPC-LATE: $late"
"$T" check "$WORK/mpc.mcap" --requirements "$REQ" >"$WORK/mpc.out" 2>&1
grep -qE '^REQ-LAT-MPC  pass  [0-9]+ releases \(50 under a timing fault on mpc not judged\)' "$WORK/mpc.out" &&
  pass "REQ-LAT-MPC: the 50 overrun releases (1.5 s at 33 Hz: an overrun drops the rate) are the fault's, not the budget's" || fail "REQ-LAT-MPC: $(grep LAT-MPC "$WORK/mpc.out")"

section "a budget the configuration breaks: exit 1"
"$T" run "$SRC/scenarios/trot_flat.yaml" --duration 2 --quiet --record "$WORK/slow.mcap" --set timing.mpc.latency_ms=12 >/dev/null; [ $? -le 1 ] || fail "run with a 12 ms MPC"
"$T" check "$WORK/slow.mcap" --requirements "$REQ" >"$WORK/slow.out" 2>&1
rc=$?
[ "$rc" -eq 1 ] && pass "exit 1 (a violation)" || fail "exit $rc, expected 1"
grep -q '^REQ-LAT-MPC  fail  mpc at 0.002 s: modelled latency 12' "$WORK/slow.out" && pass "REQ-LAT-MPC fails at the first release (2 ms: the MPC's phase)" || fail "REQ-LAT-MPC: $(grep LAT-MPC "$WORK/slow.out")"

section "a stuck contact switch on the blind trot: a condition, not a state; the no-fall clause of a fault list"
"$T" run "$SRC/scenarios/trot_flat.yaml" --duration 6 --quiet --record "$WORK/contact.mcap" \
  --fault '{type: contact_false, target: LF, start: 3, duration: 2}' --fault '{type: imu_noise, target: accel, start: 3, duration: 2, parameters: {stddev: 0.2}}' >/dev/null
[ $? -le 1 ] || fail "run with contact_false"
"$T" check "$WORK/contact.mcap" --requirements "$REQ" >"$WORK/contact.out" 2>&1
grep -qE '^REQ-CONTACT-STUCK-ON  pass  1 fault window\(s\), worst detection 0\.[0-5][0-9]* s \(bound 0\.6 s\)' "$WORK/contact.out" &&
  pass "REQ-CONTACT-STUCK-ON: contact_implausible within 0.6 s, slowed, no fall" || fail "REQ-CONTACT-STUCK-ON: $(grep CONTACT-STUCK-ON "$WORK/contact.out")"
grep -qE '^REQ-SENSOR-NO-FALL  pass  1 fault window\(s\)  \[robustness \+0\.[0-9]+ m, no_fall\]$' "$WORK/contact.out" && pass "REQ-SENSOR-NO-FALL: the IMU noise window, judged by no fall alone" ||
  fail "REQ-SENSOR-NO-FALL: $(grep SENSOR-NO-FALL "$WORK/contact.out")"
"$T" run "$SRC/scenarios/faults/contact_missing.yaml" --quiet --record "$WORK/missing.mcap" >/dev/null || fail "run faults/contact_missing"
"$T" check "$WORK/missing.mcap" --requirements "$REQ" >"$WORK/missing.out" 2>&1
grep -qE '^REQ-CONTACT-STUCK-OFF  pass  1 fault window\(s\), worst detection (0\.9[0-9]*|1|1\.0[0-9]*) s \(bound 1\.1 s\)' "$WORK/missing.out" &&
  pass "REQ-CONTACT-STUCK-OFF: a switch reading no contact through a stance distrusted after 1 s" || fail "REQ-CONTACT-STUCK-OFF: $(grep CONTACT-STUCK-OFF "$WORK/missing.out")"
printf 'requirements:\n  - {id: A, when: {fault: contact_false}, conditions: [itchy], within: 1}\n' >"$WORK/bad3.yaml"
run_cmd "$WORK/o" "$WORK/e" "$T" check "$WORK/contact.mcap" --requirements "$WORK/bad3.yaml"
[ "$RC" -eq 2 ] && grep -q "requirements\[0\].conditions\[0\]: unknown condition 'itchy'" "$WORK/e" && pass "unknown condition: exit 2" || fail "bad condition: rc $RC $(cat "$WORK/e")"

section "--json: every verdict with its robustness, its sign the verdict's"
"$T" check --json "$WORK/cam.mcap" --requirements "$REQ" >"$WORK/cam.json" 2>&1
signs=$(python3 -c "
import json, sys
rs = json.load(open(sys.argv[1]))
by = {r['id']: r for r in rs}
for r in rs:
    if r['verdict'] == 'pass': assert r['robustness'] >= 0, r
    if r['verdict'] == 'fail': assert r['robustness'] <= 0, r
    if r['verdict'] == 'not exercised': assert r['robustness'] is None, r
c = by['REQ-CAM-LOSS']
assert {x['clause'] for x in c['clauses']} == {'detection', 'speed', 'no_fall'}, c
d = [x for x in c['clauses'] if x['clause'] == 'detection'][0]
assert abs(d['robustness'] - (c['bound'] - c['measured'])) < 1e-9, c
assert by['REQ-NO-FALSE-ALARM']['verdict'] == 'pass' and by['REQ-RECOVERY']['verdict'] == 'pass', (by['REQ-NO-FALSE-ALARM'], by['REQ-RECOVERY'])
e = by['REQ-LAT-END-TO-END']
assert e['verdict'] == 'pass' and abs(e['robustness'] - (50 - e['measured'])) < 1e-9, e
print(len(rs), 'verdicts; REQ-CAM-LOSS', c['robustness'], c['unit'], c['clause'])
" "$WORK/cam.json" 2>&1) && pass "$signs" || fail "check --json: $signs"

section "a bound the run misses"
sed 's/within: 0.05$/within: 0.01/' "$REQ" >"$WORK/tight.yaml"
"$T" check "$WORK/mpc.mcap" --requirements "$WORK/tight.yaml" >"$WORK/tight.out" 2>&1
grep -qE '^REQ-MPC-LATE  fail  fault at 3 s: detected only after 0\.0.*\[robustness -0\.0[0-9]+ s, detection\]$' "$WORK/tight.out" && pass "10 ms bound: fail with the measured latency, robustness negative" || fail "tight: $(grep MPC-LATE "$WORK/tight.out")"

section "bad input"
printf 'requirements:\n  - {id: A, when: {fault: meteor}, states: [NOMINAL], within: 1}\n' >"$WORK/bad.yaml"
run_cmd "$WORK/o" "$WORK/e" "$T" check "$WORK/mpc.mcap" --requirements "$WORK/bad.yaml"
[ "$RC" -eq 2 ] && grep -q "bad.yaml:2: requirements\[0\].when.fault: unknown fault type 'meteor'" "$WORK/e" && pass "unknown fault: exit 2, file:line: key" || fail "bad fault: rc $RC $(cat "$WORK/e")"
printf 'requirements:\n  - {id: A, when: {fault: mpc_skip}, states: [CALM], within: 1}\n' >"$WORK/bad2.yaml"
run_cmd "$WORK/o" "$WORK/e" "$T" check "$WORK/mpc.mcap" --requirements "$WORK/bad2.yaml"
[ "$RC" -eq 2 ] && grep -q "requirements\[0\].states\[0\]: unknown state 'CALM'" "$WORK/e" && pass "unknown state: exit 2" || fail "bad state: rc $RC $(cat "$WORK/e")"
head -c 1000 "$WORK/mpc.mcap" >"$WORK/cut.mcap"
run_cmd "$WORK/o" "$WORK/e" "$T" check "$WORK/cut.mcap" --requirements "$REQ"
[ "$RC" -eq 3 ] && [ -z "$CRASH" ] && pass "a truncated log: exit 3" || fail "cut log: rc $RC $CRASH"
finish
