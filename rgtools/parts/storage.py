"""Storing part annotations in ``<workspace>/parts/%03d/``: loading, crash-safe commits, the event log."""

import json
import logging
import os
from pathlib import Path
from typing import Any

import numpy as np

from rgtools import __version__, fileio
from rgtools.errors import ConfigError, DataError
from rgtools.parts.schema import (
    EVENTS,
    MANIFEST,
    MANIFEST_SCHEMA,
    SCHEMA_VERSION,
    STATUSES,
    ObjectParts,
    _npy_bytes,
    check_obj_id,
    now_iso,
    sha256_array,
    sync_face_labels,
)
from rgtools.parts.source import new_object_parts
from rgtools.workspace import Workspace

log = logging.getLogger(__name__)


def _dir(ws: Workspace, obj_id: int) -> Path:
    return ws.parts(check_obj_id(obj_id))


def _load_array(path: Path, shape_tail: tuple[int, ...], dtype: type, n: int | None = None) -> np.ndarray:
    try:
        arr = np.load(path, allow_pickle=False)
    except Exception as exc:
        raise DataError(path, f"cannot read the array ({exc})") from exc
    if arr.shape[1:] != shape_tail or (n is not None and len(arr) != n) or arr.dtype != dtype:
        want = f"({n if n is not None else 'N'}{''.join(f', {s}' for s in shape_tail)}) {np.dtype(dtype)}"
        raise DataError(path, f"expected {want}, found {arr.shape} {arr.dtype}")
    return arr


def read_manifest(path: str | Path) -> dict[str, Any]:
    """Read and validate a ``manifest.json``; anything wrong is a one-line :class:`DataError`."""
    import jsonschema

    path = Path(path)
    try:
        doc = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise DataError(path, f"corrupt manifest ({exc}); fix or delete it, it will not be overwritten") from exc
    try:
        jsonschema.validate(doc, MANIFEST_SCHEMA)
    except jsonschema.ValidationError as exc:
        where = "/".join(str(p) for p in exc.absolute_path) or "top level"
        raise DataError(path, f"manifest does not match schema v{SCHEMA_VERSION} at {where}: {exc.message}; "
                              "it will not be overwritten") from None
    return doc


def load_object_parts(ws: Workspace, obj_id: int) -> ObjectParts | None:
    """The stored annotation of ``obj_id``, or None when it was never annotated.

    Raises :class:`DataError` (one line, naming the file) when the manifest or an array is corrupt or
    inconsistent; nothing is modified.
    """
    folder = _dir(ws, obj_id)
    mpath = folder / MANIFEST
    if not mpath.is_file():
        return None
    doc = read_manifest(mpath)
    if doc["obj_id"] != obj_id:
        raise DataError(mpath, f"obj_id is {doc['obj_id']}, expected {obj_id} (the folder name)")
    points = _load_array(folder / "points.npy", (3,), np.float32)
    n = len(points)
    labels = _load_array(folder / "point_labels.npy", (), np.int16, n)
    if labels.size and (labels.min() < 0 or labels.max() > len(doc["parts"])):
        raise DataError(folder / "point_labels.npy",
                        f"labels must be 0..{len(doc['parts'])}, found {labels.min()}..{labels.max()}")
    if sha256_array(points) != doc["points_sha256"]:
        raise DataError(folder / "points.npy", "sha256 differs from manifest points_sha256 (points changed)")
    faces = face_labels = normals = None
    if (folder / "point_faces.npy").is_file():
        faces = _load_array(folder / "point_faces.npy", (), np.int32, n)
        num_faces = doc["source"].get("num_faces")
        face_labels = _load_array(folder / "face_labels.npy", (), np.int16, num_faces)
    if (folder / "normals.npy").is_file():
        normals = _load_array(folder / "normals.npy", (3,), np.float32, n)
    manifest = {k: v for k, v in doc.items() if k not in ("parts", "status")}
    return ObjectParts(obj_id, list(doc["parts"]), points, faces, labels, face_labels, doc["status"], manifest,
                       normals)


def _write_npy(path: Path, array: np.ndarray) -> None:
    fileio.write_bytes(path, _npy_bytes(array))


def save_object_parts(ws: Workspace, obj: ObjectParts, event: dict[str, Any] | None = None) -> Path:
    """Write ``obj`` under ``ws.parts(obj.obj_id)`` atomically and append ``event`` to the event log.

    Arrays first, ``manifest.json`` last. ``points.npy`` / ``point_faces.npy`` / ``normals.npy`` are
    written only when the folder lacks them or ``obj.manifest`` has no ``points_sha256`` yet (points never
    change after the first save). An existing manifest that is corrupt is not overwritten:
    the save raises :class:`DataError` instead. Returns the folder.
    """
    folder = _dir(ws, obj.obj_id)
    mpath = folder / MANIFEST
    if mpath.is_file():
        read_manifest(mpath)  # refuse to overwrite a corrupt manifest
    if obj.status not in STATUSES:
        raise ConfigError(f"status: expected one of {', '.join(STATUSES)}, found {obj.status!r}")
    labels = np.ascontiguousarray(obj.point_labels, dtype=np.int16)
    if labels.shape != (obj.num_points,):
        raise ConfigError(f"point_labels: expected ({obj.num_points},), found {labels.shape}")
    obj.point_labels = labels
    folder.mkdir(parents=True, exist_ok=True)
    points_sha = obj.manifest.get("points_sha256")
    if points_sha is None or not (folder / "points.npy").is_file():
        # points never change once written (import_ground_truth drops them to resample)
        points = np.ascontiguousarray(obj.points, dtype=np.float32)
        points_sha = sha256_array(points)
        _write_npy(folder / "points.npy", points)
        if obj.point_faces is not None:
            _write_npy(folder / "point_faces.npy", np.ascontiguousarray(obj.point_faces, dtype=np.int32))
        if obj.normals is not None:
            _write_npy(folder / "normals.npy", np.ascontiguousarray(obj.normals, dtype=np.float32))
    _write_npy(folder / "point_labels.npy", labels)
    if obj.face_labels is not None:
        sync_face_labels(obj)
        _write_npy(folder / "face_labels.npy", np.ascontiguousarray(obj.face_labels, dtype=np.int16))
    doc = dict(obj.manifest)
    doc.update(
        schema_version=SCHEMA_VERSION,
        obj_id=obj.obj_id,
        parts=list(obj.parts),
        status=obj.status,
        updated=now_iso(),
        points_sha256=points_sha,
        counts=obj.counts(),
        tool={"name": "rgtools", "version": __version__},
    )
    doc.setdefault("created", doc["updated"])
    doc.setdefault("review", None)
    fileio.write_json(mpath, doc)
    obj.manifest = {k: v for k, v in doc.items() if k not in ("parts", "status")}
    if event is not None:
        append_event(ws, obj.obj_id, event)
    return folder


def append_event(ws: Workspace, obj_id: int, event: dict[str, Any]) -> None:
    """Append one JSON line to ``events.jsonl`` (fsynced); ``time`` is added when missing."""
    folder = _dir(ws, obj_id)
    folder.mkdir(parents=True, exist_ok=True)
    record = {"time": now_iso(), **event}
    line = json.dumps(record, sort_keys=True, ensure_ascii=False, default=_json_default) + "\n"
    with open(folder / EVENTS, "a", encoding="utf-8") as f:
        f.write(line)
        f.flush()
        os.fsync(f.fileno())


def _json_default(value: Any) -> Any:
    if isinstance(value, np.integer):
        return int(value)
    if isinstance(value, np.floating):
        return float(value)
    if isinstance(value, np.ndarray):
        return value.tolist()
    raise TypeError(f"not JSON serialisable: {type(value).__name__}")


def read_events(ws: Workspace, obj_id: int) -> list[dict[str, Any]]:
    """The event log of one object; a torn last line (crash mid-append) is skipped."""
    path = _dir(ws, obj_id) / EVENTS
    if not path.is_file():
        return []
    events = []
    lines = path.read_text(encoding="utf-8").splitlines()
    for i, line in enumerate(lines):
        if not line.strip():
            continue
        try:
            events.append(json.loads(line))
        except json.JSONDecodeError as exc:
            if i == len(lines) - 1:
                log.warning("%s: skipping a torn last line", path)
                break
            raise DataError(path, f"line {i + 1} is not JSON ({exc})") from exc
    return events


def read_status(ws: Workspace, obj_id: int) -> tuple[str, float]:
    """``(status, labelled fraction)`` from the manifest alone (cheap: for object lists); ``("todo", 0)``
    when never annotated. A corrupt manifest raises :class:`DataError`."""
    mpath = _dir(ws, obj_id) / MANIFEST
    if not mpath.is_file():
        return "todo", 0.0
    doc = read_manifest(mpath)
    counts = doc["counts"]
    total = max(int(counts["points"]), 1)
    return doc["status"], 1.0 - int(counts["unlabelled"]) / total


def list_annotated(ws: Workspace) -> list[int]:
    """Object ids that have a ``manifest.json`` in the workspace."""
    if not ws.parts_dir.is_dir():
        return []
    return sorted(int(p.name) for p in ws.parts_dir.iterdir()
                  if p.name.isdigit() and len(p.name) == 3 and (p / MANIFEST).is_file())


def is_usable(obj: ObjectParts | None) -> bool:
    """True when the pipeline may consume these labels: status ``approved`` or ``auto``."""
    return obj is not None and obj.status in ("approved", "auto")


def load_or_new(root: str | Path, ws: Workspace, obj_id: int, **kwargs: Any) -> ObjectParts:
    """The stored annotation, or a fresh unlabelled one (not saved)."""
    return load_object_parts(ws, obj_id) or new_object_parts(root, obj_id, **kwargs)


