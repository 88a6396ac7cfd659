"""Benchmark of the written object models: dense PLY (rgtools.synth.remesh) and dex-net SDF, per object.

Run on demand (not part of the tests)::

    .venv/bin/python benchmarks/bench_models.py                  # every library object
    .venv/bin/python benchmarks/bench_models.py --label 0 7 15   # also grasp-label time, coarse vs dense

Prints one row per library object (seed 0): faces before → after subdivision, the 95th-percentile and
largest distance from 20,000 uniform surface samples to the nearest vertex (what graspnetAPI's point-cloud
view of the model leaves uncovered) before → after, the sizes of nontextured.ply, textured.obj and
textured.sdf as ``rgtools synth`` writes them, and the subdivision and SDF CPU times (one thread; CPU, not wall: the machine is shared).
With ``--label``: ``label_object`` (96 points) on the built and on the dense mesh of those objects.
With ``--synth``: the per-object work of ``rgtools synth`` before dense models (build, label, write PLY +
OBJ) and now (build, subdivide, label, SDF, write PLY + OBJ + SDF), one thread, wall and CPU seconds, and
the render time of one 1280×720 frame of a 10-object scene with built vs dense meshes.
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

import numpy as np

from rgtools import graspnet
from rgtools.catalog import bundled_catalog
from rgtools.grasps import camera_matrix
from rgtools.synth import remesh
from rgtools.synth.antipodal import label_object
from rgtools.synth.objects import build_object
from rgtools.synth.render import SceneRenderer
from rgtools.synth.scenes import camera_trajectory, footprint, place_objects


def _timed(fn):
    """``(wall s, CPU s, fn())``."""
    t0, c0 = time.perf_counter(), time.process_time()
    value = fn()
    return time.perf_counter() - t0, time.process_time() - c0, value


def bench_synth_objects(points: int) -> None:
    """Per-object synth work before and after dense models, in the same process (same machine load)."""
    catalog = list(bundled_catalog("synthetic"))
    totals = np.zeros(4)
    with tempfile.TemporaryDirectory() as tmp:
        for entry in catalog:
            def before(entry=entry):
                obj = build_object(entry, 0)
                label_object(obj.vertices, obj.faces, points, np.random.default_rng(0), nthreads=1)
                graspnet.write_model(tmp, entry.id, obj.to_trimesh())

            def after(entry=entry):
                coarse = build_object(entry, 0)
                obj = remesh.remesh_object(coarse)
                label_object(obj.vertices, obj.faces, points, np.random.default_rng(0), nthreads=1)
                sdf = remesh.signed_distance_field(coarse.vertices, coarse.faces, nthreads=1)
                graspnet.write_model(tmp, entry.id, obj.to_trimesh(), sdf=sdf)

            (wb, cb, _), (wa, ca, _) = _timed(before), _timed(after)
            totals += (wb, cb, wa, ca)
            print(f"synth object {entry.id:3d} {entry.name:<18} before {wb:6.2f} s wall {cb:6.2f} s CPU | "
                  f"after {wa:6.2f} s wall {ca:6.2f} s CPU")
    n = len(catalog)
    print(f"synth objects, mean per object ({points} grasp points, 1 thread): before {totals[0] / n:.2f} s wall "
          f"{totals[1] / n:.2f} s CPU, after {totals[2] / n:.2f} s wall {totals[3] / n:.2f} s CPU")
    built = [build_object(e, 0) for e in catalog]
    dense = [remesh.remesh_object(o) for o in built]
    rng = np.random.default_rng(0)
    ids = rng.permutation(len(built))[:10]
    layout = place_objects(ids, {i: footprint(built[i].vertices) for i in ids}, rng)
    pose = np.linalg.inv(camera_trajectory(1, rng)[0])
    for name, objects in (("built", built), ("dense", dense)):
        meshes = [(objects[i].vertices.astype(float) @ P[:3, :3].T + P[:3, 3], objects[i].faces)
                  for i, P in zip(layout.obj_ids, layout.poses, strict=True)]
        renderer = SceneRenderer(meshes, layout.obj_ids, [objects[i].face_colors for i in layout.obj_ids],
                                 np.array([160, 140, 120], np.uint8), nthreads=1)
        renderer.render(camera_matrix("kinect"), pose, 1280, 720)  # warm-up
        w, c, _ = _timed(lambda r=renderer: r.render(camera_matrix("kinect"), pose, 1280, 720))
        faces = sum(len(objects[i].faces) for i in layout.obj_ids)
        print(f"render kinect 1280x720, 10 objects, {name} meshes ({faces} faces): {w:.3f} s wall, {c:.3f} s CPU")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--label", type=int, nargs="*", default=[], help="object ids to time grasp labelling on")
    parser.add_argument("--points", type=int, default=96)
    parser.add_argument("--synth", action="store_true", help="per-object synth time before/after, render time")
    args = parser.parse_args()
    if args.synth:
        bench_synth_objects(args.points)
        return
    rows, totals = [], np.zeros(3)
    print(f"{'id':>3} {'object':<18} {'faces':>15} {'gap p95 mm':>13} {'max mm':>5} {'ply MB':>6} {'obj MB':>6} "
          f"{'sdf MB':>6} {'sdf dims':>13} {'remesh CPU s':>12} {'sdf CPU s':>9}")
    with tempfile.TemporaryDirectory() as tmp:
        for entry in bundled_catalog("synthetic"):
            coarse = build_object(entry, 0)
            _, t_remesh, dense = _timed(lambda c=coarse: remesh.remesh_object(c))
            _, t_sdf, sdf = _timed(lambda c=coarse: remesh.signed_distance_field(c.vertices, c.faces, nthreads=1))
            graspnet.write_model(tmp, entry.id, dense.to_trimesh(), sdf=sdf)
            sizes = np.array([Path(p).stat().st_size for p in (graspnet.model_mesh_path(tmp, entry.id),
                                                               graspnet.model_obj_path(tmp, entry.id),
                                                               graspnet.model_sdf_path(tmp, entry.id))]) / 1e6
            totals += sizes
            before = remesh.surface_gaps(coarse.vertices, coarse.faces, 20_000, np.random.default_rng(entry.id))
            after = remesh.surface_gaps(dense.vertices, dense.faces, 20_000, np.random.default_rng(entry.id))
            rows.append(np.percentile(after, 95))
            print(f"{entry.id:3d} {entry.name:<18} {len(coarse.faces):6d} → {len(dense.faces):6d} "
                  f"{np.percentile(before, 95) * 1000:5.1f} → {np.percentile(after, 95) * 1000:4.2f} "
                  f"{after.max() * 1000:5.2f} {sizes[0]:6.2f} {sizes[1]:6.2f} {sizes[2]:6.2f} "
                  f"{'×'.join(map(str, sdf.dims)):>13} {t_remesh:12.2f} {t_sdf:9.2f}")
    n = len(rows)
    print(f"largest 95th-percentile gap {max(rows) * 1000:.2f} mm; mean per object: PLY {totals[0] / n:.2f} MB, "
          f"OBJ {totals[1] / n:.2f} MB, SDF {totals[2] / n:.2f} MB; total {totals.sum():.1f} MB for {n} objects")
    catalog = bundled_catalog("synthetic")
    for obj_id in args.label:
        coarse = build_object(catalog[obj_id], 0)
        dense = remesh.remesh_object(coarse)
        times = [_timed(lambda o=obj: label_object(o.vertices, o.faces, args.points, np.random.default_rng(0),
                                                   nthreads=1))[1] for obj in (coarse, dense)]
        print(f"label {coarse.name:<18} {args.points} points, 1 thread: built mesh ({len(coarse.faces)} faces) "
              f"{times[0]:.2f} s CPU, dense ({len(dense.faces)} faces) {times[1]:.2f} s CPU")


if __name__ == "__main__":
    main()
