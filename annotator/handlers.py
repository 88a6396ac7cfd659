"""What every control, gesture and hotkey does: ``handler(app, state, ...)`` functions.

They run on the browser's worker thread under its lock (:meth:`AnnotatorApp.bind`), call the
:class:`~rgtools.annotator.session.AnnotationSession`, then redraw (:mod:`~rgtools.annotator.render`) and
refresh the panel (:mod:`~rgtools.annotator.panel`). Actions arrive as the ``Literal`` types of
:mod:`~rgtools.annotator.state` and are dispatched with ``match`` ... ``assert_never``: an unknown action is a
:class:`ConfigError`, never some other action.
"""

from __future__ import annotations

import dataclasses
from typing import TYPE_CHECKING, Any, NoReturn

import numpy as np
from rgtools.annotator import navigation as nav
from rgtools.annotator import panel, render
from rgtools.annotator import selection as sel
from rgtools.annotator.state import (
    ASSISTS,
    CLICK_TOOLS,
    EDIT_ACTIONS,
    PART_ACTIONS,
    PLANE_ACTIONS,
    SEGMENT_METHODS,
    SHOW_ACTIONS,
    VIEWS,
    Assist,
    ClickTool,
    ClientState,
    Decision,
    EditAction,
    Mode,
    PartAction,
    PlaneAction,
    SegmentMethod,
    ShowAction,
    View,
)

from rgtools.errors import ConfigError

if TYPE_CHECKING:
    from rgtools.annotator.state import App as AnnotatorApp


def unknown(kind: str, value: Any, allowed: tuple[str, ...]) -> NoReturn:
    """The end of every ``match``: type checkers prove it unreachable; at run time a clear error."""
    raise ConfigError(f"{kind}: expected one of {', '.join(allowed)}, found {value!r}")


def check_choice(kind: str, value: Any, allowed: tuple[str, ...]) -> str:
    """A choice from the browser (button label, dropdown value) validated against its ``Literal`` type."""
    if value not in allowed:
        unknown(kind, value, allowed)
    return value


def _camera(state: ClientState) -> sel.Camera:
    """The browser camera with the canvas's CSS size as its image size (when the page helper sent it).

    viser reports the drawing-buffer size (CSS pixels × the device pixel ratio, which viser lowers while
    frames are slow, and which is 2 on HiDPI screens); screen positions are normalised either way, but radii
    in pixels (brush, pick) must be the CSS pixels the user sees (the brush circle is drawn in them)."""
    cam = sel.Camera.from_viser(state.client.camera)
    if state.css_size is not None:
        w, h = state.css_size
        if abs(w / h - cam.aspect) < 0.02 * cam.aspect:  # the same canvas (not mid-resize)
            cam = dataclasses.replace(cam, image_width=int(round(w)), image_height=int(round(h)))
    return cam


def css_size(text: str) -> tuple[float, float] | None:
    """The canvas's CSS ``(width, height)`` at the end of a page-helper message, or None."""
    try:
        w, h = (float(x) for x in text.split(",")[-2:])
    except ValueError:
        return None
    return (w, h) if 0 < w < 1e5 and 0 < h < 1e5 else None


def _writable(state: ClientState) -> bool:
    return state.session is not None and not state.session.read_only


def _redraw(app: AnnotatorApp, state: ClientState, before: np.ndarray, parts_before: list[str]) -> None:
    s = state.session
    with state.client.atomic():
        if s.obj.parts != parts_before:
            app.draw_object(state)
        else:
            render.redraw_labels(state, before)
        panel.refresh_status(app, state)


# ------------------------------------------------------------------------------------------ selection gestures


def on_rect(app: AnnotatorApp, state: ClientState, event, mode: Mode | None) -> None:
    s = state.session
    if not _writable(state):
        return
    camera = _camera(state)
    state.last_rect = (camera, tuple(event.screen_min), tuple(event.screen_max))
    s.select_rect(camera, event.screen_min, event.screen_max, mode or state.mode)
    render.draw_selection(state)


def on_click(app: AnnotatorApp, state: ClientState, event, mode: Mode | None) -> None:
    s = state.session
    if not _writable(state):
        return
    camera = _camera(state)
    index = s.pick(camera, event.screen_pos)
    if index is None:
        return
    m = mode or state.mode
    tool: ClickTool = state.click_tool
    match tool:
        case "segment":
            ensure_segments(app, state)
            s.select_segment(index, m)
        case "region":
            s.grow_region(index, state.region_angle_deg, m)
        case "seed":
            s.add_seed(index)
        case "point":
            s.select_brush(camera, [event.screen_pos], state.brush_radius_px, m)
        case _:
            unknown("click tool", tool, CLICK_TOOLS)
    render.draw_selection(state)
    state.last_hover = None  # the selection changed: recompute the preview on the next move


def on_brush(app: AnnotatorApp, state: ClientState, event) -> None:
    s = state.session
    if not _writable(state):
        return
    pos = tuple(event.end_screen_pos)
    if event.phase == "start":
        state.stroke = [tuple(event.start_screen_pos), pos]
        state.stroke_log = []
    else:
        state.stroke.append(pos)
    segment = state.stroke[-2:]
    camera = _camera(state)
    state.stroke_log.append((camera, tuple(segment)))  # what each brush step selected with (tests)
    s.select_brush(camera, segment, state.brush_radius_px, state.mode)
    render.draw_selection(state)
    if event.phase == "end":
        state.stroke = []


def on_lasso(app: AnnotatorApp, state: ClientState, event) -> None:
    s = state.session
    if not _writable(state):
        return
    if event.phase == "start":
        state.stroke = [tuple(event.start_screen_pos)]
        state.lasso_world = [tuple(event.start_position)]
    state.stroke.append(tuple(event.end_screen_pos))
    state.lasso_world.append(tuple(event.end_position))
    scene = state.client.scene
    if len(state.lasso_world) >= 2:
        w = np.asarray(state.lasso_world, dtype=np.float32)
        scene.add_line_segments("/lasso", np.stack([w[:-1], w[1:]], axis=1), render.SELECTED, thickness=2.0,
                                thickness_units="screen")
    if event.phase == "end":
        camera = _camera(state)
        state.last_lasso = (camera, list(state.stroke))  # what the lasso selected with (tests)
        s.select_lasso(camera, state.stroke, state.mode)
        scene.remove_by_name("/lasso")
        state.stroke, state.lasso_world = [], []
        render.draw_selection(state)


def ensure_segments(app: AnnotatorApp, state: ClientState) -> None:
    """Compute the click tool's segments on first use, telling the user which kind (and why)."""
    s = state.session
    if s.segments is not None:
        return
    s.compute_segments("auto")
    n = int(s.segments.max()) + 1
    app.notify(state, "Segments", f"{n} {s.segments_method}" + (f": {s.segments_note}" if s.segments_note else "")
               + "; the pointer highlights what a click takes")
    with state.client.atomic():
        render.draw_part(state, 0, s.obj.point_labels)
        panel.refresh_status(app, state)


def on_hover(app: AnnotatorApp, state: ClientState) -> None:
    """Highlight what a click at the pointer (sent by the page helper) would take. While a plane cut is
    placed its preview stays drawn instead; the region under the pointer is still tracked (``last_hover``),
    for **C** to place the plane again within it."""
    text, state.hover_text, state.hover_queued = state.hover_text, None, False
    s = state.session
    if text is None:
        return
    parts = text.split(",")
    if len(parts) >= 4:
        state.css_size = css_size(text) or state.css_size
    if s is None:
        return

    def nothing_under_pointer() -> None:
        state.last_hover = None
        if state.gizmo is None:
            render.draw_hover(state, None)

    if s.read_only or parts[0] == "out" or len(parts) < 2 or state.click_tool == "point":
        nothing_under_pointer()
        return
    try:
        pos = (float(parts[0]), float(parts[1]))
    except ValueError:
        return  # not from our page helper: ignore
    if not (0.0 <= pos[0] <= 1.0 and 0.0 <= pos[1] <= 1.0):
        return
    camera = _camera(state)
    index = s.pick(camera, pos)
    if index is None:
        nothing_under_pointer()
        return
    if state.last_hover is not None and state.last_hover[1][index] and state.click_tool != "seed":
        return  # still inside the highlighted region: nothing to redraw
    if state.click_tool == "segment":
        ensure_segments(app, state)
    mask = s.click_mask(state.click_tool, index, camera, pos, angle_deg=state.region_angle_deg,
                        radius_px=state.brush_radius_px)
    if state.gizmo is None:
        render.draw_hover(state, mask)
    state.last_hover = (index, mask)


# ------------------------------------------------------------------------------------------ tools and modes


def set_mode(app: AnnotatorApp, state: ClientState, mode: Mode) -> None:
    state.mode = check_choice("mode", mode, ("add", "subtract"))
    app.update_cursor(state)
    render.draw_selection(state)


def set_click_tool(app: AnnotatorApp, state: ClientState, tool: ClickTool) -> None:
    state.click_tool = check_choice("click tool", tool, CLICK_TOOLS)
    state.last_hover = None
    if state.gizmo is None:  # (a plane cut's preview stays)
        render.draw_hover(state, None)
    app.update_cursor(state)
    panel.refresh_status(app, state)


def cycle_click_tool(app: AnnotatorApp, state: ClientState) -> None:
    tool = CLICK_TOOLS[(CLICK_TOOLS.index(state.click_tool) + 1) % len(CLICK_TOOLS)]
    set_click_tool(app, state, tool)
    app.notify(state, "Click tool", f"{tool}")


def set_part(app: AnnotatorApp, state: ClientState, k: int) -> None:
    s = state.session
    if s is None:
        return
    if not 1 <= k <= len(s.obj.parts):
        raise ConfigError(f"part {k}: this object has {len(s.obj.parts)} parts")
    s.active_part = k
    panel.refresh_status(app, state)


def commit(app: AnnotatorApp, state: ClientState, part: int | None = None) -> None:
    """Label the selection with ``part`` (default: the active part); Shift+k commits to part k.

    Shift+k with nothing selected takes what the pointer highlights (the region a click would take), so
    naming a proposed region is one key press with the pointer over it; not while a plane cut is placed
    (its preview is drawn then, not the highlight).
    """
    s = state.session
    if part is not None:
        set_part(app, state, part)
        if not s.selection.any() and state.last_hover is not None and state.gizmo is None:
            s.set_selection(state.last_hover[1], "replace")
    before, parts_before = s.obj.point_labels.copy(), list(s.obj.parts)
    n = s.commit()
    _redraw(app, state, before, parts_before)
    app.notify(state, "Committed", f"{n:,} points → {s.obj.parts[s.active_part - 1]}")
    app.refresh_object_lists()


def label_rest(app: AnnotatorApp, state: ClientState) -> None:
    s = state.session
    before, parts_before = s.obj.point_labels.copy(), list(s.obj.parts)
    n = s.label_rest()
    _redraw(app, state, before, parts_before)
    app.notify(state, "Label rest", f"{n:,} unlabelled points → {s.obj.parts[s.active_part - 1]}")
    app.refresh_object_lists()


def edit(app: AnnotatorApp, state: ClientState, action: EditAction) -> None:
    s = state.session
    if s is None:
        return
    before, parts_before = s.obj.point_labels.copy(), list(s.obj.parts)
    match action:
        case "Undo":
            edit_ = s.undo()
            if edit_ is not None:
                app.notify(state, "Undone", edit_.label(parts_before))
        case "Redo":
            edit_ = s.redo()
            if edit_ is not None:
                app.notify(state, "Redone", edit_.label(s.obj.parts))
        case "Erase":
            s.erase()
        case "Clear":
            s.clear_selection()
            s.seeds.clear()
        case "Save":
            s.save("save")
            app.notify(state, "Saved", f"object {s.obj.obj_id:03d} → {app.ws.parts(s.obj.obj_id)}")
        case _:
            unknown("edit action", action, EDIT_ACTIONS)
    _redraw(app, state, before, parts_before)
    if action != "Clear":
        app.refresh_object_lists()


def part_edit(app: AnnotatorApp, state: ClientState, action: PartAction) -> None:
    s = state.session
    name = state.ui.part_name.value
    match action:
        case "Add":
            s.active_part = s.add_part(name)
        case "Rename":
            s.rename_part(s.active_part, name)
        case "Remove":
            s.remove_part(s.active_part)
        case _:
            unknown("part action", action, PART_ACTIONS)
    app.rebuild_part_commands(state)
    with state.client.atomic():
        app.draw_object(state)
        panel.refresh_status(app, state)


def show(app: AnnotatorApp, state: ClientState, action: ShowAction) -> None:
    s = state.session
    match action:
        case "Hide part":
            s.hide(s.active_part, s.active_part not in s.hidden)
        case "Isolate":
            s.isolate(s.active_part)
        case "Show all":
            s.isolate(None)
        case _:
            unknown("show action", action, SHOW_ACTIONS)
    with state.client.atomic():
        for k, handle in state.clouds.items():
            handle.visible = k not in s.hidden
        panel.refresh_status(app, state)


def toggle(app: AnnotatorApp, state: ClientState, flag: str) -> None:
    """Flip a checkbox (its on_update handler applies the change)."""
    box = {"visible_only": state.ui.visible_only, "lock_labelled": state.ui.lock}[flag]
    box.value = not box.value
    set_flag(app, state, flag, box.value)


def set_flag(app: AnnotatorApp, state: ClientState, flag: str, value: bool) -> None:
    if state.session is not None and flag in ("visible_only", "lock_labelled"):
        setattr(state.session, flag, bool(value))


# ------------------------------------------------------------------------------------------ assists


def segments(app: AnnotatorApp, state: ClientState, method: SegmentMethod) -> None:
    s = state.session
    match method:
        case "proposals":
            n = s.propose()
            text = (f"{n} regions proposed for {len(s.obj.parts)} parts: point at a region and press Shift+k to name "
                    "it part k (name two regions alike to merge them); F labels the rest as the active part")
        case "components" | "supervoxels":
            s.compute_segments(method)
            n = int(s.segments.max()) + 1
            text = f"{n} {s.segments_method}" + (f" — {s.segments_note}" if s.segments_note else "")
        case _:
            unknown("segments", method, SEGMENT_METHODS)
    set_click_tool(app, state, "segment")
    with state.client.atomic():
        render.draw_part(state, 0, s.obj.point_labels)
        panel.refresh_status(app, state)
    app.notify(state, "Segments", text)


def assist(app: AnnotatorApp, state: ClientState, name: Assist) -> None:
    s = state.session
    before, parts_before = s.obj.point_labels.copy(), list(s.obj.parts)
    match name:
        case "Propagate seeds":
            n = s.propagate()
        case "Smooth":
            n = s.smooth()
        case "Fill unlabelled":
            n = s.fill_unlabelled()
        case "Import ground truth":
            n = s.import_ground_truth()
        case _:
            unknown("assist", name, ASSISTS)
    _redraw(app, state, before, parts_before)
    app.notify(state, name, f"{n:,} points changed (Ctrl+Z undoes)")
    app.refresh_object_lists()


def plane_scope(state: ClientState) -> np.ndarray | None:
    """(N,) bool the plane cut placed now is limited to (None: the whole object): the selection if any;
    else the region the pointer highlights (segment or region tool: what a click there would take), so
    "pointer on a region + C" is one action, like naming a region with Shift+k; else nothing."""
    s = state.session
    if s.selection.any():
        return s.selection.copy()
    if state.last_hover is not None and state.click_tool in ("segment", "region"):
        return state.last_hover[1].copy()
    return None


def plane(app: AnnotatorApp, state: ClientState, action: PlaneAction) -> None:
    """Plane cut. The gizmo sits *beside* the object (moved within the plane towards the camera, which does
    not change the cut), and the side "Select side" takes is previewed as a cyan tint on the points, inside
    a magenta outline of the cut's scope (:func:`plane_scope`) when it has one."""
    s = state.session
    scene = state.client.scene
    if action != "Done" and state.gizmo is None:
        action = "Place"
    match action:
        case "Place":
            scope = plane_scope(state)  # before anything redraws the hover preview
            pts = s.obj.points
            lo, hi = pts.min(axis=0), pts.max(axis=0)
            centre, size = (lo + hi) / 2, float(np.linalg.norm(hi - lo))
            cam = np.asarray(state.client.camera.position, dtype=np.float64)
            towards = cam - centre
            towards[2] = 0.0  # the default plane is horizontal (normal +z): slide it in xy only
            towards = towards / (np.linalg.norm(towards) or 1.0)
            position = centre + towards * size * 0.6
            state.gizmo = scene.add_transform_controls("/plane", scale=size * 0.35, position=tuple(position),
                                                       disable_sliders=True)
            half = size * 0.75
            quad = np.array([[-half, -half, 0], [half, -half, 0], [half, half, 0], [-half, half, 0]], np.float32)
            quad[:, :2] -= (towards * size * 0.6)[:2]  # the quad stays centred on the object
            scene.add_mesh_simple("/plane/quad", quad, np.array([[0, 1, 2], [0, 2, 3]], np.int32),
                                  color=(80, 160, 255), opacity=0.25, side="double")
            state.gizmo.on_update(app.bind(state, lambda st, e: plane_preview(app, st) if e.phase == "end" else None))
            state.plane_sign = 1.0
            state.plane_scope = scope  # the cut stays within this
            plane_preview(app, state)
            where = ("the whole object" if scope is None else
                     f"{int(scope.sum()):,} {'selected' if s.selection.any() else 'highlighted'} points (magenta outline)")
            app.notify(state, "Plane cut", f"cuts {where}; drag the gizmo, Flip, then Select side")
        case "Done":
            scene.remove_by_name("/plane")
            state.gizmo = None
            state.last_hover = None  # tracked but not drawn during the cut: draw it on the next move
            render.draw_hover(state, None)
        case "Flip":
            state.plane_sign = -state.plane_sign
            plane_preview(app, state)
        case "Select side":
            origin, normal = plane_pose(state)
            s.plane_select(origin, normal, state.plane_scope, "replace" if state.mode == "add" else "subtract")
            render.draw_selection(state)
        case _:
            unknown("plane action", action, PLANE_ACTIONS)


def plane_pose(state: ClientState) -> tuple[np.ndarray, np.ndarray]:
    rotation = sel.quat_to_matrix(np.asarray(state.gizmo.wxyz))
    return np.asarray(state.gizmo.position, dtype=np.float64), rotation[:, 2] * state.plane_sign


def plane_side_mask(state: ClientState) -> np.ndarray:
    """(N,) bool: the points "Select side" would take now."""
    from rgtools.annotator import assists

    s = state.session
    origin, normal = plane_pose(state)
    side = assists.plane_side(s.obj.points, origin, normal) & s.selectable()
    return side if state.plane_scope is None else side & state.plane_scope


def plane_preview(app: AnnotatorApp, state: ClientState) -> None:
    if state.gizmo is not None:
        render.draw_plane_preview(state, plane_side_mask(state), state.plane_scope)


# ------------------------------------------------------------------------------------------ review and navigation


def submit(app: AnnotatorApp, state: ClientState) -> None:
    s = state.session
    unlabelled = s.submit()
    if unlabelled == 0:
        after_status(app, state, "Submitted")
        return
    gui = state.client.gui
    modal = gui.add_modal("Submit with unlabelled points?")
    with modal:
        gui.add_markdown(f"{unlabelled:,} of {s.num_points:,} points have no part.")

        def submit_anyway(st: ClientState, event) -> None:
            modal.close()
            st.session.submit(force=True)
            after_status(app, st, "Submitted")

        gui.add_button("Submit anyway", color="orange").on_click(app.bind(state, submit_anyway))
        gui.add_button("Keep labelling").on_click(lambda event: modal.close())


def review(app: AnnotatorApp, state: ClientState, decision: Decision) -> None:
    s = state.session
    s.review(check_choice("decision", decision, ("approved", "rejected")), comment=state.ui.comment.value or None,
             reviewer=app.cfg.user)
    after_status(app, state, decision.capitalize())


def after_status(app: AnnotatorApp, state: ClientState, title: str) -> None:
    panel.refresh_status(app, state)
    app.refresh_object_lists()
    app.notify(state, title, f"object {state.session.obj.obj_id:03d}: {state.session.obj.status}")


def step_object(app: AnnotatorApp, state: ClientState, step: int) -> None:
    """N / Shift+N: the next / previous object that needs work (reviewers: that is submitted)."""
    current = state.session.obj.obj_id if state.session is not None else None
    wanted = nav.NEEDS_REVIEW if app.cfg.reviewer else nav.NEEDS_WORK
    status_of = {i: app.status_of(i)[0] for i in app.obj_ids}
    target = nav.step_object(app.obj_ids, status_of, current, step, wanted)
    if target is None:
        what = "submitted" if app.cfg.reviewer else "needing work"
        app.notify(state, "Nothing left", f"no other object {what}; {nav.overview(status_of)}")
        return
    app.open_object(state, target)


def set_filter(app: AnnotatorApp, state: ClientState, flt: nav.Filter) -> None:
    state.filter = check_choice("filter", flt, nav.FILTERS)
    panel.refresh_object_list(app, state)


def view(app: AnnotatorApp, state: ClientState, v: View) -> None:
    render.frame_camera(state, check_choice("view", v, VIEWS))
