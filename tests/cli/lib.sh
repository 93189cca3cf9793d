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

# run_cmd OUT ERR CMD...: runs CMD under `timeout ${RUN_TIMEOUT:-10}`, stdout to OUT, stderr to ERR.
# Sets RC to the exit code and CRASH to a reason when the command hung, died from
# a signal or printed a crash message (empty otherwise).
run_cmd() {
  local out=$1 err=$2
  shift 2
  timeout "${RUN_TIMEOUT:-10}" "$@" >"$out" 2>"$err"
  RC=$?
  CRASH=""
  if [ "$RC" -eq 124 ]; then
    CRASH="timed out after ${RUN_TIMEOUT:-10} s"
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

# need_js_packages: node and npm, and tests/js's locked packages (@mcap/core, fzstd,
# protobufjs) installed with `npm ci` when node_modules is missing or stale. Sets JS.
# Returns 1 (after a fail) when they cannot be had.
need_js_packages() {
  JS="$SRC/tests/js"
  if ! command -v node >/dev/null 2>&1; then
    fail "node is not installed: this test needs Node.js >= 18 and npm (scripts/install-deps.sh installs them)"
    return 1
  fi
  if ! command -v npm >/dev/null 2>&1; then
    fail "npm is not installed (node $(node --version) is): on Debian 12, Debian's nodejs package does not ship npm; install it: apt-get install npm (scripts/install-deps.sh should)"
    return 1
  fi
  # `npm ls` fails when node_modules is missing or does not match the lock file.
  if (cd "$JS" && npm ls --depth=0 >/dev/null 2>&1); then
    return 0
  fi
  echo "   npm ci in $JS"
  if (cd "$JS" && timeout 300 npm ci --no-audit --no-fund >"$WORK/npm.log" 2>&1); then
    pass "npm ci installed $(cd "$JS" && npm ls --depth=0 2>/dev/null | tail -n +2 | tr -d '\n' | tr -s ' ')"
    return 0
  fi
  cat "$WORK/npm.log" >&2
  fail "npm ci failed in tests/js (log above)" "cd tests/js && npm ci --no-audit --no-fund"
  return 1
}
