#!/usr/bin/env bash
# terrace margin: the boundary of one fault field where a case starts to fail.
#   margin.sh TERRACE_BINARY SOURCE_DIR
#   1. the lateral push that fells the standing robot: the search's bracket is
#      within its tolerance, and its two ends, run directly, stand and fall;
#   2. over a fault's duration; a range without a failure (exit 0, said so);
#      a case that fails at the passing end (exit 1);
#   3. bad input exits 2 naming what is wrong;
#   4. a campaign's `margins:` section writes margins.jsonl, and `terrace
#      campaign compare` flags a margin made worse on purpose (a softer stance
#      falls to a smaller push) while the same folder compares clean.
set -u -o pipefail
T=${1:-} SRC=${2:-}
source "$(dirname "$0")/lib.sh"
cd "$WORK" || exit 1
STAND=$SRC/scenarios/stand.yaml
PUSH='{type: push, start: 1.5, duration: 0.3, parameters: {force: [0, 100, 0]}}'

section "the push that fells the standing robot"
"$T" margin "$STAND" --duration 3 --fault "$PUSH" --param 'force[1]' --range 0 2000 --tol 10 -j 2 --requirement no_fall --json >m.json 2>m.err
rc=$?
read -r outcome lo hi runs < <(python3 -c "import json; m = json.load(open('m.json')); print(m['outcome'].replace(' ', '_'), m['passes']['value'], m['fails']['value'], m['runs'])" 2>/dev/null)
[ $rc -eq 0 ] && [ "${outcome:-}" = boundary ] && python3 -c "import sys; lo, hi = float('$lo'), float('$hi'); sys.exit(0 if 0 < hi - lo <= 10 and lo < hi else 1)" &&
  pass "boundary between $lo N and $hi N (within the 10 N tolerance, $runs runs)" || fail "margin: exit $rc, $(cat m.json m.err)"
fell() {  # fell REPRODUCE -> true/false (the run's summary)
  local cmd=${1/terrace run/\"$T\" run}
  eval "$cmd --quiet --summary-json direct.json" >/dev/null 2>&1
  python3 -c "import json; print(str(json.load(open('direct.json'))['fell']).lower())"
}
pass_cmd=$(python3 -c "import json; print(json.load(open('m.json'))['passes']['reproduce'])")
fail_cmd=$(python3 -c "import json; print(json.load(open('m.json'))['fails']['reproduce'])")
[ "$(fell "$pass_cmd")" = false ] && pass "run directly, $lo N: the robot stands" || fail "the passing end fell" "$pass_cmd"
[ "$(fell "$fail_cmd")" = true ] && pass "run directly, $hi N: the robot falls" || fail "the failing end stood" "$fail_cmd"

section "over a duration; a range without a failure; a case failing at the passing end"
"$T" margin "$STAND" --duration 3 --fault '{type: push, start: 1.5, duration: 0.1, parameters: {force: [0, 400, 0]}}' --param duration --range 0.01 1.0 --tol 0.02 --requirement no_fall --quiet >d.out 2>&1
rc=$?
[ $rc -eq 0 ] && grep -q "no_fall passes at .* and fails at " d.out && pass "duration: $(head -1 d.out)" || fail "duration margin: exit $rc, $(cat d.out)"
"$T" margin "$STAND" --duration 3 --fault "$PUSH" --param 'force[1]' --range 0 20 --requirement no_fall --quiet >n.out 2>&1
rc=$?
[ $rc -eq 0 ] && grep -q "no failure in the range" n.out && pass "0-20 N: exit 0, no failure in the range" || fail "no-failure range: exit $rc, $(cat n.out)"
"$T" margin "$STAND" --duration 3 --fault "$PUSH" --param 'force[1]' --range 1000 2000 --requirement no_fall --quiet >f.out 2>&1
rc=$?
[ $rc -eq 1 ] && grep -q "fails at the passing end" f.out && pass "1000-2000 N: exit 1, it fails at the passing end" || fail "failing pass end: exit $rc, $(cat f.out)"

section "bad input: exit 2"
bad() {  # bad EXPECTED ARGS...
  local want=$1
  shift
  "$T" margin "$STAND" --duration 3 "$@" >b.out 2>b.err
  local rc=$?
  [ $rc -eq 2 ] && grep -qF "$want" b.err && pass "$(head -1 b.err)" || fail "margin $*: exit $rc, $(cat b.out b.err)"
}
bad "force is a list of 3: name one element, force[1]" --fault "$PUSH" --param force --range 0 100
bad "fault push has no such field (start, duration, force)" --fault "$PUSH" --param mass --range 0 100
bad "the scenario has no push fault" --fault push --param 'force[1]' --range 0 100
bad "'no_flight' is neither a criterion of the scenario nor a requirement" --fault "$PUSH" --param 'force[1]' --range 0 100 --requirement no_flight
bad "the two ends are equal" --fault "$PUSH" --param 'force[1]' --range 5 5
bad "value 99999 out of range" --fault '{type: push, start: 1.5, duration: 0.3, parameters: {force: [0, 99999, 0]}}' --param 'force[1]' --range 0 100

section "a campaign's margins, compared"
sed 's/^  kp: .*/  kp: 60/' "$STAND" >soft_stand.yaml
sed -i "s|robot: robots/|robot: $SRC/scenarios/robots/|" soft_stand.yaml
for side in stiff soft; do
  scen=$([ $side = stiff ] && echo "$STAND" || echo "$WORK/soft_stand.yaml")
  cat >margins_$side.yaml <<EOT
name: $side
margins:
  push_stand: {scenario: $scen, duration: 3, fault: {type: push, start: 1.5, duration: 0.3, parameters: {force: [0, 100, 0]}}, param: 'force[1]', range: [0, 400], requirement: no_fall, tol: 10}
EOT
  "$T" campaign margins_$side.yaml -o $side -j 2 >$side.out 2>&1 || fail "campaign margins_$side.yaml: $(cat $side.out)"
done
b_stiff=$(python3 -c "import json; print(json.loads(open('stiff/margins.jsonl').readline())['boundary'])" 2>/dev/null)
b_soft=$(python3 -c "import json; print(json.loads(open('soft/margins.jsonl').readline())['boundary'])" 2>/dev/null)
[ -n "$b_stiff" ] && [ -n "$b_soft" ] && pass "margins.jsonl: the push margin is $b_stiff N at kp 300, $b_soft N at kp 60" || fail "margins: $(cat stiff.out soft.out)"
printf '{"name":"torn' >>stiff/margins.jsonl  # a write cut short
"$T" campaign margins_stiff.yaml -o stiff -j 2 >again.out 2>&1
rc=$?
[ $rc -eq 0 ] && [ "$(wc -l <stiff/margins.jsonl)" -eq 1 ] && [ -z "$(tail -c 1 stiff/margins.jsonl | tr -d '\n')" ] &&
  pass "resumed over a torn last line: the line dropped, the margin kept, nothing run again" || fail "torn margins.jsonl: exit $rc, $(cat again.out)"
"$T" fmea stiff >fmea.out 2>&1
grep -qE '^\| push \| environment \| pushed \|.*\| push_stand: parameters.force\[1\] holds at [0-9.]+, fails at [0-9.]+ \|' fmea.out &&
  pass "fmea: the push row carries the margin measured on it" || fail "fmea margins: $(grep '^| push' fmea.out)"
"$T" campaign compare stiff stiff >same.out 2>&1
rc=$?
[ $rc -eq 0 ] && grep -q "compare: 0 got worse" same.out && pass "a folder against itself: exit 0, nothing worse" || fail "compare same: exit $rc, $(cat same.out)"
"$T" campaign compare stiff soft >worse.out 2>&1
rc=$?
[ $rc -eq 1 ] && grep -qE "^push_stand .* WORSE$" worse.out && pass "the softer stance's margin is flagged: exit 1, $(grep push_stand worse.out | tr -s ' ')" ||
  fail "compare worse: exit $rc, $(cat worse.out)"
"$T" campaign compare soft stiff >better.out 2>&1
rc=$?
[ $rc -eq 0 ] && pass "the other way round it got better: exit 0" || fail "compare better: exit $rc, $(cat better.out)"
finish
