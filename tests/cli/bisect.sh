#!/usr/bin/env bash
# terrace bisect on a throw-away repository made from the project: five commits
# after the base, of which one changes a gain by 1e-9 (the swing-foot kp in the
# WBC), one does not build, and the others change nothing the run does (a
# README line, a comment in C++, a docs line). bisect names the gain's commit
# (and the unbuildable one before it as the only other candidate), the first
# divergent tick, channel and field, and leaves the user's checkout and its
# uncommitted change alone.
T=$1 SRC=$2
source "$(dirname "$0")/lib.sh"
cd "$WORK" || exit 1
R=$WORK/repo
mkdir -p "$R"
# The project as committed, without its golden logs (not part of any build).
git -C "$SRC" archive HEAD | tar -x -C "$R" --exclude='golden/*.mcap'
cd "$R" || exit 1
git init -q -b main . && git config user.email t@t && git config user.name test
git add -A && git commit -qm "base" || fail "base commit"
echo "One more line." >>README.md && git commit -qam "README: a line"
sed -i '1s|^|// A comment that changes no behaviour.\n|' engine/mpc/planner.cpp && git commit -qam "planner: a comment"
echo "this is not C++" >>engine/wbc/whole_body_controller.cpp && git commit -qam "wbc: a broken build"
sed -i '$d' engine/wbc/whole_body_controller.cpp
sed -i 's|config_.kp_swing \* (ref.foot_position\[leg\] - pos)|(config_.kp_swing + 1e-9) * (ref.foot_position[leg] - pos)|' engine/wbc/whole_body_controller.cpp
grep -q "kp_swing + 1e-9" engine/wbc/whole_body_controller.cpp || fail "the gain change did not apply"
git commit -qam "wbc: swing kp + 1e-9 (and the build fixed)"
GAIN=$(git rev-parse HEAD)
BROKEN=$(git rev-parse HEAD~1)
echo "A docs line." >>docs/CONTROL.md && git commit -qam "docs: a line"
echo "// uncommitted" >>engine/mpc/planner.cpp   # the user's work in progress
before=$(git status --porcelain; git rev-parse HEAD)

section "bisect base..HEAD on the blind trot (2 s)"
"$T" bisect --good main~5 --bad main scenarios/trot_flat.yaml --duration 2 --work "$WORK/bisect" >"$WORK/out.txt" 2>&1
rc=$?
cat "$WORK/out.txt" | sed 's/^/      /'
[ "$rc" -eq 1 ] && pass "exit 1 (the behaviour differs: the commit is named)" || fail "exit $rc" "cd $R && $T bisect --good main~5 --bad main scenarios/trot_flat.yaml --duration 2"
grep -q "^bisect: first commit whose log differs: $GAIN \"wbc: swing kp + 1e-9 (and the build fixed)\"" "$WORK/out.txt" &&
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

section "bad input"
"$T" bisect --good nosuchrev --bad main scenarios/trot_flat.yaml --work "$WORK/bisect" >"$WORK/e.txt" 2>&1; rc=$?
[ "$rc" -eq 2 ] && grep -q "nosuchrev: not a commit" "$WORK/e.txt" && pass "an unknown revision: exit 2" || fail "unknown revision: exit $rc: $(cat "$WORK/e.txt")"
"$T" bisect --good main --bad main~2 scenarios/trot_flat.yaml --work "$WORK/bisect" >"$WORK/e.txt" 2>&1; rc=$?
[ "$rc" -eq 2 ] && grep -q "is not an ancestor" "$WORK/e.txt" && pass "good after bad: exit 2" || fail "reversed: exit $rc: $(cat "$WORK/e.txt")"
finish
