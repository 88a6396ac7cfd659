"""Headless Chromium for the annotator: screenshots, end-to-end tests and the first-view benchmark.

Uses the system browser (Debian ``chromium`` at ``/usr/bin/chromium``) through PyPI ``playwright``; never
``playwright install`` (it downloads browsers). WebGL runs on SwiftShader (software), so keep clouds small.

    python -m rgtools.annotator.browser docs/images    # the screenshots of docs/annotator.md
"""

from __future__ import annotations

import contextlib
import logging
import re
import subprocess
import sys
import tempfile
import time
from collections.abc import Iterator
from pathlib import Path

from rgtools.browser import CHROMIUM, CHROMIUM_ARGS, chromium_page  # noqa: F401  (re-exported for tests)

log = logging.getLogger(__name__)


def wait_for(predicate, timeout_s: float = 30.0, interval_s: float = 0.05, what: str = "condition"):
    """Poll ``predicate()`` until it returns something truthy; raise TimeoutError naming ``what``."""
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        value = predicate()
        if value:
            return value
        time.sleep(interval_s)
    raise TimeoutError(f"timed out after {timeout_s:.0f} s waiting for {what}")


@contextlib.contextmanager
def annotate_server(root: str | Path, log_path: str | Path, *args: str, what: str = "the server to start"
                    ) -> Iterator[tuple[subprocess.Popen, int]]:
    """``rgtools annotate --root ROOT --port 0 ARGS`` in its own process, output to ``log_path``.

    Yields ``(process, port)`` once it listens; the process is killed on exit if it still runs.
    """
    log_path = Path(log_path)
    with open(log_path, "w") as log_file:
        server = subprocess.Popen(
            [sys.executable, "-c", "import sys; from rgtools.cli import main; main(sys.argv[1:])",
             "annotate", "--root", str(root), "--port", "0", *args],
            stdout=log_file, stderr=subprocess.STDOUT)
    try:
        port = wait_for(lambda: (m := re.search(r"annotator on http://127\.0\.0\.1:(\d+)", log_path.read_text()))
                        and int(m.group(1)), 60, what=what)
        yield server, port
    finally:
        if server.poll() is None:
            server.kill()
            server.wait()


def gesture_until(gesture, predicate, what: str, *, tries: int = 3, timeout_s: float = 15.0, reset=None):
    """Run ``gesture()`` until ``predicate()`` holds, at most ``tries`` times; returns the predicate's value.

    A software-rendered client on a loaded machine can drop a gesture (a drag that starts before the
    proxy mesh is drawn hits nothing), so tests repeat it, calling ``reset()`` first, instead of failing.
    """
    for attempt in range(tries):
        if attempt and reset is not None:
            reset()
        gesture()
        try:
            return wait_for(predicate, timeout_s, what=what)
        except TimeoutError:
            if attempt == tries - 1:
                raise
            log.warning("no %s after %.0f s; repeating the gesture", what, timeout_s)
    return None


def open_app(page, app, timeout_s: float = 60.0):
    """Load the app in ``page`` and wait until its object is drawn; returns the client's ``ClientState``."""
    page.goto(f"http://127.0.0.1:{app.port}/")
    state = wait_for(lambda: next((s for s in app.states.values() if s.session is not None and s.clouds), None),
                     timeout_s, what="the annotator to open an object")
    return state


def settled_camera(state, timeout_s: float = 30.0, quiet_s: float = 1.5):
    """The browser camera once the app framed the object and the view stopped changing for ``quiet_s``."""
    wait_for(lambda: state.framed, timeout_s, what="the first camera framing")
    last, since = None, time.monotonic()
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        cam = _camera_or_none(state)
        if cam is not None and cam == last:
            if time.monotonic() - since > quiet_s:
                return cam
        else:
            last, since = cam, time.monotonic()
        time.sleep(0.1)
    raise TimeoutError(f"the browser camera did not settle within {timeout_s:.0f} s")


def _dismiss_notifications(page) -> None:
    close = page.locator(".mantine-Notification-closeButton")
    for i in range(close.count()):
        try:
            close.nth(i).click(timeout=2000)
        except Exception:  # closed by itself meanwhile
            log.debug("notification already gone")


def _drill_root(path: Path) -> Path:
    """A root with the synthetic power drill (one connected piece, four parts)."""
    from rgtools import fileio, graspnet
    from rgtools.catalog import bundled_catalog
    from rgtools.synth.objects import build_object

    entry = next(e for e in bundled_catalog("synthetic") if e.name == "power drill")
    obj = build_object(entry, 0)
    graspnet.write_model(path, 0, obj.to_trimesh())
    graspnet.write_part_ground_truth(path, 0, obj.face_labels.astype("int16"), list(entry.parts))
    fileio.write_json(path / "catalog.json", {"dataset": "drill", "version": 1, "objects": [
        {"id": 0, "category": entry.category, "name": entry.name, "parts": list(entry.parts)}]})
    return path


def screenshot(folder: str | Path, width: int = 1280, height: int = 800) -> list[Path]:
    """Write ``annotator.png`` (mug: labels, a selection, the hover preview), ``annotator_help.png`` (the
    ``?`` overlay) and ``annotator_proposals.png`` (the drill's part proposals, two regions named)."""
    import numpy as np
    from rgtools.annotator.app import AnnotateConfig, AnnotatorApp
    from rgtools.annotator.sample_data import make_sample_root
    from rgtools.annotator.selection import project

    from rgtools import parts
    from rgtools.workspace import Workspace

    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    out = []
    with tempfile.TemporaryDirectory() as tmp:
        root = make_sample_root(Path(tmp) / "sample")
        parts.import_ground_truth(root, Workspace.for_root(root), num_points=30_000)
        app = AnnotatorApp(AnnotateConfig(root=root, port=0, user="demo", num_points=30_000))
        app.last.set("demo", 0)  # open the mug (the ball is the first object needing work)
        app.start()
        try:
            with chromium_page(width, height) as page:
                state = open_app(page, app)
                camera = settled_camera(state)
                s = state.session
                s.select_rect(camera, (0.40, 0.40), (0.47, 0.58))  # a live selection on the body
                app.enqueue(state, lambda st: __import__("rgtools.annotator.render", fromlist=["x"]).draw_selection(st))
                uv, _ = project(s.obj.points, camera)
                handle = parts.read_part_ground_truth(root, 0)[0][s.obj.point_faces] == 1
                px = uv[handle] * [camera.image_width, camera.image_height]
                hx, hy = px[np.argmin(np.linalg.norm(px - np.median(px, axis=0), axis=1))]  # a pixel on the handle

                def hover() -> None:
                    page.mouse.move(hx + 20, hy + 20)
                    page.mouse.move(hx, hy, steps=3)

                gesture_until(hover, lambda: state.last_hover is not None, "the hover preview")
                state.client.get_render(height=240, width=320)  # returns once the browser has drawn frames
                _dismiss_notifications(page)
                state.last_hover = None
                gesture_until(hover, lambda: state.last_hover is not None, "the hover preview")  # the pointer moved
                time.sleep(1.0)
                out.append(folder / "annotator.png")
                page.screenshot(path=str(out[-1]))
                page.mouse.move(20, height - 20)
                page.keyboard.press("?")
                wait_for(lambda: page.evaluate("document.getElementById('rg-help').style.display") == "block", 10,
                         what="the help overlay")
                time.sleep(0.5)
                out.append(folder / "annotator_help.png")
                page.screenshot(path=str(out[-1]))
        finally:
            app.stop()
        root = _drill_root(Path(tmp) / "drill")
        app = AnnotatorApp(AnnotateConfig(root=root, port=0, user="demo", num_points=20_000))
        app.start()
        try:
            with chromium_page(width, height) as page:
                state = open_app(page, app)
                settled_camera(state)
                page.keyboard.press("p")
                wait_for(lambda: state.session.segments_method == "proposals", 60, what="the proposals")
                s = state.session
                gt = parts.read_part_ground_truth(root, 0)[0][s.obj.point_faces]
                for part in (1, 3):  # name two regions (handle, battery pack) as a user would
                    region = np.bincount(s.segments[gt == part]).argmax()
                    s.set_selection(s.segments == region, "replace")
                    s.commit(part)
                app.enqueue(state, lambda st: app.draw_object(st))
                app.enqueue(state, lambda st: __import__("rgtools.annotator.panel", fromlist=["x"]).refresh_status(app, st))
                time.sleep(1.5)
                state.client.get_render(height=240, width=320)
                _dismiss_notifications(page)
                time.sleep(1.0)
                out.append(folder / "annotator_proposals.png")
                page.screenshot(path=str(out[-1]))
        finally:
            app.stop()
    return out


def _camera_or_none(state):
    from rgtools.annotator.selection import Camera

    try:
        return Camera.from_viser(state.client.camera)
    except Exception:  # viser asserts until the first camera message arrived
        return None


if __name__ == "__main__":
    logging.basicConfig(level=logging.INFO)
    for path in screenshot(sys.argv[1] if len(sys.argv) > 1 else "docs/images"):
        print(f"wrote {path} ({path.stat().st_size // 1024} KB)")
