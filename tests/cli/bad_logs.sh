#!/usr/bin/env bash
# cli_bad_logs: terrace info / verify / export on damaged logs.
#   bad_logs.sh TERRACE_BINARY SOURCE_DIR
# Makes two short logs (drop_settle, 2 s so that they hold two chunks; zstd and
# uncompressed), then:
#   1. truncates them at every offset of the first 300 bytes (once: both logs share
#      those bytes), 100 offsets spread over each log, both sides of each chunk end,
#      inside the footer and at size-1: info --json, verify (against the intact log)
#      and export --channel /sensors/imu must each exit 3 within 10 s, never crash,
#      and say "terrace CMD: PATH: truncated at byte N (RECORD): ..."; info --json
#      must report status "truncated" and exactly the messages of the chunks complete
#      before the cut; export must print exactly those chunks' /sensors/imu rows;
#   2. flips one bit at 110 + 70 spread offsets plus the opcode/length/first byte of
#      the first record of each kind and the last 40 bytes: info exits 0 or 3 (never
#      crashes or hangs); 0 only with the intact hash, message count and per-channel
#      counts; on 3 it says "PATH: STATUS at byte N (RECORD)"; verify against the
#      intact log exits 0 only when info vouched for the content, and 3 whenever info
#      exits 3; plus: info --json output stays valid UTF-8 JSON on a corrupt log;
#   3. format_version "2" -> "3" (as is, and with DataEnd/Footer CRCs made
#      consistent): info, verify and export exit 3 and say "unsupported format
#      version" naming terrace.format;
#   4. not MCAP logs (random bytes with and without the magic, an empty file, a
#      missing file, a directory): info, verify (either side) and export exit 3 and
#      name the file and its problem.
# The sweeps (1, 2) run in bad_log_sweep.py, in parallel, with a 10 s timeout per
# command (subprocess's, equivalent to `timeout 10`); the rest uses `timeout 10`.
# TERRACE_SWEEP_STEP=N thins the sweeps N-fold (every Nth leading offset, 1/N of the
# spread offsets and flips): the sanitizer build sets 3, where every command costs
# ASan's start-up and the libFuzzer target fuzz_mcap_reader feeds the same reader
# 20 000 damaged inputs in-process. Set KEEP_WORK=1 to keep the scratch folder.
set -u -o pipefail
T=${1:-} SRC=${2:-}
source "$(dirname "$0")/lib.sh"

JOBS=${TERRACE_TEST_JOBS:-$(($(nproc) + 1))}
[ "$JOBS" -gt 4 ] && JOBS=4
[ "$JOBS" -lt 1 ] && JOBS=1
TOPIC=/sensors/imu
DURATION=2
STEP=${TERRACE_SWEEP_STEP:-1}
[[ "$STEP" =~ ^[1-9][0-9]*$ ]] || STEP=1

section "making the logs (drop_settle.yaml --duration $DURATION, zstd and none)"
declare -A MAKE
for c in zstd none; do
  MAKE[$c]="$T run $SRC/scenarios/drop_settle.yaml --duration $DURATION --compression $c --record $c.mcap --quiet"
  if ! (cd "$WORK" && timeout 60 ${MAKE[$c]}) || [ ! -s "$WORK/$c.mcap" ]; then
    fail "could not make the $c log" "${MAKE[$c]}"
    finish
  fi
  timeout 10 "$T" info --json "$WORK/$c.mcap" >"$WORK/$c.info.json" 2>"$WORK/$c.info.err"
  rc=$?
  if [ $rc -ne 0 ]; then
    fail "info on the intact $c log exited $rc (want 0): $(cat "$WORK/$c.info.err")" "${MAKE[$c]} && $T info --json $c.mcap"
    finish
  fi
  chunks=$($TOOL chunks "$WORK/$c.mcap" | wc -l)
  total=$($TOOL chunks "$WORK/$c.mcap" | awk '{s+=$2} END {print s+0}')
  msgs=$(grep -o '"messages":[0-9]*' "$WORK/$c.info.json" | cut -d: -f2)
  if [ "$chunks" -lt 2 ] || [ "$total" != "$msgs" ]; then
    fail "$c log: expected >= 2 chunks whose MessageIndex counts ($total) add up to info's messages ($msgs); got $chunks chunks" "${MAKE[$c]}"
    finish
  fi
  echo "   $c.mcap: $(stat -c %s "$WORK/$c.mcap") bytes, $chunks chunks, $msgs messages"
  pass
done

# sweep MODE LOG ARGS...: runs bad_log_sweep.py (parallel, a 10 s timeout per command) and
# adds its "N passed, N failed" to the totals; its failures are printed as they are.
sweep() {
  local out
  out=$(python3 "$SRC/tests/cli/bad_log_sweep.py" "$@" --jobs "$JOBS")
  local rc=$?
  echo "$out" | grep -v -E '^[0-9]+ passed, [0-9]+ failed$'
  local line p f
  line=$(echo "$out" | grep -E '^[0-9]+ passed, [0-9]+ failed$' | tail -1)
  if [ -z "$line" ]; then
    fail "bad_log_sweep.py $1 $(basename "$3") did not finish (exit $rc)"
    return
  fi
  p=${line%% passed*}
  f=${line#*passed, }
  f=${f%% failed*}
  PASSED=$((PASSED + p))
  FAILED=$((FAILED + f))
  echo "   $p checks passed, $f failed"
}

section "truncation: info / verify / export must exit 3 (never 0, never crash, within 10 s) and say 'PATH: truncated at byte N (RECORD)'"
# The two logs share every byte before their first chunk, so the byte-by-byte sweep of
# the first 300 bytes runs on the zstd log only.
first_chunk=$($TOOL layout "$WORK/zstd.mcap" | awk '$2=="Chunk"{print $1; exit}')
none_head=300
if [ -n "$first_chunk" ] && [ "$first_chunk" -ge 300 ] && cmp -s -n "$first_chunk" "$WORK/zstd.mcap" "$WORK/none.mcap"; then none_head=0; fi
sweep trunc "$T" "$WORK/zstd.mcap" "$TOPIC" --head 300 --head-step "$STEP" --spread $((100 / STEP)) --repro "${MAKE[zstd]}"
sweep trunc "$T" "$WORK/none.mcap" "$TOPIC" --head "$none_head" --head-step "$STEP" --spread $((100 / STEP)) --repro "${MAKE[none]}"

section "bit flips: info exits 0 (content unchanged) or 3, never crashes; verify never passes a changed log"
sweep flip "$T" "$WORK/zstd.mcap" --count $((110 / STEP)) --repro "${MAKE[zstd]}"
sweep flip "$T" "$WORK/none.mcap" --count $((70 / STEP)) --repro "${MAKE[none]}"

section "info --json on a corrupt log is valid UTF-8 JSON (a flipped high bit in terrace.fingerprint)"
off=$(grep -aob 'terrace_version' "$WORK/none.mcap" | head -1 | cut -d: -f1)
$TOOL flip "$WORK/none.mcap" "$WORK/hibit.mcap" "$off" 7
run_cmd "$WORK/hibit.json" "$WORK/hibit.err" "$T" info --json "$WORK/hibit.mcap"
repro="${MAKE[none]}; python3 tests/cli/mcap_tool.py flip none.mcap hibit.mcap $off 7; $T info --json hibit.mcap | python3 -m json.tool"
if [ -n "$CRASH" ] || [ "$RC" -ne 3 ]; then
  fail "info on a log with a flipped fingerprint byte: exit $RC ${CRASH:+($CRASH)}, want 3" "$repro"
else
  pass "info exits 3 (corrupt: data section CRC)"
fi
if why=$($TOOL json-valid "$WORK/hibit.json"); then
  pass "info --json output is valid UTF-8 JSON"
else
  fail "info --json output is not valid JSON when the log holds a non-UTF-8 byte: $why" "$repro"
fi

section "format_version 3: info / verify / export exit 3 and say 'unsupported format version'"
for variant in plain crc-fixed; do
  opt=""
  [ $variant = crc-fixed ] && opt=--fix-crc
  v2="$WORK/v2-$variant.mcap"
  if ! $TOOL set-version "$WORK/none.mcap" "$v2" 3 $opt >/dev/null; then
    fail "could not rewrite format_version in the uncompressed log"
    continue
  fi
  repro="${MAKE[none]}; python3 tests/cli/mcap_tool.py set-version none.mcap v3.mcap 3 $opt; $T CMD"
  if [ $variant = crc-fixed ]; then
    # With consistent CRCs the file is a well-formed MCAP whose only problem is the version:
    # prove that by putting "1" back with the same patcher and expecting a complete log.
    $TOOL set-version "$v2" "$WORK/v1-again.mcap" 2 --fix-crc >/dev/null
    run_cmd "$WORK/v1.out" "$WORK/v1.err" "$T" info --json "$WORK/v1-again.mcap"
    if [ "$RC" -eq 0 ] && grep -q '"status":"complete"' "$WORK/v1.out"; then
      pass "the CRC patcher is sound: version 2 again with recomputed CRCs reads as complete"
    else
      fail "the CRC patcher is wrong: version 2 again with recomputed CRCs is not complete (exit $RC: $(head -c 200 "$WORK/v1.err"))"
    fi
  fi
  for cmd in "info --json" "verify" "export"; do
    case $cmd in
      verify) args=(verify "$v2" --golden "$WORK/none.mcap") ;;
      export) args=(export "$v2" --channel "$TOPIC") ;;
      *) args=(info --json "$v2") ;;
    esac
    run_cmd "$WORK/v2.out" "$WORK/v2.err" "$T" "${args[@]}"
    r="${repro/CMD/${args[*]}}"
    r="${r//$WORK\//}"
    if [ -n "$CRASH" ]; then
      fail "$variant v2 log: $cmd $CRASH" "$r"
    elif [ "$RC" -ne 3 ]; then
      fail "$variant v2 log: $cmd exited $RC, want 3" "$r"
    else
      pass "$variant v2 log: $cmd exits 3"
    fi
    if grep -q "unsupported format version" "$WORK/v2.err" && grep -q "terrace.format" "$WORK/v2.err"; then
      pass "$variant v2 log: $cmd says 'unsupported format version' and names terrace.format"
    else
      fail "$variant v2 log: $cmd stderr does not say 'unsupported format version' and name terrace.format: $(head -c 300 "$WORK/v2.err")" "$r"
    fi
    if [ "$cmd" = "info --json" ]; then
      if grep -q '"status":"unsupported format version"' "$WORK/v2.out"; then pass "$variant v2 log: info --json status is \"unsupported format version\""; else
        fail "$variant v2 log: info --json status is not \"unsupported format version\": $(head -c 200 "$WORK/v2.out")" "$r"
      fi
    fi
    if [ "$cmd" = "export" ]; then
      if [ "$(wc -l <"$WORK/v2.out")" -le 1 ]; then pass "$variant v2 log: export prints no data rows"; else
        fail "$variant v2 log: export printed $(($(wc -l <"$WORK/v2.out") - 1)) data rows of a log whose version it cannot read" "$r"
      fi
    fi
  done
done

section "not a log at all: random bytes (with and without the MCAP magic), an empty file, a missing file, a directory"
python3 -c 'import random, sys; random.seed(7); sys.stdout.buffer.write(bytes(random.randrange(256) for _ in range(4096)))' >"$WORK/random.mcap"
{ printf '\211MCAP0\r\n'; head -c 4096 "$WORK/random.mcap"; } >"$WORK/magic-random.mcap"
: >"$WORK/empty.mcap"
mkdir "$WORK/folder.mcap"
for f in random.mcap magic-random.mcap empty.mcap missing.mcap folder.mcap; do
  p="$WORK/$f"
  for cmd in "info" "info --json" "verify" "verify-golden" "export"; do
    case $cmd in
      verify) args=(verify "$p" --golden "$WORK/none.mcap") ;;
      verify-golden) args=(verify "$WORK/none.mcap" --golden "$p") ;;
      export) args=(export "$p" --channel "$TOPIC") ;;
      *) read -r -a args <<<"$cmd"; args+=("$p") ;;
    esac
    run_cmd "$WORK/x.out" "$WORK/x.err" "$T" "${args[@]}"
    r="$T ${args[*]//$WORK\//}"
    if [ -n "$CRASH" ]; then
      fail "$f: ${args[*]//$WORK\//}: $CRASH" "$r"
    elif [ "$RC" -ne 3 ]; then
      fail "$f: ${args[*]//$WORK\//} exited $RC, want 3" "$r"
    else
      pass "$f: $cmd exits 3"
    fi
    # The message must name the file and say what is wrong with it (not only that a
    # channel is missing): "PATH: corrupt|truncated at byte N (RECORD): ..." or "cannot open/read PATH".
    if grep -qE "$p: (corrupt|truncated) at byte [0-9]+ \(|cannot (open|read) $p" "$WORK/x.err"; then
      pass "$f: $cmd names the file and its problem"
    else
      fail "$f: ${args[*]//$WORK\//}: stderr does not name the file and its problem: $(head -c 300 "$WORK/x.err" | tr '\n' ' ')" "$r"
    fi
  done
done

finish
