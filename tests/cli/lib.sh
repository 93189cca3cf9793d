# shellcheck shell=bash disable=SC2034
# Shared helpers for tests/cli/*.sh. Source it after setting T (the terrace
# binary) and SRC (the source tree):
#   T=$1 SRC=$2; source "$(dirname "$0")/lib.sh"
# Gives: WORK (a fresh mktemp -d, removed on exit), check/fail/pass counters,
# run_cmd (timeout 10 + crash detection), finish (summary line + exit code).

if [ -z "${T:-}" ] || [ -z "${SRC:-}" ]; then
  echo "usage: $0 TERRACE_BINARY SOURCE_DIR" >&2
  exit 2
fi
if [ ! -x "$T" ]; then
  echo "FAIL: terrace binary '$T' is missing or not executable (build it: cmake --build build/release --target terrace)" >&2
  exit 1
fi
T=$(cd "$(dirname "$T")" && pwd)/$(basename "$T")
SRC=$(cd "$SRC" && pwd)
TOOL="python3 $SRC/tests/cli/mcap_tool.py"
TEST_NAME=$(basename "$0" .sh)

WORK=$(mktemp -d "${TMPDIR:-/tmp}/terrace-$TEST_NAME.XXXXXX")
# Keep the scratch folder for debugging with KEEP_WORK=1.
trap '[ "${KEEP_WORK:-0}" = 1 ] && echo "scratch kept in $WORK" || rm -rf "$WORK"' EXIT
mkdir -p "$WORK/fail"

PASSED=0
FAILED=0

# pass [WHAT]: one passed check (WHAT is printed as "ok: WHAT").
pass() {
  PASSED=$((PASSED + 1))
  if [ -n "${1:-}" ]; then echo "   ok: $1"; fi
}
# fail WHAT [REPRO]: one failed check; REPRO is a command line that shows it.
fail() {
  FAILED=$((FAILED + 1))
  echo "FAIL: $1" >&2
  if [ -n "${2:-}" ]; then echo "      reproduce: $2" >&2; fi
}
section() { echo "== $*"; }

# run_cmd OUT ERR CMD...: runs CMD under `timeout 10`, stdout to OUT, stderr to ERR.
# Sets RC to the exit code and CRASH to a reason when the command hung, died from
# a signal or printed a crash message (empty otherwise).
run_cmd() {
  local out=$1 err=$2
  shift 2
  timeout 10 "$@" >"$out" 2>"$err"
  RC=$?
  CRASH=""
  if [ "$RC" -eq 124 ]; then
    CRASH="timed out after 10 s"
  elif [ "$RC" -ge 125 ]; then
    CRASH="exit code $RC (killed by a signal or could not run)"
  elif grep -aqE 'Segmentation fault|Aborted|terminate called|core dumped|AddressSanitizer|runtime error:' "$out" "$err" 2>/dev/null; then
    CRASH="crash message in its output: $(grep -ahE 'Segmentation fault|Aborted|terminate called|core dumped|AddressSanitizer|runtime error:' "$out" "$err" | head -1)"
  fi
}

# finish: prints the summary line and exits non-zero when any check failed.
finish() {
  echo "$TEST_NAME: $PASSED passed, $FAILED failed"
  [ "$FAILED" -eq 0 ]
  exit $?
}
