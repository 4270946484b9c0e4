#!/usr/bin/env bash
# simulate and sweep --slurm against a real one-node Slurm that this test starts and stops
# (tools/local_slurm.sh): the merged outputs equal a local run's apart from timings; a dry run
# prints the scripts and writes nothing; a failed shard is reported with its log and a rerun
# submits only it; --no-wait returns at once; an unreachable Slurm is a clear error.
# Skips (exit 77) only when the Slurm daemons are not installed.
#
#   bash tests/slurm/slurm_corpus_test.sh BUILD_DIR SOURCE_DIR
set -u
BUILD="$1"
SRC="$2"
source "$SRC/tools/local_slurm.sh"
if ! local_slurm_installed; then
  echo "SKIP: slurmctld, slurmd, munged, sbatch or squeue not installed (tools/setup.sh installs them)"
  exit 77
fi
WORK="$(mktemp -d /tmp/graspsim_slurm_XXXXXX)"
cleanup() {
  scancel --user="$(id -un)" 2>/dev/null
  local_slurm_stop "$WORK/cluster"
  rm -rf "$WORK"
}
trap cleanup EXIT
FAILURES=0
fail() { echo "FAIL: $*"; FAILURES=$((FAILURES + 1)); }
expect_in() {  # expect_in TEXT PATTERN WHAT
  grep -q -- "$2" <<< "$1" || { fail "$3: no '$2' in:"; echo "$1"; }
}
SIM="$BUILD/tools/simulate"
SWEEP="$BUILD/tools/sweep"
COMPARE="$BUILD/tools/compare_results"

local_slurm_start "$WORK/cluster" || { echo "FAIL: the local Slurm did not start"; exit 1; }
"$BUILD/tools/make_objects" --random 5 --seed 11 --out "$WORK/objs" 2>/dev/null || exit 1
echo "broken,missing.obj,0.1" >> "$WORK/objs/manifest.csv"
ARGS=(--objects "$WORK/objs" --template "$SRC/tests/data/scenes/box.yaml" --limit 8 --dynamics none --quiet)
OBJECTS="random_0000 random_0001 random_0002 random_0003 random_0004"

# Compares the slurm run's files with the local run's (results_compare: all but timings).
same_as_local() {  # same_as_local WHAT
  local f out
  for f in summary.json broken/error.json $(for o in $OBJECTS; do echo "$o/results.json"; done); do
    out="$("$COMPARE" "$WORK/local/objs/$f" "$WORK/slurm/objs/$f" 2>&1)" || fail "$1: $f differs: $out"
  done
  # summary.md: the same text once the times are taken out.
  diff <(sed -E 's/[0-9.]+ s \|/T |/g' "$WORK/local/objs/summary.md") \
       <(sed -E 's/[0-9.]+ s \|/T |/g' "$WORK/slurm/objs/summary.md") > /dev/null || fail "$1: summary.md differs"
}

"$SIM" "${ARGS[@]}" --threads 2 --out "$WORK/local" > /dev/null 2>&1 || fail "local run"

# Dry run: the two scripts, nothing written.
out="$("$SIM" "${ARGS[@]}" --out "$WORK/slurm" --shards 3 --slurm-dry-run 2>&1)" || fail "dry run exit"
expect_in "$out" "#SBATCH --array=0-2" "dry run"
expect_in "$out" "#SBATCH --dependency=afterok:" "dry run"
expect_in "$out" -- "--shard \"\$SLURM_ARRAY_TASK_ID\"" "dry run"
[ -e "$WORK/slurm" ] && fail "dry run wrote $WORK/slurm"

# On Slurm: three shards and the merge, the same outputs as the local run.
out="$("$SIM" "${ARGS[@]}" --out "$WORK/slurm" --shards 3 --slurm 2>&1)" || fail "slurm run: $out"
expect_in "$out" "3 of 3 shards (0-2)" "slurm run"
expect_in "$out" "merge job [0-9]* done" "slurm run"
same_as_local "slurm run"

# A failed shard (its object's folder is a file): reported with its log; the rerun resumes it alone.
rm -f "$WORK/slurm/objs/slurm/shard_1.done"
rm -rf "$WORK/slurm/objs/random_0002"
touch "$WORK/slurm/objs/random_0002"
out="$("$SIM" "${ARGS[@]}" --out "$WORK/slurm" --shards 3 --slurm 2>&1)" && fail "failed shard: exit 0"
expect_in "$out" "1 shard(s) of array job [0-9]* failed" "failed shard"
expect_in "$out" "shard 1: log $WORK/slurm/objs/slurm/logs/shard_1.log" "failed shard"
[ -s "$WORK/slurm/objs/slurm/logs/shard_1.log" ] || fail "failed shard: no log"
[ -z "$(squeue --noheader)" ] || fail "failed shard: jobs left in the queue: $(squeue --noheader)"
rm -f "$WORK/slurm/objs/random_0002"
out="$("$SIM" "${ARGS[@]}" --out "$WORK/slurm" --shards 3 --slurm 2>&1)" || fail "resumed run: $out"
expect_in "$out" "1 of 3 shards (1)" "resumed run"
same_as_local "resumed run"

# --no-wait: submitted and returned; the merge finishes on its own.
out="$("$SIM" "${ARGS[@]}" --out "$WORK/slurm" --shards 3 --slurm --no-wait 2>&1)" || fail "no-wait: $out"
expect_in "$out" "submitting the merge only" "no-wait"
expect_in "$out" "not waiting" "no-wait"
for _ in $(seq 1 100); do [ -e "$WORK/slurm/objs/slurm/merge.done" ] && break; sleep 0.1; done
[ -e "$WORK/slurm/objs/slurm/merge.done" ] || fail "no-wait: the merge did not finish"

# sweep: objects x design cells in four shards, merged equal to the local sweep.
SARGS=(--objects "$WORK/objs" --template "$SRC/tests/data/scenes/box.yaml" --torque 0.4:0.6:0.2
       --stiffness 0.3:0.6:0.3 --candidates 6 --quiet)
"$SWEEP" "${SARGS[@]}" --threads 2 --out "$WORK/sweep_local" > /dev/null 2>&1 || fail "local sweep"
out="$("$SWEEP" "${SARGS[@]}" --out "$WORK/sweep_slurm" --shards 4 --slurm 2>&1)" || fail "slurm sweep: $out"
expect_in "$out" "4 of 4 shards (0-3)" "slurm sweep"
cmp -s "$WORK/sweep_local/objs/sweep.csv" "$WORK/sweep_slurm/objs/sweep.csv" || fail "slurm sweep: sweep.csv differs"
strip_seconds() { python3 -c 'import json,sys; j=json.load(open(sys.argv[1])); [c.pop("seconds") for c in j["cells"]]; j.pop("timing"); print(json.dumps(j, sort_keys=True))' "$1"; }
[ "$(strip_seconds "$WORK/sweep_local/objs/sweep.json")" = "$(strip_seconds "$WORK/sweep_slurm/objs/sweep.json")" ] ||
  fail "slurm sweep: sweep.json differs"

# Slurm not reachable: a clear error, nothing written.
out="$(SLURM_CONF="$WORK/none.conf" "$SIM" "${ARGS[@]}" --out "$WORK/unreachable" --slurm 2>&1)" && fail "no conf: exit 0"
expect_in "$out" "SLURM_CONF names $WORK/none.conf, which cannot be read" "no conf"
local_slurm_stop "$WORK/cluster"
out="$("$SIM" "${ARGS[@]}" --out "$WORK/unreachable" --slurm 2>&1)" && fail "controller down: exit 0"
expect_in "$out" "Slurm is not reachable (SLURM_CONF=$WORK/cluster/slurm.conf)" "controller down"
[ -e "$WORK/unreachable" ] && fail "unreachable Slurm: wrote $WORK/unreachable"

if [ "$FAILURES" -gt 0 ]; then
  echo "$FAILURES failure(s); cluster logs were in $WORK/cluster/logs"
  exit 1
fi
echo "slurm corpus test: all passed"
