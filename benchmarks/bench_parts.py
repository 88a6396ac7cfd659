"""Benchmark the part pipeline (prints figures; run on demand, not in the tests).

1. **One frame**: a 1280×720 kinect frame with 10 part-labelled objects and about 1e6 6D grasps (friction
   filtered) — scene grasps with their parts, part masks, 6D → rect and rect → part — on one core.
   Target ≤ 1 s.
2. **The default synthetic dataset** (``--dataset``): ``rgtools synth`` defaults → import the ground-truth
   parts as ``auto`` → ``assign`` → ``project --workers 2``. Target ≤ 2 min for assign + project on 2 cores.
   ``--rect-rule`` / ``--rect-fallback`` pick the project stage's rect rule and fallback (``--scenes`` a
   subset); the per-part target share is printed too.
3. **Per-part grasp-point sampling** (``--sampling``): label-time cost per object of the per-part floor and
   top-up (``min_part_points`` default) against whole-surface points only (``min_part_points=0``), one thread,
   with the grasp points and force-closure, collision-free grasps each part gets.

    .venv/bin/python benchmarks/bench_parts.py             # the frame benchmark
    .venv/bin/python benchmarks/bench_parts.py --dataset   # also the whole synthetic dataset
    .venv/bin/python benchmarks/bench_parts.py --dataset --no-frame --root data/synthetic   # reuse a root
    .venv/bin/python benchmarks/bench_parts.py --no-frame --sampling --objects 0,2,3,4,6,11
"""

from __future__ import annotations

import os

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import argparse  # noqa: E402
import statistics  # noqa: E402
import tempfile  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402
from types import SimpleNamespace  # noqa: E402

import numpy as np  # noqa: E402
import trimesh  # noqa: E402
from scipy.spatial.transform import Rotation  # noqa: E402

from rgtools import assign, grasps, project  # noqa: E402

KINECT = np.array([[631.54864502, 0, 638.43517329], [0, 631.20751953, 366.49904066], [0, 0, 1]])
H, W = 720, 1280


def make_object(obj_id: int, rng: np.random.Generator) -> project.PartModel:
    """A box (2 parts, split at x = 0) or a cylinder (3 parts along z), ~5–10 cm."""
    if obj_id % 2 == 0:
        mesh = trimesh.creation.box(rng.uniform(0.05, 0.1, 3)).subdivide().subdivide()
        centres = mesh.triangles_center
        face_labels = np.where(centres[:, 0] < 0, 1, 2).astype(np.int16)
        parts = ["left", "right"]
    else:
        height = rng.uniform(0.06, 0.1)
        mesh = trimesh.creation.cylinder(radius=rng.uniform(0.02, 0.04), height=height, sections=48)
        mesh = mesh.subdivide()
        z = mesh.triangles_center[:, 2]
        face_labels = (1 + (z > -height / 6) + (z > height / 6)).astype(np.int16)
        parts = ["base", "body", "top"]
    points, faces = trimesh.sample.sample_surface(mesh, 20000, seed=obj_id)
    return project.PartModel(obj_id=obj_id, parts=parts, vertices=np.asarray(mesh.vertices, np.float32),
                             faces=np.asarray(mesh.faces), face_labels=face_labels,
                             points=points.astype(np.float32), point_labels=face_labels[faces])


def make_label(model: project.PartModel, num_points: int, valid_fraction: float, rng: np.random.Generator):
    """A grasp label with ``num_points`` surface points, the 300×12×4 grid and ~``valid_fraction`` valid μ."""
    mesh = trimesh.Trimesh(model.vertices, model.faces, process=False)
    points, _ = trimesh.sample.sample_surface(mesh, num_points, seed=model.obj_id)
    shape = (num_points, grasps.NUM_VIEWS, grasps.NUM_ANGLES, grasps.NUM_DEPTHS)
    offsets = np.empty((*shape, 3), np.float32)
    offsets[..., 0] = grasps.ANGLES[None, None, :, None]
    offsets[..., 1] = grasps.DEPTHS[None, None, None, :]
    offsets[..., 2] = 0.05
    scores = np.where(rng.random(shape) < valid_fraction, rng.choice([0.1, 0.2, 0.3, 0.4], shape), -1.0)
    return SimpleNamespace(points=points.astype(np.float32), offsets=offsets, scores=scores.astype(np.float32))


def render_scene(models, poses):
    """Label png and depth (mm) of the objects, by ray casting all of them in the camera frame."""
    import open3d as o3d

    scene = o3d.t.geometry.RaycastingScene()
    ids = []
    for model, pose in zip(models, poses, strict=True):
        v = model.vertices @ pose[:3, :3].T + pose[:3, 3]
        ids.append(scene.add_triangles(o3d.core.Tensor(v.astype(np.float32)),
                                       o3d.core.Tensor(model.faces.astype(np.uint32))))
    v, u = np.mgrid[0:H, 0:W]
    uv = np.stack([u.ravel(), v.ravel()], axis=1)
    rays = project.pixel_rays(uv, KINECT, np.eye(4))
    hit = scene.cast_rays(o3d.core.Tensor(rays))
    gid = hit["geometry_ids"].numpy()
    lookup = np.zeros(max(ids) + 2, np.uint8)
    for model, i in zip(models, ids, strict=True):
        lookup[i] = model.obj_id + 1
    label = np.where(gid == o3d.t.geometry.RaycastingScene.INVALID_ID, 0, lookup[np.minimum(gid, len(lookup) - 1)])
    depth = np.where(label > 0, hit["t_hit"].numpy() * 1000, 0).astype(np.uint16)  # rays have z = 1
    return label.reshape(H, W).astype(np.uint8), depth.reshape(H, W)


def bench_frame(repeats: int) -> None:
    rng = np.random.default_rng(0)
    models = [make_object(i, rng) for i in range(10)]
    poses = np.tile(np.eye(4), (10, 1, 1))
    poses[:, :3, :3] = Rotation.random(10, random_state=1).as_matrix()
    for i in range(10):
        poses[i, :3, 3] = (-0.24 + 0.12 * (i % 5), -0.07 + 0.14 * (i // 5), 0.5)
    label, depth = render_scene(models, poses)
    labels = {m.obj_id: make_label(m, 100, 0.07, rng) for m in models}
    approaches = -grasps.generate_views(grasps.NUM_VIEWS)
    t0 = time.perf_counter()
    assignments = {m.obj_id: assign.assign_object(m.obj_id, m.parts, m.points, m.point_labels,
                                                  labels[m.obj_id].points, labels[m.obj_id].scores.shape,
                                                  approaches, grasps.DEPTHS, 0.005)
                   for m in models}
    t_assign = time.perf_counter() - t0
    part_models = {m.obj_id: m for m in models}
    filters = project.ProjectFilters()
    obj_ids = [m.obj_id for m in models]
    for m in models:  # build the ray-casting scenes once (a worker does this once per object)
        m.raycasting_scene()
    times, parts_t, cpu = [], [], []
    for _ in range(repeats):
        t0, c0 = time.perf_counter(), time.process_time()
        g, gp = project.scene_part_grasps(obj_ids, poses, labels, assignments, None, 0.4)
        t1 = time.perf_counter()
        out = project.project_frame(label, KINECT, obj_ids, poses, part_models, g, gp, filters, depth)
        t2 = time.perf_counter()
        times.append(t2 - t0)
        cpu.append(time.process_time() - c0)
        parts_t.append((t1 - t0, t2 - t1))
    t0 = time.perf_counter()
    part_mask = project.render_part_mask(label, KINECT, obj_ids, poses, part_models, depth)
    t_mask = time.perf_counter() - t0
    with tempfile.TemporaryDirectory() as tmp:
        t0 = time.perf_counter()
        project.save_frame_labels(Path(tmp) / "f.npz", out)
        t_save = time.perf_counter() - t0
        size = (Path(tmp) / "f.npz").stat().st_size
    best = int(np.argmin(times))
    print(f"frame 1280x720, 10 objects ({int((label > 0).sum()):,} object pixels), {len(g):,} 6D grasps, "
          f"{len(out.rects):,} rects ({int((out.rect_parts > 0).sum()):,} on a part), one core")
    print(f"  scene grasps + parts: {parts_t[best][0]:.3f} s   part masks + rects + filters: "
          f"{parts_t[best][1]:.3f} s (part masks alone {t_mask:.3f} s)")
    print(f"  total per frame: best {min(times):.3f} s, median {statistics.median(times):.3f} s "
          f"over {repeats} (CPU best {min(cpu):.3f} s; load average {os.getloadavg()[0]:.1f}; target <= 1 s)")
    print(f"  write frame file: {t_save:.3f} s, {size / 1e3:.0f} kB; "
          f"assign (10 objects x 100 points x 300 x 4 centres): {t_assign:.2f} s")
    assert part_mask.shape == (H, W)


def bench_assign_real_size() -> None:
    """Assign one object of GraspNet size: 3,500 grasp points × 300 views × 4 depths = 4.2M centres."""
    rng = np.random.default_rng(1)
    model = make_object(1, rng)  # three parts
    mesh = trimesh.Trimesh(model.vertices, model.faces, process=False)
    points, _ = trimesh.sample.sample_surface(mesh, 3500, seed=2)
    approaches = -grasps.generate_views(grasps.NUM_VIEWS)
    t0, c0 = time.perf_counter(), time.process_time()
    a = assign.assign_object(1, model.parts, model.points, model.point_labels, points, (3500, 300, 12, 4),
                             approaches, grasps.DEPTHS, 0.005)
    dt, dc = time.perf_counter() - t0, time.process_time() - c0
    moved = float((a.grasp_parts != a.point_parts[:, None, None]).mean())
    print(f"assign one GraspNet-size object (3 parts, 20k annotation points, 4.2M grasp centres), one core: "
          f"{dt:.2f} s ({dc:.2f} s CPU); centre part differs from point part for {100 * moved:.1f} % of (point, view, depth)")


def _cpu_seconds() -> float:
    """User + system CPU seconds of this process and its finished children (the pool workers)."""
    import resource

    own, children = resource.getrusage(resource.RUSAGE_SELF), resource.getrusage(resource.RUSAGE_CHILDREN)
    return own.ru_utime + own.ru_stime + children.ru_utime + children.ru_stime


def bench_sampling(obj_ids: list[int]) -> None:
    """Label time and per-part grasps of library objects: area-only sampling vs the per-part floor."""
    from scipy.spatial import cKDTree

    from rgtools.catalog import bundled_catalog
    from rgtools.synth import antipodal
    from rgtools.synth.objects import build_object

    catalog = bundled_catalog("synthetic")
    print("per-part grasp-point sampling, 96 whole-surface points, one thread "
          f"(load average {os.getloadavg()[0]:.1f}); per part: points / force-closure self-collision-free grasps")
    for obj_id in obj_ids:
        obj = build_object(catalog[obj_id], 0)
        cells = []
        for floor in (0, antipodal.MIN_PART_POINTS):
            t0, c0 = time.perf_counter(), time.process_time()
            lab = antipodal.label_object(obj.vertices, obj.faces, 96, np.random.default_rng([0, 2, obj_id]),
                                         nthreads=1, face_labels=obj.face_labels if obj.parts else None,
                                         min_part_points=floor, min_part_grasps=antipodal.MIN_PART_GRASPS if floor else 0)
            wall, cpu = time.perf_counter() - t0, time.process_time() - c0
            _, face = cKDTree(obj.vertices[obj.faces].mean(axis=1)).query(lab.points)  # the part of each point
            part = obj.face_labels[face]
            good = ((lab.scores > 0) & ~lab.collision).reshape(len(part), -1).sum(axis=1)
            per = ", ".join(f"{name} {int((part == k).sum())}/{int(good[part == k].sum()):,}"
                            for k, name in enumerate(obj.parts, start=1))
            cells.append(f"{len(lab.points)} pts {cpu:.1f} s CPU ({wall:.1f} s wall) [{per}]")
        print(f"  {obj_id:3d} {obj.name:16s} no floor: {cells[0]}\n      {'':16s} floor {antipodal.MIN_PART_POINTS}: "
              f"{cells[1]}")


def bench_dataset(workers: int, existing_root: Path | None, rect_rule: str = "cone", rect_fallback: str = "topdown",
                  scenes: list[int] | None = None) -> None:
    """The default ``rgtools synth`` dataset, end to end (synthesis itself is not counted).

    With ``existing_root`` (a root written by ``rgtools synth`` with default options) synthesis is
    skipped; the workspace always goes to a temporary folder.
    """
    from rgtools import parts
    from rgtools.synth import SynthConfig, synthesize
    from rgtools.workspace import Workspace

    with tempfile.TemporaryDirectory() as tmp:
        t0 = time.perf_counter()
        if existing_root is None:
            root = Path(tmp) / "synthetic"
            synthesize(SynthConfig(out=root, workers=workers))
        else:
            root = existing_root
        t_synth = time.perf_counter() - t0
        ws = Workspace.for_root(root, Path(tmp) / "ws")
        t0 = time.perf_counter()
        parts.import_ground_truth(root, ws)
        t_import = time.perf_counter() - t0
        load = os.getloadavg()[0]
        t0, c0 = time.perf_counter(), _cpu_seconds()
        assign.run_assign(assign.AssignConfig(root=root, workspace=ws.path, workers=workers))
        t_assign, c_assign = time.perf_counter() - t0, _cpu_seconds() - c0
        t0, c0 = time.perf_counter(), _cpu_seconds()
        report = project.run_project(project.ProjectConfig(root=root, workspace=ws.path, workers=workers,
                                                           rect_rule=rect_rule, rect_fallback=rect_fallback,
                                                           scenes=scenes))
        t_project, c_project = time.perf_counter() - t0, _cpu_seconds() - c0
        print(f"default synthetic dataset ({report.frames_written} frames, {len(report.objects_with_parts)} objects "
              f"with parts), {workers} workers, load average {load:.1f} at start: synth {t_synth:.1f} s "
              f"(not counted), import GT {t_import:.1f} s")
        print(f"  assign {t_assign:.1f} s wall ({c_assign:.1f} s CPU), project {t_project:.1f} s wall "
              f"({c_project:.1f} s CPU, {1000 * c_project / max(1, report.frames_written):.0f} ms CPU per frame); "
              f"assign + project {t_assign + t_project:.1f} s wall, {(c_assign + c_project) / workers:.1f} s "
              f"CPU / {workers} cores (target <= 120 s), rect rule {rect_rule}, fallback {rect_fallback}")
        t0 = time.perf_counter()
        project.run_project(project.ProjectConfig(root=root, workspace=ws.path, workers=workers,
                                                  rect_rule=rect_rule, rect_fallback=rect_fallback, scenes=scenes))
        print(f"  resume with nothing to do: {time.perf_counter() - t0:.2f} s")
        from rgtools.stats import compute_stats

        s = compute_stats(root, ws.path)
        shares = sorted(s.parts, key=lambda p: p.target_share)
        print(f"  parts visible with a rect target: min {100 * shares[0].target_share:.1f} % "
              f"({shares[0].object_name} / {shares[0].part}), median "
              f"{100 * shares[len(shares) // 2].target_share:.1f} %; "
              f"{sum(p.target_share >= 0.95 for p in s.parts)} of {len(s.parts)} parts at >= 95 %")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--dataset", action="store_true", help="Also run the whole default synthetic dataset.")
    parser.add_argument("--no-frame", action="store_true", help="Skip the single-frame and assign benchmarks.")
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--root", type=Path, help="Use this default synthetic root instead of synthesising one.")
    parser.add_argument("--rect-rule", default="cone", help="The project stage's rect rule (cone, graspnet).")
    parser.add_argument("--rect-fallback", default="topdown", help="The project stage's fallback (topdown, none).")
    parser.add_argument("--scenes", help="Scene ids to project (e.g. 0-3; default all).")
    parser.add_argument("--sampling", action="store_true", help="Per-part grasp-point sampling cost per object.")
    parser.add_argument("--objects", default="0,2,3,4,6,11", help="Library object ids for --sampling.")
    args = parser.parse_args()
    if not args.no_frame:
        bench_frame(args.repeats)
        bench_assign_real_size()
    if args.sampling:
        bench_sampling([int(i) for i in args.objects.split(",")])
    if args.dataset:
        from rgtools.ids import parse_ids

        bench_dataset(args.workers, args.root, args.rect_rule, args.rect_fallback,
                      parse_ids(args.scenes) if args.scenes else None)


if __name__ == "__main__":
    main()
