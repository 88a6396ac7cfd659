"""Storing part annotations in ``<workspace>/parts/%03d/``: loading, crash-safe commits, the event log."""

import io
import json
import logging
import os
from collections.abc import Iterable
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

#: The pending commit of a save (see :func:`save_object_parts`).
JOURNAL = "commit.npz"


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
    path = Path(path)
    try:
        doc = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise DataError(path, f"corrupt manifest ({exc}); fix or delete it, it will not be overwritten") from exc
    _check_manifest(path, doc)
    return doc


def _journal(folder: Path) -> Path:
    return folder / JOURNAL


def _read_journal(path: Path) -> dict[str, Any] | None:
    """The pending commit: ``{"manifest": dict, "point_labels": (N,) int16, "face_labels": (F,) int16 | None,
    "event": dict | None}``; None when there is none, also when the writer finished it and deleted it while
    this reader looked (then its files are in place)."""
    try:
        with np.load(path, allow_pickle=False) as z:
            out = {"point_labels": z["point_labels"], "face_labels": z["face_labels"] if "face_labels" in z else None,
                   "manifest": json.loads(bytes(z["manifest"]).decode("utf-8")),
                   "event": json.loads(bytes(z["event"]).decode("utf-8")) if z["event"].size else None}
    except FileNotFoundError:
        return None
    except Exception as exc:  # zip, npy and JSON errors of a damaged file
        raise DataError(path, f"unreadable pending commit ({type(exc).__name__}: {exc}); "
                              "delete it to go back to the previous save") from exc
    if out["point_labels"].dtype != np.int16 or out["point_labels"].ndim != 1:
        raise DataError(path, f"point_labels: expected (N,) int16, found {out['point_labels'].shape} "
                              f"{out['point_labels'].dtype}")
    _check_manifest(path, out["manifest"])
    return out


def _check_manifest(path: Path, doc: Any) -> None:
    import jsonschema

    try:
        jsonschema.validate(doc, MANIFEST_SCHEMA)
    except jsonschema.ValidationError as exc:
        where = "/".join(str(p) for p in exc.absolute_path) or "top level"
        raise DataError(path, f"manifest does not match schema v{SCHEMA_VERSION} at {where}: {exc.message}; "
                              "it will not be overwritten") from None


def load_object_parts(ws: Workspace, obj_id: int) -> ObjectParts | None:
    """The stored annotation of ``obj_id``, or None when it was never annotated.

    A pending commit (``commit.npz``: a save killed after its commit point) is read as the current state
    without writing anything (:func:`recover` applies it). Raises :class:`DataError` (one line, naming the
    file) when the manifest or an array is corrupt or the labels are out of step with the manifest.
    """
    folder = _dir(ws, obj_id)
    for attempt in range(3):  # a save in another process may land between reading the manifest and the labels
        try:
            return _load(folder, obj_id)
        except _OutOfStep as exc:
            if attempt == 2:
                raise DataError(exc.path, exc.problem) from None
    return None


class _OutOfStep(Exception):
    def __init__(self, path: Path, problem: str):
        super().__init__(problem)
        self.path, self.problem = path, problem


def _load(folder: Path, obj_id: int) -> ObjectParts | None:
    mpath = folder / MANIFEST
    journal = _journal(folder)
    pending = _read_journal(journal)
    if pending is None and not mpath.is_file():
        return None
    doc = pending["manifest"] if pending is not None else read_manifest(mpath)
    if doc["obj_id"] != obj_id:
        raise DataError(mpath, f"obj_id is {doc['obj_id']}, expected {obj_id} (the folder name)")
    points = _load_array(folder / "points.npy", (3,), np.float32)
    n = len(points)
    lpath = journal if pending is not None else folder / "point_labels.npy"
    labels = pending["point_labels"] if pending is not None else _load_array(lpath, (), np.int16, n)
    if len(labels) != n:
        raise DataError(lpath, f"expected ({n},) labels, found {labels.shape}")
    want = doc.get("labels_sha256")
    if want is not None and sha256_array(labels) != want:
        raise _OutOfStep(lpath, "labels differ from the manifest's labels_sha256 (written by another program?)")
    if labels.size and (labels.min() < 0 or labels.max() > len(doc["parts"])):
        raise DataError(lpath, f"labels must be 0..{len(doc['parts'])}, found {labels.min()}..{labels.max()}")
    if sha256_array(points) != doc["points_sha256"]:
        raise DataError(folder / "points.npy", "sha256 differs from manifest points_sha256 (points changed)")
    faces = face_labels = normals = None
    if (folder / "point_faces.npy").is_file():
        faces = _load_array(folder / "point_faces.npy", (), np.int32, n)
        num_faces = doc["source"].get("num_faces")
        if pending is not None and pending["face_labels"] is not None:
            face_labels = pending["face_labels"]
        else:
            face_labels = _load_array(folder / "face_labels.npy", (), np.int16, num_faces)
    if (folder / "normals.npy").is_file():
        normals = _load_array(folder / "normals.npy", (3,), np.float32, n)
    manifest = {k: v for k, v in doc.items() if k not in ("parts", "status")}
    return ObjectParts(obj_id, list(doc["parts"]), points, faces, labels, face_labels, doc["status"], manifest,
                       normals)


def _write_npy(path: Path, array: np.ndarray) -> None:
    fileio.write_bytes(path, _npy_bytes(array))


def _journal_bytes(labels: np.ndarray, face_labels: np.ndarray | None, doc: dict[str, Any],
                   event: dict[str, Any] | None) -> bytes:
    buf = io.BytesIO()
    arrays = {"point_labels": labels,
              "manifest": np.frombuffer(fileio.canonical_json(doc).encode("utf-8"), dtype=np.uint8),
              "event": np.frombuffer(_event_line(event).encode("utf-8") if event else b"", dtype=np.uint8)}
    if face_labels is not None:
        arrays["face_labels"] = face_labels
    np.savez(buf, **arrays)
    return buf.getvalue()


def _apply(folder: Path, pending: dict[str, Any]) -> None:
    """Write a pending commit's files (each atomically) and append its event once; then drop the journal."""
    _write_npy(folder / "point_labels.npy", np.ascontiguousarray(pending["point_labels"], dtype=np.int16))
    if pending["face_labels"] is not None:
        _write_npy(folder / "face_labels.npy", np.ascontiguousarray(pending["face_labels"], dtype=np.int16))
    fileio.write_json(folder / MANIFEST, pending["manifest"])
    event = pending["event"]
    if event is not None and _last_event_seq(folder / EVENTS) != event.get("seq"):
        _append_line(folder / EVENTS, _event_line(event))
    _journal(folder).unlink(missing_ok=True)


def recover(ws: Workspace, obj_id: int) -> bool:
    """Finish a commit that was killed after its commit point (call while holding the object's edit lock).

    Returns True when a pending commit was applied.
    """
    folder = _dir(ws, obj_id)
    journal = _journal(folder)
    pending = _read_journal(journal)
    if pending is None:
        return False
    _apply(folder, pending)
    log.info("object %03d: finished an interrupted commit", obj_id)
    return True


def clean_temp_files(ws: Workspace, obj_ids: Iterable[int] | None = None) -> int:
    """Delete the temporary files of killed writes (:func:`rgtools.fileio.clean_orphan_temps`) in the given
    object folders (default: all); returns how many were removed.

    Call only for folders no live process is writing (the annotator checks the edit locks first).
    """
    if not ws.parts_dir.is_dir():
        return 0
    folders = ([ws.parts(check_obj_id(i)) for i in obj_ids] if obj_ids is not None
               else [p for p in ws.parts_dir.iterdir() if p.is_dir() and p.name.isdigit()])
    return sum(fileio.clean_orphan_temps(folder, recursive=False) for folder in folders if folder.is_dir())


def save_object_parts(ws: Workspace, obj: ObjectParts, event: dict[str, Any] | None = None) -> Path:
    """Commit ``obj`` under ``ws.parts(obj.obj_id)`` and append ``event`` to the event log, as one atomic step.

    The commit point is one file: ``commit.npz`` (new point labels, face labels, manifest and event) is
    written atomically, then its files are written (each atomically) and it is deleted. A kill before the
    commit point leaves the previous state; after it, readers see the new state (they read the journal)
    and :func:`recover` (or the next save) finishes it. ``points.npy`` / ``point_faces.npy`` /
    ``normals.npy`` never change once written and are written before the first manifest. The manifest
    records ``labels_sha256`` and a commit counter ``seq`` (also in the event), so labels out of step with
    their manifest are detected on load. An existing manifest that is corrupt is not overwritten: the save
    raises :class:`DataError` instead. Returns the folder.
    """
    folder = _dir(ws, obj.obj_id)
    mpath = folder / MANIFEST
    if _journal(folder).is_file():
        recover(ws, obj.obj_id)  # an earlier killed commit: finish it first (its event must not be lost)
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
    face_labels = None
    if obj.face_labels is not None:
        sync_face_labels(obj)
        face_labels = np.ascontiguousarray(obj.face_labels, dtype=np.int16)
    doc = dict(obj.manifest)
    seq = int(doc.get("seq", 0)) + 1
    doc.update(
        schema_version=SCHEMA_VERSION,
        obj_id=obj.obj_id,
        parts=list(obj.parts),
        status=obj.status,
        updated=now_iso(),
        points_sha256=points_sha,
        labels_sha256=sha256_array(labels),
        seq=seq,
        counts=obj.counts(),
        tool={"name": "rgtools", "version": __version__},
    )
    doc.setdefault("created", doc["updated"])
    doc.setdefault("review", None)
    record = None if event is None else {"time": now_iso(), **event, "seq": seq}
    fileio.write_bytes(_journal(folder), _journal_bytes(labels, face_labels, doc, record))  # the commit point
    _apply(folder, {"point_labels": labels, "face_labels": face_labels, "manifest": doc,
                    "event": None if record is None else json.loads(_event_line(record))})
    obj.manifest = {k: v for k, v in doc.items() if k not in ("parts", "status")}
    return folder


def _event_line(record: dict[str, Any]) -> str:
    return json.dumps(record, sort_keys=True, ensure_ascii=False, default=_json_default) + "\n"


def _append_line(path: Path, line: str) -> None:
    with open(path, "a", encoding="utf-8") as f:
        f.write(line)
        f.flush()
        os.fsync(f.fileno())


def _last_event_seq(path: Path) -> int | None:
    """``seq`` of the last complete line of the event log (read from its tail only)."""
    if not path.is_file():
        return None
    with open(path, "rb") as f:
        f.seek(0, os.SEEK_END)
        size = f.tell()
        f.seek(max(0, size - 65536))
        tail = f.read().decode("utf-8", errors="replace").splitlines()
    for line in reversed(tail):
        try:
            return json.loads(line).get("seq")
        except (json.JSONDecodeError, AttributeError):
            continue  # a torn last line
    return None


def append_event(ws: Workspace, obj_id: int, event: dict[str, Any]) -> None:
    """Append one JSON line to ``events.jsonl`` (fsynced); ``time`` is added when missing."""
    folder = _dir(ws, obj_id)
    folder.mkdir(parents=True, exist_ok=True)
    _append_line(folder / EVENTS, _event_line({"time": now_iso(), **event}))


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
    folder = _dir(ws, obj_id)
    mpath = folder / MANIFEST
    pending = _read_journal(_journal(folder))
    if pending is not None:
        doc = pending["manifest"]
    elif not mpath.is_file():
        return "todo", 0.0
    else:
        doc = read_manifest(mpath)
    counts = doc["counts"]
    total = max(int(counts["points"]), 1)
    return doc["status"], 1.0 - int(counts["unlabelled"]) / total


def list_annotated(ws: Workspace) -> list[int]:
    """Object ids that have a ``manifest.json`` in the workspace."""
    if not ws.parts_dir.is_dir():
        return []
    return sorted(int(p.name) for p in ws.parts_dir.iterdir()
                  if p.name.isdigit() and len(p.name) == 3 and ((p / MANIFEST).is_file() or (p / JOURNAL).is_file()))


def is_usable(obj: ObjectParts | None) -> bool:
    """True when the pipeline may consume these labels: status ``approved`` or ``auto``."""
    return obj is not None and obj.status in ("approved", "auto")


def load_or_new(root: str | Path, ws: Workspace, obj_id: int, **kwargs: Any) -> ObjectParts:
    """The stored annotation, or a fresh unlabelled one (not saved)."""
    return load_object_parts(ws, obj_id) or new_object_parts(root, obj_id, **kwargs)


