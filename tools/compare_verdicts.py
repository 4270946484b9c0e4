#!/usr/bin/env python3
"""Compares the dynamic verdicts of two simulate runs of the same object in two forms.

Two scenes of one object (e.g. scenes/mug.yaml, a union of convex parts, and
scenes/mug_surface.yaml, the same mug as one surface simulated on its convex decomposition) give
candidates with different ids but the same face, roll and face point when their bounding boxes
agree; candidates are joined on those. Prints how many verdicts agree, the held counts, the
disagreements by pair of verdicts and each disagreeing candidate's ids.

  build/tools/simulate --scene scenes/mug.yaml --dynamics all --no-render --out /tmp/a
  build/tools/simulate --scene scenes/mug_surface.yaml --dynamics all --no-render --out /tmp/b
  python3 tools/compare_verdicts.py /tmp/a/mug/results.json /tmp/b/mug_surface/results.json
"""
import collections
import json
import sys


def load(path):
    """Candidates with a dynamic verdict, keyed by (face, roll, face point in 0.1 mm)."""
    try:
        with open(path) as f:
            results = json.load(f)
    except (OSError, ValueError) as e:
        sys.exit(f"{path}: cannot read results: {e}")
    out = {}
    for c in results.get("candidates", []):
        if not c.get("dynamics"):
            continue
        key = (c["face"], round(c["roll_deg"]), tuple(round(x * 1e4) for x in c["face_point"]))
        out[key] = (c["id"], c["dynamics"]["verdict"])
    return out, results.get("object", {})


def main(argv):
    if len(argv) != 3:
        sys.exit(__doc__)
    a, _ = load(argv[1])
    b, b_object = load(argv[2])
    common = sorted(k for k in a if k in b)
    if not common:
        sys.exit("no candidate in common (are the bounding boxes and planner settings the same?)")
    agree = [k for k in common if a[k][1] == b[k][1]]
    pairs = collections.Counter((a[k][1], b[k][1]) for k in common if a[k][1] != b[k][1])
    held = lambda run: sum(run[k][1] == "held" for k in common)
    print(f"{len(common)} candidates in common ({len(a)} and {len(b)} with a verdict)")
    print(f"verdicts equal: {len(agree)} ({100.0 * len(agree) / len(common):.1f}%)")
    print(f"held: {held(a)} in {argv[1]}, {held(b)} in {argv[2]}")
    if "decomposition" in b_object:
        d = b_object["decomposition"]
        print(f"second run's decomposition: {d.get('parts')} parts, deviation {1e3 * d.get('deviation', 0):.2f} mm")
    for (va, vb), n in sorted(pairs.items(), key=lambda p: -p[1]):
        ids = [f"{a[k][0]}/{b[k][0]}" for k in common if (a[k][1], b[k][1]) == (va, vb)]
        print(f"  {va} -> {vb}: {n} (ids first/second: {' '.join(ids)})")


if __name__ == "__main__":
    main(sys.argv)
