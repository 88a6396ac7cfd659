"""Benchmark of rgtools.grasps: rotations, 6D → rect, scene grasps of one frame, NMS and rect IoU.

Run on one core (the script sets ``OMP_NUM_THREADS=1`` before NumPy loads):

    .venv/bin/python benchmarks/bench_grasps.py            # full sizes (needs ~3 GB of RAM)
    .venv/bin/python benchmarks/bench_grasps.py --quick    # small sizes, a smoke run

Each figure is the best of ``--repeat`` runs (the median is printed beside it); the header gives the load
average, as other jobs on the machine slow the wall-clock figures. The scene benchmark builds
one synthetic object label in memory (2,000 points × 300 × 12 × 4; μ = −1 for 70 % of the entries and
0.1/0.2/0.4/0.6/0.8/1.0 for 5 % each; widths random; angles and depths on the label grid), and streams it as
9 objects with different poses and different random collision masks (30 % in collision); the threshold
μ ≤ 0.4 keeps 15 % × 70 % ≈ 10.5 % of 259M candidates, about 27M grasps. Peak memory is measured with
tracemalloc (NumPy reports its buffers to it) as the growth during the call, next to the output size.
"""

from __future__ import annotations

import os

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("MKL_NUM_THREADS", "1")

import argparse  # noqa: E402
import statistics  # noqa: E402
import time  # noqa: E402
import tracemalloc  # noqa: E402
from collections.abc import Callable  # noqa: E402
from dataclasses import dataclass  # noqa: E402

import numpy as np  # noqa: E402

from rgtools import grasps as G  # noqa: E402


@dataclass
class SyntheticLabel:
    points: np.ndarray
    offsets: np.ndarray
    scores: np.ndarray


def make_label(num_points: int, rng: np.random.Generator) -> SyntheticLabel:
    """A label with the benchmark's μ distribution (float32 arrays like ``read_grasp_label``)."""
    shape = (num_points, G.NUM_VIEWS, G.NUM_ANGLES, G.NUM_DEPTHS)
    u = rng.random(shape, dtype=np.float32)
    scores = np.full(shape, -1.0, dtype=np.float32)
    for k, mu in enumerate((0.1, 0.2, 0.4, 0.6, 0.8, 1.0)):
        scores[(u >= 0.70 + 0.05 * k) & (u < 0.75 + 0.05 * k)] = mu
    del u
    offsets = np.empty((*shape, 3), dtype=np.float32)
    offsets[..., 0] = G.ANGLES.astype(np.float32)[None, None, :, None]
    offsets[..., 1] = G.DEPTHS.astype(np.float32)[None, None, None, :]
    offsets[..., 2] = rng.uniform(0.01, 0.1, shape).astype(np.float32)
    points = rng.uniform(-0.05, 0.05, (num_points, 3)).astype(np.float32)
    return SyntheticLabel(points, offsets, scores)


def random_pose(rng: np.random.Generator) -> np.ndarray:
    q, _ = np.linalg.qr(rng.normal(size=(3, 3)))
    pose = np.eye(4)
    pose[:3, :3] = q * np.sign(np.linalg.det(q))
    pose[:3, 3] = rng.uniform([-0.2, -0.2, 0.4], [0.2, 0.2, 0.8])
    return pose


@dataclass
class Timing:
    wall: list[float]
    cpu: list[float]

    def cells(self, unit: str = "ms") -> tuple[str, str, str]:
        scale, fmt = (1e3, "{:.1f} ms") if unit == "ms" else (1.0, "{:.2f} s")
        return (
            fmt.format(min(self.wall) * scale),
            fmt.format(statistics.median(self.wall) * scale),
            fmt.format(min(self.cpu) * scale),
        )


def timed(fn: Callable[[], object], repeat: int) -> Timing:
    """Wall-clock and process CPU time of ``repeat`` calls (CPU time is less sensitive to other load)."""
    timing = Timing([], [])
    for _ in range(repeat):
        w0, c0 = time.perf_counter(), time.process_time()
        fn()
        timing.wall.append(time.perf_counter() - w0)
        timing.cpu.append(time.process_time() - c0)
    return timing


def top_down_grasps(n: int, rng: np.random.Generator) -> np.ndarray:
    """(n, 17) float32 grasps whose approach is within ~5° of the camera +z (all pass the 0.99 filter)."""
    towards = np.tile([0.0, 0.0, 1.0], (n, 1)) + rng.normal(scale=0.03, size=(n, 3))
    towards[np.linalg.norm(towards[:, :2], axis=1) > 0.1] = [0.0, 0.0, 1.0]  # keep within ~5.7°
    rotations = G.viewpoint_to_matrix(towards, rng.uniform(0, np.pi, n))
    grasps = np.zeros((n, G.GRASP_ARRAY_LEN), dtype=np.float32)
    grasps[:, G.SCORE] = rng.choice(1.1 - G.FRICTION_LADDER, n)
    grasps[:, G.WIDTH] = rng.uniform(0.01, 0.1, n)
    grasps[:, G.HEIGHT] = G.GRASP_HEIGHT
    grasps[:, G.DEPTH] = rng.choice(G.DEPTHS, n)
    grasps[:, G.ROTATION] = rotations.reshape(-1, 9)
    grasps[:, G.TRANSLATION] = rng.uniform([-0.3, -0.2, 0.4], [0.3, 0.2, 0.9], (n, 3))
    grasps[:, G.OBJECT_ID] = rng.integers(0, 9, n)
    return grasps


def memory_scene_rows(num_points: int, rng: np.random.Generator, repeat: int) -> list[tuple[str, ...]]:
    """``scene_grasps`` on one in-memory label streamed as 9 objects (poses and collisions differ)."""
    rows: list[tuple[str, ...]] = []
    label = make_label(num_points, rng)
    poses = [random_pose(rng) for _ in range(9)]
    collisions = [rng.random(label.scores.shape, dtype=np.float32) < 0.3 for _ in range(9)]
    label_bytes = label.points.nbytes + label.offsets.nbytes + label.scores.nbytes + collisions[0].nbytes
    candidates = 9 * label.scores.size

    def objects():
        for i in range(9):
            yield i, label, poses[i], collisions[i]

    def run_scene():
        return G.scene_grasps(objects(), fric_coef_thresh=0.4, return_label_index=True)

    tracemalloc.start()  # a separate run for memory: tracemalloc slows allocation a little
    group, index = run_scene()
    _, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    num, out_bytes = len(group), group.array.nbytes + index.nbytes
    del group, index
    t = timed(run_scene, repeat)
    name = f"scene_grasps, 9 × {num_points:,} points ({candidates / 1e6:.0f}M candidates → {num / 1e6:.1f}M)"
    rows.append((name, *t.cells("s"), "≤ 4 s"))
    rows.append(
        (
            "  memory growth during the call (tracemalloc peak)",
            f"{peak / 2**20:,.0f} MiB",
            "",
            "",
            f"output {out_bytes / 2**20:,.0f} MiB (grasps + label index); one object's labels {label_bytes / 2**20:,.0f} MiB",
        )
    )

    return rows


def disk_scene_rows(num_points: int, rng: np.random.Generator) -> list[tuple[str, ...]]:
    """``load_scene_grasps`` end to end on a temporary root (compressed npz labels, 9 objects)."""
    import tempfile
    from pathlib import Path

    from rgtools import graspnet

    with tempfile.TemporaryDirectory(prefix="bench_grasps_") as tmp:
        root = Path(tmp) / "root"
        obj_ids = list(range(9))
        label_bytes = 0
        collisions = []
        for obj_id in obj_ids:
            label = make_label(num_points, rng)
            collision = rng.random(label.scores.shape, dtype=np.float32) < 0.3
            graspnet.write_grasp_label(
                root, obj_id, label.points, label.offsets, label.scores, collision, compress_level=1
            )
            label_bytes = label.points.nbytes + label.offsets.nbytes + label.scores.nbytes + collision.nbytes
            collisions.append(rng.random(label.scores.shape, dtype=np.float32) < 0.3)
            del label, collision
        graspnet.write_collision_labels(root, 0, collisions, compress_level=1)
        del collisions
        graspnet.write_object_id_list(graspnet.object_id_list_path(root, 0), obj_ids)
        poses = np.stack([random_pose(rng) for _ in obj_ids])
        graspnet.write_annotation(graspnet.frame_path(root, 0, "kinect", "annotations", 0), obj_ids, poses)

        def run():
            return G.load_scene_grasps(root, 0, "kinect", 0, fric_coef_thresh=0.4, return_label_index=True)

        tracemalloc.start()
        group, index = run()
        _, peak = tracemalloc.get_traced_memory()
        tracemalloc.stop()
        num, out_bytes = len(group), group.array.nbytes + index.nbytes
        del group, index
        t = timed(run, 1)
    name = f"load_scene_grasps from disk, 9 × {num_points:,} points (→ {num / 1e6:.2f}M)"
    return [
        (name, *t.cells("s"), "-"),
        (
            "  memory growth during the call (tracemalloc peak)",
            f"{peak / 2**20:,.0f} MiB",
            "",
            "",
            f"output {out_bytes / 2**20:,.0f} MiB + one object's labels {label_bytes / 2**20:,.0f} MiB",
        ),
    ]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="small sizes (smoke run)")
    parser.add_argument("--repeat", type=int, default=5, help="runs per figure (best and median printed)")
    parser.add_argument("--scene-repeat", type=int, default=2, help="runs of the scene-grasps figure")
    parser.add_argument(
        "--disk-points",
        type=int,
        default=300,
        help="grasp points per object of the on-disk load_scene_grasps run (0 skips it)",
    )
    args = parser.parse_args()
    load_at_start = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
    rng = np.random.default_rng(0)
    n = 10_000 if args.quick else 1_000_000
    num_points = 50 if args.quick else 2_000
    rows: list[tuple[str, ...]] = []

    # 1. view + angle → rotation
    towards = rng.normal(size=(n, 3)).astype(np.float32)
    angles = rng.uniform(0, np.pi, n).astype(np.float32)
    t = timed(lambda: G.viewpoint_to_matrix(towards, angles), args.repeat)
    rows.append((f"viewpoint_to_matrix, {n:,} grasps (float32)", *t.cells(), "≤ 60 ms"))
    view_angle = rng.integers(0, G.NUM_VIEWS * G.NUM_ANGLES, n)
    templates = G.template_rotations().reshape(-1, 3, 3)
    t = timed(lambda: np.take(templates, view_angle, axis=0), args.repeat)
    rows.append((f"template_rotations lookup, {n:,} grasps", *t.cells(), "≤ 60 ms"))

    # 2. 6D → rect, every grasp passing the approach filter
    grasps = top_down_grasps(n, rng)
    if not (grasps[:, 10] > G.APPROACH_THRESH).all():
        raise RuntimeError("benchmark grasps must all pass the approach filter")
    t = timed(lambda: G.grasps_to_rects(grasps, "kinect"), args.repeat)
    rows.append((f"grasps_to_rects, {n:,} grasps (all kept)", *t.cells(), "≤ 45 ms"))

    # 3. NMS and rect IoU (no targets; for reference)
    nms_input = grasps[: min(n, 100_000)]
    kept = len(G.nms_grasps(nms_input)[1])
    t = timed(lambda: G.nms_grasps(nms_input), max(1, args.repeat // 2))
    rows.append((f"nms_grasps, {len(nms_input):,} grasps → {kept:,} kept", *t.cells(), "-"))
    rects = G.grasps_to_rects(grasps[:1000], "kinect")[0]
    t = timed(lambda: G.rect_iou(rects[:, None], rects[None, :]), max(1, args.repeat // 2))
    rows.append(("rect_iou, 1,000 × 1,000 pairs", *t.cells(), "-"))

    # 4. scene grasps of one frame: 9 objects streamed one at a time (in memory, then from disk)
    rows.extend(memory_scene_rows(num_points, rng, args.scene_repeat))
    if args.disk_points:
        rows.extend(disk_scene_rows(10 if args.quick else args.disk_points, rng))

    header = ("benchmark", "wall best", "wall median", "CPU best", "target")
    widths = [max(len(r[i]) for r in [header, *rows] if not r[0].startswith("  ")) for i in range(5)]
    load_at_end = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
    print(
        f"rgtools.grasps benchmark (one core, OMP_NUM_THREADS={os.environ['OMP_NUM_THREADS']}; "
        f"load average {load_at_start:.1f} at start, {load_at_end:.1f} at end on {os.cpu_count()} CPUs)"
    )
    print(" | ".join(h.ljust(w) for h, w in zip(header, widths, strict=True)))
    print("-+-".join("-" * w for w in widths))
    for r in rows:
        print(" | ".join(c.ljust(w) for c, w in zip(r, widths, strict=False)))


if __name__ == "__main__":
    main()
