#!/usr/bin/env bash
# terrace bisect on a throw-away repository. Its "project" is a stand-in whose
# CMake build compiles one C file and whose target `terrace` is a wrapper around
# the terrace under test, so each probed commit's build (a real cmake configure
# and build in its own worktree) takes seconds, not a full build of the
# project; what changes behaviour is the commit's scenario, which bisect runs
# from the probed commit. Five commits after the base: a README line, a comment
# in the C file (new build inputs, same behaviour), a broken build, the trot's
# kd + 1e-9 (with the build fixed), a docs line. bisect names the gain's commit
# (and the unbuildable one before it as the only other candidate), the first
# divergent tick, channel and field, reuses the binary of commits with the same
# build inputs, and leaves the user's checkout and its uncommitted change alone.
# Then the rest of its exit codes: good and bad giving the same log (0), a GOOD
# whose build or run exceeds its deadline (4, the worktree removed), bad
# revisions (2).
T=$1 SRC=$2
source "$(dirname "$0")/lib.sh"
cd "$WORK" || exit 1
R=$WORK/repo
mkdir -p "$R/scenarios"
cp "$SRC/scenarios/trot_flat.yaml" "$R/scenarios/"
cp -r "$SRC/scenarios/robots" "$R/scenarios/"
cat >"$R/CMakeLists.txt" <<EOF
cmake_minimum_required(VERSION 3.20)
project(standin C)
# A stand-in for the project: its build compiles check.c; its terrace is the binary under test.
add_executable(check check.c)
file(WRITE \${CMAKE_BINARY_DIR}/terrace.sh "#!/bin/sh\nexec $T \"\\\$@\"\n")
add_custom_target(terrace ALL DEPENDS check
  COMMAND \${CMAKE_COMMAND} -E copy \${CMAKE_BINARY_DIR}/terrace.sh \${CMAKE_BINARY_DIR}/terrace
  COMMAND chmod +x \${CMAKE_BINARY_DIR}/terrace)
EOF
printf 'int main(void) { return 0; }\n' >"$R/check.c"
echo "# stand-in" >"$R/README.md"
mkdir -p "$R/docs" && echo "docs" >"$R/docs/NOTES.md"
cd "$R" || exit 1
git init -q -b main . && git config user.email t@t && git config user.name test
git add -A && git commit -qm "base" || fail "base commit"
echo "One more line." >>README.md && git commit -qam "README: a line"
sed -i '1s|^|/* A comment that changes no behaviour. */\n|' check.c && git commit -qam "check.c: a comment"
echo "this is not C" >>check.c && git commit -qam "a broken build"
sed -i '$d' check.c
sed -i 's|^  kd: 1.5$|  kd: 1.500000001|' scenarios/trot_flat.yaml
grep -q "kd: 1.500000001" scenarios/trot_flat.yaml || fail "the gain change did not apply"
git commit -qam "trot: kd + 1e-9 (and the build fixed)"
GAIN=$(git rev-parse HEAD)
BROKEN=$(git rev-parse HEAD~1)
echo "A docs line." >>docs/NOTES.md && git commit -qam "docs: a line"
echo "/* uncommitted */" >>check.c   # the user's work in progress
before=$(git status --porcelain; git rev-parse HEAD)

section "bisect base..HEAD on the blind trot (2 s)"
"$T" bisect --good main~5 --bad main scenarios/trot_flat.yaml --duration 2 --work "$WORK/bisect" >"$WORK/out.txt" 2>&1
rc=$?
cat "$WORK/out.txt" | sed 's/^/      /'
[ "$rc" -eq 1 ] && pass "exit 1 (the behaviour differs: the commit is named)" || fail "exit $rc" "cd $R && $T bisect --good main~5 --bad main scenarios/trot_flat.yaml --duration 2"
grep -q "^bisect: first commit whose log differs: $GAIN \"trot: kd + 1e-9 (and the build fixed)\"" "$WORK/out.txt" &&
  pass "names the gain's commit" || fail "did not name $GAIN"
grep -q "^bisect: or one of these commits before it, which could not be tested: ${BROKEN:0:12}$" "$WORK/out.txt" &&
  pass "the commit that does not build is skipped, and named as the only other candidate" || fail "the broken commit is not reported as skipped"
grep -q "skipped: does not build" "$WORK/out.txt" && pass "its build failure is said" || fail "no 'does not build'"
grep -qE "^bisect: against [0-9a-f]{12} \(the newest tested commit before it\): first divergence at t=[0-9]+ ns \([0-9.]+ s\), channel /[a-z_/]+, field [a-z_]+" "$WORK/out.txt" &&
  pass "the first divergent tick, channel and field against the last good commit" || fail "no divergence line"
grep -q "reusing the binary of the same build inputs" "$WORK/out.txt" && pass "commits with the same build inputs share a binary" || fail "no reuse"
[ "$(git status --porcelain; git rev-parse HEAD)" = "$before" ] && pass "the checkout, its HEAD and its uncommitted change are untouched" ||
  fail "the user's tree changed: $(git status --porcelain)"
[ "$(git worktree list | wc -l)" -eq 1 ] && pass "no worktree left behind" || fail "worktrees left: $(git worktree list)"

section "the same log at both ends: exit 0; deadlines: exit 4"
"$T" bisect --good main~5 --bad main~4 scenarios/trot_flat.yaml --duration 2 --work "$WORK/bisect" >"$WORK/e.txt" 2>&1; rc=$?
[ "$rc" -eq 0 ] && grep -q "good and bad give the same log" "$WORK/e.txt" && pass "a README line changes nothing: exit 0" ||
  fail "same log: exit $rc: $(tail -3 "$WORK/e.txt")"
# A BAD whose build sleeps past its deadline (a new build key: its CMakeLists differs).
git stash -q
git checkout -q -b slow main~5
printf 'execute_process(COMMAND sleep 30)\n' >>CMakeLists.txt && git commit -qam "a slow configure"
SLOW=$(git rev-parse HEAD)
git checkout -q main && git stash pop -q
"$T" bisect --good main~5 --bad "$SLOW" scenarios/trot_flat.yaml --duration 2 --build-timeout 2 --work "$WORK/bisect" >"$WORK/e.txt" 2>&1; rc=$?
[ "$rc" -eq 4 ] && grep -q "cannot be tested: does not build (timed out after 2 s" "$WORK/e.txt" &&
  pass "a BAD whose build exceeds --build-timeout: exit 4, and says so" || fail "build timeout: exit $rc: $(tail -3 "$WORK/e.txt")"
"$T" bisect --good main~5 --bad main scenarios/trot_flat.yaml --duration 2 --run-timeout 0.05 --work "$WORK/bisect" >"$WORK/e.txt" 2>&1; rc=$?
[ "$rc" -eq 4 ] && grep -q "its run failed (timed out after 0.05 s)" "$WORK/e.txt" &&
  pass "a GOOD whose run exceeds --run-timeout: exit 4" || fail "run timeout: exit $rc: $(tail -3 "$WORK/e.txt")"
[ "$(git worktree list | wc -l)" -eq 1 ] && pass "no worktree left behind after the timeouts" || fail "worktrees left: $(git worktree list)"

section "bad input"
"$T" bisect --good nosuchrev --bad main scenarios/trot_flat.yaml --work "$WORK/bisect" >"$WORK/e.txt" 2>&1; rc=$?
[ "$rc" -eq 2 ] && grep -q "nosuchrev: not a commit" "$WORK/e.txt" && pass "an unknown revision: exit 2" || fail "unknown revision: exit $rc: $(cat "$WORK/e.txt")"
"$T" bisect --good main --bad main~2 scenarios/trot_flat.yaml --work "$WORK/bisect" >"$WORK/e.txt" 2>&1; rc=$?
[ "$rc" -eq 2 ] && grep -q "is not an ancestor" "$WORK/e.txt" && pass "good after bad: exit 2" || fail "reversed: exit $rc: $(cat "$WORK/e.txt")"
finish
