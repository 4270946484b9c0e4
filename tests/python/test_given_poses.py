"""Grasps a user brings: a pose list run by `simulate --poses` and read by graspsim.read_poses give
the same records bit for bit, Candidate.from_pose equals the list's poses, a bounding-box
candidate given back as a pose with --advance equals the candidate, and bad poses are refused."""
import json
import os
import subprocess

import numpy as np
import pytest

import graspsim
from test_analyze import expect_same


def pose_row(pid, m, joint=""):
    """A CSV row: id, x y z, qw qx qy qz of the 4 x 4 pose m (rotation to quaternion), joint cell."""
    r = m[:3, :3]
    w = np.sqrt(max(0.0, 1.0 + np.trace(r))) / 2.0
    q = [w, (r[2, 1] - r[1, 2]) / (4 * w), (r[0, 2] - r[2, 0]) / (4 * w), (r[1, 0] - r[0, 1]) / (4 * w)]
    cells = [str(pid)] + [repr(float(v)) for v in m[:3, 3]] + [repr(float(v)) for v in q] + [joint]
    return ",".join(cells)


@pytest.fixture(scope="module")
def poses_run(mug, binary_dir, tmp_path_factory):
    """A pose list of four poses around mug candidate 61 and the CLI's results for it."""
    tmp = tmp_path_factory.mktemp("given")
    c = mug.candidate(61)
    placed = graspsim.place(mug, c).palm
    inside = placed.copy()
    inside[:3, 3] += 0.03 * c.approach
    joint = mug.joint_names[1]
    rest = mug.rest_posture
    rows = ["id,x,y,z,qw,qx,qy,qz," + joint,
            pose_row(61, placed, repr(float(rest[1]))),  # where it is, in contact
            pose_row(7, inside, repr(float(rest[1]))),  # inside the mug
            pose_row(3, placed, "0.2")]  # a start posture of its own
    path = tmp / "poses.csv"
    path.write_text("\n".join(rows) + "\n")
    out = tmp / "out"
    subprocess.run([os.path.join(binary_dir, "tools", "simulate"), "--scene", mug.path, "--poses", str(path),
                    "--quiet", "--no-render", "--no-fidelity", "--out", str(out)],
                   check=True, stdout=subprocess.DEVNULL)
    with open(out / "mug" / "results.json") as f:
        return path, json.load(f)


def test_the_cli_and_python_give_the_same_records(mug, poses_run):
    path, results = poses_run
    assert results["summary"]["given"] == {"poses": 3, "source": str(path)}
    refs = results["candidates"]
    assert [r["id"] for r in refs] == [61, 7, 3]
    poses = graspsim.read_poses(mug, str(path))
    assert [p.id for p in poses] == [61, 7, 3] and all(p.given for p in poses)
    for p, ref in zip(poses, refs):
        expect_same(graspsim.analyze(mug, p), ref["quasistatic"])
        d = graspsim.simulate(mug, p)
        if ref["dynamics"] is None:
            assert d.verdict == "penetrates"
        else:
            assert d.verdict == ref["dynamics"]["verdict"]
            assert d.displacement == ref["dynamics"]["displacement"]
            assert d.final_q.tolist() == ref["dynamics"]["final_q"]
    assert refs[1]["quasistatic"]["outcome"] == "penetrates" and refs[1]["dynamics"] is None
    assert graspsim.place(mug, poses[1]).penetrates
    assert refs[0]["given"]["advance"] is False and refs[0]["given"]["travel"] == 0.0
    assert refs[2]["given"]["posture"][1] == 0.2


def test_from_pose_equals_the_list(mug, poses_run):
    path, results = poses_run
    listed = graspsim.read_poses(mug, str(path))
    c = graspsim.Candidate.from_pose(mug, listed[0].start, id=61, joints=listed[0].posture)
    assert c.given and not c.advance and c.id == 61
    assert np.array_equal(c.start, listed[0].start) and np.array_equal(c.posture, listed[0].posture)
    expect_same(graspsim.analyze(mug, c), results["candidates"][0]["quasistatic"])


def test_a_box_candidate_given_back_with_advance_is_the_candidate(mug):
    box = mug.candidate(61)
    given = graspsim.Candidate.from_pose(mug, box.start, id=61, approach=box.approach, advance=True)
    a, b = graspsim.analyze(mug, box), graspsim.analyze(mug, given)
    assert a.outcome == b.outcome and a.quality == b.quality and a.epsilon == b.epsilon
    assert np.array_equal(a.final_q, b.final_q) and np.array_equal(a.palm, b.palm)


def test_bad_poses_are_refused(mug):
    m = np.eye(4)
    m[0, 0] = 1.1
    with pytest.raises(graspsim.InputError, match="not orthonormal"):
        graspsim.Candidate.from_pose(mug, m)
    with pytest.raises(graspsim.InputError, match="beyond its limits"):
        graspsim.Candidate.from_pose(mug, np.eye(4), joints=np.full(len(mug.joint_names), 9.0))
    with pytest.raises(ValueError, match="graspit"):
        graspsim.Candidate.from_pose(mug, np.eye(4), frame="graspit")
    far = np.eye(4)
    far[2, 3] = 2.0
    with pytest.warns(UserWarning, match="beyond the hand's reach"):
        graspsim.Candidate.from_pose(mug, far)


def test_a_given_pose_belongs_to_its_scene(mug):
    phone = graspsim.load_scene(os.path.join(os.path.dirname(mug.path), "phone.yaml"))
    c = graspsim.Candidate.from_pose(mug, mug.candidate(61).start, advance=True)
    with pytest.raises(ValueError, match="from scene 'mug'"):
        graspsim.analyze(phone, c)
