#!/usr/bin/env bash
# Fault injection: kills a long command with SIGKILL at random moments and checks that nothing it
# had written is lost or half-written, and that a run after the kills ends as an uninterrupted one.
#
#   bash tools/kill_test.sh N SECONDS OUT -- COMMAND [ARGS...]
#
# COMMAND writes into OUT (give it `--out OUT`). The script
#   1. runs COMMAND to the end: the reference, kept in OUT.ref;
#   2. N times: starts COMMAND on OUT as the last run left it, kills it after a random time in
#      [0, SECONDS) s, and checks every file under OUT: each .json parses, each .png ends with its
#      IEND chunk, each .csv and .md ends with a newline (a hidden temporary of an interrupted
#      write may remain: the next run removes it);
#   3. runs COMMAND to the end once more and compares each results.json with the reference
#      (compare_results), sweep.csv and the sweep's best.txt byte for byte, and that no
#      temporary is left.
# Prints one line per kill and a summary; exits 1 when any check fails.
set -uo pipefail

if [ $# -lt 5 ] || [ "$4" != "--" ]; then
  sed -n '2,17p' "$0" >&2
  exit 2
fi
n="$1"; seconds="$2"; out="$3"; shift 4
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
compare="${COMPARE_RESULTS:-$root/build/tools/compare_results}"
python="${PYTHON:-/usr/bin/python3}"
failures=0

check_files() {  # check_files DIR: every visible file whole
  "$python" - "$1" <<'EOF'
import json, os, sys
bad = []
for dirpath, _, files in os.walk(sys.argv[1]):
    for name in files:
        if name.startswith("."):
            continue
        path = os.path.join(dirpath, name)
        data = open(path, "rb").read()
        try:
            if name.endswith(".json"):
                json.loads(data)
            elif name.endswith(".png"):
                assert data[:8] == b"\x89PNG\r\n\x1a\n" and data[-8:-4] == b"IEND", "no IEND"
            elif name.endswith((".csv", ".md", ".txt", ".html")) and data:
                assert data.endswith(b"\n"), "no final newline"
        except Exception as e:
            bad.append(f"{path}: {e}")
print("\n".join(bad))
sys.exit(1 if bad else 0)
EOF
}

rm -rf "$out" "$out.ref"
start=$(date +%s%N)
"$@" >/dev/null 2>&1 || { echo "kill_test: the reference run failed: $*" >&2; exit 1; }
echo "kill_test: reference run: $(( ($(date +%s%N) - start) / 1000000 )) ms"
cp -a "$out" "$out.ref"

for i in $(seq 1 "$n"); do
  delay=$("$python" -c "import random; print(round(random.uniform(0, $seconds), 2))")
  "$@" >/dev/null 2>&1 &
  pid=$!
  sleep "$delay"
  if kill -9 "$pid" 2>/dev/null; then state="killed"; else state="had ended"; fi
  wait "$pid" 2>/dev/null
  files=$(find "$out" -type f ! -name '.*' | wc -l)
  temps=$(find "$out" -type f -name '.*' | wc -l)
  if bad=$(check_files "$out"); then verdict="every file whole"; else verdict="HALF-WRITTEN: $bad"; failures=$((failures + 1)); fi
  echo "kill_test: kill $i at ${delay} s ($state): $files files, $temps temporaries left; $verdict"
done

"$@" >/dev/null 2>&1 || { echo "kill_test: the run after the kills failed" >&2; exit 1; }
left=$(find "$out" -type f -name '.*.partial-*' | wc -l)
[ "$left" -eq 0 ] || { echo "kill_test: $left temporaries left after the last run"; failures=$((failures + 1)); }
compared=0
while IFS= read -r ref; do
  rel="${ref#"$out.ref"/}"
  if [ ! -f "$out/$rel" ]; then echo "kill_test: $rel missing after the last run"; failures=$((failures + 1)); continue; fi
  case "$rel" in
    */results.json)
      "$compare" "$ref" "$out/$rel" >/dev/null || { echo "kill_test: $rel differs from the reference"; failures=$((failures + 1)); } ;;
    *sweep.csv|*best.txt)
      cmp -s "$ref" "$out/$rel" || { echo "kill_test: $rel differs from the reference"; failures=$((failures + 1)); } ;;
    *) continue ;;
  esac
  compared=$((compared + 1))
done < <(find "$out.ref" -type f \( -name results.json -o -name sweep.csv -o -name best.txt \))
echo "kill_test: $n kills; after the last run $compared result files compared with the reference; $failures failures"
[ "$failures" -eq 0 ]
