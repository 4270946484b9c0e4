"""The dynamic check from Python against the C++ pipeline's verdicts (tests/data/golden)."""
import graspsim


def test_held_candidate(mug, golden):
    ref = golden["candidates"][12]["dynamics"]
    d = graspsim.simulate(mug, mug.candidates()[12])
    assert d.verdict == "held" == ref["verdict"]
    assert d.held
    assert d.displacement == ref["displacement"]  # Bullet runs are bitwise repeatable
    assert d.displacement < 0.02
    assert d.final_q.tolist() == ref["final_q"]
    assert d.final_object_in_palm.shape == (4, 4)
    assert d.links_touching == ref["links_touching"] >= 2


def test_simulate_all(mug, golden):
    ids = [0, 10]
    results = graspsim.simulate_all(mug, ids, threads=2)
    assert [d.verdict for d in results] == [golden["candidates"][i]["dynamics"]["verdict"] for i in ids]
    assert [d.verdict for d in results] == ["dropped", "held"]

