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
import threading
import time
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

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


def gesture_until(gesture, predicate, what: str, *, tries: int = 5, timeout_s: float = 15.0, reset=None):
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


# ------------------------------------------------------------------ the scripted proposal flow


def naming_plan(segments: np.ndarray, truth: np.ndarray) -> tuple[list[tuple[int, int]], int]:
    """The naming script of the proposal flow: ``([(region, part), ...], last)``.

    Each region is named after the true part most of its points carry (the user's eye); the regions of
    the part with the most points are left for last, for *k + F* (label the rest), so they cost two key
    presses in all instead of one each. Regions whose points are mostly unlabelled in the truth are skipped.
    """
    from rgtools.annotator.proposals import best_assignment_accuracy

    naming = best_assignment_accuracy(segments, truth)[1]
    by_part: dict[int, list[int]] = {}
    for r, p in naming.items():
        by_part.setdefault(p, []).append(r)
    last = max((p for p in by_part if p), key=lambda p: sum(int((segments == r).sum()) for r in by_part[p]))
    plan = [(r, p) for p, regs in by_part.items() if p not in (0, last) for r in regs]
    return plan, last


def oracle_plane(s, truth: np.ndarray, part: int) -> tuple[np.ndarray, float, np.ndarray] | None:
    """The plane cut that best carves the true ``part`` out of the proposal region holding most of it,
    picked by looking at the truth (the user's eye): ``(normal (3,), offset, scope (N,) bool)``; the cut takes
    the scope's points with ``points @ normal > offset``. None when no plane gains anything."""
    pts = s.obj.points.astype(np.float64)
    mine = truth == part
    if not mine.any():
        return None
    seg = s.segments
    scope = seg == np.bincount(seg[mine]).argmax()
    best: tuple[int, tuple[np.ndarray, float] | None] = (0, None)
    centred = pts[mine] - pts[mine].mean(axis=0)
    axes = [np.eye(3)[i] for i in range(3)] + list(np.linalg.svd(centred, full_matrices=False)[2])
    for axis in axes:
        for sign in (1.0, -1.0):
            n = sign * axis
            proj = pts[scope] @ n
            for q in np.linspace(0.02, 0.98, 49):
                offset = float(np.quantile(proj, q))
                take = proj > offset
                gain = int((mine[scope] & take).sum() - (~mine[scope] & take).sum())
                if gain > best[0]:
                    best = (gain, (n, offset))
    if best[1] is None:
        return None
    return best[1][0], best[1][1], scope


PLANE_FOLDER = "Plane cut (C places)"


def plane_drags(normal: np.ndarray) -> int:
    """Gizmo drags of one plane cut: a move, plus a rotation unless the plane is horizontal (the default)."""
    return 1 if abs(abs(float(normal[2])) - 1.0) < 1e-9 else 2


def plane_actions(normal: np.ndarray) -> int:
    """Actions of one plane cut: **C** (Place, with the pointer on the region to cut: the cut's scope), the
    gizmo drags (:func:`plane_drags`), Flip if the normal points down, Select side, **Shift+k**."""
    return 3 + plane_drags(normal) + (1 if normal[2] < 0 else 0)


def _z_to(normal: np.ndarray) -> tuple[float, float, float, float]:
    """``wxyz`` of a rotation whose z axis is ``normal`` (the plane gizmo's normal is its z axis)."""
    from rgtools.annotator.selection import matrix_to_quat

    z = np.asarray(normal, dtype=np.float64) / np.linalg.norm(normal)
    helper = np.array([1.0, 0.0, 0.0]) if abs(z[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    x = np.cross(helper, z)
    x /= np.linalg.norm(x)
    return tuple(float(v) for v in matrix_to_quat(np.stack([x, np.cross(z, x), z], axis=1)))


def drain(app, state, timeout_s: float = 120.0) -> None:
    """Wait until the tab's worker has run everything queued so far (its events are handled in order)."""
    done = threading.Event()
    app.enqueue(state, lambda st: done.set())
    if not done.wait(timeout_s):
        raise TimeoutError(f"the annotator's worker did not finish within {timeout_s:.0f} s")


@dataclass
class FlowResult:
    """One object annotated through the browser by :func:`proposal_flow`."""

    obj_id: int
    wall_s: float  # page.goto → the submitted labels on disk
    open_s: float  # page.goto → object drawn and the camera settled
    accuracy: float  # point_labels.npy on disk against the ground truth
    actions: int  # the actions ``bench_annotator.py --proposals`` counts: keys, buttons and gizmo drags of the script
    extras: int  # page actions it does not count: the submit, opening a folder, view buttons, orbit drags
    regions: int  # proposed regions
    plane_cuts: int
    missed: list[str] = field(default_factory=list)  # steps that could not be driven (see the log)
    log: list[tuple[str, bool]] = field(default_factory=list)  # (page action, counted in ``actions``)
    steps: list[tuple[str, float]] = field(default_factory=list)  # (what, seconds since page.goto)


class _Driver:
    """Pointer, keys and waits of one tab (``page`` + the server-side ``state`` of the same tab)."""

    VIEWS = ("Front", "Top", "Side")

    def __init__(self, page, app, state, t0: float):
        self.page, self.app, self.state, self.t0 = page, app, state, t0
        self.actions = 0  # the script's actions (what --proposals counts)
        self.extras = 0  # the submit, folder and view clicks, orbit drags
        self.log: list[tuple[str, bool]] = []  # (action, counted in actions)
        self.steps: list[tuple[str, float]] = []
        self.opened_folders: set[str] = set()
        self.view = "Front"
        self._camera = None

    @property
    def s(self):
        return self.state.session

    def mark(self, what: str) -> None:
        self.steps.append((what, time.perf_counter() - self.t0))

    def key(self, combo: str, extra: bool = False) -> None:
        self.page.keyboard.press(combo)
        self.count(combo, extra)

    def count(self, what: str, extra: bool = False) -> None:
        """Record one page action: the script's (``actions``) or an ``extra`` (not in --proposals)."""
        self.log.append((what, not extra))
        if extra:
            self.extras += 1
        else:
            self.actions += 1

    def button(self, name: str, folder: str | None = None, extra: bool = False) -> None:
        """Click a panel button (opening its collapsed folder first: one more click, an extra)."""
        if folder is not None and folder not in self.opened_folders:
            self.page.get_by_text(folder, exact=True).first.click()
            self.opened_folders.add(folder)
            self.count(f"open {folder}", extra=True)
        self.page.get_by_role("button", name=name, exact=True).first.click()
        self.count(name, extra)

    def camera(self, previous=None):
        """The settled browser camera, read once after opening and after each view change (once it differs
        from ``previous``); nothing else moves it in this script."""
        if previous is not None:
            wait_for(lambda: _camera_or_none(self.state) not in (None, previous), 30, what="the new view")
            self._camera = None
        if self._camera is None:
            self._camera = settled_camera(self.state, quiet_s=0.4)
        return self._camera

    def pixel(self, camera, mask: np.ndarray) -> tuple[float, float] | None:
        """A page pixel over the 3D canvas (not the panel or a notification) where the pointer picks a point
        of ``mask`` (N,) bool; preferably one where it also does 4 px around (the click and the hover round
        the position differently), else 2 px, else just there. None if ``mask`` is not visible in ``camera``."""
        s = self.s
        uv, _ = s.project(camera)
        idx = np.flatnonzero(s.rect_mask(camera, (0.0, 0.0), (1.0, 1.0)) & mask)
        if idx.size == 0:
            return None
        # page pixels from the canvas's CSS box: the camera's image size is the render resolution, which
        # viser lowers while frames are slow (1120 × 700 for a 1280 × 800 canvas on a loaded machine)
        left, top, width, height = self.page.evaluate(
            "(() => { const c = [...document.querySelectorAll('canvas')].map((e) => e.getBoundingClientRect())"
            ".sort((a, b) => b.width * b.height - a.width * a.height)[0]; "
            "return [c.left, c.top, c.width, c.height]; })()")
        css = np.array([width, height], dtype=np.float64)
        px = uv[idx].astype(np.float64) * css
        keep = np.all((px > 12) & (px < css - 12), axis=1)
        idx, px = idx[keep], px[keep]
        if idx.size == 0:
            return None
        order = np.argsort(np.linalg.norm(px - np.median(px, axis=0), axis=1))
        order = np.concatenate([order[:30], order[30::max(1, (len(order) - 30) // 60)]])
        picked = {}

        def picks(j: int, d: tuple[float, float]) -> bool:
            if (j, d) not in picked:
                i = s.pick(camera, (uv[idx[j]] * css + d) / css)
                picked[(j, d)] = i is not None and bool(mask[i])
            return picked[(j, d)]

        for robust in (4.0, 2.0, 0.0):
            offsets = [(0.0, 0.0)] + ([(robust, 0.0), (-robust, 0.0), (0.0, robust), (0.0, -robust)] if robust else [])
            for j in order:
                if all(picks(int(j), d) for d in offsets):
                    x, y = px[j] - 0.5 + [left, top]  # the page helper reports pixel x as (x + 0.5) / width
                    if self.page.evaluate("([x, y]) => { const e = document.elementFromPoint(x, y); "
                                          "return !!e && e.tagName === 'CANVAS'; }", [float(x), float(y)]):
                        return float(x), float(y)
        return None

    def orbit_below(self) -> None:
        """A plain drag upwards over the canvas (an orbit; plain drags never select): the camera swings
        below the object, to reach what faces down (soles, bases)."""
        box = self.page.evaluate("(() => { const r = document.elementFromPoint(innerWidth * 0.35, innerHeight / 2)"
                                 ".getBoundingClientRect(); return [r.left, r.top, r.width, r.height]; })()")
        x, y = box[0] + box[2] * 0.35, box[1] + box[3] * 0.75
        self.page.mouse.move(x, y)
        self.page.mouse.down()
        self.page.mouse.move(x, y - box[3] * 0.3, steps=10)
        self.page.mouse.up()
        self.count("orbit drag", extra=True)

    def point_at(self, mask: np.ndarray, what: str, tries: int = 3) -> tuple[float, float] | None:
        """Move the pointer onto ``mask`` until the hover preview is on it, switching views (Front, Top,
        Side buttons) when it is not visible; returns the pixel, None if no view shows it (or the preview
        never lands on it: each retry re-reads the camera, in case a view change was still moving it)."""
        state = self.state
        for attempt in range(tries):
            if attempt:
                self._camera = None
            camera = self.camera()
            xy = None
            for v in [self.view] + [v for v in (*self.VIEWS, "below") if v != self.view]:
                if v == "below":  # no button for it: orbit from the front view, as a user would
                    if self.view != "Front":
                        self.button("Front", folder="View", extra=True)
                        camera = self.camera(previous=camera)
                    self.orbit_below()
                    camera = self.camera(previous=camera)
                    self.view = v
                elif v != self.view:
                    self.button(v, folder="View", extra=True)
                    self.view = v
                    camera = self.camera(previous=camera)
                xy = self.pixel(camera, mask)
                if xy is not None:
                    break
            if xy is None:
                return None
            x, y = xy
            self.page.mouse.move(x + 6, y + 6)  # a small detour, so the page sees a move even if already there
            self.page.mouse.move(x, y, steps=2)
            try:
                wait_for(lambda: state.last_hover is not None and mask[state.last_hover[0]], 15,
                         what=f"the hover preview on {what}")
                return x, y
            except TimeoutError:
                now = _camera_or_none(state)
                log.warning("the hover preview did not land on %s at (%.0f, %.0f) (camera %s, now %s; hover %s -> %s); "
                            "re-reading the camera", what, x, y, camera, now, state.hover_last,
                            None if state.last_hover is None else state.last_hover[0])
        return None


def proposal_flow(page, app, obj_id: int, truth_faces: np.ndarray, *, max_plane_cuts: int = 3,
                  timeout_s: float = 120.0) -> FlowResult:
    """Annotate ``obj_id`` in ``page`` through the app the way a user does with the proposals, and submit.

    The script is the one ``benchmarks/bench_annotator.py --proposals`` counts (``FlowResult.actions``):
    **P**; the pointer on each region of :func:`naming_plan` and **Shift+k**; **k**, **F** for the rest; while
    the point accuracy is below 95 %, one plane cut per part (:func:`oracle_plane`): the pointer on the region
    to cut and **C** (*Place*: the highlighted region is the cut's scope), the gizmo moved onto the plane,
    *Flip* if the normal points down, *Select side*, **Shift+k**. Then **Ctrl+Enter** submits. Not counted
    there (``FlowResult.extras``): the submit, the clicks that open the *Plane cut* and *View* folders, view
    buttons and orbit drags (to reach a region no view shows). Pointer moves count in neither. Keys, clicks
    and buttons go through the page. The one thing not driven through the page is the gizmo drag: the
    transform gizmo's pose is set on its viser handle (what a drag's end sends the server) and the side
    preview is redrawn as after a drag. ``truth_faces`` (F,) is the part per mesh face (``parts_gt``); it
    steers the script like a user's eye and scores the labels on disk.
    """
    from rgtools.annotator import handlers

    from rgtools import parts as P

    known = set(app.states)
    app.last.set(app.cfg.user, obj_id)  # the page opens the object the user had open last
    t0 = time.perf_counter()
    page.goto(f"http://127.0.0.1:{app.port}/")
    state = wait_for(lambda: next((x for c, x in app.states.items() if c not in known and x.session is not None
                                   and x.session.obj.obj_id == obj_id and x.clouds), None),
                     timeout_s, what=f"object {obj_id:03d} to open")
    # the panel shows the object once the page has handled every message before it (hotkeys included),
    # so a key pressed now is not lost to a page still building its panel
    page.get_by_text(f"{obj_id:03d} {app.names[obj_id]}", exact=True).first.wait_for(timeout=timeout_s * 1000)
    d = _Driver(page, app, state, t0)
    d.camera()
    open_s = time.perf_counter() - t0
    d.mark("opened")
    s = state.session
    truth = np.asarray(truth_faces, dtype=np.int64)[s.obj.point_faces]
    missed: list[str] = []

    def press_p() -> None:
        d.key("p")

    gesture_until(press_p, lambda: s.segments_method == "proposals", "the proposals", timeout_s=timeout_s / 2)
    drain(app, state)
    regions = int(s.segments.max()) + 1
    d.mark("proposed")
    plan, last = naming_plan(s.segments, truth)
    for r, p in plan:
        mask = s.segments == r
        if d.point_at(mask, f"region {r}") is None:
            missed.append(f"region {r} ({int(mask.sum())} points, part {p}): no view let the pointer pick it, left to F")
            continue
        d.key(f"Shift+{p}")
        wait_for(lambda mask=mask, p=p: (s.labels[mask] == p).all(), 30, what=f"Shift+{p} on region {r}")
    d.key(str(last))
    d.key("f")
    wait_for(lambda: not (s.labels == 0).any(), 30, what="F (label the rest)")
    drain(app, state)
    d.mark("named")
    cuts = 0
    while float((s.labels == truth).mean()) < 0.95 and cuts < max_plane_cuts:
        worst = max(range(1, len(s.obj.parts) + 1), key=lambda k: int(((truth == k) & (s.labels != k)).sum()))
        plane = oracle_plane(s, truth, worst)
        if plane is None:
            break
        normal, offset, scope = plane
        if d.point_at(scope, "the region to cut") is None:
            missed.append(f"plane cut for part {worst}: no view let the pointer pick its region")
            break
        d.key("c")  # Place, scoped to the highlighted region (nothing is selected)
        wait_for(lambda scope=scope: state.gizmo is not None and state.plane_scope is not None
                 and np.array_equal(state.plane_scope, scope), 30, what="the plane gizmo, scoped to the region")
        drain(app, state)

        def move_gizmo(st, normal=normal, offset=offset) -> None:  # what dragging the gizmo ends with
            gizmo = st.gizmo
            gizmo.wxyz = _z_to(normal if normal[2] >= 0 else -normal)
            here = np.asarray(gizmo.position, dtype=np.float64)
            gizmo.position = tuple(here + normal * (offset - here @ normal))
            handlers.plane_preview(app, st)

        app.enqueue(state, move_gizmo)
        drain(app, state)
        for drag in ("move", "rotate")[:plane_drags(normal)]:
            d.count(f"gizmo {drag} drag")
        if normal[2] < 0:
            d.button("Flip", folder=PLANE_FOLDER)
            wait_for(lambda: state.plane_sign < 0, 30, what="Flip")
        expected = handlers.plane_side_mask(state)  # what Select side takes with the gizmo's pose
        d.button("Select side", folder=PLANE_FOLDER)
        try:
            wait_for(lambda expected=expected: np.array_equal(s.selection, expected), 30, what="Select side")
        except TimeoutError:
            now = handlers.plane_side_mask(state)
            raise TimeoutError(f"Select side: selection {int(s.selection.sum())} (scope {int(scope.sum())}), expected "
                               f"{int(expected.sum())}, now {int(now.sum())}, sign {state.plane_sign}, gizmo "
                               f"{state.gizmo.position} {state.gizmo.wxyz}, mode {state.mode}, scope "
                               f"{None if state.plane_scope is None else int(state.plane_scope.sum())}") from None
        d.key(f"Shift+{worst}")
        wait_for(lambda expected=expected, worst=worst: not s.selection.any() and (s.labels[expected] == worst).all(),
                 30, what=f"Shift+{worst} after the plane cut")
        drain(app, state)
        cuts += 1
        d.mark(f"plane cut {cuts}")
    d.key("Control+Enter", extra=True)
    wait_for(lambda: P.read_status(app.ws, obj_id)[0] == "submitted", timeout_s, what="the submitted status on disk")
    wall_s = time.perf_counter() - t0
    d.mark("submitted")
    folder = app.ws.parts(obj_id)
    stored = np.load(folder / "point_labels.npy")
    faces = np.load(folder / "point_faces.npy")
    accuracy = float((stored == np.asarray(truth_faces, dtype=np.int64)[faces]).mean())
    return FlowResult(obj_id, wall_s, open_s, accuracy, d.actions, d.extras, regions, cuts, missed=missed,
                      log=d.log, steps=d.steps)


def _camera_or_none(state):
    """The camera the server's handlers use (image size in CSS pixels once the page sent it), or None."""
    from rgtools.annotator.handlers import _camera

    try:
        return _camera(state)
    except Exception:  # viser asserts until the first camera message arrived
        return None


if __name__ == "__main__":
    logging.basicConfig(level=logging.INFO)
    for path in screenshot(sys.argv[1] if len(sys.argv) > 1 else "docs/images"):
        print(f"wrote {path} ({path.stat().st_size // 1024} KB)")
