#!/usr/bin/env python3
"""Measures quasistatic model variants against dynamic verdicts computed once.

The dynamic check of a candidate starts from the same placement whatever the quasistatic model,
so `simulate --all` is run once with dynamics (BASE), and each variant only with `--dynamics none`;
the two are joined by candidate id. For each variant and object it prints #stable, precision and
recall of `stable` against `held` (over candidates with a dynamic verdict), %QS-S of the variant's
top grasps, and the distinct touching links per outcome.

  python3 tools/measure_variants.py --simulate build/tools/simulate --base /tmp/review_base \
      --out /tmp/review_variants --variant paper --variant review model=review \
      --variant threshold_off closing_threshold=off

A variant is NAME followed by quasistatic KEY=VALUE pairs (none: the scenes as shipped). With
--compare-only the variants' outputs in OUT are only read again; --by-unbalanced adds, per variant,
its grasps binned by the final QP's unbalanced force (held share, weight margin, and how far the
dynamic check's closing moved the held ones).
"""
import argparse
import collections
import json
import os
import subprocess
import sys

OBJECTS = ["flask", "plane", "mug", "phone", "glass"]


def parse_variants(argv):
    """Splits `--variant NAME K=V ...` groups out of argv."""
    variants, rest, current = [], [], None
    for arg in argv:
        if arg == "--variant":
            current = []
            variants.append(current)
        elif current is not None and not arg.startswith("--"):
            current.append(arg)
        else:
            current = None
            rest.append(arg)
    out = []
    for v in variants:
        if not v:
            sys.exit("--variant needs a name")
        pairs = {}
        for kv in v[1:]:
            if "=" not in kv:
                sys.exit("variant %s: %r is not KEY=VALUE" % (v[0], kv))
            k, val = kv.split("=", 1)
            pairs[k] = val
        out.append((v[0], pairs))
    return out, rest


def number_or_text(value):
    """A number when it reads as one, else the text as it is (never YAML's booleans: `off` stays 'off')."""
    try:
        return int(value)
    except ValueError:
        pass
    try:
        return float(value)
    except ValueError:
        return value


def write_scenes(src, dst, pairs):
    """Copies the five scenes into dst with quasistatic keys overridden; hands and objects linked."""
    import yaml
    os.makedirs(dst, exist_ok=True)
    for sub in ("hands", "objects"):
        link = os.path.join(dst, sub)
        if not os.path.exists(link):
            os.symlink(os.path.abspath(os.path.join(src, sub)), link)
    for name in OBJECTS:
        with open(os.path.join(src, name + ".yaml")) as f:
            scene = yaml.safe_load(f)
        qs = scene.setdefault("quasistatic", {})
        for k, v in pairs.items():
            qs[k] = number_or_text(v)
        with open(os.path.join(dst, name + ".yaml"), "w") as f:
            yaml.safe_dump(scene, f, sort_keys=False)


def load(path):
    with open(path) as f:
        return json.load(f)


def verdicts(base_dir, name):
    held = {}
    for c in load(os.path.join(base_dir, name, "results.json"))["candidates"]:
        if c.get("dynamics"):
            held[c["id"]] = c["dynamics"]["verdict"] == "held"
    return held


def measure(variant_dir, base_dir):
    rows = {}
    for name in OBJECTS:
        held = verdicts(base_dir, name)
        res = load(os.path.join(variant_dir, name, "results.json"))
        tp = fp = fn = tn = 0
        top_held, top = 0, 0
        links = collections.defaultdict(collections.Counter)
        for c in res["candidates"]:
            qs = c["quasistatic"]
            links[qs["outcome"]][len({k["link"] for k in qs["contacts"]})] += 1
            if c["id"] not in held:
                continue
            stable, h = qs["outcome"] == "stable", held[c["id"]]
            tp += stable and h
            fp += stable and not h
            fn += (not stable) and h
            tn += (not stable) and not h
            if c["rank"] > 0:
                top += 1
                top_held += h
        rows[name] = dict(stable=tp + fp, tp=tp, fp=fp, fn=fn, tn=tn, top=top, top_held=top_held, links=links)
    return rows


def ratio(a, b):
    return "%.2f" % (a / b) if b else "-"


def report(name, rows):
    print("## %s" % name)
    print("| object | #stable | precision | recall | %QS-S (top) |")
    print("|---|---|---|---|---|")
    total = collections.Counter()
    for obj in OBJECTS:
        r = rows[obj]
        for k in ("stable", "tp", "fp", "fn", "tn", "top", "top_held"):
            total[k] += r[k]
        print("| %s | %d | %s | %s | %s (%d/%d) |" % (obj, r["stable"], ratio(r["tp"], r["tp"] + r["fp"]),
              ratio(r["tp"], r["tp"] + r["fn"]), ratio(r["top_held"], r["top"]), r["top_held"], r["top"]))
    mean_qs = [rows[o]["top_held"] / rows[o]["top"] for o in OBJECTS if rows[o]["top"]]
    print("| total | %d | %s | %s | %s (%d/%d; mean over objects %s) |" % (
        total["stable"], ratio(total["tp"], total["tp"] + total["fp"]), ratio(total["tp"], total["tp"] + total["fn"]),
        ratio(total["top_held"], total["top"]), total["top_held"], total["top"],
        "%.2f" % (sum(mean_qs) / len(mean_qs)) if mean_qs else "-"))
    outcomes = collections.defaultdict(collections.Counter)
    for obj in OBJECTS:
        for outcome, counter in rows[obj]["links"].items():
            outcomes[outcome].update(counter)
    print("\ntouching links per outcome (all objects): " + "; ".join(
        "%s %s" % (o, ", ".join("%d link(s): %d" % (n, c[n]) for n in sorted(c))) for o, c in sorted(outcomes.items())))
    print()
    return total


UNBALANCED_EDGES = [0.0, 1e-3, 0.1, 1.0, 3.0, 10.0, float("inf")]


def by_unbalanced(variant_dir, base_dir):
    """The grasps that pass every test but the weight stage (outcome stable or drops_weight), binned by
    the final QP's unbalanced force: how many are held, how many hold their weight (margin >= 1,
    where the variant computed it) and of those held, and how far the dynamic check's closing moved
    the com of the held ones (median)."""
    bins = [dict(n=0, held=0, weight=0, weight_held=0, moved=[]) for _ in UNBALANCED_EDGES[:-1]]
    for name in OBJECTS:
        base = {c["id"]: c["dynamics"] for c in load(os.path.join(base_dir, name, "results.json"))["candidates"]
                if c.get("dynamics")}
        for c in load(os.path.join(variant_dir, name, "results.json"))["candidates"]:
            qs = c["quasistatic"]
            if c["id"] not in base or qs["outcome"] not in ("stable", "drops_weight"):
                continue
            f = qs["final_unbalanced_force"]
            b = bins[max(i for i in range(len(bins)) if f >= UNBALANCED_EDGES[i])]
            dyn = base[c["id"]]
            held = dyn["verdict"] == "held"
            holds_weight = qs.get("weight", {}).get("margin", -1.0) >= 1.0
            b["n"] += 1
            b["held"] += held
            b["weight"] += holds_weight
            b["weight_held"] += holds_weight and held
            if held:
                b["moved"].append(1e3 * dyn["close_displacement"])
    print("| final unbalanced force (N) | grasps | held | margin >= 1 (held) | closing moved the held com (median) |")
    print("|---|---|---|---|---|")
    for i, b in enumerate(bins):
        if not b["n"]:
            continue
        moved = sorted(b["moved"])
        print("| [%g, %g) | %d | %d (%.0f%%) | %d (%d) | %s |" % (
            UNBALANCED_EDGES[i], UNBALANCED_EDGES[i + 1], b["n"], b["held"], 100.0 * b["held"] / b["n"], b["weight"],
            b["weight_held"], "%.1f mm" % moved[len(moved) // 2] if moved else "-"))
    print()


def main():
    variants, rest = parse_variants(sys.argv[1:])
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--simulate", default="build/tools/simulate")
    ap.add_argument("--base", required=True, help="output of `simulate --all` with dynamics")
    ap.add_argument("--out", required=True, help="where each variant's scenes and results go")
    ap.add_argument("--scenes", default="scenes", help="the shipped scenes")
    ap.add_argument("--threads", default="2")
    ap.add_argument("--compare-only", action="store_true", help="only read the variants' outputs again")
    ap.add_argument("--run-only", action="store_true", help="only run the variants (BASE may still be running)")
    ap.add_argument("--by-unbalanced", action="store_true",
                    help="also bin each variant's grasps by the final unbalanced force (held, weight, closing motion)")
    args = ap.parse_args(rest)
    if not variants:
        variants = [("base", {})]
    for name, pairs in variants:
        vdir = os.path.join(args.out, name)
        if not args.compare_only:
            write_scenes(args.scenes, os.path.join(vdir, "scenes"), pairs)
            subprocess.run([args.simulate, "--all", "--scenes-dir", os.path.join(vdir, "scenes"), "--dynamics",
                            "none", "--threads", args.threads, "--quiet", "--no-render", "--out",
                            os.path.join(vdir, "out")], check=True, stdout=subprocess.DEVNULL)
        if args.run_only:
            continue
        print("variant %s: %s" % (name, " ".join("%s=%s" % kv for kv in pairs.items()) or "(scenes as shipped)"))
        report(name, measure(os.path.join(vdir, "out"), args.base))
        if args.by_unbalanced:
            by_unbalanced(os.path.join(vdir, "out"), args.base)


if __name__ == "__main__":
    main()
