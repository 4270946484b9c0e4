#!/usr/bin/env python3
"""bench_overhead: the Python module's per-candidate overhead over the C++ call, one thread.

    PYTHONPATH=build/python python3 python/bench/bench_overhead.py [--scene scenes/mug.yaml] [--repeat 3]

For every candidate of the scene, `repeat` times: the wall time of graspsim.analyze(scene, c) as
Python sees it (argument conversion, GIL release, workspace from the pool, result conversion)
and, reading outcome, quality, epsilon and the contacts as arrays, against QsResult.seconds, the
time of the placement and Algorithm 1 measured inside C++ around the same calls the pipeline
makes (experiment/pipeline.cc). Also analyze_all(threads=1), the whole loop in C++. Prints figures
only.
"""
import argparse
import os
import statistics
import sys
import time

import graspsim


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--scene", default=os.path.join(os.path.dirname(__file__), "..", "..", "scenes", "mug.yaml"))
    ap.add_argument("--repeat", type=int, default=3, help="passes over the candidates")
    args = ap.parse_args()

    scene = graspsim.load_scene(args.scene)
    cands = scene.candidates()
    # Untimed: the geometry and one workspace are built, numpy is imported on the first array.
    r = graspsim.analyze(scene, cands[0])
    _ = (r.contacts.points, r.final_q, r.palm)

    call_wall, call_cpp, read_wall = [], [], []
    for _ in range(args.repeat):
        for c in cands:
            t0 = time.perf_counter()
            r = graspsim.analyze(scene, c)
            t1 = time.perf_counter()
            _ = (r.outcome, r.quality, r.epsilon, r.contacts.points, r.contacts.normals, r.final_q, r.palm)
            t2 = time.perf_counter()
            call_wall.append(t1 - t0)
            read_wall.append(t2 - t0)
            call_cpp.append(r.seconds)

    t0 = time.perf_counter()
    batch = graspsim.analyze_all(scene, cands, threads=1)
    batch_wall = time.perf_counter() - t0
    batch_cpp = sum(r.seconds for r in batch)

    n = len(call_wall)
    cpp, wall, read = sum(call_cpp), sum(call_wall), sum(read_wall)
    per = [w - c for w, c in zip(call_wall, call_cpp)]
    print(f"scene {scene.name}: {len(cands)} candidates x {args.repeat} passes, one thread "
          f"(python {sys.version.split()[0]}, graspsim {graspsim.__version__})")
    print(f"C++ (QsResult.seconds): mean {1e3 * cpp / n:.3f} ms per candidate")
    print(f"graspsim.analyze:       mean {1e3 * wall / n:.3f} ms per call; overhead {1e6 * (wall - cpp) / n:.1f} us "
          f"per call (median {1e6 * statistics.median(per):.1f} us) = {100 * (wall - cpp) / cpp:.2f}%")
    print(f"  and reading outcome, quality, epsilon, contacts, final_q, palm: {1e6 * (read - cpp) / n:.1f} us "
          f"per call = {100 * (read - cpp) / cpp:.2f}%")
    print(f"analyze_all(threads=1): {batch_wall:.3f} s wall for {len(cands)} candidates, C++ {batch_cpp:.3f} s: "
          f"overhead {100 * (batch_wall - batch_cpp) / batch_cpp:.2f}%")


if __name__ == "__main__":
    main()
