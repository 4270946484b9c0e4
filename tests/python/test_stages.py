"""One stage for every caller (quasistatic/analysis_stage.h, GraspSimulator::Simulate): Python's
analyze and simulate give the record `simulate` writes to results.json, for a few mug candidates
under every quasistatic.model (paper, review, robust; robust adds the pose robustness)."""
import json
import os
import subprocess

import pytest
import yaml

import graspsim
from conftest import MUG

# A dropped candidate, a held one and one whose pose robustness under the robust model is
# neither 0 nor 1.
IDS = [0, 10, 27]


def mug_with_model(tmp_path, model):
    """The shipped mug scene under quasistatic.model `model`, written to tmp_path."""
    with open(MUG) as f:
        scene = yaml.safe_load(f)
    scenes = os.path.dirname(MUG)
    scene["hand"] = os.path.join(scenes, scene["hand"])
    scene["object"]["mesh"] = os.path.join(scenes, scene["object"]["mesh"])
    scene["quasistatic"]["model"] = model
    path = tmp_path / ("mug_" + model + ".yaml")
    with open(path, "w") as f:
        yaml.safe_dump(scene, f)
    return str(path)


@pytest.mark.parametrize("model", ["paper", "review", "robust"])
def test_python_stages_equal_the_pipeline(model, binary_dir, tmp_path):
    path = mug_with_model(tmp_path, model)
    scene = graspsim.load_scene(path)
    for i in IDS:
        out = tmp_path / ("out" + str(i))
        subprocess.run([os.path.join(binary_dir, "tools", "simulate"), "--scene", path, "--candidate", str(i),
                        "--quiet", "--no-render", "--no-fidelity", "--threads", "2", "--out", str(out)],
                       check=True, stdout=subprocess.DEVNULL)
        with open(out / "mug" / "results.json") as f:
            record = json.load(f)["candidates"][0]
        assert record["id"] == i
        q, d = graspsim.analyze(scene, i), graspsim.simulate(scene, i)
        ref = record["quasistatic"]
        assert q.outcome == ref["outcome"], (model, i)
        assert q.quality == ref["quality"], (model, i)
        assert q.epsilon == ref["epsilon"], (model, i)
        assert q.robustness == ref.get("robustness", -1.0), (model, i)
        assert d.verdict == record["dynamics"]["verdict"], (model, i)
        assert d.displacement == record["dynamics"]["displacement"], (model, i)
        if model == "robust" and q.stable:
            assert q.robustness >= 0.0, i
