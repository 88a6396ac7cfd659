"""One progress-bar helper for every long loop.

Bars are off when ``RGTOOLS_NO_PROGRESS`` is set, when stderr is not a terminal, or after
:func:`set_enabled(False)` (the CLI's ``--quiet``).
"""

from __future__ import annotations

import os
import sys
from collections.abc import Iterable, Iterator
from typing import TypeVar

from tqdm.auto import tqdm

T = TypeVar("T")
_enabled: bool | None = None


def set_enabled(enabled: bool | None) -> None:
    """Force bars on or off; ``None`` restores the automatic choice."""
    global _enabled
    _enabled = enabled


def enabled() -> bool:
    if _enabled is not None:
        return _enabled
    return not os.environ.get("RGTOOLS_NO_PROGRESS") and sys.stderr.isatty()


def track(items: Iterable[T], desc: str, total: int | None = None, unit: str = "it") -> Iterator[T]:
    """Iterate over ``items`` with a progress bar labelled ``desc``."""
    if total is None and hasattr(items, "__len__"):
        total = len(items)  # type: ignore[arg-type]
    yield from tqdm(items, desc=desc, total=total, unit=unit, disable=not enabled(), dynamic_ncols=True)


def bar(total: int, desc: str, unit: str = "it") -> tqdm:
    """A manually updated bar (``with bar(n, "frames") as b: b.update()``)."""
    return tqdm(total=total, desc=desc, unit=unit, disable=not enabled(), dynamic_ncols=True)
