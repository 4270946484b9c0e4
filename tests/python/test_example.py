"""The README's example script (python/example.py) runs and prints what the README shows."""
import os
import subprocess
import sys

from conftest import ROOT


def test_example_runs():
    out = subprocess.run([sys.executable, os.path.join(ROOT, "python", "example.py")], cwd=ROOT, check=True,
                         capture_output=True, text=True).stdout
    lines = out.splitlines()
    assert lines[0] == "mug: 340 candidates, 31 stable"
    assert lines[1].startswith("best: candidate 61 (-x, roll 0): stable")
    assert "dynamics: held" in out
    assert "picture: (300, 400, 3) uint8" in out
    assert lines[-1].startswith("error: scenes/missing.yaml: cannot open file")
