"""``rgtools project --executor ray`` on a real two-node Ray cluster that loses a node mid-run.

The same cluster and the same choreography as ``tests/test_ray_cluster.py`` (whose helpers this module
uses): a task of the test holds the head's only CPU, so the project's frame tasks go to the second node;
as soon as one of them executes there, the test SIGKILLs that node's raylet and frees the head. Ray
retries the lost frames on the head, and every frame file must hold the same bytes as a serial
``rgtools project`` of the same inputs (member by member: the npz's zip headers carry the write time).

Skipped when Ray is not installed or the cluster cannot start; marked ``ray_cluster`` and ``slow``.
"""

from __future__ import annotations

import os
import shutil
import time
import zipfile
from pathlib import Path

import pytest
from test_ray_cluster import _hold_cpu, _raylet, _workers, run_and_kill_second_node, two_node_cluster  # noqa: F401

pytestmark = [pytest.mark.slow, pytest.mark.ray_cluster]


def _frame_files(frames: Path) -> dict[str, dict[str, bytes]]:
    """``{scene/cam/NNNN.npz: {member: uncompressed bytes}}`` of every frame file under ``frames``."""
    out = {}
    for path in sorted(frames.glob("scene_*/*/[0-9][0-9][0-9][0-9].npz")):
        with zipfile.ZipFile(path) as z:
            out[path.relative_to(frames).as_posix()] = {name: z.read(name) for name in sorted(z.namelist())}
    return out


def test_project_survives_losing_a_ray_node(two_node_cluster, tiny_shards, tmp_path):  # noqa: F811
    import ray
    import test_ray_cluster
    from ray.util.scheduling_strategies import NodeAffinitySchedulingStrategy

    from rgtools.workspace import Workspace

    address, head, second = two_node_cluster
    reference = Workspace.for_root(tiny_shards.root).frames_dir  # tiny_shards ran a serial project
    expected = _frame_files(reference)
    assert len(expected) == 12
    ws = tmp_path / "ws"  # the same part labels and assignments, no frames yet
    for name in ("parts", "assign"):
        shutil.copytree(Workspace.for_root(tiny_shards.root).path / name, ws / name)
    raylet = _raylet(second)
    assert raylet is not None, "no raylet under the second node"

    release = tmp_path / "release"
    ray.init(address=address, log_to_driver=False)
    try:
        ray.cloudpickle.register_pickle_by_value(test_ray_cluster)  # workers cannot import tests/
        head_id = ray.get_runtime_context().get_node_id()
        hold = ray.remote(num_cpus=1, max_retries=0)(_hold_cpu).options(
            scheduling_strategy=NodeAffinitySchedulingStrategy(head_id, soft=False))
        holder = hold.remote(str(release), 150.0)
        deadline = time.monotonic() + 60
        while not any("ray::_hold_cpu" in cmd for cmd in _workers(head).values()):
            assert time.monotonic() < deadline, "the head never ran the task that holds its CPU"
            time.sleep(0.05)

        args = ["project", "--root", str(tiny_shards.root), "--workspace", str(ws), "--executor", "ray",
                "--address", address]
        env = {**os.environ, "RGTOOLS_NO_PROGRESS": "1"}
        env.pop("RAY_ADDRESS", None)
        log_path = tmp_path / "driver.log"
        driver, killed_after = run_and_kill_second_node(
            args, env, second, raylet, release, log_path, lambda: len(_frame_files(ws / "frames")), "frame")
        ray.get(holder, timeout=30)
    finally:
        release.touch()
        ray.shutdown()
    print(f"killed the second node's raylet while it projected a frame, after {killed_after} of 12 frames")
    log = log_path.read_text()
    assert driver.returncode == 0, log[-3000:]
    assert "12 frame(s) written" in log
    assert killed_after < 12  # mid-run: the head projected the rest
    assert not raylet.is_running()
    assert _frame_files(ws / "frames") == expected
    assert head.proc.poll() is None
