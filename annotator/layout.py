"""The GUI of one browser tab: panel layout with typed handles (:class:`Handles`), hotkeys / command
palette (:func:`commands`, one table that also feeds the ``?`` overlay), and the page helpers.

Reviewer mode and read-only objects hide the editing folders (``Handles.edit_folders``); only viewing,
navigation and the review box stay.
"""

from __future__ import annotations

import functools
from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from rgtools.annotator import client_js
from rgtools.annotator import handlers as H
from rgtools.annotator import navigation as nav
from rgtools.annotator.state import (
    ASSISTS,
    CLICK_TOOLS,
    EDIT_ACTIONS,
    PART_ACTIONS,
    PLANE_ACTIONS,
    SHOW_ACTIONS,
    VIEWS,
    ClientState,
    Handles,
)

if TYPE_CHECKING:
    from rgtools.annotator.state import App as AnnotatorApp


@dataclass(frozen=True)
class Command:
    """One palette entry: label, hotkey (viser key names), modifier, what it does, when it exists."""

    label: str
    hotkey: str | None
    modifier: str | None
    run: Callable[[AnnotatorApp, ClientState], None]
    editor: bool = True  # only for annotators (not in reviewer mode)
    reviewer: bool = False  # only in reviewer mode

    @property
    def keys(self) -> str:
        if self.hotkey is None:
            return "Ctrl+K menu"
        mod = {"cmd/ctrl": "Ctrl+", "cmd/ctrl+shift": "Ctrl+Shift+", "shift": "Shift+", "alt": "Alt+"}.get(
            self.modifier or "", "")
        return mod + {"enter": "Enter", "escape": "Esc"}.get(self.hotkey, self.hotkey)


def commands() -> list[Command]:
    """Every action with a hotkey or a palette entry (part keys are added per object: :func:`part_commands`)."""
    e = H.edit
    both = {"editor": False}
    return [
        Command("Commit selection to the active part", "enter", None, H.commit),
        Command("Clear selection and seeds", "escape", None, lambda a, s: e(a, s, "Clear")),
        Command("Erase selection (unlabel)", "X", None, lambda a, s: e(a, s, "Erase")),
        Command("Label the rest (all unlabelled) as the active part", "F", None, H.label_rest),
        Command("Undo", "Z", "cmd/ctrl", lambda a, s: e(a, s, "Undo")),
        Command("Redo", "Z", "cmd/ctrl+shift", lambda a, s: e(a, s, "Redo")),
        Command("Save", "S", "cmd/ctrl", lambda a, s: e(a, s, "Save")),
        Command("Toggle add / subtract mode", "M", None,
                lambda a, s: H.set_mode(a, s, "subtract" if s.mode == "add" else "add")),
        Command("Next click tool (segment, region, seed, point)", "T", None, H.cycle_click_tool),
        Command("Toggle visible-only selection", "V", None, lambda a, s: H.toggle(a, s, "visible_only")),
        Command("Toggle lock of labelled points", "L", None, lambda a, s: H.toggle(a, s, "lock_labelled")),
        Command("Propose parts from geometry", "P", None, lambda a, s: H.segments(a, s, "proposals")),
        Command("Segments: mesh components", None, None, lambda a, s: H.segments(a, s, "components")),
        Command("Segments: supervoxels", None, None, lambda a, s: H.segments(a, s, "supervoxels")),
        *[Command(f"Assist: {name}", None, None, functools.partial(lambda a, s, n: H.assist(a, s, n), n=name))
          for name in ASSISTS],
        Command("Plane cut: Place (within the selection, else the region under the pointer)", "C", None,
                lambda a, s: H.plane(a, s, "Place")),
        *[Command(f"Plane cut: {name}", None, None, functools.partial(lambda a, s, n: H.plane(a, s, n), n=name))
          for name in PLANE_ACTIONS if name != "Place"],
        Command("Submit for review", "enter", "cmd/ctrl", H.submit),
        Command("Hide / show the active part", "H", None, lambda a, s: H.show(a, s, "Hide part"), **both),
        Command("Isolate the active part", "I", None, lambda a, s: H.show(a, s, "Isolate"), **both),
        Command("Show all parts", "U", None, lambda a, s: H.show(a, s, "Show all"), **both),
        Command("Next object needing work (reviewer: submitted)", "N", None, lambda a, s: H.step_object(a, s, 1), **both),
        Command("Previous object needing work (reviewer: submitted)", "N", "shift",
                lambda a, s: H.step_object(a, s, -1), **both),
        *[Command(f"View: {v}", None, None, functools.partial(lambda a, s, v: H.view(a, s, v), v=v), **both)
          for v in VIEWS],
        Command("Approve", "A", None, lambda a, s: H.review(a, s, "approved"), editor=False, reviewer=True),
        Command("Reject (needs a comment)", "R", None, lambda a, s: H.review(a, s, "rejected"), editor=False,
                reviewer=True),
    ]


def help_rows(reviewer: bool, num_parts: int) -> list[tuple[str, str]]:
    """``(keys, action)`` rows of the ``?`` overlay: gestures, part keys and every command."""
    rows = [("drag", "orbit the camera"), ("?", "this help")]
    if not reviewer:
        rows += [("Shift+drag", "rectangle select (Ctrl+Shift+drag subtracts)"),
                 ("Alt+drag on the object", "brush (a circle shows its size)"), ("Ctrl+Alt+drag", "lasso"),
                 ("click", "click tool: segment / region / seed / point (the pointer highlights what it takes)"),
                 ("Ctrl+click", "subtract what the click tool takes"),
                 (f"1–{max(num_parts, 1)}", "active part"), (f"Shift+1–{max(num_parts, 1)}", "commit the selection to part k (nothing selected: the highlighted region)")]
    for c in commands():
        if (reviewer and c.editor) or (not reviewer and c.reviewer):
            continue
        rows.append((c.keys, c.label))
    rows.append(("Ctrl+K", "command palette (every action)"))
    return rows


def part_commands(app: AnnotatorApp, state: ClientState) -> list:
    """Hotkeys 1–k (active part) and Shift+1–k (commit to part k) for the open object's k parts only."""
    gui = state.client.gui
    out = []
    s = state.session
    if s is None or app.cfg.reviewer:
        return out
    for k, name in enumerate(s.obj.parts[:9], start=1):
        c = gui.add_command(f"Part {k}: {name}", hotkey=str(k))
        c.on_trigger(app.bind(state, functools.partial(lambda st, e, k: H.set_part(app, st, k), k=k)))
        out.append(c)
        c = gui.add_command(f"Commit selection to part {k}: {name}", hotkey=str(k), modifier="shift")
        c.on_trigger(app.bind(state, functools.partial(lambda st, e, k: H.commit(app, st, k), k=k)))
        out.append(c)
    return out


def _on(app: AnnotatorApp, state: ClientState, func: Callable[..., None], *args: Any):
    return app.bind(state, lambda st, e: func(app, st, *args))


def build(app: AnnotatorApp, state: ClientState) -> Handles:
    """Add the panel, the commands and the page helpers for one browser; returns the handles."""
    gui = state.client.gui
    reviewer = app.cfg.reviewer
    who = f"reviewer {app.cfg.user}" if reviewer else f"annotator {app.cfg.user}"
    gui.add_html(client_js.script_html())
    help_html = gui.add_html(client_js.help_html(help_rows(reviewer, 9)))
    cursor = gui.add_html(client_js.config_html(state.brush_radius_px, state.mode, state.click_tool, not reviewer))
    edit_folders = []
    with gui.add_folder("Object", expand_by_default=True):
        gui.add_markdown(f"*{who}* · press **?** for shortcuts")
        filter_ = gui.add_dropdown("Show", list(nav.FILTERS), initial_value="all")
        filter_.on_update(app.bind(state, lambda st, e: H.set_filter(app, st, filter_.value)))
        obj = gui.add_dropdown("Object", ["(loading)"], initial_value="(loading)")
        obj.on_update(app.bind(state, lambda st, e: app.open_from_dropdown(st)))
        gui.add_button_group("Go", ["◀ Prev", "Next ▶"]).on_click(
            app.bind(state, lambda st, e: H.step_object(app, st, -1 if e.target.value == "◀ Prev" else 1)))
        overview = gui.add_markdown("")
        status = gui.add_markdown("")
        progress = gui.add_progress_bar(0.0, color="green")
    with gui.add_folder("Review", expand_by_default=reviewer):
        comment = gui.add_text("Comment", "", multiline=True)
        if reviewer:
            gui.add_button("Approve (A)", color="green").on_click(_on(app, state, H.review, "approved"))
            gui.add_button("Reject (R)", color="red").on_click(_on(app, state, H.review, "rejected"))
        else:
            gui.add_button("Submit for review (Ctrl+Enter)").on_click(_on(app, state, H.submit))
    with gui.add_folder("Parts", expand_by_default=True):
        parts_folder = gui.add_folder("Active part (1–9 · Shift+k commits)", expand_by_default=True)
        with gui.add_folder("Edit parts", expand_by_default=False) as f:
            edit_folders.append(f)
            part_name = gui.add_text("Part name", "")
            gui.add_button_group("Part", list(PART_ACTIONS), disabled=reviewer).on_click(
                app.bind(state, lambda st, e: H.part_edit(app, st, H.check_choice("part action", e.target.value,
                                                                                   PART_ACTIONS))))
        gui.add_button_group("Show", list(SHOW_ACTIONS)).on_click(
            app.bind(state, lambda st, e: H.show(app, st, H.check_choice("show", e.target.value, SHOW_ACTIONS))))
    with gui.add_folder("Select", expand_by_default=True) as f:
        edit_folders.append(f)
        mode = gui.add_button_group("Mode (M)", ["add", "subtract"], disabled=reviewer)
        mode.on_click(app.bind(state, lambda st, e: H.set_mode(app, st, H.check_choice("mode", e.target.value,
                                                                                       ("add", "subtract")))))
        click_tool = gui.add_button_group("Click tool (T)", list(CLICK_TOOLS), disabled=reviewer)
        click_tool.on_click(app.bind(state, lambda st, e: H.set_click_tool(
            app, st, H.check_choice("click tool", e.target.value, CLICK_TOOLS))))
        visible_only = gui.add_checkbox("Visible only (V)", True, disabled=reviewer)
        visible_only.on_update(app.bind(state, lambda st, e: H.set_flag(app, st, "visible_only", e.target.value)))
        lock = gui.add_checkbox("Lock labelled (L)", False, disabled=reviewer)
        lock.on_update(app.bind(state, lambda st, e: H.set_flag(app, st, "lock_labelled", e.target.value)))
        brush = gui.add_slider("Brush radius px", 2, 100, 1, state.brush_radius_px, disabled=reviewer)

        def set_brush(st: ClientState, e) -> None:
            st.brush_radius_px = float(e.target.value)
            app.update_cursor(st)

        brush.on_update(app.bind(state, set_brush))
        selected = gui.add_markdown("")
        gui.add_button("Commit to part (Enter)", color="blue", disabled=reviewer).on_click(_on(app, state, H.commit))
        gui.add_button_group("Edit", list(EDIT_ACTIONS), disabled=reviewer).on_click(
            app.bind(state, lambda st, e: H.edit(app, st, H.check_choice("edit", e.target.value, EDIT_ACTIONS))))
        history = gui.add_markdown("")
    with gui.add_folder("Assists", expand_by_default=True) as f:
        edit_folders.append(f)
        gui.add_button("Propose parts (P)", color="violet", disabled=reviewer).on_click(
            _on(app, state, H.segments, "proposals"))
        gui.add_button_group("Segments", ["components", "supervoxels"], disabled=reviewer).on_click(
            app.bind(state, lambda st, e: H.segments(app, st, H.check_choice("segments", e.target.value,
                                                                              ("components", "supervoxels")))))
        angle = gui.add_slider("Region angle °", 1, 60, 1, state.region_angle_deg, disabled=reviewer)
        angle.on_update(app.bind(state, lambda st, e: setattr(st, "region_angle_deg", float(e.target.value))))
        gui.add_button_group("Label", list(ASSISTS), disabled=reviewer).on_click(
            app.bind(state, lambda st, e: H.assist(app, st, H.check_choice("assist", e.target.value, ASSISTS))))
        with gui.add_folder("Plane cut (C places)", expand_by_default=False):
            gui.add_button_group("Plane", list(PLANE_ACTIONS), disabled=reviewer).on_click(
                app.bind(state, lambda st, e: H.plane(app, st, H.check_choice("plane", e.target.value, PLANE_ACTIONS))))
    with gui.add_folder("View", expand_by_default=False):
        point_size = gui.add_slider("Point size ×", 0.2, 4.0, 0.1, 1.0)
        point_size.on_update(app.bind(state, lambda st, e: app.draw_object(st)))
        gui.add_button_group("Camera", list(VIEWS)).on_click(
            app.bind(state, lambda st, e: H.view(app, st, H.check_choice("view", e.target.value, VIEWS))))
    hover = gui.add_text(client_js.HOVER_LABEL, "")
    hover.on_update(lambda e: app.hover(state, hover.value))
    for c in commands():
        if (reviewer and c.editor) or (not reviewer and c.reviewer):
            continue
        handle = gui.add_command(c.label, hotkey=c.hotkey, modifier=c.modifier)
        handle.on_trigger(app.bind(state, functools.partial(lambda st, e, run: run(app, st), run=c.run)))
    return Handles(object=obj, filter=filter_, overview=overview, status=status, progress=progress, comment=comment,
                   parts_folder=parts_folder, part_name=part_name, mode=mode, click_tool=click_tool,
                   visible_only=visible_only, lock=lock, brush=brush, selected=selected, angle=angle, history=history,
                   point_size=point_size, cursor=cursor, hover=hover, help=help_html, edit_folders=edit_folders)
