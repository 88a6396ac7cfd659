"""Part-annotation schema: statuses and their transitions, the manifest schema, :class:`ObjectParts`,
id / name checks, face ↔ point label rules and part edits (no file I/O)."""

import datetime as _dt
import hashlib
import io
import logging
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from rgtools.errors import ConfigError
from rgtools.fileio import sha256_file  # noqa: F401  (re-exported)
from rgtools.ids import parse_ids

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
        "labels_sha256": {"type": "string"},
        "seq": {"type": "integer", "minimum": 1},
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
    face_fill : (F,) int64 or None
        Not stored: for each face, the sampled face whose label it takes (itself when it has samples); set
        from the mesh by :func:`rgtools.parts.source.face_fill_map`. See :func:`face_labels_from_points`.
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
    face_fill: np.ndarray | None = field(default=None, repr=False)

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




def now_iso() -> str:
    """The current UTC time as ISO-8601 with seconds (``2026-12-13T19:20:00Z``)."""
    return _dt.datetime.now(_dt.UTC).strftime("%Y-%m-%dT%H:%M:%SZ")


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


def point_labels_from_faces(face_labels: np.ndarray, point_faces: np.ndarray) -> np.ndarray:
    """Point labels (N,) int16 = the label of each point's face."""
    return np.asarray(face_labels, dtype=np.int16)[np.asarray(point_faces, dtype=np.int64)]


def face_labels_from_points(
    point_labels: np.ndarray,
    point_faces: np.ndarray,
    num_faces: int,
    previous: np.ndarray | None = None,
    fill: np.ndarray | None = None,
) -> np.ndarray:
    """Face labels (F,) int16 from point labels: the rule that keeps faces consistent with the points.

    - A face with samples takes the **majority** label of its points; ties go to the lower label, and
      unlabelled points (0) vote too, so a face whose points were erased goes back to 0 and a face whose
      points disagree takes the label most of its area carries.
    - A face without samples (small faces: a 20k-point sample misses many faces of a dense scan) takes the
      label of the sampled face given by ``fill`` (F,) (the nearest sampled face by centroid,
      :func:`rgtools.parts.source.face_fill_map`); without ``fill`` it keeps its ``previous`` label (0 when
      None).

    So with every point labelled, no face is left unlabelled.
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
    if fill is not None:
        out = out[np.asarray(fill, dtype=np.int64)]
    return out


def sync_face_labels(obj: ObjectParts) -> None:
    """Recompute ``obj.face_labels`` from its point labels (meshes only; see :func:`face_labels_from_points`)."""
    if obj.is_mesh:
        obj.face_labels = face_labels_from_points(obj.point_labels, obj.point_faces, len(obj.face_labels),
                                                  previous=obj.face_labels, fill=obj.face_fill)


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


