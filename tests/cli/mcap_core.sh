#!/usr/bin/env bash
# cli_mcap_core: terrace's logs read with the reference MCAP reader (@mcap/core, npm).
#   mcap_core.sh TERRACE_BINARY SOURCE_DIR
# Makes a zstd log and an uncompressed one (drop_settle.yaml, 2 s), installs
# tests/js's pinned packages with `npm ci` when tests/js/node_modules is missing or
# does not match package-lock.json, and runs tests/js/check_counts.mjs on each log:
# McapIndexedReader (summary + indexes, readMessages) and McapStreamReader (every
# record, CRCs checked, valid footer) must count exactly the messages per topic that
# `terrace info --json` reports; the Statistics record must agree too. Then a
# perceive_step log is decoded as Foxglove Studio decodes protobuf channels
# (tests/js/check_decode.mjs: protobufjs Root from each schema's FileDescriptorSet).
# Set KEEP_WORK=1 to keep the scratch folder.
set -u -o pipefail
T=${1:-} SRC=${2:-}
source "$(dirname "$0")/lib.sh"
JS="$SRC/tests/js"

need_js_packages || finish

for c in zstd none; do
  section "$c log: @mcap/core counts == terrace info --json counts"
  log="$WORK/$c.mcap"
  make="$T run $SRC/scenarios/drop_settle.yaml --duration 2 --compression $c --record $c.mcap --quiet"
  if ! (cd "$WORK" && timeout 60 $make) || [ ! -s "$log" ]; then
    fail "could not make the $c log" "$make"
    continue
  fi
  run_cmd "$WORK/$c.json" "$WORK/$c.info.err" "$T" info --json "$log"
  if [ "$RC" -ne 0 ] || [ -n "$CRASH" ]; then
    fail "terrace info --json on the $c log exited $RC $CRASH: $(head -c 300 "$WORK/$c.info.err")" "$make; terrace info --json $c.mcap"
    continue
  fi
  pass "terrace info --json: $(grep -o '"messages":[0-9]*' "$WORK/$c.json")"
  if (cd "$JS" && timeout 60 node check_counts.mjs "$log" "$WORK/$c.json"); then
    pass "@mcap/core agrees on the $c log"
  else
    fail "@mcap/core disagrees with terrace info on the $c log (see above)" \
      "$make; terrace info --json $c.mcap > $c.json; node tests/js/check_counts.mjs $c.mcap $c.json"
  fi
done

section "Foxglove-style decoding (protobufjs from the logged FileDescriptorSets): perceive_step"
make="$T run $SRC/scenarios/perceive_step.yaml --duration 0.3 --record perceive.mcap --quiet"
if ! (cd "$WORK" && timeout 60 $make) || [ ! -s "$WORK/perceive.mcap" ]; then
  fail "could not make the perception log" "$make"
elif (cd "$JS" && timeout 60 node check_decode.mjs "$WORK/perceive.mcap"); then
  pass "every protobuf channel decodes; /perception/map is a 100 x 100 foxglove.Grid, depth a 16UC1 (mm) foxglove.RawImage"
else
  fail "protobufjs could not decode the perception log as Foxglove would (see above)" "$make; node tests/js/check_decode.mjs perceive.mcap"
fi
if (cd "$JS" && timeout 60 node check_decode.mjs "$WORK/zstd.mcap" >"$WORK/nodecode.out" 2>&1); then
  fail "check_decode.mjs exits 0 on a log without perception channels"
else
  pass "check_decode.mjs reports a log without /perception/map"
fi

section "the check itself: a wrong count in the JSON must be reported"
python3 - "$WORK/zstd.json" "$WORK/wrong.json" <<'EOF'
import json, sys
j = json.load(open(sys.argv[1]))
j["channels"]["/sensors/imu"] += 1
json.dump(j, open(sys.argv[2], "w"))
EOF
if (cd "$JS" && timeout 60 node check_counts.mjs "$WORK/zstd.mcap" "$WORK/wrong.json" >"$WORK/wrong.out" 2>&1); then
  fail "check_counts.mjs exits 0 although /sensors/imu's count in the JSON is off by one"
elif grep -q "/sensors/imu" "$WORK/wrong.out"; then
  pass "check_counts.mjs exits non-zero and names /sensors/imu"
else
  fail "check_counts.mjs failed without naming /sensors/imu: $(head -c 300 "$WORK/wrong.out")"
fi

finish
