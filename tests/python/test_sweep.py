"""The design sweep from Python: counts that agree with analyze_all over the same candidates,
and the saved state that a rerun resumes from."""
import os

import numpy as np
import pytest

import graspsim


def test_sweep_counts_agree_with_analyze(mug, tmp_path):
    out = tmp_path / "sweep"
    s = graspsim.sweep([mug], torque=(0.4, 0.6, 0.2), stiffness=(0.6, 0.6, 0.1), candidates=20, threads=2,
                       out_dir=str(out))
    assert s.objects == ["mug"]
    assert s.torque.tolist() == [0.4, 0.6] and s.stiffness.tolist() == [0.6]
    assert s.stable.shape == (1, 2, 1) and s.stable.dtype.kind == "i"
    assert s.candidates == [20]
    assert len(s.cells) == 2 and s.cells[1].torque_ratio == 0.6
    cands = graspsim.sweep_candidates(mug, 20)
    assert [c.id for c in cands] == [i * 340 // 20 for i in range(20)]
    for k, tr in enumerate(s.torque):
        results = graspsim.analyze_all(mug, cands, threads=2, design=(tr, 0.6))
        assert s.stable[0, k, 0] == sum(r.stable for r in results)
    for name in ("sweep.csv", "sweep.json", "best.txt", "sweep_state.json", "heatmap_average.png"):
        assert os.path.exists(out / name), name
    assert s.best in [(0.4, 0.6), (0.6, 0.6)]
    # Resumed from the saved state: the same cells without analysing again.
    again = graspsim.sweep([mug], torque=(0.4, 0.6, 0.2), stiffness=(0.6, 0.6, 0.1), candidates=20,
                           out_dir=str(out))
    assert np.array_equal(again.stable, s.stable)
    assert [c.seconds for c in again.cells] == [c.seconds for c in s.cells]


def test_sweep_without_a_folder(mug):
    s = graspsim.sweep([mug], torque=(0.6, 0.6, 0.2), stiffness=(0.3, 0.3, 0.1), candidates=5)
    assert s.stable.shape == (1, 1, 1)


def test_bad_ranges(mug):
    with pytest.raises(ValueError, match="torque"):
        graspsim.sweep([mug], torque=(1.0, 0.2, 0.2))
    with pytest.raises(ValueError, match="at least one scene"):
        graspsim.sweep([])
