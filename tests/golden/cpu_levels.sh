#!/usr/bin/env bash
# The same log on an older x86-64 CPU: a perceptive golden scenario re-run with
# OpenCV's run-time dispatch limited to SSE2 (OPENCV_CPU_DISABLE) and llvmpipe
# rendering with 128-bit vectors (LP_NATIVE_VECTOR_WIDTH) must give the golden's
# log hash. The fingerprint must show both limits took effect, or the test
# proves nothing.
set -uo pipefail
. "$(dirname "$0")/lib.sh"
golden=${3:-perceive_step}
entry=$(manifest_entries "$golden.mcap")
IFS='|' read -r scenario _ seed hash duration <<< "$entry"
[ -n "$scenario" ] || { echo "FAIL: golden/$golden.mcap is not in golden/MANIFEST.yaml"; echo "0 passed, 1 failed"; exit 1; }
dur=(); [ -n "$duration" ] && dur=(--duration "$duration")
OPENCV_CPU_DISABLE=AVX512-SKX,AVX512F,AVX2,FMA3,AVX,FP16,POPCNT,SSE4.2,SSE4.1,SSSE3,SSE3 LP_NATIVE_VECTOR_WIDTH=128 \
  "$terrace" run "$scenario" --seed "$seed" "${dur[@]}" --record "$tmp/old_cpu.mcap" --quiet 2>"$tmp/stderr" ||
  { cat "$tmp/stderr"; echo "FAIL: run failed"; echo "0 passed, 1 failed"; exit 1; }
info=$("$terrace" info "$tmp/old_cpu.mcap" --json)
fail=0
grep -q '"opencv_dispatch":"baseline"' <<< "$info" || { echo "FAIL: OpenCV dispatch was not limited: $(grep -o '"opencv_dispatch":"[^"]*"' <<< "$info")"; fail=1; }
grep -q '128 bits' <<< "$info" || { echo "FAIL: llvmpipe did not render at 128 bits: $(grep -o '"mesa":"[^"]*"' <<< "$info")"; fail=1; }
got=$(sed -n 's/.*"hash":"\([0-9a-f]*\)".*/\1/p' <<< "$info")
if [ "$got" != "$hash" ]; then
  echo "FAIL: $scenario on a limited CPU: log hash $got != golden hash $hash"
  "$terrace" verify "$tmp/old_cpu.mcap" --golden "golden/$golden.mcap" --mode exact | sed 's/^/     /'
  fail=1
fi
if [ $fail -eq 0 ]; then
  echo "ok   $scenario with OpenCV at SSE2 and llvmpipe at 128 bits: hash $got = golden/$golden.mcap"
  echo "1 passed, 0 failed"
else
  echo "0 passed, 1 failed"
fi
exit $fail
