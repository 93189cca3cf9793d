#!/usr/bin/env bash
# cli_exit_table: every subcommand through every exit code it can give
# (engine/core/exit_code.hpp; README.md's table):
#   0 ok · 1 the behaviour failed or differs · 2 bad usage or input · 3 a bad log · 4 environment/internal.
# One row per (subcommand, code) with the smallest command that gives it. What a
# command cannot give is listed at the end with the reason. bisect's rows need a
# repository of commits and builds: tests/cli/bisect.sh walks 0, 1, 2 and 4.
#   exit_table.sh TERRACE_BINARY SOURCE_DIR
set -u -o pipefail
T=${1:-} SRC=${2:-}
source "$(dirname "$0")/lib.sh"
cd "$WORK" || exit 1

# row CODE WHAT ARGS...: terrace ARGS must exit CODE (and never crash).
# row_env VAR=VALUE CODE WHAT ARGS...: the same with VAR set for terrace alone.
row() { row_env "TERRACE_EXIT_TABLE=1" "$@"; }
row_env() {
  local env=$1 want=$2 what=$3
  shift 3
  run_cmd out.txt err.txt env "$env" "$T" "$@"
  if [ -n "$CRASH" ]; then
    fail "$what: $CRASH" "terrace $*"
  elif [ "$RC" -ne "$want" ]; then
    fail "$what: exit $RC, want $want: $(head -c 300 err.txt out.txt | tr '\n' ' ')" "terrace $*"
  else
    local name=${1:-(none)}
    [ "$name" = golden ] && name="golden $2"
    pass "$(printf '%-20s %s  %s' "$name" "$want" "$what")"
  fi
}

section "fixtures"
ln -s "$SRC/scenarios" scenarios  # the manifests' scenario paths are relative to the repository
D=$SRC/scenarios/drop_settle.yaml
"$T" run "$D" --duration 1 --record ok.mcap --quiet
"$T" run "$D" --duration 1 --seed 99 --record seed99.mcap --quiet
head -c $(($(stat -c %s ok.mcap) / 2)) ok.mcap >cut.mcap
"$T" run "$D" --duration 1 --compression none --record none.mcap --quiet
$TOOL flip none.mcap corrupt.mcap $(($(stat -c %s none.mcap) / 2)) 3 >/dev/null
"$T" run "$SRC/scenarios/trot_flat.yaml" --duration 0.5 --set timing.mpc.latency_ms=12 --record slow.mcap --quiet
printf 'name: bad\nseed: 1\nnot_a_key: 3\n' >bad.yaml
printf 'requirements:\n  - {id: X, when: {fault: nope}}\n' >bad_req.yaml
mkdir -p g
cp "$SRC/golden/drop_settle.mcap" g/
python3 - "$SRC/golden/MANIFEST.yaml" g/MANIFEST.yaml <<'PY'
import sys
text = open(sys.argv[1]).read()
head, *blocks = text.split("\n  - ")
open(sys.argv[2], "w").write(head + "".join("\n  - " + b for b in blocks if "log: drop_settle.mcap" in b))
PY
mkdir -p gbad && cp g/* gbad/ && sed -i 's/^    hash: .*/    hash: "00000000000000000000000000000000"/; s/^    commit: .*/    commit: unknown/' gbad/MANIFEST.yaml
cat >c.yaml <<EOF
name: tiny
scenarios: [$D]
duration: 0.3
EOF
cat >cfail.yaml <<EOF
name: tinyfail
scenarios: [$D]
duration: 1.5
variants:
  strict: {"criteria[1].limit": 1e-6}
EOF
"$T" keygen -o key --name tester >/dev/null
[ -s ok.mcap ] && [ -s slow.mcap ] && [ -s key ] && pass "ok.mcap, seed99.mcap, cut.mcap, slow.mcap, g/, key" || { fail "fixtures"; finish; }

section "subcommand  code  what gives it"
row 0 "a run that passes" run "$D" --duration 0.2 --quiet
row 1 "a run that fails a criterion" run "$D" --duration 1.5 --set "criteria[1].limit=1e-6" --quiet
row 2 "a scenario with an unknown key" run bad.yaml
row 0 "a log against itself" verify ok.mcap --golden ok.mcap
row 1 "another seed" verify seed99.mcap --golden ok.mcap
row 2 "no --golden" verify ok.mcap
row 3 "a truncated log" verify cut.mcap --golden ok.mcap
row 0 "two identical logs" diff ok.mcap ok.mcap
row 1 "another seed" diff ok.mcap seed99.mcap --first
row 2 "one log" diff ok.mcap
row 3 "a truncated log" diff ok.mcap cut.mcap
row 0 "a log" info ok.mcap
row 2 "no log" info
row 3 "a truncated log" info cut.mcap
row 0 "a channel" export ok.mcap --channel /sensors/imu --format jsonl -o imu.jsonl
row 2 "a channel the log lacks" export ok.mcap --channel /no/such
row 3 "a truncated log" export cut.mcap --channel /sensors/imu
row 0 "its own recorded inputs" replay ok.mcap
row 2 "no log" replay
row 3 "a truncated log" replay cut.mcap
row 0 "every exercised requirement passes" check ok.mcap --requirements "$SRC/scenarios/requirements.yaml"
row 1 "a 12 ms MPC breaks its 10 ms budget" check slow.mcap --requirements "$SRC/scenarios/requirements.yaml"
row 2 "a bad requirements file" check ok.mcap --requirements bad_req.yaml
row 3 "a truncated log" check cut.mcap --requirements "$SRC/scenarios/requirements.yaml"
row 0 "a report written" report ok.mcap -o ok.html --no-images
row 2 "no -o" report ok.mcap
row 3 "a corrupt log (one bit flipped)" report corrupt.mcap -o x.html
row_env TERRACE_CHROMIUM=/bin/false 4 "--pdf where Chromium cannot print" report ok.mcap -o pdf.html --no-images --pdf
row 0 "a copy of a golden folder" fsck g
row 2 "a path that does not exist" fsck no/such/path
row 3 "a truncated log" fsck cut.mcap
row 0 "a key pair written" keygen -o key2 --name tester
row 2 "a key that exists" keygen -o key --name tester
row 0 "a log signed" sign ok.mcap --key key -o ok.signed.mcap
row 2 "a public key as the secret one" sign ok.mcap --key key.pub
row 3 "a truncated log" sign cut.mcap --key key
RUN_TIMEOUT=60 row 0 "the golden's full log, by this build" golden materialize drop_settle --dir g -o full.mcap
RUN_TIMEOUT=60 row 1 "a manifest hash nothing reproduces" golden materialize drop_settle --dir gbad -o x.mcap
row 2 "a golden the manifest lacks" golden materialize nope --dir g
RUN_TIMEOUT=60 row 0 "an unchanged golden" golden update --allow-dirty "$D" --dir g --reason unchanged
row 2 "no --reason" golden update "$D" --dir g
RUN_TIMEOUT=60 row 0 "a campaign that passes" campaign c.yaml -o camp
RUN_TIMEOUT=60 row 1 "a campaign with a failing case" campaign cfail.yaml -o campfail
row 2 "a campaign file that does not exist" campaign nope.yaml -o x
mkdir -p torn && cp camp/campaign.json torn/ && { head -1 camp/results.jsonl; echo '{"id": "x", "sta'; head -1 camp/results.jsonl; } >torn/results.jsonl
row 3 "a torn line in the middle of results.jsonl" campaign c.yaml -o torn
row_env PATH=/nonexistent 4 "--slurm where sbatch cannot run" campaign c.yaml -o slurm --slurm
row 0 "the cases a 99 % claim at 95 % needs" campaign plan --target-rate 0.99 --confidence 0.95
grep -q "^campaign plan: 299 cases with at most 0 failing" out.txt && pass "campaign plan: 299 cases (the reliability tables' figure)" ||
  fail "campaign plan: $(cat out.txt)" "terrace campaign plan --target-rate 0.99 --confidence 0.95"
row 2 "a target no finite campaign shows" campaign plan --target-rate 1
RUN_TIMEOUT=60 row 0 "a case that passes: nothing to minimize" minimize "$SRC/scenarios/stand.yaml" --duration 3 --quiet \
  --fault '{type: imu_noise, target: gyro, start: 2.5, duration: 0.3, parameters: {stddev: 0.001}}'
RUN_TIMEOUT=300 row 1 "a push that fells the robot: its minimal plan" minimize "$SRC/scenarios/stand.yaml" --duration 4 --quiet \
  --fault '{type: push, target: base, start: 2.8, duration: 0.4, parameters: {force: [0, 900, 0]}}'
RUN_TIMEOUT=60 row 2 "a criterion that does not fail" minimize "$SRC/scenarios/stand.yaml" --duration 4 --quiet --criterion no_such \
  --fault '{type: push, target: base, start: 2.8, duration: 0.4, parameters: {force: [0, 900, 0]}}'
row 0 "--version" --version
row 2 "no subcommand" 

section "what a subcommand cannot give"
cat <<'EOF'
   run 3: it reads no log (a bad snapshot to resume is a bad input file: 2).
   run 4, verify 4, diff 4, info 1/4, export 1/4, replay 4, check 4, fsck 1/4, keygen 1/3/4, sign 1/4:
      nothing these do depends on the environment beyond their files (a crash would be 128+signal,
      which the suite's sanitizer build rules out); info, export, fsck, keygen and sign judge no behaviour.
   replay 1: needs a log whose recorded outputs another stack made (test_cross_build replays the x87 build's).
   golden update 1/3/4: a changed hash rewrites the golden (0); a bad log it made itself is 3 (never seen);
      minimize 3/4, golden materialize 3/4: a trial or a commit that cannot run (tests/cli/minimize.sh,
      bisect.sh's deadlines give the same path).
   bisect: 0, 1, 2 and 4 in tests/cli/bisect.sh (it needs a repository of commits to build).
EOF
finish
