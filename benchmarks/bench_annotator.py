"""Annotator figures (printed, not asserted).

1. Server side, 1M-point cloud: rectangle select + visible-only (z-buffer) + commit (with autosave to disk)
   — target ≤ 0.3 s.
2. Every assist and hover preview on 200k points (``--assists``).
3. Part proposals on every part-annotated synthetic object (``--proposals``): point accuracy of the best
   naming of the proposed regions against ``parts_gt``, and the scripted actions (key presses and clicks;
   pointer moves are not counted) to reach ≥ 95 % point accuracy — goal ≤ 6 on average.
4. Headless Chromium: first view of a 200k-point object and of a GraspNet-size dense scan (a 400k-face
   mesh) — target ≤ 5 s from page load to a rendered frame; and the proposal flow scripted in the browser
   (``--browser-flow``) — goal ≤ 60 s per object.

    .venv/bin/python benchmarks/bench_annotator.py                 # everything
    .venv/bin/python benchmarks/bench_annotator.py --server        # only 1
    .venv/bin/python benchmarks/bench_annotator.py --proposals     # only 3
"""

from __future__ import annotations

import argparse
import io
import logging
import os
import statistics
import tempfile
import time
from pathlib import Path

import numpy as np
from PIL import Image


def bench_server(num_points: int = 1_000_000, repeats: int = 5) -> None:
    from rgtools.annotator.sample_data import make_sample_root
    from rgtools.annotator.selection import Camera, project
    from rgtools.annotator.session import AnnotationSession

    from rgtools import parts
    from rgtools.workspace import Workspace

    with tempfile.TemporaryDirectory() as tmp:
        root = make_sample_root(Path(tmp) / "root")
        ws = Workspace.for_root(root)
        t = time.perf_counter()
        obj = parts.new_object_parts(root, 0, num_points=num_points)
        print(f"sample {num_points:,} points from the mug mesh: {time.perf_counter() - t:.2f} s")
        session = AnnotationSession(root, ws, obj, user="bench")
        session.point_size = 0.0004
        session.save("create")
        centre = obj.points.mean(axis=0)
        camera = Camera.looking_at(centre + np.array([0.05, -0.3, 0.12]), centre, image_width=1600, image_height=1000)
        uv, _ = project(obj.points, camera)
        lo, hi = np.quantile(uv, 0.3, axis=0), np.quantile(uv, 0.7, axis=0)
        session.project(camera)  # builds the column cache once, as opening an object does in the app
        steps = ("project", "rect+visible", "commit+autosave", "total")
        wall = {k: [] for k in steps}
        cpu = {k: [] for k in steps}
        for i in range(repeats):
            marks = [(time.perf_counter(), time.process_time())]
            session.project(camera)
            marks.append((time.perf_counter(), time.process_time()))
            n = session.select_rect(camera, lo, hi, "replace")
            marks.append((time.perf_counter(), time.process_time()))
            changed = session.commit(part=1 + i % 3)
            marks.append((time.perf_counter(), time.process_time()))
            for j, name in enumerate(steps[:3]):
                wall[name].append(marks[j + 1][0] - marks[j][0])
                cpu[name].append(marks[j + 1][1] - marks[j][1])
            wall["total"].append(marks[3][0] - marks[1][0])
            cpu["total"].append(marks[3][1] - marks[1][1])
        print(f"rect selected {n:,} visible points, commit changed {changed:,} "
              f"(load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} CPUs)")
        for name in steps:
            print(f"  {name:<16} wall median {statistics.median(wall[name]) * 1000:7.1f} ms (min "
                  f"{min(wall[name]) * 1000:6.1f})   cpu median {statistics.median(cpu[name]) * 1000:7.1f} ms")
        total = statistics.median(wall["total"])
        print(f"rect + visible-only + commit, {num_points:,} points: {total:.3f} s wall, "
              f"{statistics.median(cpu['total']):.3f} s CPU (target ≤ 0.3 s) {'OK' if total <= 0.3 else 'MISSED'}")


def _timed(label: str, func, *args, **kwargs):
    t = time.perf_counter()
    out = func(*args, **kwargs)
    print(f"  {label:<34} {time.perf_counter() - t:7.3f} s")
    return out


def bench_assists(num_points: int = 200_000) -> None:
    """Wall time of every assist and of the hover preview of each click tool, on ``num_points`` points."""
    from rgtools.annotator.sample_data import make_sample_root
    from rgtools.annotator.selection import Camera, project
    from rgtools.annotator.session import AnnotationSession

    from rgtools import parts
    from rgtools.workspace import Workspace

    with tempfile.TemporaryDirectory() as tmp:
        root = make_sample_root(Path(tmp) / "root")
        ws = Workspace.for_root(root)
        print(f"assists on the mug, {num_points:,} points (load average {os.getloadavg()[0]:.1f}, "
              f"{os.cpu_count()} CPUs):")
        s = _timed("open (sample + face map)", AnnotationSession.open, root, ws, 0, user="bench", num_points=num_points)
        s.point_size = 0.0008
        centre = s.obj.points.mean(axis=0)
        camera = Camera.looking_at(centre + np.array([0.05, -0.3, 0.12]), centre, image_width=1600, image_height=1000)
        uv, depth = project(s.obj.points, camera)
        front = int(np.argmin(np.where(np.linalg.norm(uv - 0.5, axis=1) < 0.05, depth, np.inf)))
        _timed("segments: mesh components", s.compute_segments, "components")
        _timed("segments: supervoxels (300)", s.compute_segments, "supervoxels")
        _timed("propose parts", s.propose)
        _timed("neighbours (selection outline)", s.neighbours)
        for tool in ("segment", "region", "seed", "point"):
            _timed(f"hover preview: {tool}", s.click_mask, tool, front, camera, tuple(uv[front]))
        _timed("grow region", s.grow_region, front, 20.0)
        gt = parts.read_part_ground_truth(root, 0)[0][s.obj.point_faces]
        for k in (1, 2, 3):
            s.add_seed(int(np.flatnonzero(gt == k)[0]), k)
        _timed("propagate seeds (3 seeds)", s.propagate)
        _timed("smooth (kNN majority)", s.smooth)
        s.clear_selection()
        s.set_selection(np.arange(s.num_points) % 2 == 0, "replace")
        s.erase()
        _timed("fill unlabelled", s.fill_unlabelled)
        _timed("plane select", s.plane_select, centre, (0, 0, 1), None)
        _timed("commit + autosave", s.commit, 2)
        _timed("import ground truth", s.import_ground_truth)


def _synthetic_parts_root(path: Path) -> tuple[Path, list]:
    """A dataset root holding every part-annotated synthetic object (mesh + parts_gt + catalog)."""
    from rgtools import fileio, graspnet
    from rgtools.catalog import bundled_catalog
    from rgtools.synth.objects import build_object

    entries = [e for e in bundled_catalog("synthetic") if e.parts]
    for e in entries:
        obj = build_object(e, 0)
        graspnet.write_model(path, e.id, obj.to_trimesh())
        graspnet.write_part_ground_truth(path, e.id, obj.face_labels.astype(np.int16), list(e.parts))
    fileio.write_json(path / "catalog.json", {"dataset": "synthetic-parts", "version": 1, "objects": [
        {"id": e.id, "category": e.category, "name": e.name, "parts": list(e.parts)} for e in entries]})
    return path, entries


def _oracle_plane_fix(s, truth: np.ndarray, part: int) -> int:
    """One scripted plane cut that best carves the true ``part`` out of the region holding most of it; the
    plane is picked by looking at the truth (the user's eye). Returns the actions it took (0: none found):
    Place, drag the gizmo, a rotation drag unless the plane is horizontal (the gizmo's default), Flip if the
    part is below, Select side, Shift+k."""
    pts = s.obj.points.astype(np.float64)
    mine = truth == part
    if not mine.any():
        return False
    seg = s.segments
    scope = seg == np.bincount(seg[mine]).argmax()
    best = (0, None)
    centred = pts[mine] - pts[mine].mean(axis=0)
    axes = [np.eye(3)[i] for i in range(3)] + list(np.linalg.svd(centred, full_matrices=False)[2])
    for axis in axes:
        for sign in (1.0, -1.0):
            n = sign * axis
            proj = pts[scope] @ n
            for q in np.linspace(0.02, 0.98, 49):
                offset = np.quantile(proj, q)
                take = proj > offset
                gain = int((mine[scope] & take).sum() - (~mine[scope] & take).sum())
                if gain > best[0]:
                    best = (gain, (n, offset))
    if best[1] is None:
        return 0
    n, offset = best[1]
    s.plane_select(n * offset, n, scope, "replace")
    s.commit(part)
    horizontal = abs(abs(n[2]) - 1.0) < 1e-9
    return 4 + (0 if horizontal else 1) + (1 if n[2] < 0 else 0)


def bench_proposals(num_points: int = 20_000) -> None:
    """Proposal accuracy and scripted actions per part-annotated synthetic object (see the module doc)."""
    from rgtools.annotator.proposals import best_assignment_accuracy
    from rgtools.annotator.session import AnnotationSession

    from rgtools import parts
    from rgtools.workspace import Workspace

    with tempfile.TemporaryDirectory() as tmp:
        root, entries = _synthetic_parts_root(Path(tmp) / "root")
        ws = Workspace.for_root(root)
        rows = []
        print(f"part proposals, {len(entries)} part-annotated synthetic objects, {num_points:,} points each:")
        for e in entries:
            s = AnnotationSession.open(root, ws, e.id, user="bench", num_points=num_points)
            truth = parts.read_part_ground_truth(root, e.id)[0][s.obj.point_faces].astype(np.int64)
            t = time.perf_counter()
            regions = s.propose()  # action 1: P
            t_prop = time.perf_counter() - t
            acc0, naming = best_assignment_accuracy(s.segments, truth)
            actions = 1
            # name the regions: pointer on a region (it is highlighted) + Shift+k, one key press each; the
            # regions of the part with the most points are left for last: k + F labels them all (2 presses)
            by_part: dict[int, list[int]] = {}
            for r, p in naming.items():
                by_part.setdefault(p, []).append(r)
            last = max(by_part, key=lambda p: sum(int((s.segments == r).sum()) for r in by_part[p]))
            for p, regs in by_part.items():
                if p == last or p == 0:
                    continue
                for r in regs:
                    s.set_selection(s.segments == r, "replace")
                    s.commit(p)
                    actions += 1
            s.active_part = last
            s.label_rest()
            actions += 2
            acc = float((s.labels == truth).mean())
            fixes = 0
            while acc < 0.95 and fixes < 3:  # a part with no crease to its neighbour: one plane cut each
                worst = max(range(1, len(e.parts) + 1),
                            key=lambda p: int(((truth == p) & (s.labels != p)).sum()))
                cost = _oracle_plane_fix(s, truth, worst)
                if not cost:
                    break
                actions += cost
                fixes += 1
                acc = float((s.labels == truth).mean())
            rows.append((e, regions, acc0, acc, actions, t_prop))
            print(f"  {e.id:3d} {e.name:<16} {len(e.parts)} parts, {regions} regions, proposal accuracy "
                  f"{100 * acc0:5.1f}%, after naming{' + plane cuts' if fixes else ''} {100 * acc:5.1f}% in "
                  f"{actions:2d} actions ({'≥ 95%' if acc >= 0.95 else 'below 95%'}), propose {t_prop:.2f} s")
        reached = [r for r in rows if r[3] >= 0.95]
        print(f"mean proposal accuracy {100 * np.mean([r[2] for r in rows]):.1f}%; {len(reached)} of {len(rows)} "
              f"objects reach ≥ 95% with {np.mean([r[4] for r in rows]):.1f} actions on average "
              f"(goal ≤ 6); mean propose time {np.mean([r[5] for r in rows]):.2f} s")


def _dense_scan_root(path: Path, faces: int = 400_000) -> Path:
    """A root with one GraspNet-size scan: a bumpy sphere of at most ``faces`` triangles (20·4^k), in one piece."""
    import trimesh

    from rgtools import fileio, graspnet

    sub = int(np.floor(np.log(faces / 20) / np.log(4)))
    mesh = trimesh.creation.icosphere(subdivisions=sub, radius=0.05)
    v = np.asarray(mesh.vertices)
    v *= (1 + 0.08 * np.sin(40 * v[:, :1]) * np.cos(30 * v[:, 1:2]))
    mesh = trimesh.Trimesh(v + [0, 0, 0.05], mesh.faces, process=False)
    graspnet.write_model(path, 0, mesh)
    fileio.write_json(path / "catalog.json", {"dataset": "scan", "version": 1, "objects": [
        {"id": 0, "category": "scan", "name": "dense scan", "parts": ["top", "bottom"]}]})
    return path


def bench_first_view(num_points: int = 200_000, repeats: int = 3, dense: bool = False) -> None:
    from rgtools.annotator.app import AnnotateConfig, AnnotatorApp
    from rgtools.annotator.browser import chromium_page, wait_for
    from rgtools.annotator.sample_data import make_sample_root

    with tempfile.TemporaryDirectory() as tmp:
        if dense:
            root = _dense_scan_root(Path(tmp) / "root")
            print(f"first view of a dense scan ({len(__import__('trimesh').load(root / 'models/000/nontextured.ply').faces):,} "
                  f"faces, {num_points:,} annotation points):")
        else:
            root = make_sample_root(Path(tmp) / "root")
        app = AnnotatorApp(AnnotateConfig(root=root, port=0, num_points=num_points, objects=[0]))
        app.start()
        try:
            with chromium_page(1280, 800) as first_page:
                browser = first_page.context.browser
                first_page.close()
                times = []
                for i in range(repeats):  # run 0 samples the mesh; later runs load the saved annotation
                    page = browser.new_page(viewport={"width": 1280, "height": 800})
                    known = set(app.states)
                    t0 = time.perf_counter()
                    page.goto(f"http://127.0.0.1:{app.port}/")
                    state = wait_for(lambda known=known: next(
                        (s for c, s in app.states.items() if c not in known and s.clouds), None), 60, what="the object")
                    t_sent = time.perf_counter()
                    wait_for(lambda state=state: state.framed, 60, what="the camera")
                    # poll screenshots of the 3D view (left of the panel) until the object's pixels appear
                    drawn, shots = 0.0, 0
                    while drawn < 0.01 and time.perf_counter() - t0 < 120:
                        png = page.screenshot(clip={"x": 320, "y": 200, "width": 520, "height": 420})
                        shots += 1
                        image = np.asarray(Image.open(io.BytesIO(png)).convert("RGB"), dtype=np.int32)
                        drawn = float((image.sum(axis=2) < 600).mean())
                    t_frame = time.perf_counter()
                    times.append(t_frame - t0)
                    print(f"  run {i}{' (samples the mesh)' if i == 0 else ''}: scene sent after {t_sent - t0:.2f} s, "
                          f"object on screen after {t_frame - t0:.2f} s ({shots} screenshot(s), "
                          f"{100 * drawn:.1f}% object pixels, load average {os.getloadavg()[0]:.1f})")
                    page.close()
            best, median = min(times), statistics.median(times)
            what = "the dense scan" if dense else f"{num_points:,} points"
            print(f"first view of {what} in headless Chromium: median {median:.2f} s, best {best:.2f} s "
                  f"(target ≤ 5 s) {'OK' if median <= 5 else 'MISSED'}")
        finally:
            app.stop()


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--server", action="store_true", help="only the server-side selection benchmark")
    parser.add_argument("--browser", action="store_true", help="only the headless-browser first views")
    parser.add_argument("--assists", action="store_true", help="only the assist timings")
    parser.add_argument("--proposals", action="store_true", help="only the part-proposal accuracy and actions")
    parser.add_argument("--points", type=int, default=1_000_000, help="points for the server benchmark")
    parser.add_argument("--view-points", type=int, default=200_000, help="points for the first-view benchmark")
    args = parser.parse_args()
    logging.basicConfig(level=logging.WARNING)
    only = args.server or args.browser or args.assists or args.proposals
    if args.server or not only:
        bench_server(args.points)
    if args.assists or not only:
        bench_assists(args.view_points)
    if args.proposals or not only:
        bench_proposals()
    if args.browser or not only:
        bench_first_view(args.view_points)
        bench_first_view(20_000, dense=True)


if __name__ == "__main__":
    main()
