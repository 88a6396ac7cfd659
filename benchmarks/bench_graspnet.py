"""Benchmark rgtools.graspnet: ``rgtools check`` speed, frame read rate, grasp-label read/write.

Builds a GraspNet-sized scene in a temporary folder (1280×720 frames; per-frame files are hard links of
one written frame per camera, so building is quick while the check still opens every file), then prints:

- ``check`` (fast, ``--deep``, ``--poses``): seconds per root and milliseconds per frame;
- ``load_frame`` rate (rgb + depth + label + meta + XML + camera files) in frames per second;
- one object's grasp labels with ``--points`` points (× 300 × 12 × 4): write time and size, compressed
  and stored; read time (inflated, memory-mapped, memory-mapped then summed).

Usage::

    .venv/bin/python benchmarks/bench_graspnet.py                 # 1 scene × 256 frames × 2 cameras
    .venv/bin/python benchmarks/bench_graspnet.py --points 2000   # a heavy object's labels (~600 MB)
    .venv/bin/python benchmarks/bench_graspnet.py --root /data/graspnet --scenes 0-4   # a real download
"""

from __future__ import annotations

import argparse
import os
import tempfile
import time
from pathlib import Path

import numpy as np
from scipy.spatial.transform import Rotation

from rgtools import graspnet as g

W, H = 1280, 720


def build_scene(root: Path, scene_id: int, num_frames: int, obj_ids: list[int], rng: np.random.Generator) -> None:
    """One scene: real per-scene files, one written frame per camera hard-linked to every ann id."""
    g.write_object_id_list(g.object_id_list_path(root, scene_id), obj_ids)
    grids = [g.read_grasp_label(root, o, collision=False).grid_shape for o in obj_ids]
    g.write_collision_labels(root, scene_id, [rng.random(grid) < 0.3 for grid in grids])
    g.write_rs_wrt_kn(g.rs_wrt_kn_path(root, scene_id), np.tile(np.eye(4), (num_frames, 1, 1)))
    K = np.array([[631.55, 0, 638.43], [0, 631.21, 366.50], [0, 0, 1]])
    poses = np.tile(np.eye(4), (len(obj_ids), 1, 1))
    poses[:, :3, :3] = Rotation.random(len(obj_ids), random_state=scene_id).as_matrix()
    poses[:, :3, 3] = rng.uniform(-0.2, 0.2, (len(obj_ids), 3)) + [0, 0, 0.5]
    yy, xx = np.mgrid[0:H, 0:W]
    for cam in g.CAMERAS:
        g.write_camK(g.camera_file(root, scene_id, cam, "camK"), K)
        g.write_camera_poses(g.camera_file(root, scene_id, cam, "camera_poses"), np.tile(np.eye(4), (num_frames, 1, 1)))
        g.write_cam0_wrt_table(g.camera_file(root, scene_id, cam, "cam0_wrt_table"), np.eye(4))
        # smooth images with a little noise compress like real frames, not like white noise
        rgb = np.stack([(xx * 0.2) % 256, (yy * 0.3) % 256, (xx + yy) % 256], -1).astype(np.uint8)
        rgb = (rgb + rng.integers(0, 8, rgb.shape, dtype=np.uint8)).astype(np.uint8)
        depth = (450 + 100 * np.sin(xx / 90.0) * np.cos(yy / 70.0) + rng.integers(0, 4, (H, W))).astype(np.uint16)
        label = np.zeros((H, W), np.uint8)
        for k, o in enumerate(obj_ids):
            cx, cy = 150 + 120 * k, 360
            label[(xx - cx) ** 2 + (yy - cy) ** 2 < 50**2] = o + 1
        first = {kind: g.frame_path(root, scene_id, cam, kind, 0) for kind in g.REQUIRED_FRAME_KINDS}
        g.write_rgb(first["rgb"], rgb)
        g.write_depth(first["depth"], depth)
        g.write_label(first["label"], label)
        g.write_meta(first["meta"], poses, obj_ids, K)
        g.write_annotation(first["annotations"], obj_ids, poses)
        for ann_id in range(1, num_frames):
            for kind, src in first.items():
                os.link(src, g.frame_path(root, scene_id, cam, kind, ann_id))


def build_objects(root: Path, obj_ids: list[int], num_points: int, rng: np.random.Generator) -> None:
    import trimesh

    for o in obj_ids:
        g.write_model(root, o, trimesh.creation.icosphere(3, radius=0.04))
        write_labels(root, o, num_points, rng, compress=False)


def label_arrays(num_points: int, rng: np.random.Generator) -> dict[str, np.ndarray]:
    """Realistic label values: angle/depth on their grids, μ = −1 for 70 %, 30 % self-collision."""
    shape = (num_points, 300, 12, 4)
    offsets = np.empty((*shape, 3), np.float32)
    offsets[..., 0] = (np.arange(12) * np.pi / 12)[None, None, :, None]
    offsets[..., 1] = (0.01 * np.arange(1, 5))[None, None, None, :]
    offsets[..., 2] = rng.uniform(0.01, 0.1, shape).astype(np.float32)
    mu = rng.choice(np.array([0.1, 0.2, 0.4, 0.6, 0.8, 1.0], np.float32), shape)
    mu[rng.random(shape) < 0.7] = -1
    return {"points": rng.uniform(-0.04, 0.04, (num_points, 3)), "offsets": offsets, "scores": mu,
            "collision": rng.random(shape) < 0.3}


def write_labels(root: Path, obj_id: int, num_points: int, rng: np.random.Generator, compress: bool) -> None:
    a = label_arrays(num_points, rng)
    g.write_grasp_label(root, obj_id, a["points"], a["offsets"], a["scores"], a["collision"], compress=compress)


def timed(fn, repeat: int = 1) -> tuple[float, object]:
    best, out = float("inf"), None
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - t0)
    return best, out


def bench_check(root: Path, scenes: tuple[int, ...] | None, deep: bool) -> None:
    modes = [("fast", {}), ("fast, 2 threads", {"workers": 2}), ("--poses", {"poses": True})]
    if deep:
        modes += [(f"--deep, {min(8, os.cpu_count() or 1)} threads", {"deep": True}),
                  ("--deep, 1 thread", {"deep": True, "workers": 1})]
    for label, kw in modes:
        cfg = g.CheckConfig(root=root, scenes=scenes, **kw)
        seconds, report = timed(lambda cfg=cfg: g.check_root(cfg), repeat=1 if "deep" in label else 2)
        frames = sum(report.counts["frames"].values())
        print(f"check {label:18s}: {seconds:7.2f} s for {frames} frames ({1e3 * seconds / max(frames, 1):.2f} ms/frame), "
              f"{len(report.errors)} errors")


def bench_load_frame(root: Path, scene_id: int, n: int) -> None:
    frames = g.list_frames(root, scene_id, "kinect")[:n]
    g.load_frame(root, scene_id, "kinect", frames[0])  # warm imports
    seconds, _ = timed(lambda: [g.load_frame(root, scene_id, "kinect", a) for a in frames])
    print(f"load_frame                : {len(frames) / seconds:7.1f} frames/s ({1e3 * seconds / len(frames):.1f} ms/frame, "
          f"{W}×{H})")


def bench_labels(work: Path, num_points: int) -> None:
    rng = np.random.default_rng(1)
    cells = num_points * 300 * 12 * 4
    print(f"grasp labels              : {num_points} points × 300 × 12 × 4 = {cells / 1e6:.1f}M grasps per object")
    arrays = label_arrays(num_points, rng)
    for name, compress, level in [("level 6", True, 6), ("level 1", True, 1), ("stored ", False, 6)]:
        root = work / name.replace(" ", "")
        seconds, _ = timed(lambda root=root, a=arrays, c=compress, lv=level: g.write_grasp_label(
            root, 0, a["points"], a["offsets"], a["scores"], a["collision"], compress=c, compress_level=lv))
        size = g.grasp_label_path(root, 0).stat().st_size / 2**20
        t_full, _ = timed(lambda root=root: g.read_grasp_label(root, 0, mmap=False), repeat=2)
        t_nocoll, _ = timed(lambda root=root: g.read_grasp_label(root, 0, collision=False, mmap=False), repeat=2)
        line = (f"  {name} write {seconds:6.2f} s, {size:6.1f} MiB; read {t_full:5.2f} s (all keys), "
                f"{t_nocoll:5.2f} s (no collision)")
        if not compress:
            t_map, _ = timed(lambda root=root: g.read_grasp_label(root, 0), repeat=3)
            t_touch, _ = timed(lambda root=root: float(np.asarray(g.read_grasp_label(root, 0).scores).sum()))
            line += f", {1e3 * t_map:.2f} ms (mmap), {t_touch:.2f} s (mmap + sum of scores)"
        print(line)
        g.grasp_label_path(root, 0).unlink()


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--root", type=Path, help="check an existing root instead of building one")
    parser.add_argument("--scenes", default=None, help="scene ids of --root to check, e.g. 0-4")
    parser.add_argument("--frames", type=int, default=256, help="frames per camera of the built scene")
    parser.add_argument("--points", type=int, default=1000, help="grasp points of the label benchmark")
    parser.add_argument("--no-deep", action="store_true", help="skip the (slow) check --deep run")
    args = parser.parse_args()
    os.environ.setdefault("RGTOOLS_NO_PROGRESS", "1")
    with tempfile.TemporaryDirectory(prefix="bench_graspnet_") as tmp:
        work = Path(tmp)
        if args.root is not None:
            root, scenes = args.root, g.parse_scene_ids(args.scenes) if args.scenes else None
        else:
            root, scenes = work / "root", None
            rng = np.random.default_rng(0)
            t0 = time.perf_counter()
            build_objects(root, [0, 1, 2, 3], 20, rng)
            build_scene(root, 0, args.frames, [0, 1, 2, 3], rng)
            print(f"built 1 scene × {args.frames} frames × 2 cameras ({W}×{H}) in {time.perf_counter() - t0:.1f} s")
        bench_check(root, scenes, deep=not args.no_deep)
        first = (scenes or tuple(g.list_scenes(root)))[0]
        bench_load_frame(root, first, 32)
        bench_labels(work, args.points)


if __name__ == "__main__":
    main()
