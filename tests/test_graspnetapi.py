"""graspnetAPI 1.2.11's own evaluator (``GraspNetEval.eval_scene``) on a root written by ``rgtools synth``.

graspnetAPI lives in its own interpreter (it pins old NumPy; docs/graspnet.md has the install on Python 3.11 /
NumPy 2): set ``RGTOOLS_GRASPNETAPI_PYTHON`` to it, or build ``.gnapi-venv`` with ``make gnapi``. Skipped when
neither that interpreter nor this one can import graspnetAPI.
"""

from __future__ import annotations

import importlib.util
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

HARNESS = Path(__file__).with_name("graspnetapi_eval.py")
REPO = Path(__file__).resolve().parent.parent


def _graspnetapi_python() -> str | None:
    candidates = [os.environ.get("RGTOOLS_GRASPNETAPI_PYTHON"), str(REPO / ".gnapi-venv" / "bin" / "python")]
    if importlib.util.find_spec("graspnetAPI") is not None:
        candidates.insert(0, sys.executable)
    for python in filter(None, candidates):
        if Path(python).is_file():
            probe = subprocess.run([python, "-c", "import graspnetAPI"], capture_output=True, timeout=120)
            if probe.returncode == 0:
                return python
    return None


@pytest.fixture(scope="module")
def gnapi_python():
    python = _graspnetapi_python()
    if python is None:
        pytest.skip("graspnetAPI not importable (set RGTOOLS_GRASPNETAPI_PYTHON or run `make gnapi`)")
    return python


@pytest.mark.slow
def test_graspnetapi_evaluator_runs_on_a_synthetic_scene(gnapi_python, tiny_dataset, tmp_path):
    """eval_scene reads our models (nontextured.ply points, textured.obj + textured.sdf), annotations and
    camera files; ground-truth grasps score high and the same grasps moved off the objects score zero."""
    frames = len(list((tiny_dataset / "scenes" / "scene_0000" / "kinect" / "annotations").glob("*.xml")))
    proc = subprocess.run([gnapi_python, str(HARNESS), str(tiny_dataset), "--scene", "0", "--camera", "kinect",
                           "--frames", str(frames), "--control", "--dump", str(tmp_path / "dump")],
                          capture_output=True, text=True, timeout=1200)
    assert proc.returncode == 0, proc.stderr[-3000:]
    result = json.loads(proc.stdout.strip().splitlines()[-1])
    assert result["gt"]["accuracy_shape"] == [frames, 50, 6]
    assert min(result["grasps"]) > 0
    # the force-closure check on our SDF must accept most ground-truth grasps (GraspNet's own: AP ≈ 0.46)
    assert result["gt"]["ap"] > 0.4, result
    # ... and the collision / empty-gripper check on our dense PLY points must reject grasps in the air
    assert result["control"]["ap"] < 0.05, result
