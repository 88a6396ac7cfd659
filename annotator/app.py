"""The viser web app: ``rgtools annotate --root DATA`` serves it on http://127.0.0.1:8080.

Modules: this one is the server (connections, opening objects, locks, the worker per browser);
:mod:`~rgtools.annotator.layout` builds each browser's panel and hotkeys with typed handles;
:mod:`~rgtools.annotator.handlers` is what every control does; :mod:`~rgtools.annotator.render` draws;
:mod:`~rgtools.annotator.panel` updates the panel's text; :mod:`~rgtools.annotator.client_js` adds what viser
has no API for (hover, keyboard focus, brush cursor, the ``?`` overlay).

Each browser gets its own scene and panel (viser ``client.scene`` / ``client.gui``); its labels live in
one :class:`~rgtools.annotator.session.AnnotationSession`. An object is edited by one browser at a time:
within this server by :class:`~rgtools.annotator.locks.EditLocks`, across servers on the same workspace by
a lock file with heartbeat (:class:`~rgtools.annotator.locks.FileLocks`); others open it read-only, with
the editing controls hidden. In reviewer mode (``--review``) every object is read-only; A / R approve or
reject. A reload (or a restart) reopens the object the user had open last.
"""

from __future__ import annotations

import logging
import threading
import time
import warnings
from pathlib import Path

from rgtools.annotator import client_js, layout, panel, render
from rgtools.annotator import handlers as H
from rgtools.annotator import navigation as nav
from rgtools.annotator.config import AnnotateConfig, default_user  # noqa: F401  (re-exported)
from rgtools.annotator.locks import HEARTBEAT_S, EditLocks, FileLocks
from rgtools.annotator.session import AnnotationSession, ReadOnlyError
from rgtools.annotator.state import ClientState, Mode

from rgtools import parts as P
from rgtools._optional import require
from rgtools.errors import ConfigError, RgtoolsError
from rgtools.workspace import Workspace

log = logging.getLogger(__name__)

LOCAL_HOSTS = ("127.0.0.1", "localhost", "::1")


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


class AnnotatorApp:
    """The annotator server. ``AnnotatorApp(cfg).start()`` returns at once; :meth:`serve_forever` blocks."""

    def __init__(self, cfg: AnnotateConfig, *, stale_s: float | None = None):
        cfg.validate()
        self.cfg = cfg
        self.root = Path(cfg.root)
        self.ws = Workspace.for_root(self.root, cfg.workspace)
        models = P.list_models(self.root)
        if not models:
            raise ConfigError(f"--root: no models under {self.root / 'models'}")
        ids = cfg.objects if cfg.objects is not None else models
        missing = sorted(set(ids) - set(models))
        if missing:
            raise ConfigError(f"--objects: {', '.join(f'{i:03d}' for i in missing)} not under {self.root / 'models'} "
                              f"(the root has {len(models)} models, {models[0]:03d}..{models[-1]:03d})")
        self.obj_ids: list[int] = sorted(set(ids))
        files = FileLocks(self.ws, owner=cfg.user) if stale_s is None else FileLocks(self.ws, cfg.user, stale_s)
        self.locks = EditLocks(files)
        self.states: dict[int, ClientState] = {}
        self.server = None
        self.names = {i: (P.catalog_parts(self.root, i)[0] or f"object {i}") for i in self.obj_ids}
        self.last = nav.LastObject(self.ws.path / "annotator_last.json")
        self._status_cache: dict[int, tuple[int, tuple[str, float]]] = {}
        self._stop = threading.Event()
        self._heartbeat: threading.Thread | None = None

    # ------------------------------------------------------------------ server

    def start(self):
        """Start the viser server (non-blocking) and return it."""
        viser = require("viser")
        warning = host_warning(self.cfg.host)
        if warning:
            log.warning("%s", warning)
        self._startup_cleanup()
        self.server = viser.ViserServer(host=self.cfg.host, port=self.cfg.port, label="rgtools annotate",
                                        verbose=False)
        self.server.scene.set_up_direction("+z")
        # points carry their own shading; no HDRI environment or shadows (costly in software WebGL)
        self.server.scene.configure_environment_map(hdri=None)
        self.server.scene.configure_default_lights(enabled=True, cast_shadow=False)
        self.server.initial_camera.position = (0.0, -0.3, 0.2)  # object models are ~0.1 m, at the origin
        self.server.initial_camera.look_at = (0.0, 0.0, 0.04)
        self.server.initial_camera.up = (0.0, 0.0, 1.0)
        self.server.gui.configure_theme(control_width="large", dark_mode=False, show_share_button=False)
        self.server.on_client_connect(self._on_connect)
        self.server.on_client_disconnect(self._on_disconnect)
        self.server.scene.on_rect_select(modifier="shift")(self._gesture(H.on_rect, None))
        self.server.scene.on_rect_select(modifier="cmd/ctrl+shift")(self._gesture(H.on_rect, "subtract"))
        self.server.scene.on_click()(self._gesture(H.on_click, None))
        self.server.scene.on_click(modifier="cmd/ctrl")(self._gesture(H.on_click, "subtract"))
        self._stop.clear()
        self._heartbeat = threading.Thread(target=self._beat, name="annotator-heartbeat", daemon=True)
        self._heartbeat.start()
        log.info("annotator on http://%s:%d (%d objects, workspace %s, %s %s)", self.cfg.host, self.port,
                 len(self.obj_ids), self.ws.path, "reviewer" if self.cfg.reviewer else "annotator", self.cfg.user)
        return self.server

    def _startup_cleanup(self) -> None:
        """Finish killed commits and delete orphan temp files, in folders no live process holds."""
        free = [i for i in P.list_annotated(self.ws) if self.locks.files.holder(i) is None]
        for obj_id in free:
            try:
                P.recover(self.ws, obj_id)
            except RgtoolsError as exc:
                log.error("%s", exc)
        P.clean_temp_files(self.ws, [i for i in self.obj_ids if self.locks.files.holder(i) is None])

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
        self._stop.set()
        if self.server is not None:
            self.server.stop()
            self.server = None
        for cid, state in list(self.states.items()):
            s = state.session
            if s is not None and s.dirty and not s.read_only and self.locks.still_held(s.obj.obj_id, cid):
                try:
                    state.session.save("close")
                except RgtoolsError as exc:
                    log.error("%s", exc)
        self.locks.files.release_all()

    def _beat(self) -> None:
        while not self._stop.wait(HEARTBEAT_S):
            lost = self.locks.files.heartbeat()
            for client_id in self.locks.lost(lost):
                state = self.states.get(client_id)
                if state is not None:
                    self.enqueue(state, self._lock_lost)

    def _lock_lost(self, state: ClientState) -> None:
        if state.session is None or state.session.read_only:
            return
        state.session.read_only = True
        state.read_only_reason = "the edit lock was taken over by another server"
        self.notify(state, "Read-only", f"object {state.session.obj.obj_id:03d}: {state.read_only_reason}",
                    color="red")
        self.apply_access(state)

    # ------------------------------------------------------------------ plumbing

    def _guard(self, state: ClientState, func, *args):
        """Run a handler under the client lock; user errors become a notification and a console line."""
        with state.lock:
            if self._stop.is_set():  # queued before the server stopped: nobody to draw for
                return None
            try:
                return func(state, *args)
            except RgtoolsError as exc:
                log.error("%s", exc)
                self.notify(state, "Not done", str(exc), color="red")
            except Exception as exc:  # a bug must not kill the server thread; keep the traceback in the log
                log.exception("annotator handler failed")
                self.notify(state, "Error", f"{type(exc).__name__}: {exc}", color="red")
        return None

    def notify(self, state: ClientState, title: str, body: str, color: str | None = None) -> None:
        with warnings.catch_warnings():  # viser warns when the tab closed meanwhile; nothing to tell then
            warnings.simplefilter("ignore", UserWarning)
            try:
                state.client.add_notification(title, body, auto_close_seconds=4.0 if color is None else 8.0,
                                              color=color)
            except Exception:  # client gone
                log.debug("notification to a closed client dropped")

    def bind(self, state: ClientState, func):
        """A viser callback that runs ``func(state, event)`` guarded, in arrival order.

        viser calls ``async`` callbacks in message order on its event loop; this one only queues the work
        on the client's single worker thread, so a key press and the drag after it are handled in the
        order they were made, and long operations do not block the event loop.
        """

        async def callback(event) -> None:
            self.enqueue(state, func, event)

        return callback

    def enqueue(self, state: ClientState, func, *args) -> None:
        try:
            state.worker.submit(self._guard, state, func, *args)
        except RuntimeError:  # the client disconnected and its worker was shut down
            log.debug("event after disconnect dropped")

    def _gesture(self, handler, mode: Mode | None):
        async def callback(event) -> None:
            state = self.states.get(event.client_id)
            if state is not None:
                self.enqueue(state, lambda st, e: handler(self, st, e, mode), event)

        return callback

    def hover(self, state: ClientState, text: str) -> None:
        """A pointer position from the page; only the latest one is handled (the worker may lag behind)."""
        state.hover_text = str(text)[:64]
        state.hover_last = state.hover_text
        if not state.hover_queued:
            state.hover_queued = True
            self.enqueue(state, lambda st: H.on_hover(self, st))

    def on_part_button(self, state: ClientState, event, k: int) -> None:
        H.set_part(self, state, k)

    # ------------------------------------------------------------------ connections

    def _on_connect(self, client) -> None:
        state = ClientState(client)
        self.states[client.client_id] = state

        def frame_once(st: ClientState) -> None:
            if not st.framed and st.session is not None:
                st.framed = True
                render.frame_camera(st)

        async def first_camera(camera) -> None:  # the browser sends its own initial view first; frame after it
            if not state.framed:
                self.enqueue(state, frame_once)

        client.camera.on_update(first_camera)

        def setup(st: ClientState) -> None:
            st.ui = layout.build(self, st)
            panel.refresh_object_list(self, st)
            self.open_object(st, self.first_object())

        self.enqueue(state, setup)

    def first_object(self) -> int:
        """The object this user had open last, else the first one needing work (reviewers: submitted)."""
        last = self.last.get(self.cfg.user)
        if last in self.obj_ids:
            return last
        wanted = nav.NEEDS_REVIEW if self.cfg.reviewer else nav.NEEDS_WORK
        return next((i for i in self.obj_ids if self.status_of(i)[0] in wanted), self.obj_ids[0])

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

        self.enqueue(state, close)  # after the events already queued
        state.worker.shutdown(wait=False)

    # ------------------------------------------------------------------ objects

    def status_of(self, obj_id: int) -> tuple[str, float]:
        """``(status, labelled fraction)`` from the manifest (cached by mtime); ``("corrupt", 0)`` if unreadable."""
        folder = self.ws.parts(obj_id)
        stamps = [(folder / name).stat().st_mtime_ns if (folder / name).is_file() else 0
                  for name in (P.MANIFEST, P.JOURNAL)]
        stamp = hash(tuple(stamps))
        cached = self._status_cache.get(obj_id)
        if cached is not None and cached[0] == stamp:
            return cached[1]
        try:
            value = P.read_status(self.ws, obj_id)
        except RgtoolsError as exc:  # still listed; opening it shows the error
            log.warning("%s", exc)
            value = ("corrupt", 0.0)
        self._status_cache[obj_id] = (stamp, value)
        return value

    def refresh_object_lists(self) -> None:
        for state in list(self.states.values()):
            with state.lock:
                panel.refresh_object_list(self, state)

    def open_from_dropdown(self, state: ClientState) -> None:
        if state.suppress_dropdown:
            return
        label = state.ui.object.value
        obj_id = state.ui.object_map.get(label)
        if obj_id is None:  # not one of the labels we offered
            raise ConfigError(f"object: unknown choice {label!r}")
        if state.session is None or state.session.obj.obj_id != obj_id:
            self.open_object(state, obj_id)

    def open_object(self, state: ClientState, obj_id: int, reload: bool = False) -> None:
        obj_id = P.check_obj_id(obj_id)
        if obj_id not in self.obj_ids:
            raise ConfigError(f"object {obj_id} is not offered by this server")
        cid = state.client.client_id
        old = state.session
        if old is not None and old.obj.obj_id == obj_id and not reload:
            return
        started = time.perf_counter()
        held_before = self.locks.holder(obj_id) == cid
        reason = None
        if self.cfg.reviewer:
            read_only = True
        else:
            ok, reason = self.locks.acquire(obj_id, cid)
            read_only = not ok
        try:
            s = AnnotationSession.open(self.root, self.ws, obj_id, user=self.cfg.user, read_only=read_only,
                                       num_points=self.cfg.num_points)
        except Exception:  # e.g. a corrupt manifest: keep the current object (and its lock) open
            if not held_before and not read_only:
                self.locks.release(obj_id, cid)
            if state.ui is not None and old is None:
                state.ui.status.content = f"**object {obj_id:03d} could not be opened** (see the notification)"
            raise
        if old is not None:
            if old.dirty and not old.read_only:
                old.save("close")
            if old.obj.obj_id != obj_id:
                self._release(old.obj.obj_id, cid)
        s.before_save = lambda: self._check_lock(obj_id, cid)
        self.last.set(self.cfg.user, obj_id)  # before anything a reload could race with
        state.session = s
        state.read_only_reason = reason if read_only else None
        state.opened_at = time.monotonic()
        s.point_size = render.default_point_size(s.obj.points)
        state.shading = render.lambert(s.normals())
        state.stroke.clear()
        state.lasso_world.clear()
        state.last_hover = None
        state.gizmo = None
        state.client.scene.remove_by_name("/plane")
        if not state.framed and _has_camera(state.client):  # the first camera message came while loading
            state.framed = True
        with state.client.atomic():
            self.draw_object(state)
            render.draw_hover(state, None)
            if state.framed:
                render.frame_camera(state)
            if state.ui is not None:
                review = s.obj.manifest.get("review") or {}
                state.ui.comment.value = review.get("comment") or ""  # this object's comment, not the last one's
            self.rebuild_part_commands(state)
            self.apply_access(state)
            panel.refresh_status(self, state)
            panel.refresh_object_list(self, state)
        log.info("object %03d: %d points drawn in %.2f s (%s)", obj_id, s.num_points, time.perf_counter() - started,
                 "read-only" if read_only else "editing")
        if not (self.ws.parts(obj_id) / P.MANIFEST).is_file() and not read_only:
            s.save("create")  # after drawing (first view is faster); the points are fixed from now on
        if reason and not read_only:
            self.notify(state, "Lock taken over", reason, color="orange")
        if read_only and not self.cfg.reviewer:
            self.notify(state, "Read-only", f"object {obj_id:03d} is being edited by {reason}")

    def _check_lock(self, obj_id: int, client_id: int) -> None:
        if not self.locks.still_held(obj_id, client_id):
            raise ReadOnlyError(f"object {obj_id:03d}: this server no longer holds its edit lock; "
                                "the change was not saved (reopen the object)")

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
                    self.open_object(st, obj_id, reload=True)
                    if not st.session.read_only:
                        self.notify(st, "Editable", f"object {obj_id:03d} was released; you can edit it now")

                self.enqueue(other, reopen)
                break

    # ------------------------------------------------------------------ drawing helpers

    def draw_object(self, state: ClientState) -> None:
        render.draw_object(state, lambda f: self.bind(state, f),
                           lambda st, e: H.on_brush(self, st, e), lambda st, e: H.on_lasso(self, st, e))

    def apply_access(self, state: ClientState) -> None:
        """Hide the editing controls while the object is read-only (reviewer mode, or locked elsewhere)."""
        editable = state.session is not None and not state.session.read_only
        for folder in state.ui.edit_folders if state.ui is not None else []:
            folder.visible = editable
        self.update_cursor(state)

    def update_cursor(self, state: ClientState) -> None:
        if state.ui is not None:
            editable = state.session is not None and not state.session.read_only
            state.ui.cursor.content = client_js.config_html(state.brush_radius_px, state.mode, state.click_tool,
                                                            editable)

    def rebuild_part_commands(self, state: ClientState) -> None:
        if state.ui is None:
            return
        for c in state.ui.part_commands:
            c.remove()
        state.ui.part_commands = layout.part_commands(self, state)
        n = len(state.session.obj.parts) if state.session is not None else 9
        state.ui.help.content = client_js.help_html(layout.help_rows(self.cfg.reviewer, n))


def serve(cfg: AnnotateConfig) -> None:
    """Run the annotator until Ctrl+C (what ``rgtools annotate`` calls)."""
    app = AnnotatorApp(cfg)
    app.start()
    app.serve_forever()
