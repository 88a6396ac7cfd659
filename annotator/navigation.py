"""Moving between objects: next/previous object needing work, status filters, the overview line, and the
last object each user had open (so a reload or a restart reopens it).

Pure functions over ``{obj_id: status}`` maps, plus :class:`LastObject`, a small JSON file
``<workspace>/annotator_last.json`` (``{"<user>": obj_id}``, written atomically).
"""

from __future__ import annotations

import json
import logging
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Literal, get_args

from rgtools import fileio

log = logging.getLogger(__name__)

#: Object-list filters offered in the GUI.
Filter = Literal["all", "needs work", "submitted", "approved", "rejected"]
FILTERS: tuple[str, ...] = get_args(Filter)
#: Statuses an annotator still has to work on (N / Shift+N visit these).
NEEDS_WORK = ("todo", "in_progress", "rejected")
#: Statuses a reviewer has to look at.
NEEDS_REVIEW = ("submitted",)


def matches(status: str, flt: Filter) -> bool:
    if flt == "all":
        return True
    if flt == "needs work":
        return status in NEEDS_WORK
    return status == flt


def step_object(ids: Sequence[int], status_of: Mapping[int, str], current: int | None, step: int,
                wanted: Sequence[str]) -> int | None:
    """The next (``step`` = +1) or previous (-1) object after ``current`` whose status is in ``wanted``,
    wrapping around; None when no other object qualifies."""
    ids = list(ids)
    if not ids:
        return None
    start = ids.index(current) if current in ids else (-1 if step > 0 else 0)
    n = len(ids)
    for k in range(1, n + 1):
        obj = ids[(start + step * k) % n]
        if obj != current and status_of.get(obj, "todo") in wanted:
            return obj
    return None


def overview(status_of: Mapping[int, str]) -> str:
    """``"3 of 24 approved · 2 submitted · 1 in progress · 18 todo"`` (statuses with no object omitted)."""
    counts: dict[str, int] = {}
    for status in status_of.values():
        counts[status] = counts.get(status, 0) + 1
    total = len(status_of)
    rest = [f"{counts[s]} {s.replace('_', ' ')}" for s in ("submitted", "rejected", "in_progress", "todo", "auto")
            if counts.get(s)]
    return " · ".join([f"{counts.get('approved', 0)} of {total} approved", *rest])


class LastObject:
    """The object each user last opened, in ``<workspace>/annotator_last.json``."""

    def __init__(self, path: Path):
        self.path = Path(path)

    def _read(self) -> dict[str, int]:
        try:
            doc = json.loads(self.path.read_text(encoding="utf-8"))
        except FileNotFoundError:
            return {}
        except (OSError, ValueError, UnicodeDecodeError) as exc:  # a convenience file: never fatal
            log.warning("%s: unreadable (%s); starting at the first object", self.path, exc)
            return {}
        return {str(k): int(v) for k, v in doc.items() if isinstance(v, int)} if isinstance(doc, dict) else {}

    def get(self, user: str) -> int | None:
        return self._read().get(user)

    def set(self, user: str, obj_id: int) -> None:
        doc = self._read()
        if doc.get(user) == obj_id:
            return
        doc[user] = int(obj_id)
        try:
            fileio.write_json(self.path, doc)
        except OSError as exc:
            log.warning("%s: cannot remember the last object (%s)", self.path, exc)
