"""Pictures as numpy arrays: shape, dtype, content, and the checks on the arguments."""
import numpy as np
import pytest

import graspsim


def not_blank(img):
    """Share of pixels that are not the white background."""
    return float(np.mean(np.any(img < 250, axis=2)))


def test_render_final(mug):
    r = graspsim.analyze(mug, 12)
    img = graspsim.render(mug, mug.candidates()[12], analysis=r, width=160, height=120)
    assert img.shape == (120, 160, 3)
    assert img.dtype == np.uint8
    assert 0.05 < not_blank(img) < 0.95  # the hand and the mug fill part of the frame
    # The contacts are drawn in red (render/render_scene.h's kContactColor).
    red = (img[:, :, 0] > 180) & (img[:, :, 1] < 80) & (img[:, :, 2] < 80)
    assert red.sum() > 0
    # Deterministic: the same picture again, analysed here this time.
    assert np.array_equal(graspsim.render(mug, 12, width=160, height=120), img)


def test_render_rest_and_views(mug):
    img = graspsim.render(mug, 12, posture="rest", view="three_quarter", width=96, height=64, cones=True,
                          label="rest")
    assert img.shape == (64, 96, 3)
    assert not_blank(img) > 0.05
    assert "three_quarter" in graspsim.view_names()


def test_default_size_is_the_scenes(mug):
    img = graspsim.render(mug, 12)
    assert img.shape == (mug.parameters["render"]["height"], mug.parameters["render"]["width"], 3)


def test_bad_arguments(mug):
    with pytest.raises(ValueError, match="posture"):
        graspsim.render(mug, 12, posture="open")
    with pytest.raises(ValueError, match="view must be one of"):
        graspsim.render(mug, 12, view="sideways")
    with pytest.raises(ValueError, match="16..8192"):
        graspsim.render(mug, 12, width=8)
