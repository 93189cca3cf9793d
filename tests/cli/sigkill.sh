#!/usr/bin/env bash
# cli_sigkill: a run killed with SIGKILL leaves a log whose complete chunks are usable.
#   sigkill.sh TERRACE_BINARY SOURCE_DIR
# Starts `terrace run scenarios/stand.yaml --duration 60 --record LOG --quiet`, waits
# until LOG holds a few flushed chunks (chunks reach the disk at least every 1 s of
# logical time), kills it with SIGKILL, then checks:
#   - the killed log is a byte prefix of an uninterrupted run's log (same command line);
#   - `info --json` exits 3, status "truncated", and counts exactly the messages (> 0)
#     and chunks of the complete chunks on disk;
#   - `export --channel /sim/ground_truth --format csv` exits 3, prints the rows of the
#     complete chunks (> 0 data rows), and they are the first rows of the uninterrupted
#     run's export (same header, same values);
#   - `verify` of the killed log against the uninterrupted one exits 3.
# Set KEEP_WORK=1 to keep the scratch folder.
set -u -o pipefail
T=${1:-} SRC=${2:-}
source "$(dirname "$0")/lib.sh"

SCEN="$SRC/scenarios/stand.yaml"
TOPIC=/sim/ground_truth
RUN=("$T" run "$SCEN" --duration 60 --quiet)
MIN_BYTES=${SIGKILL_MIN_BYTES:-600000} # a few chunks of stand.yaml (~170 kB per logical second)
cd "$WORK" || exit 1

section "start ${RUN[*]} --record killed.mcap, wait for >= $MIN_BYTES bytes, kill -9"
"${RUN[@]}" --record killed.mcap &
pid=$!
deadline=$((SECONDS + 30))
while :; do
  size=$(stat -c %s killed.mcap 2>/dev/null || echo 0)
  [ "$size" -ge "$MIN_BYTES" ] && break
  if ! kill -0 "$pid" 2>/dev/null; then
    wait "$pid"
    fail "the run ended (exit $?) before its log reached $MIN_BYTES bytes (it has $size)" "${RUN[*]} --record killed.mcap"
    finish
  fi
  if [ $SECONDS -ge $deadline ]; then
    kill -9 "$pid" 2>/dev/null
    wait "$pid" 2>/dev/null
    fail "the log did not reach $MIN_BYTES bytes within 30 s (it has $size): are chunks not flushed every logical second?" "${RUN[*]} --record killed.mcap"
    finish
  fi
  sleep 0.01
done
kill -9 "$pid"
wait "$pid" 2>/dev/null
rc=$?
if [ $rc -ne 137 ]; then
  fail "the run was not killed by SIGKILL (exit $rc; it must still have been running 60 logical seconds in)"
  finish
fi
size=$(stat -c %s killed.mcap)
pass "killed at $size bytes"

section "uninterrupted reference run (same command line)"
if ! timeout 60 "${RUN[@]}" --record full.mcap || [ ! -s full.mcap ]; then
  fail "the uninterrupted run failed" "${RUN[*]} --record full.mcap"
  finish
fi
pass "full.mcap: $(stat -c %s full.mcap) bytes"
if cmp -s -n "$size" killed.mcap full.mcap; then
  pass "the killed log is a byte prefix of the uninterrupted log (deterministic writer)"
else
  fail "the killed log is not a byte prefix of the uninterrupted one: $(cmp -n "$size" killed.mcap full.mcap 2>&1)" \
    "${RUN[*]} --record a.mcap & sleep 0.3; kill -9 \$!; ${RUN[*]} --record b.mcap; cmp a.mcap b.mcap"
fi

# What the complete chunks on disk hold (from the reference log's chunk table: same bytes).
read -r _ want_msgs want_rows want_chunks < <($TOOL cut-expect full.mcap "$TOPIC" "$size")
echo "   the first $size bytes hold $want_chunks complete chunks: $want_msgs messages, $want_rows $TOPIC rows"
if [ "$want_chunks" -lt 2 ]; then
  fail "fewer than 2 complete chunks on disk at $size bytes; raise SIGKILL_MIN_BYTES"
fi

section "info --json on the killed log: exit 3, status truncated, the complete chunks' messages counted"
repro="${RUN[*]} --record killed.mcap & (wait until it is ~${MIN_BYTES} bytes); kill -9 \$!; $T info --json killed.mcap"
run_cmd info.json info.err "$T" info --json killed.mcap
if [ -n "$CRASH" ]; then
  fail "info: $CRASH" "$repro"
elif [ "$RC" -ne 3 ]; then
  fail "info exited $RC, want 3: $(head -c 300 info.err)" "$repro"
else
  pass "info exits 3"
fi
status=$(grep -o '"status":"[^"]*"' info.json | head -1)
msgs=$(grep -o '"messages":[0-9]*' info.json | head -1 | cut -d: -f2)
chunks=$(grep -o '"chunks":[0-9]*' info.json | head -1 | cut -d: -f2)
if [ "$status" = '"status":"truncated"' ]; then pass 'status "truncated"'; else
  fail "info --json status is ${status:-missing}, want \"truncated\"" "$repro"
fi
if grep -qE "^terrace info: killed\.mcap: truncated at byte [0-9]+ \(" info.err; then
  pass "stderr: $(head -1 info.err)"
else
  fail "info stderr does not say 'killed.mcap: truncated at byte N (RECORD)': $(head -c 300 info.err)" "$repro"
fi
if [ "${msgs:-0}" -gt 0 ] && [ "$msgs" = "$want_msgs" ]; then
  pass "messages = $msgs (all of the complete chunks)"
else
  fail "info --json messages = ${msgs:-missing}, want $want_msgs (the messages of the $want_chunks complete chunks)" "$repro"
fi
if [ "${chunks:-x}" = "$want_chunks" ]; then
  pass "chunks = $chunks"
else
  fail "info --json chunks = ${chunks:-missing} for a log whose $want_chunks complete chunks it read (messages = ${msgs:-?}); want $want_chunks" "$repro"
fi

section "export $TOPIC --format csv on the killed log: exit 3, the complete chunks' rows, a prefix of the full run's rows"
repro="${RUN[*]} --record killed.mcap & (wait until it is ~${MIN_BYTES} bytes); kill -9 \$!; $T export killed.mcap --channel $TOPIC --format csv"
run_cmd killed.csv export.err "$T" export killed.mcap --channel "$TOPIC" --format csv
if [ -n "$CRASH" ]; then
  fail "export: $CRASH" "$repro"
elif [ "$RC" -ne 3 ]; then
  fail "export exited $RC, want 3: $(head -c 300 export.err)" "$repro"
else
  pass "export exits 3 ($(head -1 export.err))"
fi
run_cmd full.csv full.err "$T" export full.mcap --channel "$TOPIC" --format csv
if [ "$RC" -ne 0 ]; then
  fail "export of the uninterrupted log exited $RC: $(head -c 300 full.err)" "$T export full.mcap --channel $TOPIC --format csv"
fi
lines=$(wc -l <killed.csv)
rows=$((lines > 0 ? lines - 1 : 0))
if [ "$rows" -gt 0 ] && [ "$rows" -eq "$want_rows" ]; then
  pass "$rows data rows (all of the complete chunks)"
else
  fail "export printed $rows data rows, want $want_rows (> 0: the $TOPIC messages of the complete chunks)" "$repro"
fi
if [ "$lines" -gt 0 ] && [ "$lines" -le "$(wc -l <full.csv)" ] && head -n "$lines" full.csv | cmp -s - killed.csv; then
  pass "its $lines lines equal the first $lines lines of the uninterrupted run's export"
else
  fail "the killed log's export is not a prefix of the uninterrupted run's export: $(head -n "$lines" full.csv | diff - killed.csv | head -5 | tr '\n' ' ')" \
    "$repro > a.csv; $T export full.mcap --channel $TOPIC --format csv | head -n \$(wc -l < a.csv) | diff - a.csv"
fi

section "verify killed.mcap --golden full.mcap: exit 3 (a truncated log is not comparable)"
run_cmd v.out v.err "$T" verify killed.mcap --golden full.mcap
if [ -z "$CRASH" ] && [ "$RC" -eq 3 ] && grep -q "killed.mcap: truncated at byte" v.err; then
  pass "verify exits 3: $(head -1 v.err)"
else
  fail "verify of the killed log exited $RC ${CRASH:+($CRASH)}, want 3 with 'killed.mcap: truncated at byte N': $(head -c 300 v.err)" \
    "$T verify killed.mcap --golden full.mcap"
fi

finish
