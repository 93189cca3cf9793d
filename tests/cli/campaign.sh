#!/usr/bin/env bash
# cli_campaign: terrace campaign end to end.
#   campaign.sh TERRACE_BINARY SOURCE_DIR
# A small campaign (stand and trot_in_place, 0.6 s each, 2 seeds, a variant, a
# push fault plan on the trot scenario only; 8 cases) run with -j 2, then:
#   1. results.jsonl: one complete JSON line per case with the documented
#      fields; junit.xml parses, has one testcase per case and the failure
#      count of the results; the table is printed; the exit code is 0 only when
#      every case passed;
#   2. a second run right after runs nothing and leaves results.jsonl as it was;
#   3. the reproduce command of three cases picked at random gives the
#      recorded log_hash;
#   4. a campaign killed with SIGKILL mid-way leaves only complete lines, and
#      restarted completes with each case exactly once and the same hashes as
#      the uninterrupted run;
#   5. a changed campaign file is refused (exit 2) unless --restart;
#   6. a case over its timeout ends as `timeout`, a case whose run fails as
#      `error` with its stderr tail, and the campaign goes on;
#   7. bad campaign files exit 2 naming file, line and key; a torn middle line
#      in results.jsonl exits 3;
#   8. a scenario's variations: drawn from the seed (others for another seed),
#      in the summary and the log header, redrawn by replay, reproduced by seed;
#   9. --goldens: a golden case whose scenario changed (one gain) fails with
#      verify's verdict (the first divergence on the same build) and in JUnit;
#  10. a campaign whose binary is deleted once it runs (a rebuild) still runs
#      every case with the binary it started with;
#  11. `requirements:` checks each case's log: the verdicts are in the results,
#      a failed requirement fails the case, `judge: requirements` leaves the
#      scenario's own criteria out; a bad requirements file exits 2; its JUnit
#      failure message names the failed requirement;
#  13. fault plans drawn per case (onsets and magnitudes from the seed, in the
#      results and the log, reproduced by the reproduce command), repeats and
#      `combine:` pairs with overlapping windows; bad ranges, fields, repeats
#      and combinations exit 2 naming file, line and key;
#  12. every result line and junit.xml name the build (commit, dirty, fingerprint,
#      binary); resuming with another binary is refused unless --restart or
#      --allow-mixed-builds (which records both builds); a second campaign in the
#      same folder is refused while the first runs; --retry errors reruns only
#      the error and timeout cases.
# Set KEEP_WORK=1 to keep the scratch folder.
set -u -o pipefail
T=${1:-} SRC=${2:-}
source "$(dirname "$0")/lib.sh"
cd "$WORK" || exit 1
mkdir -p scen
cp "$SRC/scenarios/stand.yaml" "$SRC/scenarios/trot_in_place.yaml" scen/
ln -s "$SRC/scenarios/robots" scen/robots

cat >small.yaml <<'EOF'
name: small
scenarios: [scen/stand.yaml, "scen/trot_*.yaml"]
seeds: [1, 2]
duration: 0.6
variants:
  default: {}
  soft: {controller.kd: 6}
fault_plans:
  none: []
  push:
    scenarios: [trot_*]
    faults: [{type: push, target: base, start: 0.2, duration: 0.1, parameters: {force: [0, 60, 0]}}]
EOF
CASES=12  # stand: 2 variants x 2 seeds; trot_in_place: 2 variants x 2 plans x 2 seeds

# results FILE: prints "id status log_hash" per line, and checks each line is complete.
results() {
  python3 - "$1" <<'PY'
import json, sys
need = ["id", "scenario", "seed", "variant", "fault_plan", "variations", "passed", "criteria", "status", "log", "log_hash",
        "wall_time_s", "reproduce"]
text = open(sys.argv[1]).read()
if text and not text.endswith("\n"):
    sys.exit("last line is torn")
for n, line in enumerate(text.splitlines(), 1):
    r = json.loads(line)
    missing = [k for k in need if k not in r]
    if missing:
        sys.exit("line %d lacks %s" % (n, missing))
    if r["status"] in ("passed", "failed") and ("summary" not in r or not r["criteria"]):
        sys.exit("line %d: no summary or criteria" % n)
    print(r["id"], r["status"], r["log_hash"])
PY
}

section "a campaign of $CASES cases with -j 2"
"$T" campaign small.yaml -o out -j 2 >run1.out 2>run1.err
rc=$?
if ! results out/results.jsonl >r1.txt 2>r1.err; then
  fail "results.jsonl is not one complete result per line: $(cat r1.err)" "$T campaign small.yaml -o out -j 2"
  finish
fi
n=$(wc -l <r1.txt)
[ "$n" -eq $CASES ] && pass "results.jsonl has $CASES result lines" || fail "results.jsonl has $n lines, want $CASES"
[ "$(cut -d' ' -f1 r1.txt | sort -u | wc -l)" -eq $CASES ] && pass "every case id appears once" || fail "duplicate case ids: $(cut -d' ' -f1 r1.txt | sort | uniq -d)"
nfail=$(grep -vc ' passed ' r1.txt)
if { [ "$nfail" -eq 0 ] && [ $rc -eq 0 ]; } || { [ "$nfail" -gt 0 ] && [ $rc -eq 1 ]; }; then pass "exit code $rc with $nfail failed cases"; else
  fail "exit code $rc with $nfail failed cases (want 0 when all pass, 1 otherwise): $(cat run1.err)"
fi
grep -q "stand .*default .*none .*2 .*pass rate\|pass rate" run1.out && grep -qE '^trot_in_place +soft +push +2 ' run1.out &&
  pass "the pass-rate table lists scenario x variant x fault plan" || fail "no pass-rate table in the output: $(head -c 600 run1.out)"
grep -q "stand.default.push" r1.txt && fail "the push plan ran on stand (its scenarios: [trot_*])" || pass "a fault plan applies to its scenarios only"
if python3 - out/junit.xml "$nfail" $CASES <<'PY'
import sys, xml.etree.ElementTree as ET
root = ET.parse(sys.argv[1]).getroot()
assert root.tag == "testsuites", root.tag
suite = root.find("testsuite")
for a in ("name", "tests", "failures", "errors", "time", "timestamp", "hostname"):
    assert a in suite.attrib, "testsuite lacks " + a
cases = suite.findall("testcase")
assert len(cases) == int(sys.argv[3]) == int(suite.get("tests")), (len(cases), suite.get("tests"))
bad = [c for c in cases if c.find("failure") is not None or c.find("error") is not None]
assert len(bad) == int(sys.argv[2]) == int(suite.get("failures")) + int(suite.get("errors")), (len(bad), sys.argv[2])
for c in cases:
    for a in ("name", "classname", "time"):
        assert a in c.attrib, "testcase lacks " + a
    assert len([x for x in c if x.tag in ("failure", "error", "skipped")]) <= 1
    f = c.find("failure")
    if f is not None:
        assert f.get("type") and f.get("message", "").startswith("failed: "), f.attrib
PY
then pass "junit.xml is valid JUnit: one testcase per case, failures match"; else fail "junit.xml is not what it should be"; fi
# Logs: kept for failed cases only (the default).
kept=$(ls out/logs | wc -l)
[ "$kept" -eq "$nfail" ] && pass "--keep-logs failed keeps $kept logs (the failed cases')" || fail "$kept logs kept, $nfail cases failed"

section "the same command again runs nothing"
cp out/results.jsonl before.jsonl
"$T" campaign small.yaml -o out -j 2 >run2.out 2>&1
grep -q "$CASES of $CASES cases already have results" run2.out && grep -q "(0 run now" run2.out &&
  pass "every case skipped" || fail "the second run ran cases: $(head -c 400 run2.out)"
cmp -s before.jsonl out/results.jsonl && pass "results.jsonl unchanged" || fail "results.jsonl changed on a run that ran nothing"

section "reproduce: three cases picked at random give their log_hash"
for id in $(cut -d' ' -f1 r1.txt | shuf -n 3 --random-source=<(yes)); do
  repro=$(python3 -c "import json,sys; [print(r['reproduce']) for r in map(json.loads, open('out/results.jsonl')) if r['id']=='$id']")
  want=$(grep "^$id " r1.txt | cut -d' ' -f3)
  cmd=${repro/terrace run/\"$T\" run}
  cmd=${cmd/--record $id.mcap/--record repro.mcap --quiet}
  if eval "$cmd" && got=$("$T" info --json repro.mcap | sed -n 's/.*"hash":"\([0-9a-f]*\)".*/\1/p') && [ "$got" = "$want" ]; then
    pass "$id: $repro -> $got"
  else
    fail "$id: reproduce gave ${got:-nothing}, the campaign recorded $want" "$repro"
  fi
done

section "killed with SIGKILL mid-way, then restarted"
"$T" campaign small.yaml -o killed -j 1 >kill1.out 2>&1 &
pid=$!
deadline=$((SECONDS + 120))
while [ "$(ls killed/cases/*.json 2>/dev/null | wc -l)" -lt 3 ] && kill -0 $pid 2>/dev/null && [ $SECONDS -lt $deadline ]; do sleep 0.05; done
kill -9 $pid 2>/dev/null
wait $pid 2>/dev/null
done_before=$(ls killed/cases/*.json 2>/dev/null | wc -l)
if [ "$done_before" -ge $CASES ]; then fail "the campaign finished before it could be killed"; fi
if [ ! -f killed/results.jsonl ] || results killed/results.jsonl >/dev/null 2>k.err; then pass "after SIGKILL results.jsonl holds only complete lines ($done_before cases had finished)"; else
  fail "SIGKILL left a torn results.jsonl: $(cat k.err)"
fi
"$T" campaign small.yaml -o killed -j 2 >kill2.out 2>&1
results killed/results.jsonl >r2.txt 2>/dev/null
[ "$(wc -l <r2.txt)" -eq $CASES ] && [ "$(cut -d' ' -f1 r2.txt | sort -u | wc -l)" -eq $CASES ] &&
  pass "the restarted campaign completes with each case exactly once" || fail "after the restart: $(wc -l <r2.txt) lines, $(cut -d' ' -f1 r2.txt | sort -u | wc -l) distinct ids"
if diff <(sort r1.txt | cut -d' ' -f1,3) <(sort r2.txt | cut -d' ' -f1,3) >/dev/null; then pass "same log hash per case as the uninterrupted campaign"; else
  fail "the killed-and-restarted campaign's hashes differ: $(diff <(sort r1.txt) <(sort r2.txt) | head -5)"
fi

section "a changed campaign file is refused unless --restart"
sed 's/kd: 6/kd: 7/' small.yaml >changed.yaml && cp changed.yaml small.yaml
"$T" campaign small.yaml -o out >chg.out 2>chg.err
rc=$?
[ $rc -eq 2 ] && grep -q "\-\-restart" chg.err && pass "exit 2 and says --restart" || fail "changed inputs: exit $rc, $(cat chg.err)"
"$T" campaign small.yaml -o out --restart -j 2 >rst.out 2>&1
rc=$?
[ $rc -le 1 ] && [ "$(results out/results.jsonl | wc -l)" -eq $CASES ] && grep -q "($CASES run now" rst.out &&
  pass "--restart discards the old results and runs every case" || fail "--restart: exit $rc, $(tail -3 rst.out)"

section "timeout and error cases end as such; the campaign goes on"
sed 's#robot: robots/quadruped.urdf#robot: robots/missing.urdf#; s/^name: stand$/name: broken/' scen/stand.yaml >scen/broken.yaml
cat >edge.yaml <<'EOF'
name: edge
scenarios: [scen/stand.yaml, scen/broken.yaml]
timeout: 1.0
duration: 40
EOF
"$T" campaign edge.yaml -o edge -j 2 >edge.out 2>&1
rc=$?
st=$(python3 -c "import json; [print(r['id'], r['status'], json.dumps(r.get('error', '')), json.dumps(r.get('stderr_tail', ''))) for r in map(json.loads, open('edge/results.jsonl'))]" 2>&1)
echo "$st" | grep -q '^stand.default.none.s1 timeout "timed out after 1.0 s' && pass "a 40 s run with a 1 s timeout ends as timeout" || fail "timeout case: $st"
echo "$st" | grep -q '^broken.default.none.s1 error "exited with status 2.*missing.urdf' && pass "a run that cannot load its robot is an error, with its stderr tail" || fail "error case: $st"
[ $rc -eq 1 ] && pass "exit 1 when cases failed" || fail "edge campaign exited $rc, want 1"
grep -q '<error type="timeout"' edge/junit.xml && grep -q '<error type="error"' edge/junit.xml && pass "JUnit reports them as errors" || fail "junit.xml lacks the error testcases"

section "bad campaign files: exit 2 with file, line and key; unreadable results: exit 3"
bad() {  # bad NAME 'YAML' 'expected message'
  printf '%s\n' "$2" >"$1.yaml"
  "$T" campaign "$1.yaml" -o "bad-$1" >/dev/null 2>"$1.err"
  local rc=$?
  if [ $rc -eq 2 ] && grep -qF "$3" "$1.err"; then pass "$1: exit 2, '$3'"; else fail "$1: exit $rc, $(cat "$1.err") (want '$3')"; fi
}
bad unknown_key $'name: x\nscenarios: [scen/stand.yaml]\nseed: 3' "unknown_key.yaml:3: seed: unknown key"
bad no_match $'scenarios: [scen/none*.yaml]' "no_match.yaml:1: scenarios[0]: 'scen/none*.yaml' matches no file"
bad range $'scenarios: [scen/stand.yaml]\nseeds: 5..2' "range.yaml:2: seeds: expected a range"
bad variant_key $'scenarios: [scen/stand.yaml]\nvariants:\n  v: {controller.kpp: 3}' "variant_key.yaml:3: controller.kpp: unknown key"
bad variant_range $'scenarios: [scen/stand.yaml]\nvariants:\n  v:\n    controller.kp: -1' "variant_range.yaml:4: controller.kp: value -1 out of range"
bad fault_type $'scenarios: [scen/stand.yaml]\nfault_plans:\n  f: [{type: meteor, start: 1, duration: 1}]' "unknown fault type 'meteor'"
bad plan_name $'scenarios: [scen/stand.yaml]\nfault_plans:\n  Big: []' "plan_name.yaml:3: fault_plans.Big: name 'Big'"
printf 'requirements:\n  - {id: A, when: {fault: contact_false}, conditions: [itchy], within: 1}\n' >badreq.yaml
bad req_file $'scenarios: [scen/stand.yaml]\nrequirements: badreq.yaml' "badreq.yaml:2: requirements[0].conditions[0]: unknown condition 'itchy'"
bad judge $'scenarios: [scen/stand.yaml]\njudge: requirements' "judge.yaml:2: judge: judge: requirements needs a"

mkdir -p torn && cp out/campaign.json torn/ && { head -1 out/results.jsonl; echo '{"id": "x", "sta'; tail -1 out/results.jsonl; } >torn/results.jsonl
"$T" campaign small.yaml -o torn >torn.out 2>torn.err
rc=$?
[ $rc -eq 3 ] && grep -q "results.jsonl:2" torn.err && pass "a torn middle line: exit 3 naming results.jsonl:2" || fail "torn results: exit $rc, $(cat torn.err)"


section "variations: drawn from the seed, in the summary and the log, replayed"
cp scen/stand.yaml scen/varied.yaml
sed -i 's/^name: stand$/name: varied/' scen/varied.yaml
cat >>scen/varied.yaml <<'EOT'
variations:
  - {key: 'initial.base_position[1]', uniform: [-0.1, 0.1]}
  - key: commands[0].base_height
    choice: [0.46, 0.48, 0.5]
EOT
for seed in 5 6; do
  "$T" run scen/varied.yaml --seed $seed --duration 0.3 --record v$seed.mcap --summary-json v$seed.json --quiet || fail "varied run, seed $seed"
done
v5=$(python3 -c "import json; print(json.load(open('v5.json'))['variations'])")
v6=$(python3 -c "import json; print(json.load(open('v6.json'))['variations'])")
[[ "$v5" == *"initial.base_position[1]"* ]] && [ "$v5" != "$v6" ] && pass "the summary carries the drawn values; seeds 5 and 6 draw differently ($v5 / $v6)" ||
  fail "variations in the summary: seed 5 $v5, seed 6 $v6"
grep -aq '"initial.base_position\[1\]"' v5.mcap && pass "the log header carries them" || fail "the log does not carry the drawn values"
"$T" replay v5.mcap >replay.out 2>&1 && pass "replay redraws them from the log's seed: every output reproduces" || fail "replay of a varied log: $(tail -3 replay.out)"
"$T" run scen/varied.yaml --seed 5 --duration 0.3 --record v5b.mcap --quiet
[ "$("$T" info --json v5.mcap | sed -n 's/.*"hash":"\([0-9a-f]*\)".*/\1/p')" = "$("$T" info --json v5b.mcap | sed -n 's/.*"hash":"\([0-9a-f]*\)".*/\1/p')" ] &&
  pass "scenario + seed reproduce the case bit for bit" || fail "the same seed gave another log"

section "fault plans drawn per case, intermittent and combined faults"
cat >drawn.yaml <<'EOF'
name: drawn
scenarios: [scen/trot_in_place.yaml]
seeds: [1, 2]
duration: 0.6
fault_library:
  skip: [{type: mpc_skip, start: 0.2, duration: 0.05, repeat: {every: 0.1, count: 2}}]
  slow: [{type: mpc_overrun, start: 0.2, duration: 0.2, parameters: {latency_ms: {log_uniform: [5, 40]}}}]
fault_plans:
  shove: [{type: push, start: {uniform: [0.1, 0.3]}, duration: 0.1, parameters: {force: [0, {uniform: [20, 60]}, 0]}}]
  pairs: {combine: 2, from: [shove, skip, slow], overlap: {uniform: [0, 1]}}
EOF
echo "requirements: $SRC/scenarios/requirements.yaml" >>drawn.yaml  # judged: fmea's detection latencies below
"$T" campaign drawn.yaml -o dout -j 2 --keep-logs all >dout.out 2>&1
rc=$?
ids=$(python3 -c "import json; print(' '.join(sorted(json.loads(l)['id'] for l in open('dout/results.jsonl'))))")
want="trot_in_place.default.pairs-shove+skip.s1 trot_in_place.default.pairs-shove+skip.s2 trot_in_place.default.pairs-shove+slow.s1 trot_in_place.default.pairs-shove+slow.s2 trot_in_place.default.pairs-skip+slow.s1 trot_in_place.default.pairs-skip+slow.s2 trot_in_place.default.shove.s1 trot_in_place.default.shove.s2"
[ "$ids" = "$want" ] && pass "combine: 2 builds every pair of three plans, the library's only inside pairs (exit $rc)" || fail "combined cases: $ids"
onsets=$(python3 -c "
import json
r = {json.loads(l)['id']: json.loads(l) for l in open('dout/results.jsonl')}
a, b = (r['trot_in_place.default.shove.s%d' % s]['variations'] for s in (1, 2))
assert set(a) == {'faults[0].start', 'faults[0].parameters.force[1]'}, a
assert a['faults[0].start'] != b['faults[0].start'], (a, b)
assert 0.1 <= a['faults[0].start'] < 0.3 and 20 <= a['faults[0].parameters.force[1]'] < 60, a
p = r['trot_in_place.default.pairs-skip+slow.s1']['variations']
# skip is one entry (a repeat: two windows); slow's start overlaps its first window
assert set(p) == {'faults[1].start.overlap', 'faults[1].parameters.latency_ms', 'faults[1].start'}, p
assert abs(p['faults[1].start'] - (0.2 + (1 - p['faults[1].start.overlap']) * 0.05)) < 1e-12, p
print(a['faults[0].start'], b['faults[0].start'])
" 2>&1) && pass "each case draws its onset and force from its seed ($onsets), recorded in its result; overlaps resolved" || fail "drawn values: $onsets"
grep -aq '"faults\[0\].start"' dout/logs/trot_in_place.default.shove.s1.mcap && pass "the log header carries the drawn values" || fail "the drawn values are not in the log"
for id in trot_in_place.default.shove.s2 trot_in_place.default.pairs-shove+slow.s1; do
  line=$(grep -F "\"id\":\"$id\"" dout/results.jsonl)
  repro=$(python3 -c "import json, sys; print(json.loads(sys.argv[1])['reproduce'])" "$line")
  want_hash=$(python3 -c "import json, sys; print(json.loads(sys.argv[1])['log_hash'])" "$line")
  (terrace() { "$T" "$@"; }; eval "$repro" >/dev/null 2>&1)
  got=$("$T" info --json "$id.mcap" 2>/dev/null | sed -n 's/.*"hash":"\([0-9a-f]*\)".*/\1/p')
  [ -n "$got" ] && [ "$got" = "$want_hash" ] && pass "$id: its reproduce command draws the same plan (log hash $got)" || fail "$id reproduced '$got', recorded $want_hash" "$repro"
done
"$T" campaign drawn.yaml -o sout --sample 3 >s3.out 2>&1
first=$(python3 -c "import json; print(' '.join(sorted(json.loads(l)['id'] for l in open('sout/results.jsonl'))))")
"$T" campaign drawn.yaml -o sout --sample 5 >s5.out 2>&1
grown=$(python3 -c "import json; print(' '.join(sorted(json.loads(l)['id'] for l in open('sout/results.jsonl'))))")
kept=$(python3 -c "import sys; a, b = set(sys.argv[1].split()), set(sys.argv[2].split()); print(len(a), len(b), a <= b)" "$first" "$grown")
[ "$kept" = "3 5 True" ] && grep -q "a sample of 3 of the 8 cases" s3.out && grep -q "(2 run now" s5.out &&
  pass "--sample 3 runs 3 of the 8 cases; --sample 5 keeps them and runs 2 more" || fail "--sample: $kept; $(tail -2 s3.out s5.out)"
"$T" fmea dout --requirements "$SRC/scenarios/requirements.yaml" >fmea.out 2>&1
rc=$?
rows=$(grep -c '^| [a-z_]* | [a-z]* | ' fmea.out)
[ $rc -eq 0 ] && [ "$rows" -eq 27 ] && grep -q '^| friction_change | environment | slipping |' fmea.out && ! grep -q 'none: no detector' fmea.out &&
  grep -qE '^\| mpc_skip \| timing \| policy_late, mpc_failing \| .* \| 4 \| ' fmea.out && grep -q '^diagnostic coverage: ' fmea.out &&
  pass "fmea: one row per fault type (27), each with its detector (friction_change: slipping); mpc_skip in 4 cases; $(grep '^diagnostic' fmea.out)" || fail "fmea: exit $rc, $(cat fmea.out)"
"$T" fmea dout --json | python3 -c "
import json, sys
f = json.load(sys.stdin)
assert len(f['rows']) == 27 and 0 <= f['coverage'] <= 1
skip = [r for r in f['rows'] if r['type'] == 'mpc_skip'][0]
d = skip['detection_latency_s']
assert d['windows'] >= 1 and 0 < d['min'] <= d['median'] <= d['p95'] <= d['max'] == skip['worst_latency_s'] <= skip['latency_bound_s'], skip
assert all(0 <= r['own_passed'] <= r['cases'] for r in f['rows']) and skip['own_passed'] == skip['cases'], skip  # its own requirements held
" && pass "fmea --json: mpc_skip's detection latency distribution (min <= median <= p95 <= max <= bound)" || fail "fmea --json"
"$T" fmea nothing-here >/dev/null 2>fmea.err; rc=$?
[ $rc -eq 2 ] && grep -q "no results" fmea.err && pass "fmea of a folder without results: exit 2" || fail "fmea of nothing: exit $rc $(cat fmea.err)"

bad() {  # bad NAME PLANS_YAML EXPECTED_MESSAGE
  printf 'name: bad\nscenarios: [scen/trot_in_place.yaml]\nfault_plans:\n%s\n' "$2" >"bad_$1.yaml"
  "$T" campaign "bad_$1.yaml" -o "bad_$1" >/dev/null 2>"bad_$1.err"
  local rc=$?
  [ $rc -eq 2 ] && grep -qF "$3" "bad_$1.err" && pass "exit 2: $(head -1 "bad_$1.err")" || fail "bad $1: exit $rc, $(cat "bad_$1.err")"
}
bad range '  a: [{type: push, start: {uniform: [3, 1]}, duration: 0.1}]' "bad_range.yaml:4: faults[0].start.uniform: expected [lo, hi] with lo <= hi"
bad field '  a: [{type: {choice: [push, mpc_skip]}, start: 1, duration: 0.1}]' "bad_field.yaml:4: faults[0].type: cannot be drawn"
bad repeat '  a: [{type: mpc_skip, start: 0.1, duration: 0.2, repeat: {every: 0.1, count: 2}}]' "bad_repeat.yaml:4: faults[0].repeat.every: the fault repeats before it ends"
bad from '  a: {combine: 2, from: [nothing, mpc_skip]}' "bad_from.yaml:4: fault_plans.a.from[0]: 'nothing' is neither a plan"
bad neutral '  a: {combine: 2, from: [push, mpc_skip], start: 0.1, duration: 0.1}' "the fault type push does nothing at its defaults"

section "--goldens: a case whose log differs from its golden fails, with verify's verdict"
mkdir -p g/golden g/scenarios
cp "$SRC/golden/drop_settle.mcap" g/golden/
ln -s "$SRC/scenarios/robots" g/scenarios/robots
sed 's/kp: 300/kp: 299/' "$SRC/scenarios/drop_settle.yaml" >g/scenarios/drop_settle.yaml
ghash=$("$T" info --json g/golden/drop_settle.mcap | sed -n 's/.*"hash":"\([0-9a-f]*\)".*/\1/p')
printf 'format: 1\ngoldens:\n  - {scenario: scenarios/drop_settle.yaml, log: drop_settle.mcap, seed: 3, hash: "%s"}\n' "$ghash" >g/golden/MANIFEST.yaml
"$T" campaign --goldens --manifest g/golden/MANIFEST.yaml -o gout >gout.out 2>&1
rc=$?
line=$(python3 -c "import json; r=json.loads(open('gout/results.jsonl').readline()); print(r['id'], r['status'], r['verify'])" 2>&1)
# The same build: the platform part of the fingerprints agrees (verify then
# compares bit for bit and names the field; across builds, it replays).
platform() { "$T" info --json "$1" | python3 -c "import json, sys; f = json.load(sys.stdin)['fingerprint']; print(sorted((k, v) for k, v in f.items() if k not in ('terrace_version', 'git_commit', 'cpu_model')))"; }
same_build=$([ "$(platform g/golden/drop_settle.mcap)" = "$(platform gout/logs/golden.drop_settle.mcap)" ] && echo yes)
if [ $rc -eq 1 ] && [[ "$line" == "golden.drop_settle failed verify: FAILED"* ]] && { [ -z "$same_build" ] || [[ "$line" == *"first divergence at t="*", channel "*", field "* ]]; }; then
  pass "exit 1; $line"
else
  fail "golden case with a changed gain: exit $rc, $line"
fi
grep -q 'message="failed: golden"' gout/junit.xml && pass "its JUnit failure names the golden" || fail "junit: $(grep -A2 testcase gout/junit.xml | head -5)"

section "requirements: the verdicts in the results; a violated one fails its case"
cat >reqs.yaml <<'EOF'
requirements:
  - {id: REQ-STUCK, when: {fault: contact_false}, conditions: [contact_implausible], within: 0.6, no_fall: true}
  - {id: REQ-TIGHT, when: {fault: contact_false}, conditions: [contact_implausible], within: 0.001}
EOF
cat >req.yaml <<'EOF'
name: req
scenarios: ["scen/trot_*.yaml"]
seeds: [1]
duration: 2.5
requirements: reqs.yaml
judge: requirements
fault_plans:
  stuck: [{type: contact_false, target: LF, start: 1.0, duration: 1.0}]
EOF
"$T" campaign req.yaml -o rout >rout.txt 2>&1
rc=$?
python3 - rout/results.jsonl >req.txt <<'PY'
import json, sys
for line in open(sys.argv[1]):
    c = json.loads(line)
    print(c["passed"], " ".join(f"{r['id']}={r['verdict']}:{r['measured']}" for r in c["requirements"]))
PY
line=$(cat req.txt)
case "$line" in
  "False REQ-STUCK=pass:0."*" REQ-TIGHT=fail:0."*) pass "exit $rc; $line" ;;
  *) fail "requirements in the results: exit $rc, '$line'" ;;
esac
[ $rc -eq 1 ] && pass "a failed requirement fails the campaign (exit 1)" || fail "exit $rc, expected 1"
grep -q 'message="failed: REQ-TIGHT"' rout/junit.xml && pass "its JUnit failure names the failed requirement" ||
  fail "junit.xml's failure message: $(grep -o 'message="[^"]*"' rout/junit.xml | head -2)"

section "every pass rate with its exact 95 % interval"
grep -qE '^trot_in_place +soft +push +2 +[0-9]+ +[0-9]+ +[0-9]+ +[0-9]+ % +[0-9]+-[0-9]+ %$' run1.out &&
  grep -qE '^all: [0-9]+ of 12 cases passed \([0-9]+ %; 95 % interval [0-9.]+-[0-9.]+ %, Clopper-Pearson\)' run1.out &&
  pass "the table's rows and its total carry their intervals" || fail "table: $(tail -4 run1.out)"
grep -qE '<property name="pass_rate" value="[0-9]+/12 [0-9.]+ \[[0-9.]+, [0-9.]+\]"/>' out/junit.xml &&
  grep -qE '<property name="pass_rate.trot_in_place.soft.push" value="[0-9]+/2 ' out/junit.xml &&
  pass "junit.xml's properties carry every pass rate with its interval" || fail "junit pass_rate properties: $(grep pass_rate out/junit.xml | head -3)"

section "build identity: every result and junit.xml name the build"
python3 - out/results.jsonl <<'PY' && pass "every result names its build (version, commit, dirty, fingerprint, binary)" || fail "a result without its build"
import json, sys
for line in open(sys.argv[1]):
    b = json.loads(line)["build"]
    assert set(b) == {"version", "commit", "dirty", "fingerprint", "binary"}, b
    assert len(b["fingerprint"]) == 16 and len(b["binary"]) == 16, b
PY
grep -qE '<property name="build" value="[0-9.]+ [0-9a-f]{40}(-dirty)? binary [0-9a-f]{16}"/>' out/junit.xml &&
  grep -qE '<property name="fingerprints" value="[0-9a-f]{16}( [0-9a-f]{16})*"/>' out/junit.xml &&
  pass "junit.xml's properties name the build" || fail "junit.xml properties: $(grep property out/junit.xml)"

section "another binary resuming a folder: refused unless --restart or --allow-mixed-builds"
cp "$T" ./terrace_other && printf 'x' >>./terrace_other  # another binary: its bytes differ, it runs the same
./terrace_other campaign small.yaml -o out -j 2 >mixed.out 2>&1
rc=$?
[ $rc -eq 2 ] && grep -q "holds results of another build" mixed.out && grep -q -- "--allow-mixed-builds" mixed.out &&
  pass "refused (exit 2), naming --restart and --allow-mixed-builds" || fail "another binary resumed: exit $rc, $(tail -2 mixed.out)"
./terrace_other campaign small.yaml -o out -j 2 --allow-mixed-builds >mixed.out 2>&1
rc=$?
n=$(python3 -c "import json; print(len(json.load(open('out/campaign.json'))['builds']))")
[ $rc -le 1 ] && [ "$n" -eq 2 ] && pass "--allow-mixed-builds: resumed, campaign.json lists both builds" || fail "mixed: exit $rc, $n builds"

section "one campaign per folder at a time"
"$T" campaign small.yaml -o locked -j 1 --restart >lock1.out 2>&1 &
pid=$!
for _ in $(seq 100); do [ -f locked/.lock ] && break; sleep 0.05; done
"$T" campaign small.yaml -o locked -j 1 >lock2.out 2>&1
rc=$?
wait $pid
[ $rc -eq 2 ] && grep -q "another campaign is running in locked (pid $pid)" lock2.out && pass "the second is refused (exit 2), naming the first's pid" ||
  fail "a second campaign in the same folder: exit $rc, $(cat lock2.out)"

section "--retry errors: only the cases without a verdict run again"
"$T" campaign edge.yaml -o edge --retry errors >retry.out 2>&1
rc=$?
grep -q -- "--retry errors: 2 case(s) without a verdict run again" retry.out && grep -q "(2 run now" retry.out &&
  pass "the timeout and the error case run again, nothing else" || fail "--retry errors: exit $rc, $(tail -3 retry.out)"

section "the binary deleted while the campaign runs: every case still runs with it"
cp "$T" ./terrace_copy
./terrace_copy campaign small.yaml -o moved -j 1 >moved.out 2>&1 &
pid=$!
for _ in $(seq 100); do [ -s moved/results.jsonl ] && break; sleep 0.1; done
rm -f ./terrace_copy
wait $pid
rc=$?
results moved/results.jsonl >moved.txt 2>/dev/null
[ $rc -eq 0 ] && [ "$(grep -c ' passed ' moved.txt)" -eq $CASES ] && pass "all $CASES cases passed after the binary was removed" ||
  fail "exit $rc, $(grep -vc ' passed ' moved.txt) of $(wc -l <moved.txt) cases not passed: $(grep -v ' passed ' moved.txt | head -2)"

section "an input file edited while the campaign runs: no case starts after it, exit 2"
mkdir -p edited
cp scen/trot_in_place.yaml edited/trot_in_place.yaml
printf 'name: edited\nscenarios: [edited/trot_in_place.yaml]\nseeds: [1, 2, 3, 4, 5, 6]\nduration: 0.6\n' >edit.yaml
"$T" campaign edit.yaml -o edit_out -j 1 >edit.out 2>edit.err &
pid=$!
for _ in $(seq 200); do [ -n "$(ls edit_out/cases 2>/dev/null)" ] && break; sleep 0.05; done
echo "# edited" >>edited/trot_in_place.yaml
wait $pid
rc=$?
ran=$(wc -l <edit_out/results.jsonl 2>/dev/null || echo 0)
[ $rc -eq 2 ] && grep -q "edited/trot_in_place.yaml changed while the campaign ran" edit.err && [ "$ran" -lt 6 ] &&
  pass "exit 2 naming the file; $ran of 6 cases ran, no case started after the edit" || fail "exit $rc, $ran cases: $(cat edit.err)"
"$T" campaign edit.yaml -o edit_out -j 1 >edit2.out 2>&1
rc=$?
[ $rc -eq 2 ] && grep -q "holds results of other inputs" edit2.out && pass "resuming with the edited file is refused" || fail "resume after the edit: exit $rc, $(tail -2 edit2.out)"

finish
