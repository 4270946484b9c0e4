"""Loading scenes: from a scene file, from a hand and a mesh, and every kind of bad input raising
graspsim.InputError with the message the tools print."""
import os
import warnings

import numpy as np
import pytest

import graspsim
from conftest import MUG, ROOT


def test_load_scene(mug):
    assert mug.name == "mug"
    assert mug.path == MUG
    assert mug.mass == 0.2
    assert len(mug.joint_names) == 8
    assert mug.link_names[0] == "palm"
    assert mug.rest_posture.shape == (8,)
    assert np.allclose(np.degrees(mug.rest_posture[:2]), [-35.0, 45.0])
    assert mug.bbox.shape == (2, 3)
    assert np.allclose(mug.bbox[1] - mug.bbox[0], [0.133, 0.100, 0.105], atol=1e-6)
    assert mug.parameters["planner"]["spacing"] == 0.025
    assert mug.parameters["quasistatic"]["tendon_force"] == 40.0
    assert mug.object_pose.shape == (4, 4)


def test_candidates(mug):
    cands = mug.candidates()
    assert len(cands) == 340  # results.json's "generated"
    assert [c.id for c in cands] == list(range(340))
    c = cands[12]
    assert mug.candidate(12).id == 12
    assert c.face in ("+x", "-x", "+y", "-y", "+z", "-z")
    assert c.start.shape == (4, 4)
    assert np.allclose(c.start[:3, :3] @ c.start[:3, :3].T, np.eye(3))
    # The palm's +z (the start pose's third column) is the approach.
    assert np.allclose(c.start[:3, 2], c.approach)
    assert c.approach.shape == (3,) and c.face_point.shape == (3,)


def test_missing_scene_names_the_file():
    with pytest.raises(graspsim.InputError) as e:
        graspsim.load_scene("scenes/no_such_scene.yaml")
    assert "scenes/no_such_scene.yaml" in str(e.value)
    assert e.value.file == "scenes/no_such_scene.yaml"
    assert isinstance(e.value, ValueError)


def test_bad_key_names_file_line_and_key(tmp_path):
    path = tmp_path / "bad.yaml"
    hand = os.path.join(ROOT, "scenes", "hands", "sdm.yaml")
    mesh = os.path.join(ROOT, "scenes", "objects", "mug.obj")
    path.write_text(f"name: bad\nhand: {hand}\nobject: {{mesh: {mesh}, mass: 0.2}}\n"
                    "planner: {spacing: 0.02, sapcing: 0.01}\n")
    with pytest.raises(graspsim.InputError) as e:
        graspsim.load_scene(str(path))
    message = str(e.value)
    assert message.startswith(str(path) + ":4:"), message
    assert "sapcing" in message
    assert e.value.line == 4


def test_bad_value(tmp_path):
    path = tmp_path / "neg.yaml"
    hand = os.path.join(ROOT, "scenes", "hands", "sdm.yaml")
    mesh = os.path.join(ROOT, "scenes", "objects", "mug.obj")
    path.write_text(f"name: neg\nhand: {hand}\nobject: {{mesh: {mesh}, mass: -1}}\n")
    with pytest.raises(ValueError, match="neg.yaml.*mass"):
        graspsim.load_scene(str(path))


def test_scene_from_hand_and_mesh(mug):
    hand = os.path.join(ROOT, "scenes", "hands", "sdm.yaml")
    mesh = os.path.join(ROOT, "scenes", "objects", "mug.obj")
    s = graspsim.Scene(hand=hand, mesh=mesh, mass=0.2)
    assert s.name == "mug"
    assert np.array_equal(s.com, mug.com)  # the same mesh and mass: the same mass properties
    assert s.rho == mug.rho
    assert s.parameters["planner"]["spacing"] == 0.015  # the default
    assert len(s.candidates()) > len(mug.candidates())  # a finer grid than mug.yaml's 25 mm
    assert graspsim.Scene(hand, mesh, 0.3, name="heavy_mug").name == "heavy_mug"


def test_scene_from_bad_files():
    hand = os.path.join(ROOT, "scenes", "hands", "sdm.yaml")
    mesh = os.path.join(ROOT, "scenes", "objects", "mug.obj")
    with pytest.raises(graspsim.InputError, match="no_hand.yaml"):
        graspsim.Scene(hand="no_hand.yaml", mesh=mesh, mass=0.2)
    with pytest.raises(graspsim.InputError, match="no_mesh.obj"):
        graspsim.Scene(hand=hand, mesh="no_mesh.obj", mass=0.2)
    with pytest.raises(graspsim.InputError, match="mug.obj.*mass"):
        graspsim.Scene(hand=hand, mesh=mesh, mass=0.0)


def test_warnings_of_a_surface_object():
    # The one-surface cup loads with no repair to report; the scene says so in both places.
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        cup = graspsim.load_scene(os.path.join(ROOT, "scenes", "cup.yaml"))
    assert [str(w.message) for w in caught if issubclass(w.category, graspsim.SceneWarning)] == cup.warnings


def test_bad_candidate(mug):
    with pytest.raises(graspsim.InputError, match="mug.yaml: no candidate 340"):
        mug.candidate(340)
    with pytest.raises(graspsim.InputError, match="no candidate -1"):
        graspsim.analyze(mug, -1)
    with pytest.raises(TypeError, match="Candidate or an int"):
        graspsim.analyze(mug, "twelve")


def documented(obj):
    """A docstring beyond pybind11's signature line."""
    doc = (obj.__doc__ or "").strip()
    if isinstance(obj, property) or isinstance(obj, type):
        return bool(doc)
    return len(doc.split("\n", 1)) == 2 and bool(doc.split("\n", 1)[1].strip())


def test_docstrings():
    for n in [n for n in dir(graspsim) if not n.startswith("_")]:
        obj = getattr(graspsim, n)
        if callable(obj):
            assert documented(obj), n
            if isinstance(obj, type):
                for attr, value in vars(obj).items():
                    if not attr.startswith("_") and (callable(value) or isinstance(value, property)):
                        assert documented(value), n + "." + attr
    assert graspsim.__doc__
    assert graspsim.__version__
