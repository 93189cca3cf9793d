#!/usr/bin/env bash
# terrace report: a faulted log's page (verdicts with detection latencies, the
# state and fault timelines, plots, footholds over the map, the latency budget,
# OSMesa views), self-contained, opened in headless Chromium (no console
# error, its script ran, a screenshot that is not blank), printed to PDF; a
# campaign's page with the per-case page of its failure; bad input.
T=$1 SRC=$2
source "$(dirname "$0")/lib.sh"
REQ=$SRC/scenarios/requirements.yaml
CHROMIUM=$(command -v chromium || command -v chromium-browser || true)
cd "$WORK" || exit 1

# open_page HTML PNG: console messages to WORK/console.txt, the DOM to WORK/dom.html, a screenshot.
open_page() {
  local flags=(--headless --no-sandbox --disable-gpu --no-first-run --user-data-dir="$WORK/profile" --hide-scrollbars)
  "$CHROMIUM" "${flags[@]}" --enable-logging=stderr --v=0 --dump-dom "file://$1" >"$WORK/dom.html" 2>"$WORK/chromium.err"
  grep 'CONSOLE' "$WORK/chromium.err" >"$WORK/console.txt"
  "$CHROMIUM" "${flags[@]}" --window-size=1050,2600 --screenshot="$2" "file://$1" >/dev/null 2>&1
}

section "a log: camera loss on the perceptive trot"
"$T" run "$SRC/scenarios/faults/camera_dropout.yaml" --quiet --record "$WORK/cam.mcap" >/dev/null || fail "run"
"$T" report "$WORK/cam.mcap" --requirements "$REQ" -o "$WORK/cam.html" >"$WORK/out.txt" 2>"$WORK/err.txt"
rc=$?
# PASS: every criterion and every exercised requirement (the end-to-end budget too; tests/cli/check.sh).
[ "$rc" -eq 0 ] && grep -q "^report: $WORK/cam.html (verdict PASS" "$WORK/out.txt" && pass "exit 0, the path and the verdict printed" ||
  fail "exit $rc: $(cat "$WORK/out.txt" "$WORK/err.txt")" "$T report cam.mcap --requirements $REQ -o cam.html"
H=$WORK/cam.html
grep -qE "<code>REQ-CAM-LOSS</code>.*</td><td class='pass'>pass</td><td class='num'>0\.45[0-9]* s</td><td class='num'>0\.600 s" "$H" &&
  pass "REQ-CAM-LOSS: pass, measured 0.45 s against its 0.6 s bound" || fail "REQ-CAM-LOSS row missing or wrong"
grep -q "NOMINAL → <b style='color:#e0b02a'>MAP_FROZEN</b> (camera_lost)" "$H" && grep -q "MAP_FROZEN → <b style='color:#e07b2a'>BLIND</b> (map_stale)" "$H" &&
  pass "the transitions NOMINAL → MAP_FROZEN → BLIND with their triggers" || fail "transitions missing"
grep -q "fault <b>camera_dropout</b> all starts" "$H" && pass "the fault's window" || fail "fault window missing"
n_img=$(grep -o "<img [^>]*src='data:image/png;base64," "$H" | wc -l)
[ "$n_img" -ge 4 ] && pass "$n_img inline views of the robot (onset, transitions, end)" || fail "$n_img inline views, expected ≥ 4"
grep -q "<image href='data:image/png;base64," "$H" && pass "the elevation map under the footholds" || fail "no map image"
grep -q "<svg class='plot'" "$H" && grep -q "<svg class='timeline'" "$H" && pass "plots and the timeline as inline SVG" || fail "no inline SVG"
# Modelled latency drawn per release from 5-10 ms: its median near 7.5, its max at most 10 ms.
grep -qE "<td>mpc</td><td class='num'>350</td><td class='num'>10\.00</td><td class='num'>7\.[0-9]+ / (9\.[0-9]+|10\.00)</td><td class='num'>10\.0</td><td class='num'>0</td><td class='num'>0</td><td class='num'>0</td><td class='num'>[0-9.]+ / [0-9.]+( <span class='fail'>above the modelled max</span>)?</td>" "$H" &&
  pass "latency budget: mpc 350 releases, period 10 ms, modelled 5-10 ms (median 7.x) against 10 ms, no overrun skip, measured compute (flagged when its p99 is above the model: a loaded machine)" || fail "mpc latency row: $(grep -o "<td>mpc</td>[^\n]\{0,300\}" "$H" | head -c 300)"
if grep -qiE "(src|href)=['\"]?(https?:)?//|url\((https?:)?//|<link |@import" "$H"; then fail "the page refers to something outside itself"; else pass "self-contained: nothing fetched"; fi

section "opened in headless Chromium"
if [ -z "$CHROMIUM" ]; then
  fail "no chromium on PATH (scripts/install-deps.sh installs it)"
else
  printf '<html><body><p>x</p><script>undefinedFunction();</script></body></html>' >"$WORK/bad.html"
  open_page "$WORK/bad.html" "$WORK/bad.png"
  grep -q "Uncaught ReferenceError" "$WORK/console.txt" && pass "control: a page with a script error is caught" || fail "the console check cannot see errors"
  open_page "$H" "$WORK/cam.png"
  [ ! -s "$WORK/console.txt" ] && pass "no console message" || fail "console: $(head -c 400 "$WORK/console.txt")" "chromium --headless --enable-logging=stderr --dump-dom file://$H"
  grep -q 'data-ready="1"' "$WORK/dom.html" && pass "its script ran to the end" || fail "the page's script did not finish"
  # Blank or text alone is a few percent of non-background pixels; the figures (plots, frames) bring it above 8 %.
  read -r w h colours frac < <(python3 "$SRC/tests/cli/png_stats.py" "$WORK/cam.png")
  [ "${w:-0}" -eq 1050 ] && [ "${colours:-0}" -gt 200 ] && python3 -c "import sys; sys.exit(0 if float('${frac:-0}') > 0.08 else 1)" &&
    pass "screenshot ${w}x${h}: $colours colours, $frac of it not background" || fail "blank screenshot? ${w}x${h}, $colours colours, $frac non-background"
  mkdir -p "$WORK/pdf"
  "$T" report "$WORK/cam.mcap" --requirements "$REQ" -o "$WORK/pdf/cam.html" --pdf >"$WORK/pdf.txt" 2>&1
  rc=$?
  [ "$rc" -eq 0 ] && [ "$(head -c 4 "$WORK/pdf/cam.pdf" 2>/dev/null)" = "%PDF" ] && [ "$(stat -c %s "$WORK/pdf/cam.pdf")" -gt 20000 ] &&
    pass "--pdf: a $(stat -c %s "$WORK/pdf/cam.pdf")-byte PDF beside it" || fail "--pdf: exit $rc: $(cat "$WORK/pdf.txt")"
fi

section "a campaign: one case falls, its page is linked"
mkdir -p camp
cat >camp/c.yaml <<YAML
name: report_test
scenarios: ["$SRC/scenarios/trot_flat.yaml"]
seeds: [1]
duration: 3
fault_plans:
  none: []
  # three dead knees: one alone the supervisor's slow-down (actuator_fault) survives, and two on a
  # diagonal since the estimator keeps a loaded collapsing leg (a slide, not a stuck switch)
  dead_knee: {faults: [{type: dead_joint, target: LF_KFE, start: 1.0, duration: 2.0}, {type: dead_joint, target: RH_KFE, start: 1.0, duration: 2.0}, {type: dead_joint, target: RF_KFE, start: 1.0, duration: 2.0}]}
YAML
"$T" campaign camp/c.yaml -o camp/out -j 2 >/dev/null 2>&1
"$T" report camp/out -o camp/report.html >"$WORK/camp.txt" 2>&1
rc=$?
[ "$rc" -eq 0 ] && pass "exit 0: $(cat "$WORK/camp.txt")" || fail "exit $rc: $(cat "$WORK/camp.txt")" "$T report camp/out -o camp/report.html"
grep -q "<td><code>none</code></td><td class='num' style='background:#cfeedd' title='pass rate 100 %, 95 % interval 3–100 % (Clopper–Pearson)'>1/1<br><small>3–100 %</small></td>" camp/report.html &&
  grep -q "<td><code>dead_knee</code></td><td class='num' style='background:#f1c6c2' title='pass rate 0 %, 95 % interval 0–97 % (Clopper–Pearson)'>0/1<br><small>0–97 %</small></td>" camp/report.html &&
  pass "pass-rate matrix: none 1/1 (3-100 %), dead_knee 0/1 (0-97 %)" || fail "pass-rate matrix: $(grep -o "<td><code>none</code></td>[^/]*/[^<]*<[^<]*<[^<]*" camp/report.html)"
link=$(grep -o "<a href='report_cases/[^']*\.html'>" camp/report.html | head -1 | sed "s/<a href='//; s/'>//")
[ -n "$link" ] && [ -s "camp/$link" ] && grep -q "the robot fell at" "camp/$link" && pass "the failed case's own report ($link): it fell" ||
  fail "no per-case report of the failure: '$link'"
grep -q "terrace run .*--fault .*dead_joint" camp/report.html && pass "the failure's reproduce command" || fail "no reproduce command"
if [ -n "$CHROMIUM" ]; then
  open_page "$WORK/camp/report.html" "$WORK/camp.png"
  [ ! -s "$WORK/console.txt" ] && grep -q 'data-ready="1"' "$WORK/dom.html" && pass "the campaign page opens without a console message" ||
    fail "campaign page console: $(head -c 300 "$WORK/console.txt")"
fi

section "bad input: distinct exit codes, nothing written"
"$T" report "$WORK/missing.mcap" -o "$WORK/x.html" 2>"$WORK/e.txt"; rc=$?
[ "$rc" -eq 3 ] && [ ! -e "$WORK/x.html" ] && pass "a log that does not exist: exit 3" || fail "missing log: exit $rc"
printf 'requirements:\n  - {id: REQ-X, when: {fault: no_such_fault}, states: [BLIND], within: 1}\n' >"$WORK/bad_req.yaml"
"$T" report "$WORK/cam.mcap" --requirements "$WORK/bad_req.yaml" -o "$WORK/x.html" 2>"$WORK/e.txt"; rc=$?
[ "$rc" -eq 2 ] && [ ! -e "$WORK/x.html" ] && grep -q "bad_req.yaml:2" "$WORK/e.txt" && pass "a bad requirements file: exit 2 naming file:line, no page" ||
  fail "bad requirements: exit $rc: $(cat "$WORK/e.txt")"
mkdir -p "$WORK/badcamp" && printf '{"id": "a", "status": "passed", "passed": true}\n{"id": \n' >"$WORK/badcamp/results.jsonl"
"$T" report "$WORK/badcamp" -o "$WORK/x.html" 2>"$WORK/e.txt"; rc=$?
[ "$rc" -eq 3 ] && grep -q "results.jsonl:2" "$WORK/e.txt" && [ ! -e "$WORK/x.html" ] && pass "a broken results line: exit 3 naming results.jsonl:2, as terrace campaign says" ||
  fail "broken results: exit $rc: $(cat "$WORK/e.txt")"
finish
