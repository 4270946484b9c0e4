#!/usr/bin/env bash
# Opens a report in headless Chromium (Debian's `chromium` package, installed when missing) and
# writes a screenshot, to check that the static page renders with its pictures.
#
#   bash tools/check_report.sh out/report.html report.png [WIDTH HEIGHT]
set -euo pipefail
page="${1:?usage: check_report.sh REPORT.html SCREENSHOT.png [WIDTH HEIGHT]}"
shot="${2:?usage: check_report.sh REPORT.html SCREENSHOT.png [WIDTH HEIGHT]}"
width="${3:-1280}"; height="${4:-2400}"
[ -f "$page" ] || { echo "check_report: $page: no such file" >&2; exit 2; }
if ! command -v chromium >/dev/null 2>&1; then
  sudo=""; [ "$(id -u)" -ne 0 ] && sudo="sudo"
  $sudo apt-get update -q && DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q chromium
fi
profile="$(mktemp -d)"
trap 'rm -rf "$profile"' EXIT
chromium --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
  --disable-background-networking --disable-component-update --disable-sync \
  --user-data-dir="$profile" --window-size="$width,$height" --hide-scrollbars \
  --screenshot="$(realpath -m "$shot")" "file://$(realpath "$page")" 2>/dev/null
[ -s "$shot" ] || { echo "check_report: no screenshot written" >&2; exit 1; }
echo "check_report: wrote $shot"
