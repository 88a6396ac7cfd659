"""Part-label storage: which named part every annotation point (and mesh face) of an object belongs to.

Shared by the browser annotator (``annotator/``), the batch commands (``rgtools parts``) and the pipeline
(``rgtools.assign`` / ``rgtools.project``, which consume :func:`is_usable` objects). One folder per object
in the workspace, ``Workspace.parts(obj_id)`` = ``<ws>/parts/%03d/``::

    point_labels.npy   (N,) int16     part index per annotation point: 0 = unlabelled, k = parts[k-1]
    points.npy         (N, 3) float32 annotation points, model frame, metres
    point_faces.npy    (N,) int32     source face of each point (meshes only)
    normals.npy        (N, 3) float32 unit normal per point (optional; meshes: the face normal)
    face_labels.npy    (F,) int16     part index per face of ``nontextured.ply`` (meshes only)
    manifest.json      schema-versioned metadata (parts, status, review, hashes, counts); see MANIFEST_SCHEMA
    events.jsonl       append-only log, one JSON object per line ({"time", "user", "op", ...})

Every file is written atomically (temp file + rename, :mod:`rgtools.fileio`); ``manifest.json`` is written
last, so a crash mid-save leaves the previous manifest in place. A manifest that cannot be read or does not
match the schema raises a one-line :class:`~rgtools.errors.DataError` and is never overwritten.
"""

from __future__ import annotations

import datetime as _dt
import hashlib
import io
import json
import logging
import os
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from rgtools import __version__, fileio, graspnet
from rgtools.errors import ConfigError, DataError
from rgtools.ids import parse_ids
from rgtools.progress import track
from rgtools.workspace import Workspace

log = logging.getLogger(__name__)

SCHEMA_VERSION = 1
#: Annotation states. ``auto`` = imported ground truth or an automatic draft that nobody edited.
STATUSES = ("todo", "in_progress", "submitted", "approved", "rejected", "auto")
#: Allowed status changes (``set_status``); editing moves any state to ``in_progress``.
TRANSITIONS: dict[str, tuple[str, ...]] = {
    "todo": ("in_progress", "submitted", "auto"),
    "in_progress": ("submitted", "todo"),
    "submitted": ("approved", "rejected", "in_progress"),
    "approved": ("in_progress",),
    "rejected": ("in_progress", "submitted"),
    "auto": ("in_progress", "submitted", "approved", "rejected"),
}
#: Annotation points sampled from a mesh by default.
DEFAULT_NUM_POINTS = 20_000
MAX_PARTS = 32

MANIFEST = "manifest.json"
EVENTS = "events.jsonl"

MANIFEST_SCHEMA: dict[str, Any] = {
    "type": "object",
    "required": ["schema_version", "obj_id", "parts", "status", "created", "updated", "source",
                 "points_sha256", "counts"],
    "properties": {
        "schema_version": {"const": SCHEMA_VERSION},
        "obj_id": {"type": "integer", "minimum": 0},
        "name": {"type": ["string", "null"]},
        "parts": {"type": "array", "items": {"type": "string", "minLength": 1}, "maxItems": MAX_PARTS},
        "annotator": {"type": ["string", "null"]},
        "created": {"type": "string"},
        "updated": {"type": "string"},
        "status": {"enum": list(STATUSES)},
        "review": {
            "type": ["object", "null"],
            "properties": {"reviewer": {"type": ["string", "null"]}, "comment": {"type": ["string", "null"]},
                           "time": {"type": "string"}, "decision": {"type": "string"}},
        },
        "source": {
            "type": "object",
            "required": ["path", "sha256", "kind"],
            "properties": {"path": {"type": "string"}, "sha256": {"type": ["string", "null"]},
                           "kind": {"enum": ["mesh", "points"]}, "num_faces": {"type": "integer"},
                           "num_vertices": {"type": "integer"}},
        },
        "sampling": {"type": "object"},
        "points_sha256": {"type": "string"},
        "counts": {
            "type": "object",
            "required": ["points", "unlabelled", "per_part"],
            "properties": {"points": {"type": "integer"}, "unlabelled": {"type": "integer"},
                           "faces": {"type": ["integer", "null"]},
                           "per_part": {"type": "object", "additionalProperties": {"type": "integer"}}},
        },
        "time_spent_s": {"type": "number"},
        "tool": {"type": "object"},
    },
}


@dataclass
class ObjectParts:
    """The part annotation of one object (all arrays in the model frame).

    Attributes
    ----------
    obj_id : int
    parts : list[str]
        Part names; label k means ``parts[k - 1]``, 0 unlabelled.
    points : (N, 3) float32
        Annotation points, metres.
    point_faces : (N,) int32 or None
        Source face of each point (meshes), None for point clouds.
    point_labels : (N,) int16
    face_labels : (F,) int16 or None
        Meshes only; aligned with the faces of ``nontextured.ply``.
    status : str
        One of :data:`STATUSES`.
    manifest : dict
        The rest of ``manifest.json`` (kept up to date by :func:`save_object_parts`).
    normals : (N, 3) float32 or None
        Unit normal per point when known.
    """

    obj_id: int
    parts: list[str]
    points: np.ndarray
    point_faces: np.ndarray | None
    point_labels: np.ndarray
    face_labels: np.ndarray | None
    status: str = "todo"
    manifest: dict[str, Any] = field(default_factory=dict)
    normals: np.ndarray | None = None

    @property
    def num_points(self) -> int:
        return int(len(self.points))

    @property
    def is_mesh(self) -> bool:
        return self.point_faces is not None and self.face_labels is not None

    def counts(self) -> dict[str, Any]:
        """Points per part name, unlabelled points and totals (the manifest's ``counts``)."""
        hist = np.bincount(self.point_labels.astype(np.int64), minlength=len(self.parts) + 1)
        return {
            "points": self.num_points,
            "unlabelled": int(hist[0]),
            "faces": None if self.face_labels is None else int(len(self.face_labels)),
            "per_part": {name: int(hist[k + 1]) for k, name in enumerate(self.parts)},
        }

    def labelled_fraction(self) -> float:
        return float(np.count_nonzero(self.point_labels)) / max(self.num_points, 1)


# --------------------------------------------------------------------------------------------------------
# small helpers


def now_iso() -> str:
    """The current UTC time as ISO-8601 with seconds (``2026-12-13T19:20:00Z``)."""
    return _dt.datetime.now(_dt.UTC).strftime("%Y-%m-%dT%H:%M:%SZ")


def sha256_file(path: str | Path) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for chunk in iter(lambda: f.read(1 << 20), b""):
            h.update(chunk)
    return h.hexdigest()


def sha256_array(array: np.ndarray) -> str:
    """sha256 of an array's ``.npy`` bytes (what :func:`save_object_parts` writes)."""
    return hashlib.sha256(_npy_bytes(array)).hexdigest()


def _npy_bytes(array: np.ndarray) -> bytes:
    buf = io.BytesIO()
    np.save(buf, np.ascontiguousarray(array), allow_pickle=False)
    return buf.getvalue()


def check_obj_id(obj_id: Any) -> int:
    """An object id as an int in 0..999 (ids arrive from browsers and command lines: digits only)."""
    if isinstance(obj_id, bool):
        value = None
    elif isinstance(obj_id, int | np.integer):
        value = int(obj_id)
    elif isinstance(obj_id, str) and obj_id.strip().isdigit() and obj_id.strip().isascii():
        value = int(obj_id.strip())
    else:
        value = None
    if value is None or not 0 <= value <= 999:
        raise ConfigError(f"object id: expected an integer 0..999, found {obj_id!r}")
    return value


def check_part_name(name: str) -> str:
    """A part name: 1–64 printable characters, no path separators or control characters."""
    name = str(name).strip()
    if not name or len(name) > 64 or any(c in name for c in "/\\\n\r\t\0") or not name.isprintable():
        raise ConfigError(f"part name: expected 1-64 printable characters without '/', found {name!r}")
    return name


def parse_obj_ids(text: str | None) -> list[int] | None:
    """``"0,3,5-7"`` → ``[0, 3, 5, 6, 7]``; None or ``""`` → None (all objects). See :mod:`rgtools.ids`."""
    ids = parse_ids(text, "--objects") if text is not None and str(text).strip() else None
    return None if ids is None else [check_obj_id(i) for i in ids]


# --------------------------------------------------------------------------------------------------------
# reading the dataset root (only rgtools.graspnet knows its paths)


def model_path(root: str | Path, obj_id: int) -> Path:
    """``<root>/models/%03d/nontextured.ply``."""
    return graspnet.model_mesh_path(root, obj_id)


def list_models(root: str | Path) -> list[int]:
    """Object ids that have a model folder under the root."""
    return sorted(int(i) for i in graspnet.list_models(root))


def read_model(root: str | Path, obj_id: int):
    """The object's ``nontextured.ply``: a ``trimesh.Trimesh`` (faces in file order) or, for a PLY without
    faces, a ``trimesh.PointCloud``."""
    import trimesh

    try:
        return graspnet.read_model_mesh(root, obj_id)
    except DataError:
        path = model_path(root, obj_id)
        if not path.is_file():
            raise
        try:
            cloud = trimesh.load(path, file_type="ply", process=False)
        except Exception:  # trimesh raises many types; the mesh reader's error says it better
            cloud = None
        if isinstance(cloud, trimesh.PointCloud) and len(cloud.vertices) > 0:
            return cloud
        raise


def read_part_ground_truth(root: str | Path, obj_id: int) -> tuple[np.ndarray, list[str]] | None:
    """``(face_labels (F,) int16, part names)`` from ``<root>/parts_gt/%03d.npz``, or None when absent."""
    return graspnet.read_part_ground_truth(root, obj_id)


def catalog_parts(root: str | Path, obj_id: int) -> tuple[str | None, list[str]]:
    """``(object name, part names)`` from the root's catalog; ``(None, [])`` if the object is not listed."""
    from rgtools.catalog import catalog_for_root

    try:
        cat = catalog_for_root(root)
    except DataError as exc:
        log.warning("no catalog for %s (%s); parts start empty", root, exc)
        return None, []
    if obj_id not in cat:
        return None, []
    entry = cat[obj_id]
    return entry.name, list(entry.parts)


# --------------------------------------------------------------------------------------------------------
# building annotations


def sample_mesh_points(mesh, num_points: int, seed: int = 0) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Area-uniform surface samples of a mesh.

    Returns
    -------
    points : (N, 3) float32
    point_faces : (N,) int32
        Index of the face each point lies on.
    normals : (N, 3) float32
        The face normals of those faces.
    """
    import trimesh

    if len(mesh.faces) == 0:
        raise ConfigError("cannot sample points from a mesh without faces")
    points, faces = trimesh.sample.sample_surface(mesh, int(num_points), seed=int(seed))
    normals = np.array(mesh.face_normals, dtype=np.float32)[faces]
    # plain ndarrays (trimesh returns TrackedArray, which hashes itself on every change)
    return np.array(points, dtype=np.float32), np.array(faces, dtype=np.int32), normals


def new_object_parts(
    root: str | Path,
    obj_id: int,
    *,
    num_points: int = DEFAULT_NUM_POINTS,
    seed: int = 0,
    parts: Sequence[str] | None = None,
    annotator: str | None = None,
) -> ObjectParts:
    """A fresh, unlabelled annotation of one object (not yet saved).

    Meshes get ``num_points`` area-uniform samples that keep their face index; a point-cloud PLY keeps its
    own points. Part names come from the catalog unless ``parts`` is given.
    """
    import trimesh

    obj_id = check_obj_id(obj_id)
    model = read_model(root, obj_id)
    path = model_path(root, obj_id)
    name, cat_parts = catalog_parts(root, obj_id)
    names = [check_part_name(p) for p in (parts if parts is not None else cat_parts)]
    face_labels = point_faces = normals = None
    if isinstance(model, trimesh.Trimesh) and len(model.faces) > 0:
        points, point_faces, normals = sample_mesh_points(model, num_points, seed)
        face_labels = np.zeros(len(model.faces), dtype=np.int16)
        source = {"kind": "mesh", "num_faces": int(len(model.faces)), "num_vertices": int(len(model.vertices))}
        sampling = {"method": "trimesh.sample.sample_surface", "num_points": int(num_points), "seed": int(seed)}
    else:
        vertices = np.asarray(getattr(model, "vertices", np.zeros((0, 3))), dtype=np.float32)
        if len(vertices) == 0:
            raise DataError(path, "the model has no points")
        points = vertices
        vn = getattr(model, "vertex_normals", None) if isinstance(model, trimesh.Trimesh) else None
        normals = None if vn is None or len(vn) != len(points) else np.asarray(vn, dtype=np.float32)
        source = {"kind": "points", "num_vertices": int(len(points))}
        sampling = {"method": "file points", "num_points": int(len(points))}
    rel = os.path.relpath(path, root) if path.is_file() else str(path)
    source.update(path=rel, sha256=sha256_file(path) if path.is_file() else None)
    obj = ObjectParts(
        obj_id=obj_id,
        parts=names,
        points=np.ascontiguousarray(points, dtype=np.float32),
        point_faces=point_faces,
        point_labels=np.zeros(len(points), dtype=np.int16),
        face_labels=face_labels,
        status="todo",
        normals=normals,
    )
    t = now_iso()
    obj.manifest = {
        "schema_version": SCHEMA_VERSION,
        "obj_id": obj_id,
        "name": name,
        "annotator": annotator,
        "created": t,
        "updated": t,
        "review": None,
        "source": source,
        "sampling": sampling,
        "time_spent_s": 0.0,
    }
    return obj


def point_labels_from_faces(face_labels: np.ndarray, point_faces: np.ndarray) -> np.ndarray:
    """Point labels (N,) int16 = the label of each point's face."""
    return np.asarray(face_labels, dtype=np.int16)[np.asarray(point_faces, dtype=np.int64)]


def face_labels_from_points(
    point_labels: np.ndarray,
    point_faces: np.ndarray,
    num_faces: int,
    previous: np.ndarray | None = None,
) -> np.ndarray:
    """Face labels (F,) int16 by majority vote of the points on each face.

    Ties go to the lower label, unlabelled points (0) vote too, so a face whose points were erased goes
    back to 0. Faces without any sample keep their ``previous`` label (0 when None).
    """
    labels = np.asarray(point_labels, dtype=np.int64)
    faces = np.asarray(point_faces, dtype=np.int64)
    out = np.zeros(num_faces, dtype=np.int16) if previous is None else np.array(previous, dtype=np.int16)
    if labels.size == 0:
        return out
    k = int(labels.max()) + 1
    votes = np.bincount(faces * k + labels, minlength=num_faces * k).reshape(num_faces, k)
    has = votes.any(axis=1)
    out[has] = votes[has].argmax(axis=1).astype(np.int16)
    return out


def sync_face_labels(obj: ObjectParts) -> None:
    """Recompute ``obj.face_labels`` from its point labels (meshes only)."""
    if obj.is_mesh:
        obj.face_labels = face_labels_from_points(obj.point_labels, obj.point_faces, len(obj.face_labels),
                                                  previous=obj.face_labels)


def set_status(obj: ObjectParts, status: str, *, user: str | None = None, comment: str | None = None) -> None:
    """Move ``obj`` to ``status`` along :data:`TRANSITIONS`; approve/reject record a review."""
    if status not in STATUSES:
        raise ConfigError(f"status: expected one of {', '.join(STATUSES)}, found {status!r}")
    if status == obj.status:
        return
    if status not in TRANSITIONS[obj.status]:
        raise ConfigError(f"object {obj.obj_id}: cannot change status from {obj.status!r} to {status!r}")
    if status == "rejected" and not (comment and comment.strip()):
        raise ConfigError(f"object {obj.obj_id}: rejecting needs a comment saying what to fix")
    if status in ("approved", "rejected"):
        obj.manifest["review"] = {"reviewer": user, "comment": comment or "", "time": now_iso(), "decision": status}
    obj.status = status


def add_part(obj: ObjectParts, name: str) -> int:
    """Append a part; returns its 1-based index."""
    name = check_part_name(name)
    if name in obj.parts:
        raise ConfigError(f"part {name!r} already exists in object {obj.obj_id}")
    if len(obj.parts) >= MAX_PARTS:
        raise ConfigError(f"object {obj.obj_id}: at most {MAX_PARTS} parts")
    obj.parts.append(name)
    return len(obj.parts)


def rename_part(obj: ObjectParts, index: int, name: str) -> None:
    """Rename part ``index`` (1-based); labels are unchanged."""
    name = check_part_name(name)
    if not 1 <= index <= len(obj.parts):
        raise ConfigError(f"part index: expected 1..{len(obj.parts)}, found {index}")
    if name in obj.parts and obj.parts.index(name) != index - 1:
        raise ConfigError(f"part {name!r} already exists in object {obj.obj_id}")
    obj.parts[index - 1] = name


def remove_part(obj: ObjectParts, index: int) -> None:
    """Remove part ``index`` (1-based): its points become unlabelled, later parts shift down by one."""
    if not 1 <= index <= len(obj.parts):
        raise ConfigError(f"part index: expected 1..{len(obj.parts)}, found {index}")
    del obj.parts[index - 1]
    for arr in (obj.point_labels, obj.face_labels):
        if arr is None:
            continue
        arr[arr == index] = 0
        arr[arr > index] -= 1


# --------------------------------------------------------------------------------------------------------
# storage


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


# --------------------------------------------------------------------------------------------------------
# ground truth


def import_ground_truth(
    root: str | Path,
    ws: Workspace,
    obj_ids: Iterable[int] | None = None,
    *,
    num_points: int = DEFAULT_NUM_POINTS,
    seed: int = 0,
    overwrite: bool = False,
) -> list[int]:
    """Import ``<root>/parts_gt/%03d.npz`` face labels as annotations with status ``auto``.

    Points are sampled from each model mesh; point labels are their face's label. Part names follow the
    catalog (ground-truth names are matched by name; unknown ones are appended). Objects that already have
    human work (any status but ``todo`` / ``auto``) are skipped unless ``overwrite``. Returns the imported ids.
    """
    ids = list_models(root) if obj_ids is None else [check_obj_id(i) for i in obj_ids]
    done: list[int] = []
    for obj_id in track(ids, "import parts"):
        gt = read_part_ground_truth(root, obj_id)
        if gt is None:
            log.info("object %03d: no part ground truth, skipped", obj_id)
            continue
        existing = load_object_parts(ws, obj_id)
        if existing is not None and existing.status not in ("todo", "auto") and not overwrite:
            log.warning("object %03d: status %s (human work), not overwritten; use overwrite", obj_id,
                        existing.status)
            continue
        gt_labels, gt_names = gt
        obj = new_object_parts(root, obj_id, num_points=num_points, seed=seed)
        if not obj.is_mesh:
            raise DataError(model_path(root, obj_id), "part ground truth needs a triangle mesh")
        if len(gt_labels) != len(obj.face_labels):
            raise DataError(graspnet.part_ground_truth_path(root, obj_id),
                            f"face_labels has {len(gt_labels)} entries, the mesh has {len(obj.face_labels)} faces")
        names = list(obj.parts)
        remap = np.zeros(len(gt_names) + 1, dtype=np.int16)
        for k, name in enumerate(gt_names, start=1):
            if name not in names:
                names.append(check_part_name(name))
            remap[k] = names.index(name) + 1
        obj.parts = names
        obj.face_labels = remap[gt_labels.astype(np.int64)]
        obj.point_labels = point_labels_from_faces(obj.face_labels, obj.point_faces)
        obj.status = "auto"
        obj.manifest["annotator"] = "ground-truth import"
        if existing is not None:
            obj.manifest["created"] = existing.manifest.get("created", obj.manifest["created"])
        save_object_parts(ws, obj, event={"op": "import_gt", "user": "rgtools", "parts": names,
                                          "n_points": obj.num_points})
        done.append(obj_id)
    return done


# --------------------------------------------------------------------------------------------------------
# export and statistics


def export_ply(obj: ObjectParts, path: str | Path) -> Path:
    """Write the annotation points as a binary little-endian PLY with a ``label`` (int16) vertex property.

    Vertex properties: ``x y z`` float32 (metres, model frame), ``nx ny nz`` float32 when normals are
    known, ``label`` short (0 = unlabelled, k = part k). The header carries one ``comment part k name``
    line per part.
    """
    fields = [("x", "<f4"), ("y", "<f4"), ("z", "<f4")]
    if obj.normals is not None:
        fields += [("nx", "<f4"), ("ny", "<f4"), ("nz", "<f4")]
    fields.append(("label", "<i2"))
    rows = np.zeros(obj.num_points, dtype=fields)
    rows["x"], rows["y"], rows["z"] = obj.points.T
    if obj.normals is not None:
        rows["nx"], rows["ny"], rows["nz"] = obj.normals.T
    rows["label"] = obj.point_labels
    ply_types = {"<f4": "float", "<i2": "short"}
    header = ["ply", "format binary_little_endian 1.0", f"comment rgtools obj_id {obj.obj_id} status {obj.status}"]
    header += [f"comment part {k} {name}" for k, name in enumerate(obj.parts, start=1)]
    header.append(f"element vertex {obj.num_points}")
    header += [f"property {ply_types[t]} {n}" for n, t in fields]
    header.append("end_header")
    data = ("\n".join(header) + "\n").encode("ascii") + rows.tobytes()
    fileio.write_bytes(path, data)
    return Path(path)


def read_ply_labels(path: str | Path) -> tuple[np.ndarray, np.ndarray, list[str]]:
    """Read back a PLY written by :func:`export_ply`: ``(points (N,3) float32, labels (N,) int16, parts)``."""
    raw = Path(path).read_bytes()
    end = raw.find(b"end_header\n")
    if end < 0:
        raise DataError(path, "not a PLY file (no end_header)")
    header = raw[:end].decode("ascii").splitlines()
    fields, parts, n = [], {}, 0
    for line in header:
        tok = line.split()
        if tok[:2] == ["element", "vertex"]:
            n = int(tok[2])
        elif tok[0] == "property":
            fields.append((tok[2], {"float": "<f4", "short": "<i2"}[tok[1]]))
        elif tok[:2] == ["comment", "part"]:
            parts[int(tok[2])] = " ".join(tok[3:])
    rows = np.frombuffer(raw[end + len(b"end_header\n"):], dtype=fields, count=n)
    points = np.stack([rows["x"], rows["y"], rows["z"]], axis=1).astype(np.float32)
    return points, rows["label"].astype(np.int16), [parts[k] for k in sorted(parts)]


def object_stats(obj: ObjectParts) -> dict[str, Any]:
    """A summary row: id, status, points, labelled fraction, points per part."""
    counts = obj.counts()
    return {
        "obj_id": obj.obj_id,
        "name": obj.manifest.get("name"),
        "status": obj.status,
        "points": counts["points"],
        "labelled": round(obj.labelled_fraction(), 4),
        "parts": counts["per_part"],
        "annotator": obj.manifest.get("annotator"),
        "updated": obj.manifest.get("updated"),
    }


def workspace_stats(root: str | Path, ws: Workspace) -> list[dict[str, Any]]:
    """One row per model under the root (``status`` = ``todo`` for objects never annotated)."""
    rows = []
    ids = sorted(set(list_models(root)) | set(list_annotated(ws)))
    for obj_id in ids:
        obj = load_object_parts(ws, obj_id)
        if obj is None:
            name, parts = catalog_parts(root, obj_id)
            rows.append({"obj_id": obj_id, "name": name, "status": "todo", "points": 0, "labelled": 0.0,
                         "parts": dict.fromkeys(parts, 0), "annotator": None, "updated": None})
        else:
            rows.append(object_stats(obj))
    return rows


# --------------------------------------------------------------------------------------------------------
# batch commands (``rgtools parts ...``): one config dataclass and one function each


@dataclass
class ImportConfig:
    """``rgtools parts import-gt``."""

    root: Path
    """Dataset root with ``parts_gt/%03d.npz`` (written by ``rgtools synth``)."""
    workspace: Path | None = None
    """Workspace folder (default ``<root parent>/<root name>.rgtools``)."""
    objects: list[int] | None = None
    """Object ids (default: every model under the root)."""
    num_points: int = DEFAULT_NUM_POINTS
    """Annotation points sampled per mesh."""
    seed: int = 0
    """Sampling seed."""
    overwrite: bool = False
    """Replace annotations that hold human work (status other than todo / auto)."""

    def validate(self) -> None:
        if not Path(self.root).is_dir():
            raise ConfigError(f"--root: expected a dataset folder, found nothing at {self.root}")
        if not 100 <= self.num_points <= 5_000_000:
            raise ConfigError(f"--num-points: expected 100..5000000, found {self.num_points}")


def run_import(cfg: ImportConfig) -> list[int]:
    """Validate ``cfg`` and import the ground truth; returns the imported object ids."""
    cfg.validate()
    ws = Workspace.for_root(cfg.root, cfg.workspace)
    return import_ground_truth(cfg.root, ws, cfg.objects, num_points=cfg.num_points, seed=cfg.seed,
                               overwrite=cfg.overwrite)


@dataclass
class ExportConfig:
    """``rgtools parts export-ply``."""

    root: Path
    """Dataset root."""
    out: Path
    """Output folder; one ``%03d.ply`` per object."""
    workspace: Path | None = None
    """Workspace folder (default ``<root parent>/<root name>.rgtools``)."""
    objects: list[int] | None = None
    """Object ids (default: every annotated object)."""
    usable_only: bool = False
    """Only objects the pipeline would use (status approved or auto)."""

    def validate(self) -> None:
        if not Path(self.root).is_dir():
            raise ConfigError(f"--root: expected a dataset folder, found nothing at {self.root}")
        if Path(self.out).exists() and not Path(self.out).is_dir():
            raise ConfigError(f"--out: expected a folder, found a file at {self.out}")


def run_export(cfg: ExportConfig) -> list[Path]:
    """Write ``<out>/%03d.ply`` (points + ``label``) for the selected annotated objects."""
    cfg.validate()
    ws = Workspace.for_root(cfg.root, cfg.workspace)
    ids = list_annotated(ws) if cfg.objects is None else [check_obj_id(i) for i in cfg.objects]
    written = []
    for obj_id in track(ids, "export ply"):
        obj = load_object_parts(ws, obj_id)
        if obj is None:
            log.warning("object %03d: not annotated, skipped", obj_id)
            continue
        if cfg.usable_only and not is_usable(obj):
            continue
        written.append(export_ply(obj, Path(cfg.out) / f"{obj_id:03d}.ply"))
    return written


@dataclass
class StatusConfig:
    """``rgtools parts set-status``."""

    root: Path
    """Dataset root."""
    status: str
    """New status, one of STATUSES (approved / rejected record a review)."""
    objects: list[int]
    """Object ids to change."""
    workspace: Path | None = None
    """Workspace folder (default ``<root parent>/<root name>.rgtools``)."""
    user: str | None = None
    """Reviewer / annotator name for the manifest and event log."""
    comment: str | None = None
    """Review comment (required to reject)."""

    def validate(self) -> None:
        if self.status not in STATUSES:
            raise ConfigError(f"--status: expected one of {', '.join(STATUSES)}, found {self.status!r}")
        if not self.objects:
            raise ConfigError("--objects: name the objects to change, e.g. 0,3,5-7")


def run_set_status(cfg: StatusConfig) -> list[int]:
    """Apply one status change to several objects (all checked before any is written)."""
    cfg.validate()
    ws = Workspace.for_root(cfg.root, cfg.workspace)
    objs = []
    for obj_id in cfg.objects:
        obj = load_object_parts(ws, obj_id)
        if obj is None:
            raise ConfigError(f"object {obj_id}: not annotated yet (no {ws.parts(obj_id) / MANIFEST})")
        set_status(obj, cfg.status, user=cfg.user, comment=cfg.comment)
        objs.append(obj)
    for obj in objs:
        save_object_parts(ws, obj, event={"op": "set_status", "user": cfg.user, "status": cfg.status,
                                          "comment": cfg.comment})
    return [o.obj_id for o in objs]
