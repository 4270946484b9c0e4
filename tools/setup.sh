#!/usr/bin/env bash
# graspsim set-up: installs the Debian packages graspsim needs, builds it and runs it.
#
#   bash tools/setup.sh run [simulate flags...]   install, Release build, run `simulate` (mug scene)
#   bash tools/setup.sh test                      install, Release build, run every test (ctest)
#   bash tools/setup.sh sanitize                  install, ASan+UBSan build, run every test
#   bash tools/setup.sh fuzz [RUNS [SECONDS]]     install, clang libFuzzer build, run each loader
#                                                 fuzz target RUNS times (default 10^6), SECONDS at most
#   bash tools/setup.sh deps                      install only
#
# This list is the one place where the project's dependencies are named.
set -euo pipefail

PACKAGES=(
  build-essential cmake ninja-build pkg-config git
  libeigen3-dev          # Eigen: linear algebra
  libbullet-dev          # Bullet (double precision: bullet-float64): collision and multibody dynamics
  libmujoco-dev libgl-dev libopengl-dev   # MuJoCo 2.2.2: the dynamic check's second engine (its CMake config wants GL)
  libdart-dev            # DART 6.12, measured beside the two engines by bench_dart (dynamics/bench/)
  libbullet-extras-dev   # HACD (libHACD-float64): convex decomposition of non-convex objects
  coinor-libipopt-dev    # Ipopt with MUMPS: the contact-force QP
  libassimp-dev          # assimp: OBJ/STL/PLY mesh loading
  liburdfdom-dev         # urdfdom: URDF parsing
  libcoin-dev            # Coin3D: GraspIt!'s Open Inventor and VRML 1.0 geometry
  libtinyxml-dev         # TinyXML: GraspIt!'s body and robot XML
  libosmesa6-dev         # OSMesa: off-screen OpenGL rendering
  libyaml-cpp-dev        # yaml-cpp: scene and hand files
  libqhull-dev           # qhull: 6D convex hull for the GWS epsilon
  libfcl-dev             # FCL: exact distances between link shapes and a triangle-surface object (BVH)
  libcli11-dev           # CLI11: command lines
  libtbb-dev             # oneTBB: parallel candidate analysis
  nlohmann-json3-dev     # nlohmann-json: results.json, QP dumps
  libpng-dev             # libpng: PNG writing
  libgtest-dev           # GoogleTest
  pybind11-dev python3-dev python3-numpy   # the Python module graspsim (python/)
  python3-pytest         # its tests (tests/python/)
  libfreetype-dev fonts-dejavu-core   # text labels in rendered pictures
  libtinygltf-dev        # tinygltf (header-only): glTF 2.0 export of grasps (render/gltf.cc)
  libjs-three            # three.js r111: the report's 3D view, copied next to report.html
  libjs-chart.js         # Chart.js 3: the report's and the sweep's charts, copied next to their pages
  chromium libgl1-mesa-dri fonts-liberation   # headless Chromium (with what it recommends for drawing): the report's 3D view tested in a browser (tests/browser/)
  clang libfuzzer-14-dev # clang and libFuzzer: the loader fuzz targets (bash tools/setup.sh fuzz)
  slurmctld slurmd slurm-client munge   # a one-node Slurm for the corpus tests and benchmark (tools/local_slurm.sh)
)

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
JOBS="$(nproc 2>/dev/null || echo 2)"

install_deps() {
  local missing=()
  for p in "${PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if [ ${#missing[@]} -eq 0 ]; then return 0; fi
  echo "setup: installing ${missing[*]}" >&2
  local sudo=""
  if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
  $sudo apt-get update -q
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
}

build() {  # build DIR [cmake args...]
  local dir="$1"; shift
  cmake -S "$ROOT" -B "$dir" -G Ninja "$@" >/dev/null
  cmake --build "$dir" -j "$JOBS"
}

cmd="${1:-run}"; shift || true
case "$cmd" in
  deps) install_deps ;;
  run)
    install_deps
    build "$ROOT/build" -DCMAKE_BUILD_TYPE=Release
    cd "$ROOT"
    exec "$ROOT/build/tools/simulate" "$@"
    ;;
  test)
    install_deps
    build "$ROOT/build" -DCMAKE_BUILD_TYPE=Release
    cd "$ROOT/build"
    ctest --output-on-failure -j "$JOBS" --timeout 600
    ;;
  sanitize)
    install_deps
    build "$ROOT/build-asan" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DGRASPSIM_SANITIZE=ON
    cd "$ROOT/build-asan"
    # Leak checking is off: MUMPS and Mesa keep process-lifetime allocations.
    ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
      GRASPSIM_SANITIZED=1 ctest --output-on-failure -j "$JOBS" --timeout 1200
    ;;
  fuzz)
    install_deps
    runs="${1:-1000000}"
    seconds="${2:-14400}"
    dir="$ROOT/build-fuzz"
    CC=clang CXX=clang++ cmake -S "$ROOT" -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DGRASPSIM_FUZZ=ON >/dev/null
    cmake --build "$dir" -j "$JOBS" --target fuzz_mesh fuzz_scene fuzz_urdf fuzz_poses
    found=0
    # One target at a time, one process each; each runs on a copy of its corpus, so the
    # committed corpus stays as it is. Leaks inside assimp and urdfdom are suppressed.
    for target in fuzz_mesh fuzz_scene fuzz_urdf fuzz_poses; do
      work="$dir/fuzz-runs/$target"
      rm -rf "$work" && mkdir -p "$work/corpus" "$work/artifacts"
      cp "$ROOT/tests/fuzz/corpus/$target/"* "$work/corpus/"
      echo "setup: $target: $runs runs, at most $seconds s (log: $work/log)"
      start=$(date +%s)
      LSAN_OPTIONS="suppressions=$ROOT/tests/fuzz/lsan.supp" UBSAN_OPTIONS=print_stacktrace=1 \
        "$dir/tests/fuzz/$target" -runs="$runs" -max_total_time="$seconds" -timeout=10 -max_len=8192 \
        -dict="$ROOT/tests/fuzz/$target.dict" -artifact_prefix="$work/artifacts/" \
        -print_final_stats=1 "$work/corpus" >"$work/log" 2>&1 || true
      elapsed=$(( $(date +%s) - start ))
      execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$work/log" | tail -1)
      last=$(grep -E '^#[0-9]+' "$work/log" | tail -1)
      cov=$(sed -n 's/.* cov: \([0-9]*\).*/\1/p' <<<"$last")
      execs=${execs:-$(sed -n 's/^#\([0-9]*\).*/\1/p' <<<"$last")}
      ft=$(sed -n 's/.* ft: \([0-9]*\).*/\1/p' <<<"$last")
      corp=$(sed -n 's/.* corp: \([0-9]*\).*/\1/p' <<<"$last")
      crashes=$(find "$work/artifacts" -type f | wc -l)
      echo "setup: $target: ${execs:-?} executions in ${elapsed} s, cov ${cov:-?} ft ${ft:-?}," \
           "corpus ${corp:-?}, crashes $crashes"
      if [ "$crashes" -gt 0 ]; then
        found=1
        find "$work/artifacts" -type f -printf "setup: $target:   %p\n"
        grep -m1 -E 'ERROR|SUMMARY|runtime error' "$work/log" | sed "s/^/setup: $target:   /" || true
      fi
    done
    exit "$found"
    ;;
  *) echo "usage: bash tools/setup.sh run|test|sanitize|fuzz|deps" >&2; exit 2 ;;
esac
