"""The viser web app: ``rgtools annotate --root DATA`` serves it on http://127.0.0.1:8080.

Layout. Each browser gets its own scene and panels (viser ``client.scene`` / ``client.gui``); the labels
live in one :class:`~annotator.session.AnnotationSession` per browser. An object is editable by one
browser at a time (:class:`EditLocks`); a second browser on the same object opens it read-only until the
first one leaves it. In reviewer mode (``--review``) every object is read-only and the review panel
approves or rejects.

Rendering. One point cloud per part plus one for unlabelled points, so hiding, isolating and recolouring
a part are cheap; the live selection is a small overlay cloud; a transparent proxy (the mesh itself, or
a sphere around a point cloud) receives brush and lasso drags. All picking happens on the server in NumPy
(:mod:`rgtools.annotator.selection`) from the browser's camera.

Gestures: Shift+drag rectangle (Ctrl+Shift+drag subtracts), Alt+drag brush, Ctrl+Alt+drag lasso, click =
click tool (segment / region / seed), Ctrl+click removes the segment. Keys: 1–9 active part, Enter commit,
Escape clear, Ctrl+Z undo, Ctrl+Shift+Z redo, Ctrl+S save, V visible-only, L lock, H hide part, I isolate,
X erase selection.
"""

from __future__ import annotations

import functools
import logging
import threading
import time
import warnings
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from rgtools import parts as P
from rgtools._optional import require
from rgtools.annotator import selection as sel
from rgtools.annotator.session import AnnotationSession
from rgtools.errors import ConfigError, RgtoolsError
from rgtools.workspace import Workspace

log = logging.getLogger(__name__)

#: Part colours (RGB 0–255), part k uses PALETTE[(k - 1) % len].
PALETTE = [(250, 82, 82), (34, 139, 230), (64, 192, 87), (250, 176, 5), (121, 80, 242), (21, 170, 191),
           (230, 73, 128), (253, 126, 20), (130, 201, 30), (190, 75, 219), (18, 184, 134), (76, 110, 245)]
UNLABELLED = (170, 170, 170)
SELECTED = (255, 240, 0)
SEED = (20, 20, 20)
GLYPHS = {"todo": "○", "in_progress": "◐", "submitted": "●", "approved": "✓", "rejected": "✗", "auto": "⚙"}
LOCAL_HOSTS = ("127.0.0.1", "localhost", "::1")
CLICK_TOOLS = ("segment", "region", "seed", "point")

HELP = """**Gestures** — drag: orbit · Shift+drag: rectangle · Ctrl+Shift+drag: rectangle (subtract) ·
Alt+drag on the object: brush · Ctrl+Alt+drag: lasso · click: click tool · Ctrl+click: remove segment

**Keys** — 1–9 part · Enter commit · Esc clear · X erase · Ctrl+Z / Ctrl+Shift+Z undo / redo ·
Ctrl+S save · V visible-only · L lock · H hide part · I isolate · Ctrl+K all commands"""


def _has_camera(client) -> bool:
    """Whether the browser has sent its camera yet (viser asserts on camera reads before that)."""
    try:
        client.camera.update_timestamp  # noqa: B018 (the read is the test)
    except (AssertionError, AttributeError):
        return False
    return True


def host_warning(host: str) -> str | None:
    """The warning printed when binding anything but localhost (viser has no authentication)."""
    if host in LOCAL_HOSTS:
        return None
    return (f"serving on {host}: viser has no authentication, so anyone who can reach this address can read "
            "and change the labels; use --host 127.0.0.1 (the default) or an SSH tunnel")


def part_color(k: int) -> tuple[int, int, int]:
    return UNLABELLED if k == 0 else PALETTE[(k - 1) % len(PALETTE)]


@dataclass
class AnnotateConfig:
    """Options of ``rgtools annotate``."""

    root: Path
    """Dataset root (GraspNet-1Billion layout, or a root written by ``rgtools synth``)."""
    workspace: Path | None = None
    """Workspace folder (default ``<root parent>/<root name>.rgtools``); labels go to ``parts/%03d/``."""
    objects: list[int] | None = None
    """Object ids to offer (default: every model under the root)."""
    host: str = "127.0.0.1"
    """Address to bind. viser has no authentication: anything but localhost exposes the labels."""
    port: int = 8080
    """Port (the next free one is used when busy; 0 picks any free port)."""
    user: str | None = None
    """Annotator name written to manifests and event logs."""
    reviewer: bool = False
    """Reviewer mode: objects open read-only; approve / reject with a comment."""
    num_points: int = P.DEFAULT_NUM_POINTS
    """Annotation points sampled from a mesh the first time it is opened."""

    def validate(self) -> None:
        if not Path(self.root).is_dir():
            raise ConfigError(f"--root: expected a dataset folder, found no folder at {self.root}")
        if not 0 <= int(self.port) <= 65535:
            raise ConfigError(f"--port: expected 0..65535, found {self.port}")
        if not 100 <= int(self.num_points) <= 5_000_000:
            raise ConfigError(f"--num-points: expected 100..5000000, found {self.num_points}")
        if self.objects is not None:
            self.objects = [P.check_obj_id(i) for i in self.objects]
        if self.user is not None and (len(self.user) > 64 or not self.user.isprintable()):
            raise ConfigError(f"--user: expected up to 64 printable characters, found {self.user!r}")


class EditLocks:
    """Which browser (client id) may edit which object; everyone else opens it read-only."""

    def __init__(self) -> None:
        self._holders: dict[int, int] = {}
        self._lock = threading.Lock()

    def acquire(self, obj_id: int, client_id: int) -> bool:
        with self._lock:
            holder = self._holders.setdefault(obj_id, client_id)
            return holder == client_id

    def release(self, obj_id: int, client_id: int) -> None:
        with self._lock:
            if self._holders.get(obj_id) == client_id:
                del self._holders[obj_id]

    def release_all(self, client_id: int) -> None:
        with self._lock:
            for obj_id in [o for o, c in self._holders.items() if c == client_id]:
                del self._holders[obj_id]

    def holder(self, obj_id: int) -> int | None:
        return self._holders.get(obj_id)


@dataclass
class ClientState:
    """Viser handles and tool state of one browser tab."""

    client: Any
    session: AnnotationSession | None = None
    clouds: dict[int, Any] = field(default_factory=dict)
    overlay: Any = None
    proxy: Any = None
    gizmo: Any = None
    gui: dict[str, Any] = field(default_factory=dict)
    part_buttons: list[Any] = field(default_factory=list)
    mode: str = "add"
    click_tool: str = "segment"
    brush_radius_px: float = 20.0
    region_angle_deg: float = 20.0
    stroke: list[tuple[float, float]] = field(default_factory=list)
    lasso_world: list[tuple[float, float, float]] = field(default_factory=list)
    last_rect: tuple[sel.Camera, tuple[float, float], tuple[float, float]] | None = None
    stroke_log: list[tuple[sel.Camera, tuple]] = field(default_factory=list)
    last_lasso: tuple[sel.Camera, list] | None = None
    seeds_cloud: Any = None
    plane_sign: float = 1.0
    plane_scope: np.ndarray | None = None
    suppress_dropdown: bool = False
    framed: bool = False
    shading: np.ndarray | None = None
    lock: threading.RLock = field(default_factory=threading.RLock)
    worker: ThreadPoolExecutor = field(default_factory=lambda: ThreadPoolExecutor(max_workers=1))


class AnnotatorApp:
    """The annotator server. ``AnnotatorApp(cfg).start()`` returns at once; :meth:`serve_forever` blocks."""

    def __init__(self, cfg: AnnotateConfig):
        cfg.validate()
        self.cfg = cfg
        self.root = Path(cfg.root)
        self.ws = Workspace.for_root(self.root, cfg.workspace)
        ids = cfg.objects if cfg.objects is not None else P.list_models(self.root)
        if not ids:
            raise ConfigError(f"--root: no models under {self.root / 'models'}")
        self.obj_ids: list[int] = sorted(set(ids))
        self.locks = EditLocks()
        self.states: dict[int, ClientState] = {}
        self.server = None
        self._names = {i: (P.catalog_parts(self.root, i)[0] or f"object {i}") for i in self.obj_ids}
        self._status_cache: dict[int, tuple[int, tuple[str, float]]] = {}

    # ------------------------------------------------------------------ server

    def start(self):
        """Start the viser server (non-blocking) and return it."""
        viser = require("viser")
        warning = host_warning(self.cfg.host)
        if warning:
            log.warning("%s", warning)
        self.server = viser.ViserServer(host=self.cfg.host, port=self.cfg.port, label="rgtools annotate",
                                        verbose=False)
        self.server.scene.set_up_direction("+z")
        # points carry their own shading; no HDRI environment or shadows (costly in software WebGL)
        self.server.scene.configure_environment_map(hdri=None)
        self.server.scene.configure_default_lights(enabled=True, cast_shadow=False)
        self.server.initial_camera.position = (0.0, -0.3, 0.2)  # object models are ~0.1 m, at the origin
        self.server.initial_camera.look_at = (0.0, 0.0, 0.04)
        self.server.initial_camera.up = (0.0, 0.0, 1.0)
        # self.server.initial_camera.near = 0.005
        self.server.gui.configure_theme(control_width="large", dark_mode=False, show_share_button=False)
        self.server.on_client_connect(self._on_connect)
        self.server.on_client_disconnect(self._on_disconnect)
        self.server.scene.on_rect_select(modifier="shift")(self._rect_handler("mode"))
        self.server.scene.on_rect_select(modifier="cmd/ctrl+shift")(self._rect_handler("subtract"))
        self.server.scene.on_click()(self._click_handler(None))
        self.server.scene.on_click(modifier="cmd/ctrl")(self._click_handler("subtract"))
        log.info("annotator on http://%s:%d (%d objects, workspace %s)", self.cfg.host, self.port,
                 len(self.obj_ids), self.ws.path)
        return self.server

    @property
    def port(self) -> int:
        return self.server.get_port() if self.server is not None else self.cfg.port

    def serve_forever(self) -> None:
        if self.server is None:
            self.start()
        try:
            while True:
                time.sleep(1.0)
        except KeyboardInterrupt:
            log.info("stopping")
        finally:
            self.stop()

    def stop(self) -> None:
        if self.server is not None:
            self.server.stop()
            self.server = None

    # ------------------------------------------------------------------ plumbing

    def _guard(self, state: ClientState, func, *args, **kwargs):
        """Run a handler under the client lock; user errors become a notification."""
        with state.lock:
            try:
                return func(state, *args, **kwargs)
            except RgtoolsError as exc:
                self._notify(state, "Not done", str(exc), color="red")
            except Exception as exc:  # a bug must not kill the server thread; keep the traceback in the log
                log.exception("annotator handler failed")
                self._notify(state, "Error", f"{type(exc).__name__}: {exc}", color="red")
        return None

    def _notify(self, state: ClientState, title: str, body: str, color: str | None = None) -> None:
        with warnings.catch_warnings():  # viser warns when the tab closed meanwhile; nothing to tell then
            warnings.simplefilter("ignore", UserWarning)
            try:
                state.client.add_notification(title, body, auto_close_seconds=4.0, color=color)
            except Exception:  # client gone
                log.debug("notification to a closed client dropped")

    def _bind(self, state: ClientState, func):
        """A viser callback that runs ``func(state, event)`` guarded, in arrival order.

        viser calls ``async`` callbacks in message order on its event loop; this one only queues the work
        on the client's single worker thread, so a key press and the drag after it are handled in the
        order they were made, and long operations do not block the event loop.
        """

        async def callback(event) -> None:
            self._enqueue(state, func, event)

        return callback

    def _enqueue(self, state: ClientState, func, *args) -> None:
        try:
            state.worker.submit(self._guard, state, func, *args)
        except RuntimeError:  # the client disconnected and its worker was shut down
            log.debug("event after disconnect dropped")

    def _on_connect(self, client) -> None:
        state = ClientState(client)
        self.states[client.client_id] = state

        def frame_once(st: ClientState) -> None:
            if not st.framed and st.session is not None:
                st.framed = True
                self._frame_camera(st)

        async def first_camera(camera) -> None:  # the browser sends its own initial view first; frame after it
            if not state.framed:
                self._enqueue(state, frame_once)

        client.camera.on_update(first_camera)
        self._enqueue(state, lambda st: (self._build_gui(st), self._open_object(st, self.obj_ids[0])))

    def _on_disconnect(self, client) -> None:
        state = self.states.pop(client.client_id, None)
        if state is None:
            return

        def close(st: ClientState) -> None:
            if st.session is not None and st.session.dirty and not st.session.read_only:
                st.session.save("close")
            if st.session is not None:
                self._release(st.session.obj.obj_id, client.client_id)
            self.locks.release_all(client.client_id)

        self._enqueue(state, close)  # after the events already queued
        state.worker.shutdown(wait=False)

    def _rect_handler(self, mode: str):
        async def callback(event) -> None:
            state = self.states.get(event.client_id)
            if state is not None:
                self._enqueue(state, self._on_rect, event, mode)

        return callback

    def _click_handler(self, mode: str | None):
        async def callback(event) -> None:
            state = self.states.get(event.client_id)
            if state is not None:
                self._enqueue(state, self._on_click, event, mode)

        return callback

    # ------------------------------------------------------------------ GUI

    def _object_label(self, obj_id: int) -> str:
        mpath = self.ws.parts(obj_id) / P.MANIFEST
        stamp = mpath.stat().st_mtime_ns if mpath.is_file() else 0
        cached = self._status_cache.get(obj_id)
        if cached is not None and cached[0] == stamp:  # the list is rebuilt after every commit
            status, fraction = cached[1]
        else:
            status, fraction = P.read_status(self.ws, obj_id)
            self._status_cache[obj_id] = (stamp, (status, fraction))
        pct = int(round(100 * fraction))
        return f"{obj_id:03d} {self._names[obj_id]}  {GLYPHS[status]} {status} {pct}%"

    def _object_options(self) -> tuple[list[str], dict[str, int]]:
        labels = {}
        for obj_id in self.obj_ids:
            try:
                labels[self._object_label(obj_id)] = obj_id
            except RgtoolsError as exc:  # a corrupt manifest: still listed, opening it shows the error
                log.warning("%s", exc)
                labels[f"{obj_id:03d} {self._names[obj_id]}  ! corrupt"] = obj_id
        return list(labels), labels

    def _build_gui(self, state: ClientState) -> None:
        gui = state.client.gui
        g = state.gui
        mode_text = "reviewer (read-only)" if self.cfg.reviewer else f"annotator {self.cfg.user or ''}".strip()
        with gui.add_folder("Object", expand_by_default=True):
            options, mapping = self._object_options()
            g["object_map"] = mapping
            g["object"] = gui.add_dropdown("Object", options, initial_value=options[0])
            g["object"].on_update(self._bind(state, lambda s, e: self._open_from_dropdown(s)))
            g["status"] = gui.add_markdown(f"*{mode_text}*")
            g["progress"] = gui.add_progress_bar(0.0, color="green")
            with gui.add_folder("Review", expand_by_default=False):
                g["comment"] = gui.add_text("Comment", "", multiline=True)
                if self.cfg.reviewer:
                    gui.add_button("Approve", color="green").on_click(
                        self._bind(state, lambda s, e: self._review(s, "approved")))
                    gui.add_button("Reject", color="red").on_click(
                        self._bind(state, lambda s, e: self._review(s, "rejected")))
                else:
                    gui.add_button("Submit for review").on_click(self._bind(state, lambda s, e: self._submit(s)))
        with gui.add_folder("Parts", expand_by_default=True):
            g["parts_folder"] = gui.add_folder("Active part", expand_by_default=True)
            g["part_name"] = gui.add_text("Part name", "")
            gui.add_button_group("Part", ["Add", "Rename", "Remove"]).on_click(
                self._bind(state, lambda s, e: self._edit_part(s, e.target.value)))
            gui.add_button_group("Show", ["Hide part", "Isolate", "Show all"]).on_click(
                self._bind(state, lambda s, e: self._visibility(s, e.target.value)))
        with gui.add_folder("Select", expand_by_default=True):
            g["mode"] = gui.add_button_group("Mode", ["add", "subtract"])
            g["mode"].on_click(self._bind(state, lambda s, e: self._set_mode(s, e.target.value)))
            g["click_tool"] = gui.add_dropdown("Click tool", list(CLICK_TOOLS), initial_value="segment")
            g["click_tool"].on_update(self._bind(state, lambda s, e: setattr(s, "click_tool", e.target.value)))
            g["visible_only"] = gui.add_checkbox("Visible only (V)", True)
            g["visible_only"].on_update(self._bind(state, lambda s, e: self._set_flag(s, "visible_only", e.target.value)))
            g["lock"] = gui.add_checkbox("Lock labelled (L)", False)
            g["lock"].on_update(self._bind(state, lambda s, e: self._set_flag(s, "lock_labelled", e.target.value)))
            g["brush"] = gui.add_slider("Brush radius px", 2, 100, 1, state.brush_radius_px)
            g["brush"].on_update(self._bind(state, lambda s, e: setattr(s, "brush_radius_px", float(e.target.value))))
            g["selected"] = gui.add_markdown("0 selected")
            gui.add_button("Commit to part (Enter)", color="blue").on_click(self._bind(state, lambda s, e: self._commit(s)))
            gui.add_button_group("Edit", ["Undo", "Redo", "Erase", "Clear", "Save"]).on_click(
                self._bind(state, lambda s, e: self._edit_action(s, e.target.value)))
        with gui.add_folder("Assists", expand_by_default=False):
            gui.add_button_group("Segments", ["components", "supervoxels"]).on_click(
                self._bind(state, lambda s, e: self._segments(s, e.target.value)))
            g["angle"] = gui.add_slider("Region angle °", 1, 60, 1, state.region_angle_deg)
            g["angle"].on_update(self._bind(state, lambda s, e: setattr(s, "region_angle_deg", float(e.target.value))))
            gui.add_button("Propagate seeds").on_click(self._bind(state, lambda s, e: self._assist(s, "propagate")))
            gui.add_button_group("Clean up", ["Smooth", "Fill unlabelled"]).on_click(
                self._bind(state, lambda s, e: self._assist(s, e.target.value)))
            gui.add_button("Import ground truth").on_click(self._bind(state, lambda s, e: self._assist(s, "gt")))
            with gui.add_folder("Plane cut", expand_by_default=False):
                gui.add_button_group("Plane", ["Place", "Flip", "Select side", "Done"]).on_click(
                    self._bind(state, lambda s, e: self._plane(s, e.target.value)))
        with gui.add_folder("View", expand_by_default=False):
            g["point_size"] = gui.add_slider("Point size ×", 0.2, 4.0, 0.1, 1.0)
            g["point_size"].on_update(self._bind(state, lambda s, e: self._draw_object(s)))
            gui.add_button_group("Camera", ["Front", "Top", "Side"]).on_click(
                self._bind(state, lambda s, e: self._canonical_view(s, e.target.value)))
            gui.add_markdown(HELP)
        self._build_commands(state)

    def _build_commands(self, state: ClientState) -> None:
        gui = state.client.gui

        def command(label: str, hotkey: str, modifier: str | None, func) -> None:
            gui.add_command(label, hotkey=hotkey, modifier=modifier).on_trigger(self._bind(state, lambda s, e: func(s)))

        for k in range(1, 10):
            command(f"Part {k}", str(k), None, functools.partial(self._set_part, k=k))
        command("Commit selection", "enter", None, self._commit)
        command("Clear selection", "escape", None, lambda s: self._edit_action(s, "Clear"))
        command("Erase selection", "X", None, lambda s: self._edit_action(s, "Erase"))
        command("Undo", "Z", "cmd/ctrl", lambda s: self._edit_action(s, "Undo"))
        command("Redo", "Z", "cmd/ctrl+shift", lambda s: self._edit_action(s, "Redo"))
        command("Save", "S", "cmd/ctrl", lambda s: self._edit_action(s, "Save"))
        command("Toggle visible-only", "V", None,
                lambda s: setattr(s.gui["visible_only"], "value", not s.gui["visible_only"].value))
        command("Toggle lock", "L", None, lambda s: setattr(s.gui["lock"], "value", not s.gui["lock"].value))
        command("Hide active part", "H", None, lambda s: self._visibility(s, "Hide part"))
        command("Isolate active part", "I", None, lambda s: self._visibility(s, "Isolate"))

    def _rebuild_part_buttons(self, state: ClientState) -> None:
        for button in state.part_buttons:
            button.remove()
        state.part_buttons = []
        s = state.session
        counts = s.obj.counts()["per_part"]
        with state.gui["parts_folder"]:
            for k, name in enumerate(s.obj.parts, start=1):
                marker = "▶ " if k == s.active_part else ""
                hidden = " (hidden)" if k in s.hidden else ""
                button = state.client.gui.add_button(f"{marker}{k} {name} · {counts.get(name, 0)}{hidden}",
                                                     color=part_color(k))
                button.on_click(self._bind(state, functools.partial(lambda st, e, k: self._set_part(st, k), k=k)))
                state.part_buttons.append(button)
        state.gui["part_name"].value = s.obj.parts[s.active_part - 1] if s.obj.parts else ""

    def _refresh_status(self, state: ClientState) -> None:
        s = state.session
        obj = s.obj
        c = obj.counts()
        access = "read-only" if s.read_only else "editing"
        holder = self.locks.holder(obj.obj_id)
        if s.read_only and not self.cfg.reviewer and holder is not None and holder != state.client.client_id:
            access = "read-only: another browser is editing this object"
        review = obj.manifest.get("review") or {}
        lines = [f"**{obj.obj_id:03d} {self._names.get(obj.obj_id, '')}** · {GLYPHS[obj.status]} {obj.status} · {access}",
                 f"{c['points']:,} points · {c['unlabelled']:,} unlabelled · undo {len(s.undo_stack)} / redo {len(s.redo_stack)}"]
        if review:
            lines.append(f"review: {review.get('decision', '')} by {review.get('reviewer') or '?'}: {review.get('comment') or ''}")
        state.gui["status"].content = "  \n".join(lines)
        state.gui["progress"].value = 100.0 * obj.labelled_fraction()
        state.gui["selected"].content = f"{int(s.selection.sum()):,} selected · mode {state.mode}"
        self._rebuild_part_buttons(state)

    def _refresh_object_list(self) -> None:
        options, mapping = self._object_options()
        for state in list(self.states.values()):
            with state.lock:
                current = state.session.obj.obj_id if state.session is not None else None
                dd = state.gui["object"]
                state.gui["object_map"] = mapping
                value = next((k for k, v in mapping.items() if v == current), options[0])
                state.suppress_dropdown = True
                dd.options = options
                dd.value = value
                state.suppress_dropdown = False

    # ------------------------------------------------------------------ opening

    def _open_from_dropdown(self, state: ClientState) -> None:
        if state.suppress_dropdown:
            return
        label = state.gui["object"].value
        obj_id = state.gui["object_map"].get(label)
        if obj_id is None:  # not one of the labels we offered
            raise ConfigError(f"object: unknown choice {label!r}")
        if state.session is None or state.session.obj.obj_id != obj_id:
            self._open_object(state, obj_id)

    def _open_object(self, state: ClientState, obj_id: int, reload: bool = False) -> None:
        obj_id = P.check_obj_id(obj_id)
        if obj_id not in self.obj_ids:
            raise ConfigError(f"object {obj_id} is not offered by this server")
        cid = state.client.client_id
        old = state.session
        if old is not None and old.obj.obj_id == obj_id and not reload:
            return
        started = time.perf_counter()
        held_before = self.locks.holder(obj_id) == cid
        read_only = self.cfg.reviewer or not self.locks.acquire(obj_id, cid)
        try:
            s = AnnotationSession.open(self.root, self.ws, obj_id, user=self.cfg.user, read_only=read_only,
                                       num_points=self.cfg.num_points)
        except Exception:  # e.g. a corrupt manifest: keep the current object (and its lock) open
            if not held_before:
                self.locks.release(obj_id, cid)
            raise
        if old is not None:
            if old.dirty and not old.read_only:
                old.save("close")
            if old.obj.obj_id != obj_id:
                self._release(old.obj.obj_id, cid)
        state.session = s
        s.point_size = default_point_size(s.obj.points)
        state.shading = lambert(s.normals())
        state.stroke.clear()
        state.lasso_world.clear()
        if not state.framed and _has_camera(state.client):  # the first camera message came while loading
            state.framed = True
        with state.client.atomic():
            self._draw_object(state)
            if state.framed:
                self._frame_camera(state)
            self._refresh_status(state)
        log.info("object %03d: %d points drawn in %.2f s (%s)", obj_id, s.num_points, time.perf_counter() - started,
                 "read-only" if read_only else "editing")
        if not (self.ws.parts(obj_id) / P.MANIFEST).is_file() and not read_only:
            s.save("create")  # after drawing (first view is faster); the points are fixed from now on
        if read_only and not self.cfg.reviewer:
            self._notify(state, "Read-only", f"object {obj_id} is being edited in another browser")

    def _release(self, obj_id: int, client_id: int) -> None:
        """Give up the edit lock; the next browser viewing the object read-only reloads it editable."""
        if self.locks.holder(obj_id) != client_id:
            return
        self.locks.release(obj_id, client_id)
        if self.cfg.reviewer:
            return
        for other in list(self.states.values()):
            if (other.client.client_id != client_id and other.session is not None
                    and other.session.obj.obj_id == obj_id and other.session.read_only):

                def reopen(st: ClientState) -> None:
                    self._open_object(st, obj_id, reload=True)
                    if not st.session.read_only:
                        self._notify(st, "Editable", f"object {obj_id:03d} was released; you can edit it now")

                self._enqueue(other, reopen)
                break

    # ------------------------------------------------------------------ drawing

    def _size(self, state: ClientState) -> float:
        return float(state.session.point_size * state.gui["point_size"].value)

    def _draw_object(self, state: ClientState) -> None:
        for handle in state.clouds.values():
            handle.remove()
        state.clouds = {}
        for handle in (state.proxy,):
            if handle is not None:
                handle.remove()
        s = state.session
        labels = s.obj.point_labels
        for k in range(len(s.obj.parts) + 1):
            self._draw_part(state, k, labels)
        state.proxy = self._add_proxy(state)
        self._draw_selection(state)

    def _draw_part(self, state: ClientState, k: int, labels: np.ndarray) -> None:
        s = state.session
        old = state.clouds.pop(k, None)
        if old is not None:
            old.remove()
        members = labels == k
        if not members.any():
            return
        colors = shade(part_color(k), state.shading[members]) if state.shading is not None else part_color(k)
        state.clouds[k] = state.client.scene.add_point_cloud(
            f"/object/part_{k}", s.obj.points[members], colors, point_size=self._size(state),
            point_shape="circle", precision="float32", visible=k not in s.hidden)

    def _redraw_labels(self, state: ClientState, before: np.ndarray) -> None:
        """Resend only the clouds of parts whose membership changed."""
        labels = state.session.obj.point_labels
        changed = before != labels
        touched = set(np.unique(before[changed]).tolist()) | set(np.unique(labels[changed]).tolist())
        with state.client.atomic():
            for k in sorted(touched):
                self._draw_part(state, int(k), labels)
            self._draw_selection(state)
            self._refresh_status(state)

    def _draw_selection(self, state: ClientState) -> None:
        s = state.session
        idx = np.flatnonzero(s.selection)
        if state.overlay is not None:
            state.overlay.remove()
            state.overlay = None
        if idx.size:
            state.overlay = state.client.scene.add_point_cloud(
                "/selection", s.obj.points[idx], SELECTED, point_size=self._size(state) * 1.4, point_shape="circle",
                precision="float32")
        seeds, state.seeds_cloud = state.seeds_cloud, None
        if seeds is not None:
            seeds.remove()
        if s.seeds:
            ids = np.fromiter(s.seeds.keys(), dtype=np.int64)
            colors = np.array([part_color(s.seeds[i]) for i in ids], dtype=np.uint8)
            state.seeds_cloud = state.client.scene.add_point_cloud(
                "/seeds", s.obj.points[ids], colors, point_size=self._size(state) * 4, point_shape="diamond",
                precision="float32")
        if "selected" in state.gui:
            state.gui["selected"].content = f"{idx.size:,} selected · mode {state.mode}"

    def _add_proxy(self, state: ClientState):
        """Transparent mesh that receives brush (Alt) and lasso (Ctrl+Alt) drags."""
        s = state.session
        mesh = s.mesh()
        if mesh is not None:
            vertices, faces = np.asarray(mesh.vertices, np.float32), np.asarray(mesh.faces, np.int32)
        else:
            import trimesh

            lo, hi = s.obj.points.min(axis=0), s.obj.points.max(axis=0)
            sphere = trimesh.creation.icosphere(subdivisions=2, radius=float(np.linalg.norm(hi - lo)) * 0.55)
            vertices = (sphere.vertices + (lo + hi) / 2).astype(np.float32)
            faces = sphere.faces.astype(np.int32)
        proxy = state.client.scene.add_mesh_simple("/proxy", vertices, faces, opacity=0.0, side="double",
                                                   color=(255, 255, 255))
        proxy.on_drag("left", modifier="alt")(self._bind(state, lambda st, e: self._on_brush(st, e)))
        proxy.on_drag("left", modifier="cmd/ctrl+alt")(self._bind(state, lambda st, e: self._on_lasso(st, e)))
        return proxy

    def _frame_camera(self, state: ClientState, view: str = "Front") -> None:
        pts = state.session.obj.points
        lo, hi = pts.min(axis=0), pts.max(axis=0)
        centre = (lo + hi) / 2
        radius = float(np.linalg.norm(hi - lo)) / 2 or 0.1
        direction = {"Front": (0.0, -1.0, 0.45), "Top": (0.0, -0.01, 1.0), "Side": (1.0, 0.0, 0.3)}[view]
        d = np.asarray(direction) / np.linalg.norm(direction)
        cam = state.client.camera
        cam.up_direction = (0.0, 0.0, 1.0)
        cam.position = tuple(centre + d * radius * 2.6)  # position first: it drags look_at along
        cam.look_at = tuple(centre)

    def _canonical_view(self, state: ClientState, view: str) -> None:
        self._frame_camera(state, view)

    # ------------------------------------------------------------------ handlers

    def _camera(self, state: ClientState) -> sel.Camera:
        return sel.Camera.from_viser(state.client.camera)

    def _mode(self, state: ClientState, mode: str | None) -> str:
        return state.mode if mode in (None, "mode") else mode

    def _on_rect(self, state: ClientState, event, mode: str) -> None:
        s = state.session
        if s is None:
            return
        camera = self._camera(state)
        state.last_rect = (camera, tuple(event.screen_min), tuple(event.screen_max))
        s.select_rect(camera, event.screen_min, event.screen_max, self._mode(state, mode))
        self._draw_selection(state)

    def _on_click(self, state: ClientState, event, mode: str | None) -> None:
        s = state.session
        if s is None:
            return
        camera = self._camera(state)
        index = s.pick(camera, event.screen_pos)
        if index is None:
            return
        m = self._mode(state, mode)
        tool = state.click_tool
        if tool == "segment":
            s.select_segment(index, m)
        elif tool == "region":
            s.grow_region(index, state.region_angle_deg, m)
        elif tool == "seed":
            s.add_seed(index)
        else:
            s.select_brush(camera, [event.screen_pos], state.brush_radius_px, m)
        self._draw_selection(state)

    def _on_brush(self, state: ClientState, event) -> None:
        s = state.session
        if s is None:
            return
        pos = tuple(event.end_screen_pos)
        if event.phase == "start":
            state.stroke = [tuple(event.start_screen_pos), pos]
        elif event.phase == "update":
            state.stroke.append(pos)
        else:
            state.stroke.append(pos)
        segment = state.stroke[-2:]
        camera = self._camera(state)
        if event.phase == "start":
            state.stroke_log = []
        state.stroke_log.append((camera, tuple(segment)))  # what each brush step selected with (tests)
        s.select_brush(camera, segment, state.brush_radius_px, state.mode)
        self._draw_selection(state)
        if event.phase == "end":
            state.stroke = []

    def _on_lasso(self, state: ClientState, event) -> None:
        s = state.session
        if s is None:
            return
        if event.phase == "start":
            state.stroke = [tuple(event.start_screen_pos)]
            state.lasso_world = [tuple(event.start_position)]
        state.stroke.append(tuple(event.end_screen_pos))
        state.lasso_world.append(tuple(event.end_position))
        scene = state.client.scene
        if len(state.lasso_world) >= 2:
            w = np.asarray(state.lasso_world, dtype=np.float32)
            segs = np.stack([w[:-1], w[1:]], axis=1)
            scene.add_line_segments("/lasso", segs, SELECTED, thickness=2.0, thickness_units="screen")
        if event.phase == "end":
            camera = self._camera(state)
            state.last_lasso = (camera, list(state.stroke))  # what the lasso selected with (tests)
            s.select_lasso(camera, state.stroke, state.mode)
            scene.remove_by_name("/lasso")
            state.stroke, state.lasso_world = [], []
            self._draw_selection(state)

    def _set_mode(self, state: ClientState, mode: str) -> None:
        state.mode = "subtract" if mode == "subtract" else "add"
        self._draw_selection(state)

    def _set_flag(self, state: ClientState, name: str, value: bool) -> None:
        if state.session is not None:
            setattr(state.session, name, bool(value))

    def _set_part(self, state: ClientState, k: int) -> None:
        s = state.session
        if s is None:
            return
        if not 1 <= k <= len(s.obj.parts):
            raise ConfigError(f"part {k}: this object has {len(s.obj.parts)} parts")
        s.active_part = k
        self._refresh_status(state)

    def _commit(self, state: ClientState) -> None:
        s = state.session
        before = s.obj.point_labels.copy()
        n = s.commit()
        self._redraw_labels(state, before)
        self._notify(state, "Committed", f"{n:,} points → {s.obj.parts[s.active_part - 1]}")
        self._refresh_object_list()

    def _edit_action(self, state: ClientState, action: str) -> None:
        s = state.session
        if s is None:
            return
        before = s.obj.point_labels.copy()
        parts_before = list(s.obj.parts)
        if action == "Undo":
            s.undo()
        elif action == "Redo":
            s.redo()
        elif action == "Erase":
            s.erase()
        elif action == "Clear":
            s.clear_selection()
            s.seeds.clear()
        elif action == "Save":
            s.save("save")
            self._notify(state, "Saved", f"object {s.obj.obj_id:03d} → {self.ws.parts(s.obj.obj_id)}")
        if s.obj.parts != parts_before:
            with state.client.atomic():
                self._draw_object(state)
                self._refresh_status(state)
        else:
            self._redraw_labels(state, before)
        if action in ("Undo", "Redo", "Erase", "Save"):
            self._refresh_object_list()

    def _edit_part(self, state: ClientState, action: str) -> None:
        s = state.session
        name = state.gui["part_name"].value
        if action == "Add":
            s.active_part = s.add_part(name)
        elif action == "Rename":
            s.rename_part(s.active_part, name)
        elif action == "Remove":
            s.remove_part(s.active_part)
        with state.client.atomic():
            self._draw_object(state)
            self._refresh_status(state)

    def _visibility(self, state: ClientState, action: str) -> None:
        s = state.session
        if action == "Hide part":
            s.hide(s.active_part, s.active_part not in s.hidden)
        elif action == "Isolate":
            s.isolate(s.active_part)
        else:
            s.isolate(None)
        with state.client.atomic():
            for k, handle in state.clouds.items():
                handle.visible = k not in s.hidden
            self._refresh_status(state)

    def _segments(self, state: ClientState, method: str) -> None:
        s = state.session
        seg = s.compute_segments(method)
        state.click_tool = "segment"
        state.gui["click_tool"].value = "segment"
        self._notify(state, "Segments", f"{len(np.unique(seg))} {method}; click selects one")

    def _assist(self, state: ClientState, name: str) -> None:
        s = state.session
        before = s.obj.point_labels.copy()
        parts_before = list(s.obj.parts)
        if name == "propagate":
            n = s.propagate()
        elif name == "Smooth":
            n = s.smooth()
        elif name == "Fill unlabelled":
            n = s.fill_unlabelled()
        else:
            n = s.import_ground_truth()
        if s.obj.parts != parts_before:
            self._draw_object(state)
            self._refresh_status(state)
        else:
            self._redraw_labels(state, before)
        title = {"propagate": "Propagate seeds", "gt": "Ground truth"}.get(name, name)
        self._notify(state, title, f"{n:,} points changed (Ctrl+Z undoes)")
        self._refresh_object_list()

    def _plane(self, state: ClientState, action: str) -> None:
        s = state.session
        scene = state.client.scene
        pts = s.obj.points
        centre = (pts.min(axis=0) + pts.max(axis=0)) / 2
        size = float(np.linalg.norm(pts.max(axis=0) - pts.min(axis=0)))
        if action == "Place" or (state.gizmo is None and action != "Done"):
            state.gizmo = scene.add_transform_controls("/plane", scale=size * 0.4, position=tuple(centre),
                                                       disable_sliders=True)
            half = size * 0.6
            quad = np.array([[-half, -half, 0], [half, -half, 0], [half, half, 0], [-half, half, 0]], np.float32)
            scene.add_mesh_simple("/plane/quad", quad, np.array([[0, 1, 2], [0, 2, 3]], np.int32),
                                  color=(80, 160, 255), opacity=0.35, side="double")
            state.gizmo.on_update(self._bind(state, lambda st, e: self._plane_preview(st) if e.phase == "end" else None))
            state.plane_sign = 1.0
            state.plane_scope = s.selection.copy() if s.selection.any() else None  # cut within this
            self._plane_preview(state)
            return
        if action == "Done":
            for name in ("/plane", "/plane_piece"):
                scene.remove_by_name(name)
            state.gizmo = None
            return
        if action == "Flip":
            state.plane_sign = -state.plane_sign
            self._plane_preview(state)
            return
        origin, normal = self._plane_pose(state)
        s.plane_select(origin, normal, state.plane_scope, "replace" if state.mode == "add" else "subtract")
        self._draw_selection(state)

    def _plane_pose(self, state: ClientState) -> tuple[np.ndarray, np.ndarray]:
        rotation = sel.quat_to_matrix(np.asarray(state.gizmo.wxyz))
        return np.asarray(state.gizmo.position, dtype=np.float64), rotation[:, 2] * state.plane_sign

    def _plane_preview(self, state: ClientState) -> None:
        if state.gizmo is None:
            return
        origin, normal = self._plane_pose(state)
        piece = state.session.cut_preview(origin, normal)
        scene = state.client.scene
        if piece is None or len(piece[1]) == 0:
            scene.remove_by_name("/plane_piece")
            return
        scene.add_mesh_simple("/plane_piece", piece[0], piece[1], color=SELECTED, opacity=0.5, side="double")

    def _submit(self, state: ClientState) -> None:
        s = state.session
        unlabelled = s.submit()
        if unlabelled == 0:
            self._after_status(state, "Submitted")
            return
        modal = state.client.gui.add_modal("Submit with unlabelled points?")
        with modal:
            state.client.gui.add_markdown(f"{unlabelled:,} of {s.num_points:,} points have no part.")

            def submit_anyway(st: ClientState, event) -> None:
                modal.close()
                st.session.submit(force=True)
                self._after_status(st, "Submitted")

            state.client.gui.add_button("Submit anyway", color="orange").on_click(self._bind(state, submit_anyway))
            state.client.gui.add_button("Keep labelling").on_click(lambda event: modal.close())

    def _review(self, state: ClientState, decision: str) -> None:
        s = state.session
        s.review(decision, comment=state.gui["comment"].value or None, reviewer=self.cfg.user)
        self._after_status(state, decision.capitalize())

    def _after_status(self, state: ClientState, title: str) -> None:
        self._refresh_status(state)
        self._refresh_object_list()
        self._notify(state, title, f"object {state.session.obj.obj_id:03d}: {state.session.obj.status}")


LIGHT = np.array([0.5, -0.7, 0.5]) / np.linalg.norm([0.5, -0.7, 0.5])


def lambert(normals: np.ndarray) -> np.ndarray:
    """(N,) float32 brightness in [0.35, 1] from a fixed light (two-sided, so unoriented normals work)."""
    return (0.35 + 0.65 * np.abs(np.asarray(normals, dtype=np.float32) @ LIGHT.astype(np.float32))).astype(np.float32)


def shade(color: tuple[int, int, int], brightness: np.ndarray) -> np.ndarray:
    """(N, 3) uint8 colours: ``color`` scaled by ``brightness``."""
    return np.clip(np.outer(brightness, np.asarray(color, dtype=np.float32)), 0, 255).astype(np.uint8)


def default_point_size(points: np.ndarray, sample: int = 20_000) -> float:
    """A rendered point size (metres) that closes the gaps between neighbouring points: 3 × the median
    nearest-neighbour distance, estimated on a random subset (on a surface the distance scales with
    1 / sqrt(density), so a subset's distance is rescaled by sqrt(m / N))."""
    from scipy.spatial import cKDTree

    pts = np.asarray(points, dtype=np.float64)
    n = len(pts)
    if n < 2:
        return 0.002
    m = min(n, sample)
    subset = pts if m == n else pts[np.random.default_rng(0).choice(n, size=m, replace=False)]
    dist, _ = cKDTree(subset).query(subset[: min(m, 2000)], k=2)
    return float(max(np.median(dist[:, 1]) * np.sqrt(m / n) * 3.0, 1e-5))


def serve(cfg: AnnotateConfig) -> None:
    """Run the annotator until Ctrl+C (what ``rgtools annotate`` calls)."""
    app = AnnotatorApp(cfg)
    app.start()
    app.serve_forever()
