"""Shared fixtures of the graspsim module's tests: run from the source root (ctest's working
directory) with the built module on PYTHONPATH (tests/python/CMakeLists.txt)."""
import json
import os

import pytest

import graspsim

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
MUG = os.path.join(ROOT, "scenes", "mug.yaml")
GOLDEN = os.path.join(ROOT, "tests", "data", "golden", "mug_first60_results.json")


@pytest.fixture(scope="session")
def mug():
    """The shipped mug scene, loaded once per test file."""
    return graspsim.load_scene(MUG)


@pytest.fixture(scope="session")
def golden():
    """results.json of the C++ pipeline (simulate) on the mug's first 60 candidates."""
    with open(GOLDEN) as f:
        return json.load(f)


@pytest.fixture(scope="session")
def binary_dir():
    """The build folder (for the C++ tools)."""
    d = os.environ.get("GRASPSIM_BINARY_DIR")
    if not d:
        pytest.skip("GRASPSIM_BINARY_DIR is not set (run through ctest)")
    return d
