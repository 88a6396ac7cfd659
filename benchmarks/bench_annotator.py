"""Annotator speed targets (printed, not asserted).

1. Server side, 1M-point cloud: rectangle select + visible-only (z-buffer) + commit (with autosave to disk)
   — target ≤ 0.3 s.
2. Headless Chromium: first view of a 200k-point object — target ≤ 5 s from page load to a rendered frame.

    .venv/bin/python benchmarks/bench_annotator.py            # both
    .venv/bin/python benchmarks/bench_annotator.py --server   # only the NumPy part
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


def bench_first_view(num_points: int = 200_000, repeats: int = 3) -> None:
    from rgtools.annotator.app import AnnotateConfig, AnnotatorApp
    from rgtools.annotator.browser import chromium_page, wait_for
    from rgtools.annotator.sample_data import make_sample_root

    with tempfile.TemporaryDirectory() as tmp:
        root = make_sample_root(Path(tmp) / "root")
        app = AnnotatorApp(AnnotateConfig(root=root, port=0, num_points=num_points))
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
            print(f"first view of {num_points:,} points in headless Chromium: median {median:.2f} s, best {best:.2f} s "
                  f"(target ≤ 5 s) {'OK' if median <= 5 else 'MISSED'}")
        finally:
            app.stop()


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--server", action="store_true", help="only the server-side selection benchmark")
    parser.add_argument("--browser", action="store_true", help="only the headless-browser first view")
    parser.add_argument("--points", type=int, default=1_000_000, help="points for the server benchmark")
    parser.add_argument("--view-points", type=int, default=200_000, help="points for the first-view benchmark")
    args = parser.parse_args()
    logging.basicConfig(level=logging.WARNING)
    if not args.browser:
        bench_server(args.points)
    if not args.server:
        bench_first_view(args.view_points)


if __name__ == "__main__":
    main()
