#!/usr/bin/env bash
# The report's pages in a real browser: `simulate` writes the phone's and the flask's reports (the
# first 60 candidates each, the dynamic check of every candidate on both engines, the model
# variants: top grasps and misses with their recorded runs, the page over both objects, the
# charts) and the plane's candidate 169 alone (a grasp the robust variant calls stable that both
# engines drop: a miss, and no top grasp); headless Chromium opens the pages from the file system
# with its software WebGL (SwiftShader). The test fails on an error of the page's scripts or a
# console error (the page's hook: <html data-error>, a status line's data-state "error"), an
# uncaught exception in Chromium's log, a 3D view or a chart left blank, a script from the network,
# a run that does not move the object when played, a missing overlay of the two engines, or toggles
# that do not show the convex decomposition and the candidate set. The
# pages' status lines (#viewer-status, #charts-status; report/grasp_viewer.h, report/charts.h) are
# read from the DOM Chromium dumps; screenshots are written beside them.
#
#   report_browser_test.sh BUILD_DIR SOURCE_DIR
# The page's own test hooks (the URL's fragment): #play-test plays the run that moved the object
# most to its middle, #play-test=overlay a grasp's two engines, #play-test=dropped a dropped miss to
# the middle of its hold; each writes what it saw into data-run-*.
# Writes BUILD_DIR/tests/browser/{run/, run_drop/, dom_*.html, chromium_*.log, report_3d.png,
# report_3d_run.png, report_3d_overlay.png, report_3d_dropped.png, report_3d_decomposition.png,
# report_charts.png}.
# Exit 0 pass, 1 fail.
set -euo pipefail
build="${1:?usage: report_browser_test.sh BUILD_DIR SOURCE_DIR}"
source="${2:?usage: report_browser_test.sh BUILD_DIR SOURCE_DIR}"
out="$build/tests/browser"
rm -rf "$out"
mkdir -p "$out"
fail() { echo "report_browser_test: $*" >&2; exit 1; }

"$build/tools/simulate" --scene "$source/scenes/phone.yaml" --scene "$source/scenes/flask.yaml" --limit 60 \
  --engine both --quiet --threads 2 --out "$out/run" > "$out/simulate.log"
"$build/tools/simulate" --scene "$source/scenes/plane.yaml" --candidate 169 --engine both --quiet --threads 2 \
  --out "$out/run_drop" > "$out/simulate_drop.log"
for page in "$out/run/phone/report.html" "$out/run/flask/report.html" "$out/run/report.html" "$out/run_drop/plane/report.html"; do
  [ -f "$page" ] || fail "simulate wrote no $page"
  if grep -Eq '<script[^>]+src="(https?:)?//' "$page"; then fail "$page loads a script from the network"; fi
done

profile="$(mktemp -d)"
trap 'rm -rf "$profile"' EXIT
# As root (CI) Chromium needs --no-sandbox; --virtual-time-budget lets the page's promises and
# first frame run before the DOM is dumped or the screenshot taken.
flags=(--headless --no-sandbox --use-angle=swiftshader --enable-unsafe-swiftshader --user-data-dir="$profile"
       --no-first-run --disable-background-networking --disable-component-update --disable-sync
       --window-size=1280,800 --hide-scrollbars --virtual-time-budget=20000)

# visit NAME URL: dumps the page's DOM into dom_NAME.html (Chromium's log into chromium_NAME.log),
# fails on a page error or an uncaught exception, and sets $viewer and $charts to the status lines.
visit() {
  local name="$1" url="$2"
  chromium "${flags[@]}" --enable-logging=stderr --v=0 --dump-dom "$url" \
    > "$out/dom_$name.html" 2> "$out/chromium_$name.log" || fail "$name: chromium failed (see $out/chromium_$name.log)"
  local root
  root="$(grep -o '<html[^>]*>' "$out/dom_$name.html" | head -1 || true)"
  [ -n "$root" ] || fail "$name: no page in the dumped DOM ($out/dom_$name.html)"
  if grep -q 'data-error=' <<< "$root"; then fail "$name: the page met an error: $root"; fi
  if grep -E 'CONSOLE.*Uncaught' "$out/chromium_$name.log"; then fail "$name: an uncaught exception (above)"; fi
  viewer="$(grep -o '<p id="viewer-status"[^>]*>[^<]*' "$out/dom_$name.html" || true)"
  charts="$(grep -o '<p id="charts-status"[^>]*>[^<]*' "$out/dom_$name.html" || true)"
  echo "report_browser_test: $name: $viewer"
}
attr() { sed -n "s/.* $1=\"\\([^\"]*\\)\".*/\\1/p" <<< "$2"; }  # attr NAME STATUS_LINE
# viewer_ok NAME: the 3D view drew its first frame (state ok, more than 10,000 pixels).
viewer_ok() {
  [ -n "$viewer" ] || fail "$1: no #viewer-status"
  [ "$(attr data-state "$viewer")" = "ok" ] || fail "$1: the viewer's state is '$(attr data-state "$viewer")', not 'ok'"
  [ "$(attr data-pixels "$viewer")" -gt 10000 ] || fail "$1: only $(attr data-pixels "$viewer") pixels drawn: the canvas is blank"
}
# charts_ok NAME: every chart drawn (state ok, at least one chart, none with fewer than 1,000 pixels).
charts_ok() {
  [ -n "$charts" ] || fail "$1: no #charts-status"
  echo "report_browser_test: $1: $charts"
  [ "$(attr data-state "$charts")" = "ok" ] || fail "$1: the charts' state is '$(attr data-state "$charts")', not 'ok'"
  [ "$(attr data-charts "$charts")" -gt 0 ] || fail "$1: no chart drawn"
  [ "$(attr data-fewest-pixels "$charts")" -gt 1000 ] || fail "$1: a chart is (nearly) blank"
}
# played NAME MIN_MM: a run was played to a time where its object node is more than MIN_MM from
# where it started, the canvas drawn, and seeking to the run's end and back finds it there again.
played() {
  local step
  step="$(attr data-run-step-mm "$viewer")"
  [ -n "$step" ] || fail "$1: the page played no run (no data-run-step-mm)"
  awk -v m="$step" -v min="$2" 'BEGIN { exit !(m > min) }' || fail "$1: the object node moved $step mm, not more than $2 mm"
  [ "$(attr data-run-pixels "$viewer")" -gt 10000 ] || fail "$1: the canvas is blank mid-run"
  # Played to the end and back to that time, the object node is where it was (a run that reached
  # its end is not stuck at its start).
  awk -v m="$(attr data-run-replay-mm "$viewer")" 'BEGIN { exit !(m != "" && m < 0.01) }' ||
    fail "$1: back from the run's end the object node is $(attr data-run-replay-mm "$viewer") mm off"
}
shot() {  # shot FILE URL [WIDTHxHEIGHT]
  chromium "${flags[@]}" --window-size="${3:-1280,800}" --screenshot="$out/$1" "$2" > /dev/null 2>&1 ||
    fail "chromium could not take $1"
  [ -s "$out/$1" ] || fail "no $1 written"
}
url() { echo "file://$(realpath "$1")${2:-}"; }

# The phone's page: the view of its first grasp (contacts, cones), its misses, its charts.
visit static "$(url "$out/run/phone/report.html")"
viewer_ok static
charts_ok static
[ "$(attr data-misses "$viewer")" -gt 0 ] || fail "static: no miss in the phone's 3D view"
[ "$(attr data-engines "$viewer")" = "2" ] || fail "static: the grasps were not recorded on both engines"
shot report_3d.png "$(url "$out/run/phone/report.html")"

# Play a run: the one that moved the object most, to its middle.
visit play "$(url "$out/run/phone/report.html" "#play-test")"
viewer_ok play
played play 0.1
awk -v m="$(attr data-run-moved-mm "$viewer")" 'BEGIN { exit !(m > 0.1) }' || fail "play: the run moved the object node too little"
shot report_3d_run.png "$(url "$out/run/phone/report.html" "#play-test")"

# The convex decomposition and the candidate set in place of the object's mesh, and carried by the
# recorded runs too.
visit toggles "$(url "$out/run/phone/report.html" "#toggle-test")"
viewer_ok toggles
[ "$(attr data-toggle-object "$viewer")" = "false" ] || fail "toggles: the object's mesh is still shown"
[ "$(attr data-toggle-decomposition "$viewer")" -gt 0 ] || fail "toggles: no convex part shown"
[ "$(attr data-toggle-candidates "$viewer")" -gt 0 ] || fail "toggles: no candidate line shown"
[ "$(attr data-toggle-runs "$viewer")" -gt 0 ] || fail "toggles: no recorded run carries the decomposition"
[ "$(attr data-toggle-pixels "$viewer")" -gt 10000 ] || fail "toggles: the canvas is blank"
shot report_3d_decomposition.png "$(url "$out/run/phone/report.html" "#toggle-test")"

# The two engines overlaid: a grasp with both runs, both shown.
visit overlay "$(url "$out/run/phone/report.html" "#play-test=overlay")"
viewer_ok overlay
[ "$(attr data-run-visible "$viewer")" = "2" ] || fail "overlay: $(attr data-run-visible "$viewer") runs shown, not both engines'"
shot report_3d_overlay.png "$(url "$out/run/phone/report.html" "#play-test=overlay")"

# The page over both objects: the view (the first object's, loaded from its folder) and the charts.
visit combined "$(url "$out/run/report.html")"
viewer_ok combined
charts_ok combined
[ "$(attr data-object "$viewer")" = "phone" ] || fail "combined: the view shows '$(attr data-object "$viewer")', not the first object"
shot report_charts.png "$(url "$out/run/report.html")" 1280,2400

# A dropped miss: the plane's candidate 169 (a miss of the robust variant, no top grasp) mid-fall.
visit dropped "$(url "$out/run_drop/plane/report.html" "#play-test=dropped")"
viewer_ok dropped
[ "$(attr data-run-kind "$viewer")" = "miss" ] || fail "dropped: the run played is not a miss's"
[ "$(attr data-run-verdict "$viewer")" = "dropped" ] || fail "dropped: the run played was not dropped"
played dropped 1.0
shot report_3d_dropped.png "$(url "$out/run_drop/plane/report.html" "#play-test=dropped")"
echo "report_browser_test: wrote $out/report_3d*.png and report_charts.png; the phone's folder holds $(du -sk "$out/run/phone" | cut -f1) kB"
