"""``rgtools project``'s grasp candidates (``<ws>/candidates/%03d.npz``, :mod:`rgtools.candidates`).

The compact route (candidates gathered once per object; a frame reads the collision flags at their indices
only) must write the same frame files, member for member, as the label route it replaced (the whole
(Np, V, A, D) label scanned per frame with ``object_grasps``): on the smallest synthetic root and on a small
``--preset graspnet-size`` root, topdown fallback included. Then the file's staleness and its bad input.
"""

from __future__ import annotations

import os
import zipfile
from types import SimpleNamespace

import numpy as np
import pytest

from rgtools import assign as assign_mod
from rgtools import graspnet, parts, project
from rgtools.candidates import build_candidates
from rgtools.errors import DataError
from rgtools.formats import load_candidates, save_candidates
from rgtools.grasps import ANGLES, DEPTHS, candidate_grasps, label_candidates, object_grasps
from rgtools.testing import run_cli
from rgtools.workspace import Workspace


def random_label(n: int = 16, seed: int = 0) -> SimpleNamespace:
    """A float32 label like ``read_grasp_label``'s: grid angles and depths (one angle off the grid), random
    widths, 30 % of the entries with a random μ in (0, 1), the rest −1."""
    rng = np.random.default_rng(seed)
    shape = (n, 300, 12, 4)
    offsets = np.empty((*shape, 3), np.float32)
    offsets[..., 0] = ANGLES[None, None, :, None]
    offsets[..., 1] = DEPTHS
    offsets[..., 2] = rng.random(shape) * 0.08
    offsets[1, 7, 3, 2, 0] += 0.3  # computed directly, not from the cached template
    scores = np.where(rng.random(shape) < 0.3, rng.random(shape), -1.0).astype(np.float32)
    scores.reshape(-1)[np.flatnonzero(scores.reshape(-1) > 0)[:3]] = 0.4  # μ exactly at the threshold
    return SimpleNamespace(points=rng.random((n, 3)).astype(np.float32), offsets=offsets, scores=scores)


def pose(seed: int = 1) -> np.ndarray:
    from scipy.spatial.transform import Rotation

    p = np.eye(4)
    p[:3, :3] = Rotation.random(random_state=seed).as_matrix()
    p[:3, 3] = (0.1, -0.05, 0.6)
    return p


def as_candidates(label, fric_thresh: float = 0.4) -> SimpleNamespace:
    flat, mu, offsets = label_candidates(label, fric_thresh)
    return SimpleNamespace(label_shape=label.scores.shape, points=label.points, flat=flat, mu=mu, offsets=offsets)


@pytest.mark.parametrize("fric_thresh", [0.4, 0.05])
def test_candidate_grasps_are_object_grasps_bit_for_bit(fric_thresh):
    label = random_label()
    cand = as_candidates(label, fric_thresh)
    assert cand.flat.dtype == np.uint32 and np.all(np.diff(cand.flat.astype(np.int64)) > 0)
    mu = label.scores.reshape(-1)
    np.testing.assert_array_equal(cand.flat, np.flatnonzero((mu > 0) & (mu <= fric_thresh)))
    collision = np.random.default_rng(2).random(label.scores.shape) < 0.4
    for coll in (None, collision, np.ones_like(collision)):
        old, old_index = object_grasps(label, pose(), coll, fric_thresh, obj_id=7, return_label_index=True)
        new, new_index = candidate_grasps(cand, pose(), coll, obj_id=7)
        assert new.dtype == np.float32 and new.shape == old.shape
        assert new.tobytes() == old.tobytes()
        np.testing.assert_array_equal(new_index, old_index)
        assert new_index.dtype == np.int64
    assert len(candidate_grasps(cand, pose(), np.ones_like(collision))[0]) == 0
    with pytest.raises(ValueError, match="label shape"):
        candidate_grasps(cand, pose(), collision[:2])


def frame_members(frames_dir) -> dict[str, dict[str, bytes]]:
    """{scene/cam/NNNN.npz: {member: bytes}}: the zip headers carry the write time, so compare the arrays."""
    out = {}
    for path in sorted(frames_dir.glob("scene_*/*/[0-9][0-9][0-9][0-9].npz")):
        with zipfile.ZipFile(path) as z:
            out[path.relative_to(frames_dir).as_posix()] = {n: z.read(n) for n in sorted(z.namelist())}
    return out


def project_both_routes(root, tmp_path, monkeypatch, **cfg):
    """Frame members written by the compact route and by the label route, and the compact workspace."""
    out = {}
    for name in ("labels", "candidates"):
        ws = Workspace.for_root(root, tmp_path / name)
        parts.import_ground_truth(root, ws)
        assign_mod.run_assign(assign_mod.AssignConfig(root=root, workspace=ws.path))
        with monkeypatch.context() as m:
            if name == "labels":  # the route before the candidates: the whole label, filtered per frame
                m.setattr(project, "_candidates",
                          lambda obj_id: graspnet.read_grasp_label(root, obj_id, collision=False))
            report = project.run_project(project.ProjectConfig(root=root, workspace=ws.path, **cfg))
        assert report.frames_written > 0
        out[name] = frame_members(ws.frames_dir)
    return out, Workspace.for_root(root, tmp_path / "candidates")


def test_compact_route_writes_the_label_route_frames_on_the_tiny_root(tiny_dataset, tmp_path, monkeypatch):
    frames, ws = project_both_routes(tiny_dataset, tmp_path, monkeypatch)
    assert len(frames["candidates"]) == 12 and frames["candidates"] == frames["labels"]
    assert sorted(p.name for p in ws.candidates_dir.glob("*.npz")) == [
        f"{o:03d}.npz" for o in graspnet.list_grasp_labels(tiny_dataset)]
    # the topdown fallback (its grasps come from the candidates too) ran in some frame
    fallback = [project.load_frame_labels(p).rect_fallback.any() for p in ws.frames_dir.glob("scene_*/*/*.npz")]
    assert any(fallback)


@pytest.fixture(scope="module")
def graspnet_size_root(tmp_path_factory):
    """``rgtools synth --preset graspnet-size`` cut down to one kinect frame: the mug and the cup (parts),
    dense models, stored (memory-mapped) labels of 16 grasp points."""
    out = tmp_path_factory.mktemp("gnsize") / "gn"
    assert run_cli(["synth", "--out", out, "--preset", "graspnet-size", "--scenes", "1", "--frames", "1",
                    "--grasp-points", "16", "--object-ids", "0,1", "--cameras", "kinect", "--no-sdf",
                    "--no-textures", "--workers", "1"]) == 0
    assert isinstance(graspnet.read_grasp_label(out, 0, collision=False).scores, np.memmap)
    return out


@pytest.mark.slow
def test_compact_route_writes_the_label_route_frames_on_a_graspnet_size_root(graspnet_size_root, tmp_path,
                                                                               monkeypatch):
    frames, _ = project_both_routes(graspnet_size_root, tmp_path, monkeypatch, min_mask_area=1, min_part_area=1)
    assert len(frames["candidates"]) == 1 and frames["candidates"] == frames["labels"]
    fl = project.load_frame_labels(next(iter(_.frames_dir.glob("scene_*/*/*.npz"))))
    assert fl.obj_num_grasps.sum() > 0


def test_candidates_file_round_trip_and_bad_input(tmp_path):
    label = random_label(n=4)
    flat, mu, offsets = label_candidates(label, 0.4)
    from rgtools.formats import GraspCandidates

    good = GraspCandidates(obj_id=3, label_shape=label.scores.shape, fric_thresh=0.4, points=label.points,
                           flat=flat, mu=mu, offsets=offsets, source_hash="abc")
    path = tmp_path / "003.npz"
    save_candidates(path, good)
    back = load_candidates(path)
    assert back.label_shape == (4, 300, 12, 4) and back.source_hash == "abc" and back.fric_thresh == 0.4
    for name in ("points", "flat", "mu", "offsets"):
        np.testing.assert_array_equal(getattr(back, name), getattr(good, name))
        assert getattr(back, name).dtype == getattr(good, name).dtype

    def planted(**change) -> str:
        bad = tmp_path / "bad.npz"
        save_candidates(bad, GraspCandidates(**{**good.__dict__, **change}))
        with pytest.raises(DataError) as exc:
            load_candidates(bad)
        message = str(exc.value)
        assert "bad.npz" in message and "\n" not in message
        return message

    assert "offsets" in planted(offsets=offsets[:-1])  # wrong length
    assert "offsets" in planted(offsets=offsets[:, :2])  # wrong shape
    assert "points" in planted(points=label.points[:, :2])
    assert "flat" in planted(flat=flat.astype(np.int16))  # wrong dtype
    assert "flat" in planted(flat=flat[::-1].copy())  # not ascending
    assert "flat" in planted(flat=flat + np.uint32(4 * 14400))  # outside the grid
    assert "mu" in planted(mu=mu + np.float32(1))  # beyond the threshold
    assert "label_shape" in planted(label_shape=(4, 300, 12))
    # truncated, or not a candidates file at all: one line naming it, no crash
    truncated = tmp_path / "truncated.npz"
    truncated.write_bytes(path.read_bytes()[: path.stat().st_size // 2])
    with pytest.raises(DataError, match="truncated.npz"):
        load_candidates(truncated)
    with pytest.raises(DataError, match="missing.npz"):
        load_candidates(tmp_path / "missing.npz")


@pytest.fixture
def projected(tiny_dataset, tmp_path):
    """A private copy of the tiny root with part labels, assignments and projected frames."""
    import shutil

    root = tmp_path / "root"
    shutil.copytree(tiny_dataset, root)
    ws = Workspace.for_root(root, tmp_path / "ws")
    parts.import_ground_truth(root, ws)
    assign_mod.run_assign(assign_mod.AssignConfig(root=root, workspace=ws.path))
    cfg = project.ProjectConfig(root=root, workspace=ws.path, scenes=[0], cameras=["kinect"])
    assert project.run_project(cfg).frames_written == 3
    return SimpleNamespace(root=root, ws=ws, cfg=cfg)


def test_stale_candidates_are_rebuilt_and_the_frames_reprojected(projected):
    root, ws, cfg = projected.root, projected.ws, projected.cfg
    obj_ids = graspnet.list_grasp_labels(root)
    stamps = {o: ws.candidates(o).stat().st_mtime_ns for o in obj_ids}
    assert project.run_project(cfg).frames_written == 0  # up to date: nothing rebuilt
    assert {o: ws.candidates(o).stat().st_mtime_ns for o in obj_ids} == stamps
    # Another --fric-thresh: every candidates file is rebuilt with it, every frame re-projected.
    cfg.fric_thresh = 0.2
    assert project.run_project(cfg).frames_written == 3
    for o in obj_ids:
        c = load_candidates(ws.candidates(o))
        assert c.fric_thresh == 0.2 and (c.mu <= np.float32(0.2)).all()
    # A replaced grasp label (another stamp): that object's file is rebuilt, the frames re-projected.
    obj = obj_ids[0]
    label_path = graspnet.grasp_label_path(root, obj)
    before = {o: ws.candidates(o).stat().st_mtime_ns for o in obj_ids}
    label = graspnet.read_grasp_label(root, obj, mmap=False)
    scores = np.where(label.scores > 0, np.float32(0.1), label.scores)  # every valid grasp now passes
    graspnet.write_grasp_label(root, obj, label.points, label.offsets, scores, label.collision)
    os.utime(label_path, ns=(label_path.stat().st_atime_ns, label_path.stat().st_mtime_ns + 10**9))
    assert project.run_project(cfg).frames_written == 3
    after = {o: ws.candidates(o).stat().st_mtime_ns for o in obj_ids}
    assert after[obj] != before[obj] and all(after[o] == before[o] for o in obj_ids if o != obj)
    c = load_candidates(ws.candidates(obj))
    assert len(c.flat) == int((scores > 0).sum())
    expected = build_candidates(root, obj, 0.2)
    np.testing.assert_array_equal(c.flat, expected.flat)


def test_a_damaged_candidates_file_is_rebuilt(projected):
    """A truncated or foreign file under <ws>/candidates/ is not trusted: its hash cannot be read, so the
    next run that has frames to write rebuilds it (and the frames come out the same)."""
    root, ws, cfg = projected.root, projected.ws, projected.cfg
    frames = frame_members(ws.frames_dir)
    obj = graspnet.list_grasp_labels(root)[0]
    path = ws.candidates(obj)
    path.write_bytes(path.read_bytes()[:100])
    cfg.force = True
    assert project.run_project(cfg).frames_written == 3
    load_candidates(path)  # whole again
    assert frame_members(ws.frames_dir) == frames


def test_a_candidates_file_broken_during_the_run_is_a_one_line_error(projected, monkeypatch):
    """The driver checked the file's hash; if it is then replaced by a malformed one before a worker
    reads it, the worker's read refuses it with one line naming the file."""
    from rgtools import candidates as candidates_mod

    ws, cfg = projected.ws, projected.cfg
    obj = int(project.load_frame_labels(ws.frame(0, "kinect", 0)).obj_ids[0])  # in every frame of the scene
    path = ws.candidates(obj)

    def break_after(*args, **kwargs):
        built = real(*args, **kwargs)
        with np.load(path) as z:
            arrays = dict(z)
        arrays["offsets"] = arrays["offsets"][:, :2]
        np.savez(path, **arrays)
        return built

    real = candidates_mod.build_stale_candidates
    monkeypatch.setattr(project, "build_stale_candidates", break_after)
    cfg.force = True
    with pytest.raises(DataError, match="offsets") as exc:
        project.run_project(cfg)
    assert str(path) in str(exc.value) and "\n" not in str(exc.value)
