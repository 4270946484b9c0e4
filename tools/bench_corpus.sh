#!/usr/bin/env bash
# The corpus benchmark (docs/design.md section 18): quasistatic analysis only (--dynamics none)
# of a generated corpus, locally on 2 threads and through a one-node Slurm started for it
# (tools/local_slurm.sh, 2 CPUs, array tasks of 1 CPU), and the overhead of Slurm over local.
# Prints its figures; asserts nothing (the merged outputs are compared with the local ones).
#
#   bash tools/bench_corpus.sh [OBJECTS [SHARDS]]     # default 1000 objects, 100 shards
#
# Candidates per object are kept few so the run takes minutes: the template approaches three
# faces (+x, -y, +z) of the box on a 80 mm grid, two rolls (about 12 candidates per object).
# BUILD (default build/) holds the tools; WORK (default a temporary folder, removed) the files.
set -u
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${BUILD:-$ROOT/build}"
OBJECTS="${1:-1000}"
SHARDS="${2:-100}"
KEEP="${WORK:-}"
WORK="${WORK:-$(mktemp -d /tmp/graspsim_bench_corpus_XXXXXX)}"
mkdir -p "$WORK"
source "$ROOT/tools/local_slurm.sh"
cleanup() {
  scancel --user="$(id -un)" 2>/dev/null
  local_slurm_stop "$WORK/cluster"
  [ -z "$KEEP" ] && rm -rf "$WORK"
}
trap cleanup EXIT

now() { date +%s.%N; }
"$BUILD/tools/make_objects" --random "$OBJECTS" --seed 1 --out "$WORK/objs" 2>/dev/null || exit 1
cat > "$WORK/template.yaml" <<YAML
# The benchmark's hand and parameters; the object is replaced by each corpus object.
name: bench
hand: $ROOT/scenes/hands/sdm.yaml
object: {mesh: objs/random_0000.obj, mass: 0.1}
planner: {spacing: 0.08, rolls_deg: [0, 90], faces: [+x, -y, +z]}
YAML
ARGS=(--objects "$WORK/objs" --template "$WORK/template.yaml" --dynamics none --quiet)
echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg) (other work on the machine slows both runs)"

t0="$(now)"
"$BUILD/tools/simulate" "${ARGS[@]}" --threads 2 --out "$WORK/local" > "$WORK/local.log" 2>&1 || { cat "$WORK/local.log"; exit 1; }
t1="$(now)"
local_slurm_start "$WORK/cluster" || exit 1
t2="$(now)"
"$BUILD/tools/simulate" "${ARGS[@]}" --out "$WORK/slurm" --slurm --shards "$SHARDS" > "$WORK/slurm.log" 2>&1 ||
  { cat "$WORK/slurm.log"; exit 1; }
t3="$(now)"
same="$("$BUILD/tools/compare_results" "$WORK/local/objs/summary.json" "$WORK/slurm/objs/summary.json")"
python3 - "$WORK/local/objs/summary.json" "$t0" "$t1" "$t2" "$t3" "$SHARDS" "$same" <<'PY'
import json, sys
summary = json.load(open(sys.argv[1]))
t0, t1, t2, t3 = map(float, sys.argv[2:6])
objects = summary["totals"]["objects"]
candidates = sum(o.get("analysed", 0) for o in summary["objects"])
local, slurm = t1 - t0, t3 - t2
print(f"corpus: {objects} generated objects, {candidates} candidates ({candidates / objects:.1f} per object), "
      f"quasistatic only; #G {summary['totals']['G']}, stable {summary['totals']['stable']}, #QS {summary['totals']['QS']}")
print(f"local, 2 threads:           {local:8.1f} s  ({1000 * local / objects:.0f} ms per object)")
print(f"Slurm, {sys.argv[6]} shards on 2 CPUs: {slurm:8.1f} s  (submit to merged, the cluster already up)")
print(f"overhead of Slurm over local: {100 * (slurm - local) / local:+.1f}%")
print(f"merged summary against the local one: {sys.argv[7]}")
PY
