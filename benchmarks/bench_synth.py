"""Benchmark of ``rgtools synth``: the default dataset's time and size, frame rendering, grasp labelling.

Run on demand (not part of the tests)::

    .venv/bin/python benchmarks/bench_synth.py                 # default dataset, 2 workers
    .venv/bin/python benchmarks/bench_synth.py --scenes 2 --frames 4 --workers 1
    .venv/bin/python benchmarks/bench_synth.py --scenes 4 --extrapolate 100   # full library, 100 scenes

Prints: total wall time and disk size of the dataset (targets: ≤ 5 min on 2 cores, ≤ 1 GB), the
per-object grasp-labelling time, and the time to render one 1280×720 frame (RGB, depth, labels) with
one ray-casting thread (target ≤ 0.25 s per core). Every figure comes with its CPU time (this process
plus its workers), which does not grow when other jobs share the machine: on an idle 2-core machine the
wall time is about CPU time / 2 for the parallel dataset build.
"""

from __future__ import annotations

import argparse
import os
import resource
import shutil
import tempfile
import time
from pathlib import Path

import numpy as np

from rgtools import progress
from rgtools.catalog import bundled_catalog
from rgtools.grasps import camera_matrix
from rgtools.synth import SynthConfig, synthesize
from rgtools.synth.antipodal import label_object
from rgtools.synth.appearance import random_lighting, random_table
from rgtools.synth.objects import DEMO_OBJECT_IDS, build_object, surface_of
from rgtools.synth.render import SceneRenderer
from rgtools.synth.scenes import camera_trajectory, footprint, place_objects


def folder_size(path: Path) -> int:
    return sum(f.stat().st_size for f in path.rglob("*") if f.is_file())


def bench_render(num_frames: int = 8, textures: bool = True) -> None:
    """One scene of 10 objects, one thread, kinect and realsense frames (procedural or flat appearance)."""
    objects = [build_object(e, 0) for e in bundled_catalog("synthetic")]
    rng = np.random.default_rng(0)
    ids = rng.permutation(len(objects))[:10]
    layout = place_objects(ids, {i: footprint(objects[i].vertices) for i in ids}, rng)
    meshes = [(objects[i].vertices.astype(float) @ P[:3, :3].T + P[:3, 3], objects[i].faces)
              for i, P in zip(layout.obj_ids, layout.poses, strict=True)]
    t0 = time.perf_counter()
    looks = {}
    if textures:
        looks = {"surfaces": [surface_of(objects[i], 0) for i in layout.obj_ids],
                 "table_texture": random_table(np.random.default_rng(1)),
                 "lighting": random_lighting(np.random.default_rng(2))}
    renderer = SceneRenderer(meshes, layout.obj_ids, [objects[i].face_colors for i in layout.obj_ids],
                             np.array([160, 140, 120], np.uint8), nthreads=1, **looks)
    build = time.perf_counter() - t0
    for camera in ("kinect", "realsense"):
        K = camera_matrix(camera)
        poses = camera_trajectory(num_frames, rng)
        renderer.render(K, np.linalg.inv(poses[0]), 1280, 720)  # warm-up
        times, cpu = [], []
        for pose in poses:
            t0, c0 = time.perf_counter(), time.process_time()
            renderer.render(K, np.linalg.inv(pose), 1280, 720)
            times.append(time.perf_counter() - t0)
            cpu.append(time.process_time() - c0)
        print(f"render {camera} 1280x720, {len(layout.obj_ids)} objects, {'textured' if textures else 'flat'}, 1 thread: "
              f"median {np.median(times):.3f} s wall, {np.median(cpu):.3f} s CPU per frame "
              f"(scene build {build:.3f} s)")


def bench_labelling(num_points: int, names: list[str]) -> None:
    catalog = {o.name: o for o in bundled_catalog("synthetic")}
    for category in names:
        obj = build_object(catalog[category], 0)
        t0, c0 = time.perf_counter(), time.process_time()
        labels = label_object(obj.vertices, obj.faces, num_points, np.random.default_rng(0), nthreads=1)
        seconds, cpu = time.perf_counter() - t0, time.process_time() - c0
        good = (labels.scores > 0) & ~labels.collision
        print(f"label {category:<15} {len(obj.faces):5d} faces, {num_points} points x 14400: {seconds:.2f} s wall, "
              f"{cpu:.2f} s CPU, {good.sum()} collision-free force-closure grasps")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenes", type=int, default=SynthConfig.scenes)
    parser.add_argument("--frames", type=int, default=SynthConfig.frames)
    parser.add_argument("--grasp-points", type=int, default=SynthConfig.grasp_points)
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--out", type=Path, default=None, help="keep the dataset here (default: a temp folder)")
    parser.add_argument("--skip-dataset", action="store_true")
    parser.add_argument("--skip-labelling", action="store_true", help="no separate per-object labelling figures")
    parser.add_argument("--demo-objects", action="store_true",
                        help="only the demo's 24-object subset (default: the whole library)")
    parser.add_argument("--extrapolate", type=int, default=0, metavar="SCENES",
                        help="also print the time and size extrapolated to this many scenes")
    args = parser.parse_args()
    progress.set_enabled(False)
    print(f"cpus: {os.cpu_count()}, load average: {os.getloadavg()[0]:.1f}")
    bench_render(textures=False)
    bench_render(textures=True)
    if not args.skip_labelling:
        bench_labelling(args.grasp_points, ["mug", "knife", "cracker box", "ball", "teapot", "scissors"])
    if args.skip_dataset:
        return
    tmp = Path(tempfile.mkdtemp(prefix="bench_synth_"))
    out = args.out or tmp / "synth"
    try:
        cfg = SynthConfig(out=out, scenes=args.scenes, frames=args.frames, grasp_points=args.grasp_points,
                          workers=args.workers, overwrite=args.out is not None,
                          object_ids=DEMO_OBJECT_IDS if args.demo_objects else None)
        before = [resource.getrusage(who) for who in (resource.RUSAGE_SELF, resource.RUSAGE_CHILDREN)]
        result = synthesize(cfg)
        after = [resource.getrusage(who) for who in (resource.RUSAGE_SELF, resource.RUSAGE_CHILDREN)]
        cpu = sum(a.ru_utime + a.ru_stime - b.ru_utime - b.ru_stime for a, b in zip(after, before, strict=True))
        size = folder_size(out)
        obj = np.array(list(result.object_seconds.values()))
        print(f"dataset: {result.num_objects} objects x {cfg.grasp_points} grasp points, {cfg.scenes} scenes, "
              f"{result.num_frames} frames, {cfg.workers} workers: {result.total_seconds:.1f} s wall, "
              f"{cpu:.1f} s CPU, {size / 1e6:.0f} MB on disk (load average now {os.getloadavg()[0]:.1f})")
        print(f"  per object (build + label + write, inside a worker): median {np.median(obj):.2f} s, "
              f"max {obj.max():.2f} s")
        print(f"  per frame render (inside a worker): median {np.median(result.render_seconds):.3f} s")
        for sub in ("grasp_label", "collision_label", "models", "scenes"):
            print(f"  {sub:<16} {folder_size(out / sub) / 1e6:7.1f} MB")
        if args.extrapolate:
            # objects are made once; scenes cost the same each (same frames and object counts on average)
            object_wall = sum(result.object_seconds.values()) / min(cfg.workers, result.num_objects)
            scene_wall = max(result.total_seconds - object_wall, 0.0)
            per_scene_mb = (folder_size(out / "scenes") + folder_size(out / "collision_label")) / 1e6 / cfg.scenes
            fixed_mb = (size / 1e6) - per_scene_mb * cfg.scenes
            k = args.extrapolate / cfg.scenes
            total_mb = fixed_mb + per_scene_mb * args.extrapolate
            print(f"extrapolated to {args.extrapolate} scenes: about {object_wall + k * scene_wall:.0f} s wall "
                  f"({object_wall:.0f} s objects + {k * scene_wall:.0f} s scenes), {total_mb:.0f} MB "
                  f"({per_scene_mb:.1f} MB per scene)")
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    main()
