"""Id ranges on the command line: ``"0-3,7"``, split names (``"test_seen"``), or nothing (all).

The one parser behind every ``--scenes``, ``--test-scenes`` and ``--objects`` option, so every command accepts
the same forms. Scene specs also take the GraspNet-1Billion split names of
:data:`rgtools.graspnet.layout.SPLITS`, alone or mixed with ranges (``"train,test_seen"``).
"""

from __future__ import annotations

import re

from rgtools.errors import ConfigError

_RANGE = re.compile(r"(\d+)(?:\s*-\s*(\d+))?")


def parse_ids(spec: str, option: str = "--ids", names: dict[str, range] | None = None) -> list[int]:
    """Parse ``"0-3,7"`` (ranges inclusive) into sorted unique ids.

    ``names`` maps words to id ranges (the split table for scenes). A malformed or empty spec raises
    :class:`ConfigError` naming ``option``.
    """
    names = names or {}
    ids: set[int] = set()
    for part in (p.strip() for p in str(spec).split(",")):
        if not part:
            continue
        if part in names:
            ids.update(names[part])
            continue
        match = _RANGE.fullmatch(part)
        if match is None:
            words = f" or a name ({', '.join(names)})" if names else ""
            raise ConfigError(f"{option}: cannot parse {part!r}; expected ids and ranges like 0-3,7{words}")
        lo = int(match.group(1))
        hi = int(match.group(2)) if match.group(2) is not None else lo
        if hi < lo:
            raise ConfigError(f"{option}: range {part!r} ends before it starts")
        ids.update(range(lo, hi + 1))
    if not ids:
        raise ConfigError(f"{option}: no ids in {spec!r}")
    return sorted(ids)


def parse_scene_ids(spec: str, option: str = "--scenes") -> list[int]:
    """Scene ids from ``"0-99"``, ``"test_seen"`` or ``"train,160-162"``."""
    from rgtools.graspnet.layout import SPLITS

    return parse_ids(spec, option, SPLITS)


def parse_obj_ids(spec: str | None, option: str = "--objects") -> list[int] | None:
    """Object ids from ``"0,3,5-7"``; ``None`` or ``""`` means all objects (returns ``None``)."""
    if spec is None or not str(spec).strip():
        return None
    return parse_ids(spec, option)
