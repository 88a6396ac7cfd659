"""Updating the GUI panel's content: status lines, part buttons, named undo history, the object list."""

from __future__ import annotations

import functools
from typing import TYPE_CHECKING

from rgtools.annotator import navigation as nav
from rgtools.annotator.render import part_color
from rgtools.annotator.state import ClientState

if TYPE_CHECKING:
    from rgtools.annotator.state import App as AnnotatorApp

GLYPHS = {"todo": "○", "in_progress": "◐", "submitted": "●", "approved": "✓", "rejected": "✗", "auto": "⚙"}


def _minutes(seconds: float) -> str:
    seconds = float(seconds)
    return f"{seconds / 60:.1f} min" if seconds >= 60 else f"{seconds:.0f} s"


def refresh_status(app: AnnotatorApp, state: ClientState) -> None:
    """The status markdown, progress bar, part buttons, history and review box of the open object."""
    s, ui = state.session, state.ui
    if s is None or ui is None:
        return
    obj = s.obj
    c = obj.counts()
    if app.cfg.reviewer:
        access = "review (read-only)"
    elif s.read_only:
        access = f"read-only: {state.read_only_reason or 'another editor holds it'}"
    else:
        access = "editing"
    m = obj.manifest
    lines = [f"**{obj.obj_id:03d} {app.names.get(obj.obj_id, '')}** · {GLYPHS[obj.status]} {obj.status} · {access}",
             f"{c['points']:,} points · {c['unlabelled']:,} unlabelled",
             f"annotator **{m.get('annotator') or '?'}** · time spent {_minutes(m.get('time_spent_s', 0.0))}"]
    review = m.get("review") or {}
    if review:
        current = obj.status in ("approved", "rejected")
        label = "review" if current else "previous review"  # after a resubmit the old verdict is history
        lines.append(f"{label}: {review.get('decision', '')} by {review.get('reviewer') or '?'}"
                     + (f": {review['comment']}" if review.get("comment") else ""))
    if s.segments_method is not None:
        n = int(s.segments.max()) + 1
        lines.append(f"segments: {n} {s.segments_method}" + (f" ({s.segments_note})" if s.segments_note else ""))
    ui.status.content = "  \n".join(lines)
    ui.progress.value = 100.0 * obj.labelled_fraction()
    ui.selected.content = f"**{int(s.selection.sum()):,} selected** · {state.mode} mode · {state.click_tool} tool"
    history = s.history()
    shown = history[-8:]
    ui.history.content = ("**Undo history** (Ctrl+Z undoes the last)  \n" + "  \n".join(
        f"{len(history) - len(shown) + i + 1}. {h}" for i, h in enumerate(shown))) if history else "*no edits yet*"
    rebuild_part_buttons(app, state)


def rebuild_part_buttons(app: AnnotatorApp, state: ClientState) -> None:
    for button in state.part_buttons:
        button.remove()
    state.part_buttons = []
    s, ui = state.session, state.ui
    counts = s.obj.counts()["per_part"]
    with ui.parts_folder:
        for k, name in enumerate(s.obj.parts, start=1):
            marker = "▶ " if k == s.active_part else ""
            hidden = " (hidden)" if k in s.hidden else ""
            button = state.client.gui.add_button(f"{marker}{k} {name} · {counts.get(name, 0):,}{hidden}",
                                                 color=part_color(k))
            button.on_click(app.bind(state, functools.partial(app.on_part_button, k=k)))
            state.part_buttons.append(button)
    if not ui.part_name.value or ui.part_name.value in s.obj.parts:
        ui.part_name.value = s.obj.parts[s.active_part - 1] if s.obj.parts else ""


def object_options(app: AnnotatorApp, flt: nav.Filter) -> tuple[list[str], dict[str, int]]:
    """Dropdown labels (id, name, status glyph, labelled %) of the objects passing ``flt``."""
    labels: dict[str, int] = {}
    for obj_id in app.obj_ids:
        status, fraction = app.status_of(obj_id)
        if not nav.matches(status, flt):
            continue
        if status == "corrupt":
            labels[f"{obj_id:03d} {app.names[obj_id]}  ! corrupt"] = obj_id
        else:
            labels[f"{obj_id:03d} {app.names[obj_id]}  {GLYPHS[status]} {status} {int(round(100 * fraction))}%"] = obj_id
    return list(labels), labels


def refresh_object_list(app: AnnotatorApp, state: ClientState) -> None:
    """The object dropdown (filtered) and the overview line of one browser."""
    ui = state.ui
    if ui is None:
        return
    current = state.session.obj.obj_id if state.session is not None else None
    options, mapping = object_options(app, state.filter)
    if current is not None and current not in mapping.values():  # the open object always stays listed
        full, full_map = object_options(app, "all")
        label = next(k for k, v in full_map.items() if v == current)
        options, mapping = [label, *options], {label: current, **mapping}
    if not options:
        options, mapping = ["(no object matches the filter)"], {}
    ui.object_map = mapping
    value = next((k for k, v in mapping.items() if v == current), options[0])
    state.suppress_dropdown = True
    try:
        ui.object.options = options
        ui.object.value = value
    finally:
        state.suppress_dropdown = False
    ui.overview.content = nav.overview({i: app.status_of(i)[0] for i in app.obj_ids})
