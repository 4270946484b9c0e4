"""Handles belong to their scene: a candidate or an analysis from another scene, or from another
version of the same scene file, is refused with a ValueError naming both scenes; a bool is no
candidate id; and the size and range guards of the scene reader hold in Python too."""
import os
import shutil

import pytest

import graspsim
from conftest import MUG, ROOT

PHONE = os.path.join(ROOT, "scenes", "phone.yaml")


@pytest.fixture(scope="module")
def phone():
    return graspsim.load_scene(PHONE)


def test_a_candidate_of_another_scene_is_refused(mug, phone):
    with pytest.raises(ValueError, match=r"the candidate is from scene 'phone' \(.*phone\.yaml\), not from scene "
                                         r"'mug' \(.*mug\.yaml\)"):
        graspsim.analyze(mug, phone.candidate(5))
    for call in (graspsim.place, graspsim.simulate):
        with pytest.raises(ValueError, match="from scene 'phone'"):
            call(mug, phone.candidates()[5])
    with pytest.raises(ValueError, match="from scene 'phone'"):
        graspsim.analyze_all(mug, [mug.candidate(1), phone.candidate(2)])
    with pytest.raises(ValueError, match="from scene 'phone'"):
        graspsim.render(mug, phone.candidate(5), width=32, height=32)


def test_an_analysis_of_another_scene_or_candidate_is_refused(mug, phone):
    with pytest.raises(ValueError, match="the analysis is from scene 'phone'.*not from scene 'mug'"):
        graspsim.render(mug, 61, analysis=graspsim.analyze(phone, 100), width=32, height=32)
    with pytest.raises(ValueError, match="the analysis is of candidate 60, not of candidate 61"):
        graspsim.render(mug, 61, analysis=graspsim.analyze_all(mug, [60])[0], width=32, height=32)
    with pytest.raises(TypeError, match="analysis is a graspsim.QsResult"):
        graspsim.render(mug, 61, analysis=mug.candidate(61), width=32, height=32)
    image = graspsim.render(mug, 61, analysis=graspsim.analyze(mug, 61), width=32, height=32)
    assert image.shape == (32, 32, 3)


def test_the_same_files_loaded_twice_are_one_scene(mug):
    again = graspsim.load_scene(MUG)
    assert graspsim.analyze(mug, again.candidate(5)).outcome == graspsim.analyze(mug, 5).outcome


def test_another_version_of_the_same_file_is_refused(tmp_path):
    for name in ("mug.yaml",):
        shutil.copy(os.path.join(ROOT, "scenes", name), tmp_path / name)
    os.symlink(os.path.join(ROOT, "scenes", "hands"), tmp_path / "hands")
    os.symlink(os.path.join(ROOT, "scenes", "objects"), tmp_path / "objects")
    path = str(tmp_path / "mug.yaml")
    before = graspsim.load_scene(path)
    with open(path) as f:
        text = f.read()
    with open(path, "w") as f:
        f.write(text.replace("friction: 1.0,", "friction: 0.5,"))
    after = graspsim.load_scene(path)
    with pytest.raises(ValueError, match=r"from another version of scene 'mug' \(.*\), loaded before it changed"):
        graspsim.analyze(after, before.candidate(3))


def test_a_bool_is_no_candidate_id(mug):
    with pytest.raises(TypeError, match="not a bool"):
        graspsim.analyze(mug, True)
    with pytest.raises(TypeError, match="not a bool"):
        graspsim.analyze_all(mug, [1, False])
    with pytest.raises(TypeError, match="a candidate id is an int, not bool"):
        mug.candidate(True)


def test_size_and_range_guards_hold_in_python(tmp_path):
    os.symlink(os.path.join(ROOT, "scenes", "hands"), tmp_path / "hands")
    os.symlink(os.path.join(ROOT, "scenes", "objects"), tmp_path / "objects")
    with open(MUG) as f:
        text = f.read()
    fine = tmp_path / "fine.yaml"
    fine.write_text(text.replace("spacing: 0.025", "spacing: 0.0002"))
    with pytest.raises(graspsim.InputError, match=r"too large to run: .*planner\.spacing 0\.0002 m.*size_limit=False"):
        graspsim.load_scene(str(fine))
    step = tmp_path / "step.yaml"
    step.write_text(text.replace("timestep: 0.001", "timestep: 1.0"))
    with pytest.raises(graspsim.InputError, match=r"'dynamics\.timestep': 1 s is above 0\.004 s"):
        graspsim.load_scene(str(step))
    big = os.path.join(ROOT, "scenes", "objects", "mug.obj")
    hand = os.path.join(ROOT, "scenes", "hands", "sdm.yaml")
    with pytest.raises(graspsim.InputError, match=r"object\.scale 100"):
        with pytest.warns(graspsim.SceneWarning, match="larger than the hand's reach"):
            graspsim.Scene(hand, big, 0.2, scale=100.0)
