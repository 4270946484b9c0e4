#!/usr/bin/env bash
# The report's 3D view in a real browser: `simulate` writes the mug's report (the first 60
# candidates, the dynamic check of the top grasps), headless Chromium opens report.html from the
# file system with its software WebGL (SwiftShader), and the test fails on an error of the page's
# scripts, a console error, a canvas left blank after the first frame, or a script from the
# network. The page's status line (#viewer-status, report/grasp_viewer.h) is read from the DOM
# Chromium dumps; a screenshot of the page is written beside it.
#
#   report_browser_test.sh BUILD_DIR SOURCE_DIR
# With the fragment #play-test the page also plays the dynamic check of a top grasp (its own hook)
# and the test fails unless the object node moved more than 0.1 mm and the canvas is drawn mid-run.
# Writes BUILD_DIR/tests/browser/{run/, dom*.html, chromium*.log, report_3d.png, report_3d_run.png}.
# Exit 0 pass, 1 fail.
set -euo pipefail
build="${1:?usage: report_browser_test.sh BUILD_DIR SOURCE_DIR}"
source="${2:?usage: report_browser_test.sh BUILD_DIR SOURCE_DIR}"
out="$build/tests/browser"
rm -rf "$out"
mkdir -p "$out"
fail() { echo "report_browser_test: $*" >&2; exit 1; }

"$build/tools/simulate" --scene "$source/scenes/mug.yaml" --limit 60 --dynamics top --engine bullet \
  --no-fidelity --quiet --threads 2 --out "$out/run" > "$out/simulate.log"
page="$out/run/mug/report.html"
[ -f "$page" ] || fail "simulate wrote no $page"
if grep -Eq '<script[^>]+src="(https?:)?//' "$page"; then fail "$page loads a script from the network"; fi

profile="$(mktemp -d)"
trap 'rm -rf "$profile"' EXIT
# As root (CI) Chromium needs --no-sandbox; --virtual-time-budget lets the page's promises and
# first frame run before the DOM is dumped or the screenshot taken.
flags=(--headless --no-sandbox --use-angle=swiftshader --enable-unsafe-swiftshader --user-data-dir="$profile"
       --no-first-run --disable-background-networking --disable-component-update --disable-sync
       --window-size=1280,800 --hide-scrollbars --virtual-time-budget=20000)
chromium "${flags[@]}" --enable-logging=stderr --v=0 --dump-dom "file://$(realpath "$page")" \
  > "$out/dom.html" 2> "$out/chromium.log" || fail "chromium failed (see $out/chromium.log)"

status="$(grep -o '<p id="viewer-status"[^>]*>[^<]*' "$out/dom.html" || true)"
[ -n "$status" ] || fail "no #viewer-status in the dumped DOM ($out/dom.html)"
echo "report_browser_test: $status"
state="$(sed -n 's/.*data-state="\([^"]*\)".*/\1/p' <<< "$status")"
pixels="$(sed -n 's/.*data-pixels="\([0-9]*\)".*/\1/p' <<< "$status")"
[ "$state" = "ok" ] || fail "the viewer's state is '$state', not 'ok'"
[ "${pixels:-0}" -gt 10000 ] || fail "only ${pixels:-0} pixels drawn: the canvas is blank"
# Uncaught exceptions are also in Chromium's log, whatever the page's hooks saw.
if grep -E 'CONSOLE.*Uncaught' "$out/chromium.log"; then fail "an uncaught exception (above)"; fi

chromium "${flags[@]}" --screenshot="$out/report_3d.png" "file://$(realpath "$page")" \
  > /dev/null 2>&1 || fail "chromium could not take the screenshot"
[ -s "$out/report_3d.png" ] || fail "no screenshot written"

# The play bar: with #play-test the page plays the run that moved the object most to its middle
# (the grasp's AnimationMixer set from the page's own hook) and writes how far the object node
# moved over the whole run and the pixels drawn mid-run.
chromium "${flags[@]}" --enable-logging=stderr --v=0 --dump-dom "file://$(realpath "$page")#play-test" \
  > "$out/dom_play.html" 2> "$out/chromium_play.log" || fail "chromium failed (see $out/chromium_play.log)"
status="$(grep -o '<p id="viewer-status"[^>]*>[^<]*' "$out/dom_play.html" || true)"
echo "report_browser_test: $status"
state="$(sed -n 's/.*data-state="\([^"]*\)".*/\1/p' <<< "$status")"
moved="$(sed -n 's/.*data-run-moved-mm="\([0-9.]*\)".*/\1/p' <<< "$status")"
run_pixels="$(sed -n 's/.*data-run-pixels="\([0-9]*\)".*/\1/p' <<< "$status")"
[ "$state" = "ok" ] || fail "the viewer's state after playing is '$state', not 'ok'"
[ -n "$moved" ] || fail "the page played no run (no data-run-moved-mm)"
awk -v m="$moved" 'BEGIN { exit !(m > 0.1) }' || fail "the object node moved $moved mm over the run, not more than 0.1 mm"
[ "${run_pixels:-0}" -gt 10000 ] || fail "only ${run_pixels:-0} pixels drawn mid-run: the canvas is blank"
if grep -E 'CONSOLE.*Uncaught' "$out/chromium_play.log"; then fail "an uncaught exception while playing (above)"; fi
chromium "${flags[@]}" --screenshot="$out/report_3d_run.png" "file://$(realpath "$page")#play-test" \
  > /dev/null 2>&1 || fail "chromium could not take the mid-run screenshot"
[ -s "$out/report_3d_run.png" ] || fail "no mid-run screenshot written"
echo "report_browser_test: wrote $out/report_3d.png; the report folder holds $(du -sk "$out/run/mug" | cut -f1) kB"
