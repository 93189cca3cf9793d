#!/usr/bin/env bash
# terrace minimize: a standing robot with six faults, of which one (a 900 N
# side push) fells it; ddmin keeps that one alone, narrows its window and
# shrinks its force while the robot still falls; the printed command and the
# written scenario reproduce the fall; a campaign case id; bad input.
T=$1 SRC=$2
source "$(dirname "$0")/lib.sh"
cd "$WORK" || exit 1
FAULTS=(
  '{type: imu_noise, target: gyro, start: 2.5, duration: 1.0, parameters: {stddev: 0.01}}'
  '{type: encoder_noise, target: all, start: 2.6, duration: 1.0, parameters: {stddev: 0.0005}}'
  '{type: sensor_delay, target: imu, start: 2.7, duration: 0.5, parameters: {delay_ms: 5}}'
  '{type: push, target: base, start: 2.8, duration: 0.4, parameters: {force: [0, 900, 0]}}'
  '{type: imu_bias, target: accel, start: 2.9, duration: 0.5, parameters: {bias: [0.05, 0, 0]}}'
  '{type: friction_change, target: base, start: 3.0, duration: 0.5, parameters: {mu: 0.7}}'
)

section "six faults, one of which fells the robot"
FAULT_ARGS=()
for f in "${FAULTS[@]}"; do FAULT_ARGS+=(--fault "$f"); done
"$T" minimize "$SRC/scenarios/stand.yaml" --duration 4 "${FAULT_ARGS[@]}" -o "$WORK/minimal.yaml" >"$WORK/out.txt" 2>&1
rc=$?
[ "$rc" -eq 1 ] && pass "exit 1 (the case fails; its minimal plan printed)" || fail "exit $rc: $(tail -5 "$WORK/out.txt")" "$T minimize scenarios/stand.yaml --duration 4 --fault ..."
grep -q "^minimize: 6 fault(s) -> 1; the minimal plan" "$WORK/out.txt" && pass "6 faults -> 1" || fail "not reduced to one: $(grep -- '->' "$WORK/out.txt")"
grep -q "what keeps failing: no_fall" "$WORK/out.txt" && pass "the same criterion: no_fall" || fail "criterion"
line=$(grep '^  - {type: ' "$WORK/out.txt")
echo "      minimal: $line"
python3 - "$line" <<'PY' && pass "the push alone, its window narrowed inside the original and its force shrunk" || fail "minimal plan: $line"
import re, sys
s = sys.argv[1]
assert "type: push" in s, s
start = float(re.search(r"start: ([0-9.]+)", s).group(1))
dur = float(re.search(r"duration: ([0-9.]+)", s).group(1))
force = float(re.search(r"force: \[0, ([0-9.]+), 0\]", s).group(1))
assert 2.8 <= start and start + dur <= 3.2 + 1e-9, (start, dur)
assert dur <= 0.2, dur          # the 0.4 s window at least halved
assert 0 < force < 900, force   # moved toward 0 N
PY
runs=$(sed -n 's/^minimize: \([0-9]*\) runs;.*/\1/p' "$WORK/out.txt")
[ -n "$runs" ] && [ "$runs" -le 40 ] && pass "$runs runs" || fail "runs: '$runs'"
cmd=$(sed -n 's/^reproduce: terrace //p' "$WORK/out.txt")
eval "\"$T\" $cmd --quiet --summary-json \"$WORK/repro.json\"" >/dev/null 2>&1
grep -q '"fell":true' "$WORK/repro.json" && pass "the printed command reproduces the fall" || fail "reproduce: $cmd: $(head -c 300 "$WORK/repro.json")"
"$T" run "$WORK/minimal.yaml" --duration 4 --quiet --summary-json "$WORK/min.json" >/dev/null 2>&1
grep -q '"fell":true' "$WORK/min.json" && pass "the written scenario (-o) falls too" || fail "minimal.yaml does not fall"
# Without the remaining fault the robot stands: the plan is 1-minimal.
"$T" run "$SRC/scenarios/stand.yaml" --duration 4 --quiet --summary-json "$WORK/none.json" >/dev/null 2>&1
grep -q '"fell":false' "$WORK/none.json" && pass "with no fault it stands (1-minimal)" || fail "it falls without faults"

section "a campaign case id"
cat >c.yaml <<YAML
name: mini
scenarios: ["$SRC/scenarios/stand.yaml"]
seeds: [1]
duration: 4
fault_plans:
  two: {faults: [{type: imu_noise, target: gyro, start: 2.5, duration: 1.0, parameters: {stddev: 0.01}}, {type: push, target: base, start: 2.8, duration: 0.4, parameters: {force: [0, 900, 0]}}]}
YAML
"$T" minimize --campaign c.yaml stand.default.two.s1 --quiet >"$WORK/camp.txt" 2>&1
rc=$?
[ "$rc" -eq 1 ] && grep -q "2 fault(s) -> 1" "$WORK/camp.txt" && grep -q "type: push" "$WORK/camp.txt" && pass "case stand.default.two.s1: 2 faults -> the push" ||
  fail "campaign case: exit $rc: $(cat "$WORK/camp.txt")"

section "bad input"
"$T" minimize "$SRC/scenarios/stand.yaml" --duration 3 --fault '{type: imu_noise, target: gyro, start: 2.5, duration: 0.3, parameters: {stddev: 0.001}}' --quiet >"$WORK/e.txt" 2>&1; rc=$?
[ "$rc" -eq 0 ] && grep -q "the case passes" "$WORK/e.txt" && pass "a case that passes: exit 0, nothing to minimize" || fail "passing case: exit $rc: $(cat "$WORK/e.txt")"
"$T" minimize "$SRC/scenarios/stand.yaml" --duration 4 --fault "${FAULTS[3]}" --criterion no_such --quiet >"$WORK/e.txt" 2>&1; rc=$?
[ "$rc" -eq 2 ] && grep -q "'no_such' does not fail" "$WORK/e.txt" && pass "a criterion that does not fail: exit 2" || fail "unknown criterion: exit $rc: $(cat "$WORK/e.txt")"
"$T" minimize --campaign c.yaml no.such.case >"$WORK/e.txt" 2>&1; rc=$?
[ "$rc" -eq 2 ] && pass "an unknown case id: exit 2" || fail "unknown case: exit $rc: $(cat "$WORK/e.txt")"
finish
