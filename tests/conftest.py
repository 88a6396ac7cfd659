"""Shared test settings: no progress bars, no network, offline model hubs."""

import os

os.environ.setdefault("RGTOOLS_NO_PROGRESS", "1")
os.environ.setdefault("HF_HUB_OFFLINE", "1")
os.environ.setdefault("TRANSFORMERS_OFFLINE", "1")
os.environ.setdefault("MPLBACKEND", "Agg")


import pytest  # noqa: E402
from hypothesis import HealthCheck, settings  # noqa: E402

# No per-example deadline: CI machines and loaded dev machines vary by 10x; the properties are what is tested.
settings.register_profile("rgtools", deadline=None, suppress_health_check=[HealthCheck.too_slow])
settings.load_profile("rgtools")


@pytest.fixture(scope="module")
def sample_root(tmp_path_factory, request):
    """The annotator's sample dataset root (mug, ball, ...), written once per test module; a module's
    ``SAMPLE_BALL_SIZE`` sets the ball's size (default 2000)."""
    from rgtools.annotator.sample_data import make_sample_root

    size = getattr(request.module, "SAMPLE_BALL_SIZE", 2000)
    return make_sample_root(tmp_path_factory.mktemp("sample") / "root", ball_size=size)


@pytest.fixture
def ws(sample_root, tmp_path):
    """A fresh workspace of :func:`sample_root` for each test."""
    from rgtools.workspace import Workspace

    return Workspace.for_root(sample_root, tmp_path / "ws")


@pytest.fixture(scope="session")
def tiny_graspnet_root(tmp_path_factory):
    """A tiny GraspNet-1Billion root written with rgtools.graspnet's writers (treat as read-only; copy it
    before planting problems). 2 scenes × 2 cameras × 3 frames of 24×32 px, objects 0 and 2 (boxes),
    full 300×12×4 grasp grids with 3 and 5 points, consistent poses (C_0 = I, static scene)."""
    from types import SimpleNamespace

    import numpy as np
    import trimesh
    from scipy.spatial.transform import Rotation

    from rgtools import graspnet as g

    root = tmp_path_factory.mktemp("graspnet") / "root"
    rng = np.random.default_rng(0)
    obj_ids, num_points, scene_ids, num_frames = [0, 2], {0: 3, 2: 5}, [0, 1], 3
    K = np.array([[100.0, 0, 16], [0, 100.0, 12], [0, 0, 1]])
    for o in obj_ids:
        box = trimesh.creation.box((0.05, 0.04, 0.03))
        g.write_model(root, o, trimesh.Trimesh(box.vertices + 0.01 * o, box.faces, process=False))
        n = num_points[o]
        g.write_grasp_label(root, o, rng.random((n, 3)), rng.random((n, 300, 12, 4, 3)),
                            rng.choice([-1.0, 0.1, 0.4, 1.0], (n, 300, 12, 4)), rng.random((n, 300, 12, 4)) < 0.3)
        g.write_part_ground_truth(root, o, np.arange(len(box.faces)) % 3, ["lid", "side"])
    for s in scene_ids:
        g.write_object_id_list(g.object_id_list_path(root, s), obj_ids)
        g.write_rs_wrt_kn(g.rs_wrt_kn_path(root, s), np.tile(np.eye(4), (num_frames, 1, 1)))
        g.write_collision_labels(root, s, [rng.random((num_points[o], 300, 12, 4)) < 0.5 for o in obj_ids])
        T_table_obj = np.tile(np.eye(4), (len(obj_ids), 1, 1))
        T_table_obj[:, :3, :3] = Rotation.random(len(obj_ids), random_state=s).as_matrix()
        T_table_obj[:, :3, 3] = rng.uniform(-0.2, 0.2, (len(obj_ids), 3))
        for cam in g.CAMERAS:
            T_table_cam = np.tile(np.eye(4), (num_frames, 1, 1))
            T_table_cam[:, :3, :3] = Rotation.random(num_frames, random_state=7).as_matrix()
            T_table_cam[:, :3, 3] = rng.uniform(-0.5, 0.5, (num_frames, 3))
            g.write_camK(g.camera_file(root, s, cam, "camK"), K)
            g.write_camera_poses(g.camera_file(root, s, cam, "camera_poses"),
                                 np.linalg.inv(T_table_cam[0]) @ T_table_cam)
            g.write_cam0_wrt_table(g.camera_file(root, s, cam, "cam0_wrt_table"), T_table_cam[0])
            for a in range(num_frames):
                X = np.linalg.inv(T_table_cam[a]) @ T_table_obj
                g.write_rgb(g.frame_path(root, s, cam, "rgb", a), rng.integers(0, 256, (24, 32, 3), dtype=np.uint8))
                g.write_depth(g.frame_path(root, s, cam, "depth", a),
                              rng.integers(0, 3000, (24, 32)).astype(np.uint16))
                g.write_label(g.frame_path(root, s, cam, "label", a),
                              rng.choice([0] + [o + 1 for o in obj_ids], (24, 32)))
                g.write_meta(g.frame_path(root, s, cam, "meta", a), X, obj_ids, K)
                g.write_annotation(g.frame_path(root, s, cam, "annotations", a), obj_ids, X)
                g.write_rect_labels(g.frame_path(root, s, cam, "rect", a), rng.random((5, 7)))
    return SimpleNamespace(root=root, obj_ids=obj_ids, num_points=num_points, scene_ids=scene_ids,
                           num_frames=num_frames, K=K, image_size=(32, 24))


@pytest.fixture(scope="session")
def tiny_shards(tiny_dataset, tmp_path_factory):
    """Training shards of ``tiny_dataset`` made by the real pipeline (treat as read-only): part ground
    truth imported, ``assign`` and ``project`` run with their defaults, then ``rgtools export`` with the
    bundled synthetic instructions, the paper split (scene 0 train, scene 1 test), both cameras, 2 frames
    per shard (3 train and 3 test shards of 1280×720 frames).

    Attributes: ``path`` (the export folder, for ``rgtools.data.ReasoningGraspDataset``), ``manifest``,
    ``root`` (a private copy of the dataset root), ``instructions`` (the instruction files used) and
    ``source`` (``rgtools.export.source.DatasetSource``: ``source.load(FrameId)`` gives a frame's arrays).
    """
    import shutil
    from types import SimpleNamespace

    from rgtools.assign import AssignConfig, run_assign
    from rgtools.export import ExportConfig, export
    from rgtools.export.source import DatasetSource
    from rgtools.instructions.records import bundled_instruction_files
    from rgtools.parts import import_ground_truth
    from rgtools.project import ProjectConfig, run_project
    from rgtools.workspace import Workspace

    base = tmp_path_factory.mktemp("tiny_shards")
    root = base / "synth"
    shutil.copytree(tiny_dataset, root)
    import_ground_truth(root, Workspace.for_root(root))
    run_assign(AssignConfig(root=root))
    run_project(ProjectConfig(root=root))
    instructions = bundled_instruction_files("synthetic")
    config = ExportConfig(root=root, out=base / "shards", instructions=instructions, executor="serial",
                          frames_per_shard=2)
    manifest = export(config)
    return SimpleNamespace(path=config.out, manifest=manifest, root=root, instructions=instructions,
                           source=DatasetSource.for_root(root))


#: Objects of ``tiny_dataset``: mug, knife, shampoo bottle, banana (with parts), soup can, ball (part-less).
TINY_DATASET_OBJECTS = (0, 2, 7, 11, 16, 17)


def _tiny_dataset_key(cfg_json: dict) -> str:
    """Hash of the tiny dataset's config and of every source file that shapes it."""
    import hashlib
    import json
    from pathlib import Path

    repo = Path(__file__).resolve().parent.parent
    h = hashlib.sha256(json.dumps(cfg_json, sort_keys=True).encode())
    files = sorted([*(repo / "rgtools" / "synth").glob("*.py"), *(repo / "rgtools" / "grasps").glob("*.py"),
                    *(repo / "rgtools" / "graspnet").glob("*.py"), repo / "manifests" / "synthetic" / "catalog.json"])
    for f in files:
        h.update(f.name.encode() + f.read_bytes())
    return h.hexdigest()[:16]


@pytest.fixture(scope="session")
def tiny_dataset(tmp_path_factory, request):
    """The smallest ``rgtools synth`` dataset: a real GraspNet-1Billion-layout root (treat as read-only).

    Objects 0 mug, 2 knife, 7 shampoo bottle, 11 banana, 16 soup can, 17 ball (``TINY_DATASET_OBJECTS``);
    2 scenes × kinect + realsense × 3 frames of 1280×720; 12 grasp points per object (≥ 4 per part); part
    ground truth in ``parts_gt/``; seed 0. Built once per source version into pytest's cache (set
    ``RGTOOLS_TINY_DATASET_NOCACHE=1`` to rebuild) and copied into this session's temporary folder, so
    workspaces written next to it stay private. Returns the root ``Path``.
    """
    import dataclasses
    import os
    import shutil

    from rgtools.synth import SynthConfig, synthesize

    base = tmp_path_factory.mktemp("tiny_dataset")
    cfg = SynthConfig(out=base / "synth", scenes=2, frames=3, object_ids=TINY_DATASET_OBJECTS,
                      grasp_points=12, min_part_points=4, min_objects=4, max_objects=6, seed=0)
    store = getattr(request.config, "cache", None)  # None under -p no:cacheprovider
    if os.environ.get("RGTOOLS_TINY_DATASET_NOCACHE") or store is None:
        return synthesize(cfg).root
    cache = store.mkdir("rgtools_tiny_dataset") / _tiny_dataset_key(cfg.to_json())
    if not (cache / "config.json").is_file():
        build = cache.parent / f".build-{os.getpid()}"  # same file system as the cache: atomic rename
        shutil.rmtree(build, ignore_errors=True)
        synthesize(dataclasses.replace(cfg, out=build))
        try:
            os.replace(build, cache)
        except OSError:  # another session stored the same dataset first: use that one
            shutil.rmtree(build, ignore_errors=True)
        # keep the four newest versions (older sources) so the cache does not grow without bound
        versions = sorted((p for p in cache.parent.iterdir() if not p.name.startswith(".")),
                          key=lambda p: p.stat().st_mtime, reverse=True)
        for old in versions[4:]:
            shutil.rmtree(old, ignore_errors=True)
    root = base / "synth"
    shutil.copytree(cache, root)
    return root
