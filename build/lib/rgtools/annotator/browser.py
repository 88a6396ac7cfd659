"""Headless Chromium for the annotator: screenshots, end-to-end tests and the first-view benchmark.

Uses the system browser (Debian ``chromium`` at ``/usr/bin/chromium``) through PyPI ``playwright``; never
``playwright install`` (it downloads browsers). WebGL runs on SwiftShader (software), so keep clouds small.

    python -m annotator.browser docs/images/annotator.png    # screenshot of the app on the sample data
"""

from __future__ import annotations

import logging
import sys
import tempfile
import time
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


def screenshot(path: str | Path, width: int = 1280, height: int = 800) -> Path:
    """Serve the sample data (mug with imported ground truth), open it headless, write a PNG."""
    from rgtools import parts
    from rgtools.annotator.app import AnnotateConfig, AnnotatorApp
    from rgtools.annotator.sample_data import make_sample_root
    from rgtools.workspace import Workspace

    path = Path(path)
    with tempfile.TemporaryDirectory() as tmp:
        root = make_sample_root(Path(tmp) / "sample")
        ws = Workspace.for_root(root)
        parts.import_ground_truth(root, ws, num_points=30_000)
        app = AnnotatorApp(AnnotateConfig(root=root, port=0, user="demo", num_points=30_000))
        app.start()
        try:
            with chromium_page(width, height) as page:
                state = open_app(page, app)
                # show a live selection too: a rectangle over the front of the mug
                camera = settled_camera(state)
                state.session.select_rect(camera, (0.40, 0.40), (0.47, 0.58))
                app._draw_selection(state)
                time.sleep(1.0)
                state.client.get_render(height=240, width=320)  # returns once the browser has drawn frames
                close = page.locator(".mantine-Notification-closeButton")
                for i in range(close.count()):  # the "software WebGL" notice
                    close.nth(i).click()
                time.sleep(1.0)
                path.parent.mkdir(parents=True, exist_ok=True)
                page.screenshot(path=str(path))
        finally:
            app.stop()
    return path


def _camera_or_none(state):
    from rgtools.annotator.selection import Camera

    try:
        return Camera.from_viser(state.client.camera)
    except Exception:  # viser asserts until the first camera message arrived
        return None


if __name__ == "__main__":
    logging.basicConfig(level=logging.INFO)
    out = screenshot(sys.argv[1] if len(sys.argv) > 1 else "docs/images/annotator.png")
    print(f"wrote {out} ({out.stat().st_size // 1024} KB)")
