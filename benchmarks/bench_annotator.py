"""Annotator figures (printed, not asserted).

1. Server side, 1M-point cloud: rectangle select + visible-only (z-buffer) + commit (with autosave to disk)
   — target ≤ 0.3 s.
2. Every assist and hover preview on 200k points (``--assists``).
3. Part proposals on every part-annotated synthetic object (``--proposals``): point accuracy of the best
   naming of the proposed regions against ``parts_gt``, and the scripted actions (every key press, button
   click and gizmo drag that changes the labels, the selection or the cut; pointer moves are not counted,
   nor is the submit) to reach ≥ 95 % point accuracy — goal ≤ 6 on average. ``--browser-flow`` counts the
   same actions in the page, and separately what this count leaves out (the submit, folder and view clicks).
4. Headless Chromium: first view of a 200k-point object and of a GraspNet-size dense scan (a 400k-face
   mesh) — target ≤ 5 s from page load to a rendered frame; and the proposal flow scripted in the browser
   (``--browser-flow``) — goal ≤ 60 s per object.

    .venv/bin/python benchmarks/bench_annotator.py                 # everything
    .venv/bin/python benchmarks/bench_annotator.py --server        # only 1
    .venv/bin/python benchmarks/bench_annotator.py --proposals     # only 3
    .venv/bin/python benchmarks/bench_annotator.py --browser-flow [--flow-objects all]   # the flow of 4
"""

from __future__ import annotations

import argparse
import io
import logging
import os
import statistics
import tempfile
import time
import warnings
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
    t, c = time.perf_counter(), time.process_time()
    out = func(*args, **kwargs)
    print(f"  {label:<34} {time.perf_counter() - t:7.3f} s wall {time.process_time() - c:7.3f} s CPU")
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


def _synthetic_parts_root(path: Path, ids: list[int] | None = None) -> tuple[Path, list]:
    """A dataset root holding the part-annotated synthetic objects (all, or ``ids``): mesh + parts_gt + catalog."""
    from rgtools import fileio, graspnet
    from rgtools.catalog import bundled_catalog
    from rgtools.synth.objects import build_object

    entries = [e for e in bundled_catalog("synthetic") if e.parts and (ids is None or e.id in ids)]
    for e in entries:
        obj = build_object(e, 0)
        graspnet.write_model(path, e.id, obj.to_trimesh())
        graspnet.write_part_ground_truth(path, e.id, obj.face_labels.astype(np.int16), list(e.parts))
    fileio.write_json(path / "catalog.json", {"dataset": "synthetic-parts", "version": 1, "objects": [
        {"id": e.id, "category": e.category, "name": e.name, "parts": list(e.parts)} for e in entries]})
    return path, entries


def _oracle_plane_fix(s, truth: np.ndarray, part: int) -> int:
    """One scripted plane cut that best carves the true ``part`` out of the region holding most of it
    (:func:`rgtools.annotator.browser.oracle_plane`, placed by looking at the truth: the user's eye). Returns
    the actions it took (0: none found, :func:`~rgtools.annotator.browser.plane_actions`): C with the pointer on
    the region (Place, scoped to it), drag the gizmo, a rotation drag unless the plane is horizontal (the
    gizmo's default), Flip if the part is below, Select side, Shift+k."""
    from rgtools.annotator.browser import oracle_plane, plane_actions

    plane = oracle_plane(s, truth, part)
    if plane is None:
        return 0
    n, offset, scope = plane
    s.plane_select(n * offset, n, scope, "replace")
    s.commit(part)
    return plane_actions(n)


def bench_proposals(num_points: int = 20_000) -> None:
    """Proposal accuracy and scripted actions per part-annotated synthetic object (see the module doc)."""
    from rgtools.annotator.browser import naming_plan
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
            acc0 = best_assignment_accuracy(s.segments, truth)[0]
            actions = 1
            # name the regions: pointer on a region (it is highlighted) + Shift+k, one key press each; the
            # regions of the part with the most points are left for last: k + F labels them all (2 presses)
            plan, last = naming_plan(s.segments, truth)
            for r, p in plan:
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
              f"objects reach ≥ 95% with {np.mean([r[4] for r in rows]):.2f} actions on average "
              f"(goal ≤ 6; every plane cut's C included, the submit not); mean propose time "
              f"{np.mean([r[5] for r in rows]):.2f} s")


#: The browser flow's representative subset (about 1 min each): every category with a hard case among the
#: 50 — the three mugs, cup, dish, bowl, pitcher and wine glass (a rim or bowl needs a plane cut), teapot,
#: pliers, toy car, toy dog, power drill, glue gun (4–11 actions in --proposals) — and easy one-crease ones.
FLOW_OBJECTS = (0, 24, 25, 1, 14, 28, 30, 31, 41, 53, 13, 12, 43, 2, 7, 57)


def bench_browser_flow(ids: list[int] | None = None, num_points: int = 20_000) -> None:
    """The proposal flow of ``--proposals`` driven in headless Chromium, one fresh page load per object:
    wall time from ``page.goto`` to the submitted labels on disk, and their point accuracy against parts_gt."""
    from rgtools.annotator.app import AnnotateConfig, AnnotatorApp
    from rgtools.annotator.browser import chromium_page, proposal_flow

    from rgtools import parts

    with tempfile.TemporaryDirectory() as tmp:
        root, entries = _synthetic_parts_root(Path(tmp) / "root", None if ids is None else list(ids))
        order = {i: k for k, i in enumerate(ids)} if ids is not None else {}
        entries.sort(key=lambda e: order.get(e.id, e.id))
        app = AnnotatorApp(AnnotateConfig(root=root, port=0, user="bench", num_points=num_points))
        app.start()
        rows, failed = [], []
        print(f"proposal flow in headless Chromium (1280×800, software WebGL), {len(entries)} objects, "
              f"{num_points:,} points each, one page load per object:")
        try:
            with chromium_page(1280, 800) as first:
                browser = first.context.browser
                first.close()
                for e in entries:
                    page = browser.new_page(viewport={"width": 1280, "height": 800})
                    try:
                        truth = parts.read_part_ground_truth(root, e.id)[0]
                        r = proposal_flow(page, app, e.id, truth)
                    except Exception as exc:  # report it and go on with the next object
                        print(f"  {e.id:3d} {e.name:<16} FAILED: {type(exc).__name__}: {exc} "
                              f"[load {os.getloadavg()[0]:.1f}]")
                        failed.append(e.id)
                        continue
                    finally:
                        page.close()
                    rows.append((e, r))
                    steps = ", ".join(f"{what} {t:.1f}" for what, t in r.steps)
                    print(f"  {e.id:3d} {e.name:<16} {len(e.parts)} parts, {r.regions} regions, {r.plane_cuts} plane "
                          f"cut(s), {r.actions:2d} actions (+{r.extras} not counted): {r.wall_s:5.1f} s to the "
                          f"submitted labels on disk "
                          f"(object open {r.open_s:.1f} s), accuracy {100 * r.accuracy:5.1f}%  "
                          f"[load {os.getloadavg()[0]:.1f}; {steps} s]")
                    for m in r.missed:
                        print(f"      not driven: {m}")
        finally:
            app.stop()
        walls = [r.wall_s for _, r in rows]
        accs = [r.accuracy for _, r in rows]
        cut = [r.wall_s for _, r in rows if r.plane_cuts]
        print(f"browser flow: mean {np.mean(walls):.1f} s per object (median {np.median(walls):.1f} s, "
              f"{min(walls):.1f}–{max(walls):.1f} s; goal ≤ 60 s) {'OK' if max(walls) <= 60 else 'MISSED'}; "
              f"with a plane cut ({len(cut)}) {np.mean(cut) if cut else float('nan'):.1f} s, without "
              f"{np.mean([r.wall_s for _, r in rows if not r.plane_cuts]):.1f} s; open "
              f"{np.mean([r.open_s for _, r in rows]):.1f} s; mean accuracy {100 * np.mean(accs):.1f}%, "
              f"{sum(a >= 0.95 for a in accs)} of {len(rows)} ≥ 95% (lowest {100 * min(accs):.1f}%); "
              f"{np.mean([r.actions for _, r in rows]):.2f} actions on average (the --proposals count), "
              f"{np.mean([r.actions + r.extras for _, r in rows]):.2f} with the submit and folder / view clicks; "
              f"{len(failed)} failed{(' (' + ', '.join(map(str, failed)) + ')') if failed else ''}; load average "
              f"{', '.join(f'{x:.1f}' for x in os.getloadavg())}")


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


def _milestones(app, known: set, marks: dict[str, float], start: float) -> None:
    """Record the server-side milestones of a new page's first view in ``marks`` (seconds since ``start``)."""
    now = time.perf_counter() - start
    st = next((s for c, s in app.states.items() if c not in known), None)
    if st is None:
        return
    marks.setdefault("websocket", now)  # the page's JS ran and connected
    if st.session is not None:
        marks.setdefault("loaded", now)  # labels / points read or sampled
    if st.clouds and st.ui is not None and st.ui.status.content:
        marks.setdefault("scene queued", now)  # clouds, proxy and panel sent
    if st.framed:
        marks.setdefault("framed", now)


def bench_first_view(num_points: int = 200_000, repeats: int = 3, dense: bool = False,
                     dense_faces: int = 400_000) -> None:
    from rgtools.annotator.app import AnnotateConfig, AnnotatorApp
    from rgtools.annotator.browser import chromium_page, wait_for
    from rgtools.annotator.sample_data import make_sample_root

    with tempfile.TemporaryDirectory() as tmp:
        if dense:
            root = _dense_scan_root(Path(tmp) / "root", dense_faces)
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
                    marks: dict[str, float] = {}
                    start = time.perf_counter()
                    page.goto(f"http://127.0.0.1:{app.port}/", wait_until="commit")
                    wait_for(lambda known=known, marks=marks, start=start: _milestones(app, known, marks, start)
                             or {"framed", "scene queued"} <= set(marks), 120, interval_s=0.02, what="the object")
                    t_sent = start + marks["scene queued"]
                    # poll screenshots of the 3D view (left of the panel) until the object's pixels appear
                    drawn, shots = 0.0, 0
                    while drawn < 0.01 and time.perf_counter() - start < 120:
                        png = page.screenshot(clip={"x": 320, "y": 200, "width": 520, "height": 420})
                        shots += 1
                        image = np.asarray(Image.open(io.BytesIO(png)).convert("RGB"), dtype=np.int32)
                        drawn = float((image.sum(axis=2) < 600).mean())
                    t_frame = time.perf_counter()
                    times.append(t_frame - start)
                    nav = page.evaluate("(() => { const n = performance.getEntriesByType('navigation')[0]; "
                                        "return [n.domContentLoadedEventEnd, n.loadEventEnd]; })()")
                    steps = ", ".join(f"{k} {v:.2f}" for k, v in sorted(marks.items(), key=lambda kv: kv[1]))
                    print(f"  run {i}{' (samples the mesh)' if i == 0 else ''}: scene sent after {t_sent - start:.2f} s, "
                          f"object on screen after {t_frame - start:.2f} s ({shots} screenshot(s), "
                          f"{100 * drawn:.1f}% object pixels, load average {os.getloadavg()[0]:.1f}); page "
                          f"DOMContentLoaded {nav[0] / 1000:.2f} s, load {nav[1] / 1000:.2f} s; server: {steps} s")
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
    parser.add_argument("--browser-flow", action="store_true", help="only the proposal flow driven in Chromium")
    parser.add_argument("--flow-objects", default=",".join(map(str, FLOW_OBJECTS)),
                        help="object ids for --browser-flow, comma-separated, or 'all' (default: a subset of 16)")
    parser.add_argument("--points", type=int, default=1_000_000, help="points for the server benchmark")
    parser.add_argument("--view-points", type=int, default=200_000, help="points for the first-view benchmark")
    parser.add_argument("--dense-faces", type=int, default=400_000,
                        help="faces of the dense scan at most (a subdivided icosahedron: 20·4^k faces)")
    args = parser.parse_args()
    logging.basicConfig(level=logging.WARNING)
    # a page closed right after its last action leaves viser a few panel updates it cannot deliver
    warnings.filterwarnings("ignore", message="Queued a GuiUpdateMessage on a closed connection")
    only = args.server or args.browser or args.assists or args.proposals or args.browser_flow
    if args.server or not only:
        bench_server(args.points)
    if args.assists or not only:
        bench_assists(args.view_points)
    if args.proposals or not only:
        bench_proposals()
    if args.browser or not only:
        bench_first_view(args.view_points)
        bench_first_view(20_000, dense=True, dense_faces=args.dense_faces)
    if args.browser_flow or not only:
        bench_browser_flow(None if args.flow_objects == "all" else [int(x) for x in args.flow_objects.split(",")])


if __name__ == "__main__":
    main()
