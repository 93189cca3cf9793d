#!/usr/bin/env bash
# cli_exit_codes: the exit-code contract (0 ok, 1 differs, 2 bad usage / bad input
# file, 3 bad log) for usage errors, bad scenarios and robots, and verify/diff.
#   exit_codes.sh TERRACE_BINARY SOURCE_DIR
#   - bad usage -> 2: unknown subcommand, unknown flag, missing required arguments,
#     `run` with both SCENARIO and --resume (and with neither), bad option values;
#   - bad scenario (unknown key, wrong type, out-of-range value, YAML syntax error,
#     duplicate key) -> 2 with "terrace run: FILE:LINE: KEY: what" (syntax errors:
#     "FILE:LINE: ..."), and no file at the --record path;
#   - missing robot file, URDF without a required joint -> 2, the message names the
#     file (and the joint), no --record file;
#   - verify of a log against itself -> 0; against another --seed -> 1 with
#     "first divergence at t=... channel /..."; diff likewise.
# Set KEEP_WORK=1 to keep the scratch folder.
set -u -o pipefail
T=${1:-} SRC=${2:-}
source "$(dirname "$0")/lib.sh"
cd "$WORK" || exit 1

# expect_exit WANT DESCRIPTION ARGS...: runs terrace ARGS, checks the exit code (no crash).
expect_exit() {
  local want=$1 what=$2
  shift 2
  run_cmd out.txt err.txt "$T" "$@"
  if [ -n "$CRASH" ]; then
    fail "$what: $CRASH" "terrace $*"
    return 1
  fi
  if [ "$RC" -ne "$want" ]; then
    fail "$what: exit $RC, want $want (stderr: $(head -c 300 err.txt | tr '\n' ' '))" "terrace $*"
    return 1
  fi
  pass "$what -> $want"
}

section "making a short log (drop_settle.yaml --duration 1)"
expect_exit 0 "run drop_settle --duration 1" run "$SRC/scenarios/drop_settle.yaml" --duration 1 --record a.mcap --quiet
expect_exit 0 "run drop_settle --duration 1 again" run "$SRC/scenarios/drop_settle.yaml" --duration 1 --record a2.mcap --quiet
expect_exit 0 "run drop_settle --duration 1 --seed 99" run "$SRC/scenarios/drop_settle.yaml" --duration 1 --seed 99 --record seed99.mcap --quiet
[ -s a.mcap ] && [ -s seed99.mcap ] || { fail "the logs were not written"; finish; }

section "bad usage -> 2"
expect_exit 2 "no subcommand"
expect_exit 2 "unknown subcommand 'bogus'" bogus a.mcap
expect_exit 2 "unknown flag for run" run "$SRC/scenarios/drop_settle.yaml" --bogus
expect_exit 2 "unknown flag for info" info a.mcap --bogus
expect_exit 2 "info without LOG" info
expect_exit 2 "verify without --golden" verify a.mcap
expect_exit 2 "verify without LOG" verify --golden a.mcap
expect_exit 2 "diff with one log" diff a.mcap
expect_exit 2 "export without --channel" export a.mcap
expect_exit 2 "export without LOG" export --channel /sensors/imu
expect_exit 2 "export --format xml" export a.mcap --channel /sensors/imu --format xml
expect_exit 2 "export of a channel the log does not have" export a.mcap --channel /no/such/topic
expect_exit 2 "replay without LOG" replay
expect_exit 2 "run with both SCENARIO and --resume" run "$SRC/scenarios/drop_settle.yaml" --resume snap.bin --record both.mcap
[ -e both.mcap ] && fail "run with both SCENARIO and --resume left both.mcap behind"
expect_exit 2 "run with neither SCENARIO nor --resume" run --duration 1
expect_exit 2 "run --compression lz4" run "$SRC/scenarios/drop_settle.yaml" --compression lz4
expect_exit 2 "run --duration 0" run "$SRC/scenarios/drop_settle.yaml" --duration 0 --record d0.mcap
[ -e d0.mcap ] && fail "run --duration 0 left d0.mcap behind"
expect_exit 2 "run --duration abc" run "$SRC/scenarios/drop_settle.yaml" --duration abc
expect_exit 2 "run --seed abc" run "$SRC/scenarios/drop_settle.yaml" --seed abc
# A negative seed is not a seed: the scenario file rejects `seed: -1` (range [0, 2^53]),
# the command line must not wrap it to 18446744073709551615.
expect_exit 2 "run --seed -1" run "$SRC/scenarios/drop_settle.yaml" --seed -1 --duration 0.01 --record neg.mcap --quiet
[ -e neg.mcap ] && fail "run --seed -1 wrote neg.mcap (seed $("$T" info neg.mcap 2>/dev/null | sed -n 's/.*seed \([0-9]*\).*/\1/p'))" \
  "terrace run scenarios/drop_settle.yaml --seed -1 --duration 0.01 --record neg.mcap --quiet; terrace info neg.mcap"
expect_exit 2 "run --zstd-level 30" run "$SRC/scenarios/drop_settle.yaml" --zstd-level 30
expect_exit 2 "run --record into a missing folder" run "$SRC/scenarios/drop_settle.yaml" --duration 0.01 --record "$WORK/no/such/dir/x.mcap"
expect_exit 2 "run of a missing scenario file" run "$WORK/missing.yaml" --record missing.mcap
grep -q "$WORK/missing.yaml" err.txt && pass "the message names missing.yaml" || fail "no mention of the missing scenario file: $(cat err.txt)"

section "bad scenarios and robots -> 2, 'FILE:LINE: KEY: what', no log left behind"
mkdir -p sc
cp "$SRC/scenarios/stand.yaml" sc/base.yaml
cp "$SRC/scenarios/robots/quadruped.urdf" sc/quadruped.urdf
# The scenario's robot: path is relative to the scenario's folder.
sed -i 's#^robot: .*#robot: quadruped.urdf#' sc/base.yaml
expect_exit 0 "the unmodified copy runs" run sc/base.yaml --duration 0.05 --record sc/ok.mcap --quiet
line_of() { grep -n -m1 -- "$1" sc/base.yaml | cut -d: -f1; }

# bad_scenario NAME EXPECTED_STDERR_REGEX PYTHON_REPLACE_FROM PYTHON_REPLACE_TO
# Writes sc/NAME.yaml = base.yaml with the first FROM replaced by TO, runs it, and wants exit 2,
# stderr matching the regex, and no sc/NAME.mcap.
bad_scenario() {
  local name=$1 want=$2 from=$3 to=$4
  python3 - "$from" "$to" sc/base.yaml "sc/$name.yaml" <<'EOF'
import sys
frm, to, src, dst = sys.argv[1:]
s = open(src).read()
if frm not in s:
    sys.exit("exit_codes.sh: %r not found in %s" % (frm, src))
open(dst, "w").write(s.replace(frm, to, 1))
EOF
  local repro="(scenarios/stand.yaml with '${from//$'\n'/\\n}' -> '${to//$'\n'/\\n}', robot: beside it) terrace run sc/$name.yaml --record sc/$name.mcap"
  run_cmd "sc/$name.out" "sc/$name.err" "$T" run "sc/$name.yaml" --duration 0.05 --record "sc/$name.mcap" --quiet
  if [ -n "$CRASH" ]; then
    fail "$name: $CRASH" "$repro"
  elif [ "$RC" -ne 2 ]; then
    fail "$name: exit $RC, want 2 (stderr: $(head -c 300 "sc/$name.err"))" "$repro"
  else
    pass "$name: exit 2"
  fi
  if grep -qE -- "$want" "sc/$name.err"; then
    pass "$name: $(head -1 "sc/$name.err")"
  else
    fail "$name: stderr does not match /$want/: $(head -c 300 "sc/$name.err")" "$repro"
  fi
  if [ -e "sc/$name.mcap" ]; then
    fail "$name: sc/$name.mcap exists: the run wrote a log although the scenario is bad" "$repro"
  else
    pass "$name: no sc/$name.mcap left behind"
  fi
}

L=$(line_of '^  kd:')
bad_scenario unknown_key "^terrace run: sc/unknown_key\.yaml:$((L + 1)): controller\.kdd: unknown key" \
  "  kd: 8" "  kd: 8
  kdd: 3"
L=$(line_of '^name:')
bad_scenario unknown_top_key "^terrace run: sc/unknown_top_key\.yaml:$((L + 1)): colour: unknown key" \
  "name: stand" "name: stand
colour: red"
L=$(line_of '^  kp:')
bad_scenario wrong_type "^terrace run: sc/wrong_type\.yaml:$L: controller\.kp: expected a number" \
  "  kp: 300" "  kp: fast"
L=$(line_of '^  base_position:')
bad_scenario wrong_type_list "^terrace run: sc/wrong_type_list\.yaml:$L: initial\.base_position: expected a list of 3 numbers" \
  "  base_position: [0.0, 0.0, 0.252]" "  base_position: [0.0, 0.252]"
L=$(line_of '^  kp:')
bad_scenario out_of_range "^terrace run: sc/out_of_range\.yaml:$L: controller\.kp: value 99999 out of range" \
  "  kp: 300" "  kp: 99999"
L=$(line_of '^duration:')
bad_scenario out_of_range_duration "^terrace run: sc/out_of_range_duration\.yaml:$L: duration: value -1 out of range" \
  "duration: 12.0" "duration: -1"
L=$(line_of '^  kp:')
bad_scenario yaml_syntax "^terrace run: sc/yaml_syntax\.yaml:$((L + 1)): YAML syntax error" \
  "  kp: 300" "  kp: 300
 kx: 1"
# YAML mapping keys are unique; a second `seed:` must not be silently ignored (or used).
L=$(line_of '^seed:')
bad_scenario duplicate_key "^terrace run: sc/duplicate_key\.yaml:($L|$((L + 1))): seed: .*(duplicate|twice|more than once|repeated)" \
  "seed: 1" "seed: 1
seed: 2"
bad_scenario missing_robot "cannot open robot description" \
  "robot: quadruped.urdf" "robot: no_such_robot.urdf"
grep -q "sc/no_such_robot.urdf" sc/missing_robot.err && pass "missing_robot: the message names sc/no_such_robot.urdf" ||
  fail "missing_robot: the message does not name sc/no_such_robot.urdf: $(cat sc/missing_robot.err)"

# A URDF without one of the joints the stack needs (RH_KFE renamed).
sed 's/name="RH_KFE"/name="RH_KNEE"/' sc/quadruped.urdf >sc/no_joint.urdf
grep -q 'RH_KNEE' sc/no_joint.urdf || fail "could not write the URDF without RH_KFE"
bad_scenario urdf_missing_joint "^terrace run: sc/no_joint\.urdf: missing joint 'RH_KFE'" \
  "robot: quadruped.urdf" "robot: no_joint.urdf"
# The same URDF given by absolute path.
bad_scenario urdf_missing_joint_abs "^terrace run: $WORK/sc/no_joint\.urdf: missing joint 'RH_KFE'" \
  "robot: quadruped.urdf" "robot: $WORK/sc/no_joint.urdf"

section "conventions: --version, list options that take one value, a run that fails -> 1"
expect_exit 0 "--version" --version
grep -qE "^terrace [0-9]+\.[0-9]+\.[0-9]+" out.txt && grep -qE "^commit [0-9a-f]{40}|^commit unknown" out.txt &&
  grep -qE "^fingerprint [0-9a-f]{16} " out.txt && pass "--version names the version, the commit and the fingerprint" ||
  fail "--version output: $(head -c 300 out.txt)" "terrace --version"
# --set and --fault take one value each: the scenario after them is the positional argument.
expect_exit 0 "run --set KEY=VALUE SCENARIO (the scenario is not swallowed)" \
  run --set controller.kp=300 --fault '{type: push, start: 0.02, duration: 0.01, parameters: {force: [0, 1, 0]}}' \
  "$SRC/scenarios/drop_settle.yaml" --duration 0.05 --quiet
expect_exit 2 "run --fault with two values for one flag" run --fault '{type: push, start: 0.02, duration: 0.01}' \
  '{type: push, start: 0.03, duration: 0.01}' "$SRC/scenarios/drop_settle.yaml" --duration 0.05 --quiet
# A criterion the run cannot meet (a 1 µm height bound): the run completes, writes its log, and exits 1.
expect_exit 1 "run that fails a criterion" run "$SRC/scenarios/drop_settle.yaml" --duration 1.5 --set "criteria[1].limit=1e-6" \
  --record failing.mcap
grep -q "passed=no failed=max_base_height_error" out.txt && pass "its summary line names the failed criterion" ||
  fail "summary line: $(cat out.txt)" "terrace run scenarios/drop_settle.yaml --duration 1.5 --set 'criteria[1].limit=1e-6'"
[ -s failing.mcap ] && pass "the failing run kept its log" || fail "no failing.mcap"
"$T" --help >help.txt 2>&1
grep -q "^Exit codes" help.txt && grep -q "^  4  an environment or internal failure" help.txt && pass "--help lists the exit codes" ||
  fail "--help lacks the exit-code table" "terrace --help"

section "verify / diff: same log -> 0, another seed -> 1 with the first divergence"
expect_exit 0 "verify a log against itself" verify a.mcap --golden a.mcap
expect_exit 0 "verify a log against a second identical run" verify a2.mcap --golden a.mcap
grep -q "bit for bit" out.txt && pass "verify says 'bit for bit'" || fail "verify OK output lacks 'bit for bit': $(cat out.txt)"
expect_exit 0 "diff of two identical runs" diff a.mcap a2.mcap
for cmd in verify diff; do
  if [ $cmd = verify ]; then args=(verify seed99.mcap --golden a.mcap); else args=(diff seed99.mcap a.mcap); fi
  expect_exit 1 "$cmd against a run with --seed 99" "${args[@]}"
  if grep -qE "first divergence at t=[0-9.e+-]+ ns \([0-9.e+-]+ s\), channel /[a-z_/]+, field " out.txt; then
    pass "$cmd names the first divergence: $(grep -o 'first divergence.*' out.txt | cut -c1-120)"
  else
    fail "$cmd output lacks 'first divergence at t=... channel /..., field ...': $(head -c 300 out.txt err.txt)" \
      "terrace run scenarios/drop_settle.yaml --duration 1 --seed 99 --record b.mcap; terrace run scenarios/drop_settle.yaml --duration 1 --record a.mcap; terrace ${args[*]/seed99/b}"
  fi
done

finish
