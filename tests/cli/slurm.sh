#!/usr/bin/env bash
# cli_slurm: a campaign through a real (one-node) Slurm equals the same campaign run locally.
#   slurm.sh TERRACE_BINARY SOURCE_DIR
# Starts munged (a key made here), slurmctld and slurmd on this machine from a
# slurm.conf written here (own ports, state and spool folders under the scratch
# folder; nothing under /etc is touched), runs a 4-case campaign with
# `terrace campaign --slurm`, waits for the job array, merges with --collect,
# and requires the same cases with the same log_hash as `terrace campaign` run
# locally. Stops the daemons at the end. Exits 77 (ctest: skipped) with the
# reason when Slurm's daemons are not installed or cannot start here.
set -u -o pipefail
T=${1:-} SRC=${2:-}
source "$(dirname "$0")/lib.sh"

skip() {
  echo "SKIP: $1"
  exit 77
}
for b in munged slurmctld slurmd sbatch squeue sinfo; do
  command -v $b >/dev/null || skip "$b is not installed (apt-get install slurmctld slurmd slurm-client munge; scripts/install-deps.sh does)"
done

cd "$WORK" || exit 1
chmod 755 "$WORK"
mkdir -m 700 munge state spool log
dd if=/dev/urandom of=munge/munge.key bs=1024 count=1 2>/dev/null
chmod 400 munge/munge.key
H=$(hostname -s)
P=$((20000 + RANDOM % 20000))
PIDS=()
stop() {
  for p in "${PIDS[@]}"; do kill "$p" 2>/dev/null; done
  [ -f slurmd.pid ] && kill "$(cat slurmd.pid)" 2>/dev/null
  [ -f slurmctld.pid ] && kill "$(cat slurmctld.pid)" 2>/dev/null
  [ -f munge/munged.pid ] && kill "$(cat munge/munged.pid)" 2>/dev/null
  sleep 0.5
  [ "${KEEP_WORK:-0}" = 1 ] && echo "scratch kept in $WORK" || rm -rf "$WORK"
}
trap stop EXIT

section "a one-node Slurm on $H (ports $P, $((P + 1)))"
munged -f --socket="$WORK/munge/munge.socket" --key-file="$WORK/munge/munge.key" --log-file="$WORK/log/munged.log" \
  --pid-file="$WORK/munge/munged.pid" --seed-file="$WORK/munge/munged.seed" 2>log/munged.err ||
  skip "munged does not start here: $(cat log/munged.err)"
cat >slurm.conf <<EOF
ClusterName=terrace-test
SlurmctldHost=$H
SlurmUser=$(id -un)
SlurmdUser=$(id -un)
AuthType=auth/munge
AuthInfo=socket=$WORK/munge/munge.socket
CredType=cred/munge
SlurmctldPort=$P
SlurmdPort=$((P + 1))
StateSaveLocation=$WORK/state
SlurmdSpoolDir=$WORK/spool
SlurmctldPidFile=$WORK/slurmctld.pid
SlurmdPidFile=$WORK/slurmd.pid
SlurmctldLogFile=$WORK/log/slurmctld.log
SlurmdLogFile=$WORK/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MpiDefault=none
ReturnToService=2
NodeName=$H NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=terrace Nodes=$H Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF=$WORK/slurm.conf
slurmctld -c -i 2>log/slurmctld.err || skip "slurmctld does not start here: $(cat log/slurmctld.err; tail -3 log/slurmctld.log 2>/dev/null)"
slurmd 2>log/slurmd.err || skip "slurmd does not start here: $(cat log/slurmd.err; tail -3 log/slurmd.log 2>/dev/null)"
deadline=$((SECONDS + 30))
until sinfo -h -o %t 2>/dev/null | grep -q idle; do
  [ $SECONDS -ge $deadline ] && skip "the node did not come up within 30 s: $(sinfo 2>&1; tail -3 log/slurmd.log)"
  sleep 0.5
done
pass "slurmctld and slurmd up, node idle"

mkdir -p scen && cp "$SRC/scenarios/stand.yaml" "$SRC/scenarios/trot_in_place.yaml" scen/ && ln -s "$SRC/scenarios/robots" scen/robots
cat >c.yaml <<'EOF'
name: slurm
scenarios: [scen/stand.yaml, scen/trot_in_place.yaml]
seeds: [1, 2]
duration: 0.5
EOF

section "the campaign through Slurm (--slurm, then --collect)"
"$T" campaign c.yaml -o viaslurm --slurm --partition terrace >submit.out 2>&1
rc=$?
job=$(cat viaslurm/slurm/job_id 2>/dev/null)
if [ $rc -ne 0 ] || [ -z "$job" ]; then
  fail "--slurm exited $rc: $(cat submit.out)"
  finish
fi
grep -q "#SBATCH --array=0-3" viaslurm/campaign.sbatch && pass "DIR/campaign.sbatch: a job array of 4 tasks, job $job" || fail "campaign.sbatch: $(cat viaslurm/campaign.sbatch)"
deadline=$((SECONDS + 600))
while [ -n "$(squeue -h -j "$job" 2>/dev/null)" ]; do
  [ $SECONDS -ge $deadline ] && { fail "job $job still queued or running after 600 s: $(squeue)"; finish; }
  sleep 1
done
"$T" campaign c.yaml -o viaslurm --collect >collect.out 2>&1
rc=$?
[ -f viaslurm/results.jsonl ] && [ "$(wc -l <viaslurm/results.jsonl)" -eq 4 ] && pass "--collect merged 4 case results (exit $rc)" ||
  fail "--collect: exit $rc, $(cat collect.out; cat viaslurm/slurm/*.out 2>/dev/null | tail -5)"
grep -q "testcase" viaslurm/junit.xml && pass "junit.xml written" || fail "no junit.xml after --collect"

section "the same campaign locally: the same cases, the same log hashes"
"$T" campaign c.yaml -o local -j 2 >local.out 2>&1
hashes() { python3 -c "import json,sys; [print(r['id'], r['status'], r['log_hash']) for r in sorted(map(json.loads, open(sys.argv[1])), key=lambda r: r['id'])]" "$1"; }
if diff <(hashes local/results.jsonl) <(hashes viaslurm/results.jsonl) >diff.out; then
  pass "Slurm and local results agree case by case: $(hashes local/results.jsonl | tr '\n' ';')"
else
  fail "Slurm and local results differ: $(cat diff.out)"
fi
finish
