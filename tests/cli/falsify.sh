#!/usr/bin/env bash
# terrace falsify: a campaign cell's drawn fault fields searched for the
# lowest robustness of a requirement.
#   falsify.sh TERRACE_BINARY SOURCE_DIR
#   1. a lateral push on the standing robot drawn in [0, 200] N (it falls from
#      ~156 N): DIRECT finds a failing case within a budget of 10, its
#      reproduce command falls when run directly, and minimize shrinks it;
#   2. random sampling with a search seed reproduces its search;
#   3. bad input exits 2 naming what is wrong.
set -u -o pipefail
T=${1:-} SRC=${2:-}
source "$(dirname "$0")/lib.sh"
cd "$WORK" || exit 1
mkdir -p scen
cp "$SRC/scenarios/stand.yaml" scen/
ln -s "$SRC/scenarios/robots" scen/robots
cp scen/stand.yaml scen/stand_varied.yaml
sed -i 's/^name: stand$/name: stand_varied/' scen/stand_varied.yaml
printf "variations:\n  - {key: 'initial.base_position[1]', uniform: [-0.02, 0.02]}\n" >>scen/stand_varied.yaml
cat >reqs.yaml <<'EOT'
requirements:
  - {id: REQ-PUSH-NO-FALL, when: {fault: push}, no_fall: true}
EOT
cat >push.yaml <<'EOT'
name: push
scenarios: [scen/stand.yaml]
seeds: [3]
duration: 3
requirements: reqs.yaml
judge: requirements
fault_plans:
  shove: [{type: push, start: 1.5, duration: 0.3, parameters: {force: [0, {uniform: [0, 200]}, 0]}}]
EOT

section "the push that fells the standing robot, found"
"$T" falsify push.yaml --budget 10 --first-failure --json >f.json 2>f.err
rc=$?
read -r fails first runs < <(python3 -c "import json; r = json.load(open('f.json')); print(r['fails'], r['first_failure'], r['evaluations'])" 2>/dev/null)
[ $rc -eq 1 ] && [ "${fails:-}" = True ] && [ "${first:-99}" -le 10 ] && [ "$first" = "$runs" ] &&
  pass "exit 1: a failing case at run $first of 10, and the search stopped there" || fail "falsify: exit $rc, $(cat f.json f.err)"
repro=$(python3 -c "import json; print(json.load(open('f.json'))['reproduce'])")
cmd=${repro/terrace run/\"$T\" run}
eval "$cmd --quiet --summary-json direct.json" >/dev/null 2>&1
[ "$(python3 -c "import json; print(json.load(open('direct.json'))['fell'])")" = True ] && pass "its reproduce command falls, run directly" || fail "the reproduce command did not fall" "$repro"
python3 -c "import json, sys; r = json.load(open('f.json')); sys.exit(0 if 'type: push' in r['minimal_plan'] and r['minimal_reproduce'] else 1)" &&
  pass "minimize shrank it: $(python3 -c "import json; print(json.load(open('f.json'))['minimal_plan'].splitlines()[-1].strip())")" || fail "no minimal plan: $(cat f.json)"

section "the course's variations are in the box"
sed 's|scen/stand.yaml|scen/stand_varied.yaml|' push.yaml >varied.yaml
"$T" falsify varied.yaml --budget 10 --first-failure --no-minimize >v.out 2>&1
rc=$?
[ $rc -eq 1 ] && grep -q "2 drawn field(s)" v.out && grep -qF "initial.base_position[1] ~ uniform [-0.02, 0.02]" v.out && grep -q "first failure at run" v.out &&
  pass "the variation and the push: 2 fields, a failing case found ($(grep 'first failure' v.out | sed 's/.*; //'))" || fail "falsify with a variation: exit $rc, $(cat v.out)"
repro=$(grep '^reproduce: ' v.out | sed 's/^reproduce: //')
cmd=${repro/terrace run/\"$T\" run}
eval "$cmd --quiet --summary-json vdirect.json" >/dev/null 2>&1
[ "$(python3 -c "import json; print(json.load(open('vdirect.json'))['fell'])" 2>/dev/null)" = True ] && pass "its reproduce command (the variation pinned) falls" || fail "the varied case's reproduce command did not fall" "$repro"

section "random sampling: the seeded baseline"
"$T" falsify push.yaml --algorithm random --search-seed 4 --budget 6 --no-minimize --json >r1.json 2>/dev/null
"$T" falsify push.yaml --algorithm random --search-seed 4 --budget 6 --no-minimize --json >r2.json 2>/dev/null
[ -s r1.json ] && cmp -s r1.json r2.json && pass "the same search seed, the same search ($(python3 -c "import json; r = json.load(open('r1.json')); print(r['evaluations'], 'runs, best', r['best'])"))" ||
  fail "random search differs between two runs: $(cat r1.json r2.json)"

section "bad input: exit 2"
bad() {  # bad EXPECTED FILE [ARGS...]
  local want=$1 file=$2
  shift 2
  "$T" falsify "$file" --budget 3 "$@" >b.out 2>b.err
  local rc=$?
  [ $rc -eq 2 ] && grep -qF -- "$want" b.err && pass "$(head -1 b.err)" || fail "falsify $file $*: exit $rc, $(cat b.out b.err)"
}
sed '/^requirements:/d; /^judge:/d' push.yaml >noreq.yaml
bad "the campaign needs \`requirements:\`" noreq.yaml
sed 's/{uniform: \[0, 200\]}/100/' push.yaml >fixed.yaml
bad "nothing is drawn" fixed.yaml
sed 's/^seeds: \[3\]/seeds: [3]\nvariants: {a: {}, b: {controller.kd: 6}}/' push.yaml >two.yaml
bad "2 cells match" two.yaml
bad "--requirement REQ-NOPE: no such requirement" push.yaml --requirement REQ-NOPE
bad "--algorithm: annealing not in {direct,crs,random}" push.yaml --algorithm annealing
finish
