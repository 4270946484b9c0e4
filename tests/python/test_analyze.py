"""The quasistatic analysis from Python against the C++ pipeline: the first 60 mug candidates
against tests/data/golden (written by `simulate`), bit for bit, and one candidate against a fresh
`simulate --candidate` run."""
import json
import os
import subprocess
import threading

import numpy as np
import pytest

import graspsim
from conftest import MUG


def expect_same(r, ref):
    """A QsResult against the `quasistatic` object of results.json."""
    assert r.outcome == ref["outcome"]
    assert r.message == ref["message"]
    assert r.quality == ref["quality"]
    assert r.epsilon == ref["epsilon"]
    assert r.max_unbalanced == ref["max_unbalanced"]
    assert r.final_unbalanced == ref["final_unbalanced"]
    assert r.num_qps == ref["num_qps"]
    assert r.num_distance_queries == ref["num_distance_queries"]
    assert r.final_q.tolist() == ref["final_q"]
    assert r.palm[:3, 3].tolist() == ref["palm"]["xyz"]
    assert r.rho == ref["rho"]
    assert r.com.tolist() == ref["object_com"]
    assert len(r.contacts) == len(ref["contacts"])
    assert r.contacts.points.tolist() == [c["point"] for c in ref["contacts"]]
    assert r.contacts.normals.tolist() == [c["normal"] for c in ref["contacts"]]
    assert r.contacts.link_names == [c["link"] for c in ref["contacts"]]
    assert [e.stage for e in r.events] == [e["stage"] for e in ref["events"]]
    assert [e.qp_status for e in r.events] == [e["qp_status"] for e in ref["events"]]


def test_analyze_all_equals_the_pipeline(mug, golden):
    refs = golden["candidates"]
    results = graspsim.analyze_all(mug, candidates=range(60), threads=2)
    assert len(results) == 60
    for r, ref in zip(results, refs):
        expect_same(r, ref["quasistatic"])
    stable = [i for i, r in enumerate(results) if r.stable]
    assert len(stable) == golden["summary"]["stable"] == 10


def test_analyze_one(mug, golden):
    r = graspsim.analyze(mug, mug.candidates()[12])
    expect_same(r, golden["candidates"][12]["quasistatic"])
    assert r.outcome == "stable" and r.stable
    assert r.contacts.points.shape == (len(r.contacts), 3)
    assert r.contacts.points.dtype == np.float64
    assert np.allclose(np.linalg.norm(r.contacts.normals, axis=1), 1.0)
    assert r.palm.shape == (4, 4) and r.final_q.shape == (8,)
    assert r.seconds > 0.0
    # By id, with the hand file's own design ratios given explicitly: the same result.
    same = graspsim.analyze(mug, 12, design=(0.6, 0.6))
    assert same.final_q.tolist() == r.final_q.tolist() and same.quality == r.quality


def test_analyze_equals_a_fresh_simulate_run(mug, binary_dir, tmp_path):
    out = tmp_path / "out"
    subprocess.run([os.path.join(binary_dir, "tools", "simulate"), "--scene", MUG, "--candidate", "12",
                    "--dynamics", "none", "--quiet", "--no-render", "--out", str(out)],
                   check=True, stdout=subprocess.DEVNULL)
    with open(out / "mug" / "results.json") as f:
        ref = json.load(f)["candidates"][0]
    assert ref["id"] == 12
    expect_same(graspsim.analyze(mug, 12), ref["quasistatic"])
    p = graspsim.place(mug, 12)
    assert p.contact and p.palm[:3, 3].tolist() == ref["quasistatic"]["palm"]["xyz"]


def test_threads_and_gil(mug):
    ids = list(range(20, 36))
    one = graspsim.analyze_all(mug, ids, threads=1)
    # Two Python threads at once: each call releases the GIL while it works.
    results = {}
    def work(k):
        results[k] = [graspsim.analyze(mug, i) for i in ids[k::2]]
    threads = [threading.Thread(target=work, args=(k,)) for k in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    both = [None] * len(ids)
    both[0::2], both[1::2] = results[0], results[1]
    assert [r.quality for r in both] == [r.quality for r in one]
    assert [r.outcome for r in both] == [r.outcome for r in one]
    with pytest.raises(ValueError, match="threads"):
        graspsim.analyze_all(mug, ids, threads=-1)


def test_several_tendons_at_one_force_equal_the_one_tendon_mug(mug):
    """scenes/mug_tendons.yaml: one tendon per finger, each at 40 N with the one-tendon arms, so
    each tendon pulls what the one tendon pulls and the analysis is the mug's own."""
    four = graspsim.load_scene(os.path.join(os.path.dirname(MUG), "mug_tendons.yaml"))
    for c in (10, 12):
        a, b = graspsim.analyze(mug, c), graspsim.analyze(four, c)
        assert b.outcome == a.outcome
        assert b.quality == a.quality
        assert b.final_q.tolist() == a.final_q.tolist()
        assert a.tendon_forces.tolist() == [40.0]
        assert b.tendon_forces.tolist() == [40.0] * 4


def test_quasidynamic_model_equals_simulate(binary_dir, tmp_path):
    """quasistatic.model quasidynamic: analyze gives simulate's outcome, hold motion and figures."""
    with open(MUG) as f:
        text = f.read()
    scenes = os.path.dirname(MUG)
    text = text.replace("hand: hands/", "hand: " + os.path.join(scenes, "hands") + "/")
    text = text.replace("mesh: objects/", "mesh: " + os.path.join(scenes, "objects") + "/")
    text = text.replace("quasistatic: {", "quasistatic: {model: quasidynamic, ")
    path = tmp_path / "mug_qd.yaml"
    path.write_text(text)
    out = tmp_path / "out"
    subprocess.run([os.path.join(binary_dir, "tools", "simulate"), "--scene", str(path), "--candidate", "61",
                    "--dynamics", "none", "--quiet", "--no-render", "--out", str(out)],
                   check=True, stdout=subprocess.DEVNULL)
    with open(out / "mug" / "results.json") as f:
        ref = json.load(f)["candidates"][0]["quasistatic"]
    r = graspsim.analyze(graspsim.load_scene(str(path)), 61)
    assert r.outcome == ref["outcome"] and r.quality == ref["quality"] and r.epsilon == ref["epsilon"]
    qd = r.quasidynamic
    for key in ("close_displacement", "displacement", "rotation_deg", "hold_motion", "close_steps", "hold_steps"):
        assert qd[key] == ref["quasidynamic"][key], key
    assert len(qd["touching_links"]) == len(ref["quasidynamic"]["touching_links"])
    assert qd["palm_touching"] == ref["quasidynamic"]["palm_touching"]
    assert graspsim.analyze(graspsim.load_scene(MUG), 61).quasidynamic is None
