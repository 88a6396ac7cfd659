"""The derived files' formats: one place owns each file's schema, version, reader, writer and stored hash.

- ``<ws>/assign/%03d.npz`` (:class:`PartAssignment`, written by ``rgtools assign``): the part of every grasp
  of one object's grasp label, and the hashes of what it was made from.
- ``<ws>/candidates/%03d.npz`` (:class:`GraspCandidates`, written by ``rgtools project``): the entries of one
  object's grasp label that pass the friction filter, gathered once so that a frame never scans the label.
- ``<ws>/frames/scene_%04d/<camera>/%04d.npz`` (:class:`FrameLabels`, written by ``rgtools project``): one
  frame's part masks, part rect grasps and part 6D grasps, and the hash of the settings and inputs.

All are npz files with a ``format_version`` (bumped on incompatible changes; an older file is refused with a
one-line :class:`DataError`, and resuming stages recompute it), written atomically; the assignment and frame
files are compressed, the candidates stored (read whole by every worker: no inflating). Derived files are
never pickled (``allow_pickle=False``).
"""

from __future__ import annotations

import zipfile
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from rgtools import fileio
from rgtools.errors import DataError

#: Version of the ``assign/%03d.npz`` format.
ASSIGN_FORMAT_VERSION = 1
#: Version of the ``candidates/%03d.npz`` format.
CANDIDATES_FORMAT_VERSION = 1
#: Version of the ``frames/.../%04d.npz`` format.
FRAME_FORMAT_VERSION = 1

_NPZ_ERRORS = (KeyError, ValueError, OSError, EOFError, zipfile.BadZipFile)


def load_versioned(path: str | Path, version: int, keys: Sequence[str], what: str, stage: str) -> dict[str, np.ndarray]:
    """The arrays ``keys`` of a versioned npz, fully read; a missing, malformed or other-version file raises
    :class:`DataError` naming ``what`` and the ``rgtools`` ``stage`` that writes it."""
    path = Path(path)
    if not path.is_file():
        raise DataError(path, f"{what} not found (run `rgtools {stage}` first)")
    try:
        with np.load(path, allow_pickle=False) as z:
            found = int(z["format_version"])
            if found != version:
                raise ValueError(f"format_version {found}, expected {version}")
            return {k: z[k] for k in keys}
    except _NPZ_ERRORS as exc:
        raise DataError(path, f"malformed {what} ({exc}); re-run `rgtools {stage}`") from exc


def stored_string(path: str | Path, key: str, version: int) -> str | None:
    """A stored hash string of an existing file of format ``version``, or None (missing, unreadable, older)."""
    try:
        with np.load(path, allow_pickle=False) as z:
            if int(z["format_version"]) != version:
                return None
            return str(z[key])
    except _NPZ_ERRORS:
        return None


# ----------------------------------------------------------------------------- assign/%03d.npz


@dataclass(frozen=True)
class PartAssignment:
    """The part of every grasp of one object's grasp label (``<ws>/assign/%03d.npz``).

    Attributes
    ----------
    obj_id : int
    parts : list of str
        Part names; index k in the arrays means ``parts[k - 1]``, 0 = no part.
    label_shape : tuple of int
        (Np, V, A, D) of the object's grasp label.
    point_parts : (Np,) int16
        Nearest part of each grasp point.
    grasp_parts : (Np, V, D) int16
        Nearest part of each grasp centre ``point + depth · approach`` (independent of the angle).
    point_ambiguous : (Np,) bool
        The runner-up part of the grasp point is within the margin.
    grasp_ambiguous : (Np, V, D) bool
        The runner-up part of the grasp centre is within the margin.
    """

    obj_id: int
    parts: list[str]
    label_shape: tuple[int, int, int, int]
    point_parts: np.ndarray
    grasp_parts: np.ndarray
    point_ambiguous: np.ndarray
    grasp_ambiguous: np.ndarray
    source_hash: str = ""
    parts_hash: str = ""

    def parts_of(self, flat_index: np.ndarray, per_grasp: bool = True) -> np.ndarray:
        """Part index of grasps given by their flat (point, view, angle, depth) index.

        Parameters
        ----------
        flat_index : (M,) int
            C-order index into the (Np, V, A, D) label arrays (what ``rgtools.grasps`` returns per row).
        per_grasp : bool
            Use the grasp centre (default) or the grasp point.

        Returns
        -------
        parts : (M,) int16
        """
        flat_index = np.asarray(flat_index, np.int64)
        _, num_views, num_angles, num_depths = self.label_shape
        if not per_grasp:
            return self.point_parts[flat_index // (num_views * num_angles * num_depths)]
        # flat = ((p·V + v)·A + a)·D + d  →  the (p, v, d) cell is (flat // (A·D))·D + flat % D.
        cell = (flat_index // (num_angles * num_depths)) * num_depths + flat_index % num_depths
        return self.grasp_parts.reshape(-1)[cell]


def save_assignment(path: str | Path, assignment: PartAssignment) -> None:
    """Write an assignment atomically as a compressed npz."""
    def writer(f):
        np.savez_compressed(
            f,
            format_version=np.int64(ASSIGN_FORMAT_VERSION),
            obj_id=np.int64(assignment.obj_id),
            parts=np.array(assignment.parts, dtype=np.str_),
            label_shape=np.array(assignment.label_shape, np.int64),
            point_parts=assignment.point_parts.astype(np.int16),
            grasp_parts=assignment.grasp_parts.astype(np.int16),
            point_ambiguous=assignment.point_ambiguous.astype(bool),
            grasp_ambiguous=assignment.grasp_ambiguous.astype(bool),
            source_hash=np.array(assignment.source_hash),
            parts_hash=np.array(assignment.parts_hash),
        )

    fileio.write_with(path, writer)


def load_assignment(path: str | Path) -> PartAssignment:
    """Read ``<ws>/assign/%03d.npz``; a missing or malformed file raises a one-line :class:`DataError`."""
    path = Path(path)
    if not path.is_file():
        raise DataError(path, "assignment file not found (run `rgtools assign` first)")
    z = load_versioned(path, ASSIGN_FORMAT_VERSION, ["obj_id", "parts", "label_shape", "point_parts", "grasp_parts",
                                                     "point_ambiguous", "grasp_ambiguous", "source_hash",
                                                     "parts_hash"], "assignment file", "assign")
    shape = tuple(int(x) for x in z["label_shape"])
    out = PartAssignment(
        obj_id=int(z["obj_id"]), parts=[str(p) for p in z["parts"]], label_shape=shape,  # type: ignore[arg-type]
        point_parts=z["point_parts"], grasp_parts=z["grasp_parts"], point_ambiguous=z["point_ambiguous"],
        grasp_ambiguous=z["grasp_ambiguous"], source_hash=str(z["source_hash"]), parts_hash=str(z["parts_hash"]))
    if len(shape) != 4 or out.point_parts.shape != shape[:1] or out.grasp_parts.shape != (shape[0], shape[1], shape[3]):
        raise DataError(path, f"grasp_parts has shape {out.grasp_parts.shape}, expected {(shape[0], shape[1], shape[3])}")
    return out


def assignment_source_hash(path: str | Path) -> str | None:
    """The ``source_hash`` of an existing assignment file, or None."""
    return stored_string(path, "source_hash", ASSIGN_FORMAT_VERSION)


# ----------------------------------------------------------------------------- candidates/%03d.npz


@dataclass(frozen=True)
class GraspCandidates:
    """The label entries of one object that ``rgtools project`` can ever keep (``<ws>/candidates/%03d.npz``):
    ``0 < μ ≤ fric_thresh``, gathered from its grasp label once (``rgtools.grasps.label_candidates``).

    A frame reads the scene's collision flags at ``flat`` only and builds rows for the survivors
    (``rgtools.grasps.candidate_grasps``), instead of scanning the (Np, V, A, D) grid; the grasp point of an
    entry is ``flat // (V·A·D)``, its part ``PartAssignment.parts_of(flat)``.

    Attributes
    ----------
    obj_id : int
    label_shape : tuple of int
        (Np, V, A, D) of the object's grasp label.
    fric_thresh : float
        The friction threshold the entries were selected with.
    points : (Np, 3) float32
        The label's grasp points, metres, object frame.
    flat : (M,) uint32 or int64
        Strictly ascending C-order flat indices into the label grid (uint32 when the grid has ≤ 2**32 entries).
    mu : (M,) float32
        μ of each entry, 0 < μ ≤ ``fric_thresh``.
    offsets : (M, 3) float32
        In-plane angle (rad), depth (m), width (m) of each entry.
    source_hash : str
        Hash of the label file's stamp (name, size, mtime) and ``fric_thresh``: a different one is stale.
    """

    obj_id: int
    label_shape: tuple[int, int, int, int]
    fric_thresh: float
    points: np.ndarray
    flat: np.ndarray
    mu: np.ndarray
    offsets: np.ndarray
    source_hash: str = ""

    @property
    def nbytes(self) -> int:
        """Bytes of the arrays in memory."""
        return sum(a.nbytes for a in (self.points, self.flat, self.mu, self.offsets))


_CANDIDATE_KEYS = ["obj_id", "label_shape", "fric_thresh", "points", "flat", "mu", "offsets", "source_hash"]


def save_candidates(path: str | Path, candidates: GraspCandidates) -> None:
    """Write an object's candidates atomically (an uncompressed npz: read whole, nothing to inflate)."""
    def writer(f):
        np.savez(
            f,
            format_version=np.int64(CANDIDATES_FORMAT_VERSION),
            obj_id=np.int64(candidates.obj_id),
            label_shape=np.array(candidates.label_shape, np.int64),
            fric_thresh=np.float64(candidates.fric_thresh),
            points=np.asarray(candidates.points, np.float32),
            flat=np.asarray(candidates.flat),
            mu=np.asarray(candidates.mu, np.float32),
            offsets=np.asarray(candidates.offsets, np.float32),
            source_hash=np.array(candidates.source_hash),
        )

    fileio.write_with(path, writer)


def load_candidates(path: str | Path) -> GraspCandidates:
    """Read ``<ws>/candidates/%03d.npz``, checked: shapes and dtypes agree with ``label_shape``, ``flat`` is
    strictly ascending inside the grid, ``μ`` within (0, fric_thresh]. A missing, truncated or inconsistent
    file raises a one-line :class:`DataError` naming it (``rgtools project`` rebuilds it)."""
    path = Path(path)
    z = load_versioned(path, CANDIDATES_FORMAT_VERSION, _CANDIDATE_KEYS, "grasp candidates", "project")
    shape = tuple(int(x) for x in np.asarray(z["label_shape"]).reshape(-1))
    flat, mu, offsets, points = z["flat"], z["mu"], z["offsets"], z["points"]

    def bad(problem: str) -> DataError:
        return DataError(path, f"{problem}; delete it and re-run `rgtools project` (it is rebuilt)")

    if len(shape) != 4 or min(shape, default=0) < 1:
        raise bad(f"label_shape is {shape}, expected (Np, V, A, D)")
    size = int(np.prod(shape, dtype=np.int64))
    m = len(flat) if flat.ndim == 1 else -1
    for name, a, dtypes, want in (("points", points, (np.float32,), (shape[0], 3)),
                                  ("flat", flat, (np.uint32, np.int64), (m,)),
                                  ("mu", mu, (np.float32,), (m,)),
                                  ("offsets", offsets, (np.float32,), (m, 3))):
        if a.shape != want or a.dtype not in [np.dtype(d) for d in dtypes]:
            names = " or ".join(np.dtype(d).name for d in dtypes)
            raise bad(f"{name} is {a.dtype} {a.shape}, expected {names} {want}")
    thresh = float(z["fric_thresh"])
    if m and (int(flat[0]) < 0 or int(flat[-1]) >= size or not bool(np.all(flat[1:] > flat[:-1]))):
        raise bad(f"flat is not strictly ascending within the {size} entries of the label grid")
    if m and not bool(np.all((mu > 0) & (mu <= np.float32(thresh)))):
        raise bad(f"mu has values outside (0, {thresh}]")
    return GraspCandidates(obj_id=int(z["obj_id"]), label_shape=shape, fric_thresh=thresh,  # type: ignore[arg-type]
                           points=points, flat=flat, mu=mu, offsets=offsets, source_hash=str(z["source_hash"]))


def candidates_source_hash(path: str | Path) -> str | None:
    """The ``source_hash`` of an existing candidates file, or None (missing, unreadable, older format)."""
    return stored_string(path, "source_hash", CANDIDATES_FORMAT_VERSION)


# ----------------------------------------------------------------------------- frames/.../%04d.npz


FRAME_FORMAT_VERSION = 2
"""2: ``rect_fallback`` added."""


@dataclass(frozen=True)
class FrameLabels:
    """Part-level labels of one frame (``<ws>/frames/scene_%04d/<cam>/%04d.npz``).

    Per-object arrays are parallel to ``obj_ids``; per-part arrays are parallel to ``part_obj_ids``
    (one row per part of every kept object that has part labels, visible or not).

    Attributes
    ----------
    scene_id, ann_id : int
    camera : str
    obj_ids : (K,) int32
        Objects present in the frame and kept by the filters, in meta.mat order (= the XML order).
    obj_has_parts : (K,) bool
        The object has usable part labels (otherwise it is usable at object level only).
    obj_mask_areas : (K,) int32
        Visible pixels of each object in the label png.
    obj_num_grasps, obj_num_rects : (K,) int32
        6D grasps (before the cap) and rect grasps of each object.
    dropped_obj_ids : (J,) int32
        Objects present in the frame but removed by the filters (drop list, minimum mask area).
    part_mask : (H, W) uint8
        1-based part index of the object under each pixel (the object is the label png's), 0 = none.
    rects : (M, 7) float32
        Rect grasps (centre x, centre y, open x, open y, height px, score, obj_id), centres in the image.
    rect_parts : (M,) int16
        Part index of each rect (0 = its centre is not on a labelled, visible part of its object).
    grasps : (G, 17) float32
        6D grasps in the camera frame (rgtools.grasps columns), capped per (object, part).
    grasp_parts : (G,) int16
        Part index of each 6D grasp (0 = no part).
    part_obj_ids : (P,) int32, part_indices : (P,) int16, part_names : (P,) str
        The (object, part) rows of the per-part tables.
    part_areas, part_num_grasps, part_num_rects : (P,) int32
        Mask pixels, 6D grasps (before the cap) and rect grasps of each part.
    settings_hash : str
        Hash of the settings and inputs that produced the file (resuming compares it).
    rect_fallback : (M,) bool
        The rect comes from the ``topdown`` fallback (``rgtools.grasps.part_rects``), not the rect rule;
        default all False.
    """

    scene_id: int
    camera: str
    ann_id: int
    obj_ids: np.ndarray
    obj_has_parts: np.ndarray
    obj_mask_areas: np.ndarray
    obj_num_grasps: np.ndarray
    obj_num_rects: np.ndarray
    dropped_obj_ids: np.ndarray
    part_mask: np.ndarray
    rects: np.ndarray
    rect_parts: np.ndarray
    grasps: np.ndarray
    grasp_parts: np.ndarray
    part_obj_ids: np.ndarray
    part_indices: np.ndarray
    part_names: np.ndarray
    part_areas: np.ndarray
    part_num_grasps: np.ndarray
    part_num_rects: np.ndarray
    settings_hash: str = ""
    rect_fallback: np.ndarray | None = None

    def __post_init__(self) -> None:
        if self.rect_fallback is None:
            object.__setattr__(self, "rect_fallback", np.zeros(len(self.rects), bool))

    def part_pixels(self, label: np.ndarray, obj_id: int, part: int) -> np.ndarray:
        """(H, W) bool mask of one object's part, given the frame's label png."""
        return (np.asarray(label) == obj_id + 1) & (self.part_mask == part)


#: name → (dtype, number of dimensions) of every array in a frame file.
FRAME_ARRAYS: dict[str, tuple[Any, int]] = {
    "obj_ids": (np.int32, 1), "obj_has_parts": (np.bool_, 1), "obj_mask_areas": (np.int32, 1),
    "obj_num_grasps": (np.int32, 1), "obj_num_rects": (np.int32, 1), "dropped_obj_ids": (np.int32, 1),
    "part_mask": (np.uint8, 2), "rects": (np.float32, 2), "rect_parts": (np.int16, 1),
    "grasps": (np.float32, 2), "grasp_parts": (np.int16, 1), "part_obj_ids": (np.int32, 1),
    "part_indices": (np.int16, 1), "part_names": (np.str_, 1), "part_areas": (np.int32, 1),
    "part_num_grasps": (np.int32, 1), "part_num_rects": (np.int32, 1), "rect_fallback": (np.bool_, 1),
}


def save_frame_labels(path: str | Path, labels: FrameLabels) -> None:
    """Write a frame's labels atomically (compressed npz)."""
    arrays = {name: np.asarray(getattr(labels, name)).astype(dtype) for name, (dtype, _) in FRAME_ARRAYS.items()}

    def writer(f):
        np.savez_compressed(f, format_version=np.int64(FRAME_FORMAT_VERSION), scene_id=np.int64(labels.scene_id),
                            camera=np.array(labels.camera), ann_id=np.int64(labels.ann_id),
                            settings_hash=np.array(labels.settings_hash), **arrays)

    fileio.write_with(path, writer)


def load_frame_labels(path: str | Path) -> FrameLabels:
    """Read one frame's part labels; a missing or malformed file raises a one-line :class:`DataError`."""
    path = Path(path)
    if not path.is_file():
        raise DataError(path, "frame labels not found (run `rgtools project` first)")
    z = load_versioned(path, FRAME_FORMAT_VERSION, [*FRAME_ARRAYS, "scene_id", "camera", "ann_id", "settings_hash"],
                       "frame labels", "project")
    arrays = {name: z[name] for name in FRAME_ARRAYS}
    meta = {"scene_id": int(z["scene_id"]), "camera": str(z["camera"]), "ann_id": int(z["ann_id"]),
            "settings_hash": str(z["settings_hash"])}
    for name, (dtype, ndim) in FRAME_ARRAYS.items():
        a = arrays[name]
        if a.ndim != ndim or (dtype is not np.str_ and a.dtype != dtype):
            raise DataError(path, f"{name} is {a.dtype} with {a.ndim} dims, expected {np.dtype(dtype)} with {ndim}")
    checks = [("rects", arrays["rects"].shape[1:] == (7,) or len(arrays["rects"]) == 0),
              ("grasps", arrays["grasps"].shape[1:] == (17,) or len(arrays["grasps"]) == 0),
              ("rect_parts", len(arrays["rect_parts"]) == len(arrays["rects"])),
              ("rect_fallback", len(arrays["rect_fallback"]) == len(arrays["rects"])),
              ("grasp_parts", len(arrays["grasp_parts"]) == len(arrays["grasps"]))]
    for name, ok in checks:
        if not ok:
            raise DataError(path, f"{name} has shape {arrays[name].shape}, inconsistent with the other arrays")
    return FrameLabels(**meta, **arrays)


def frame_settings_hash(path: str | Path) -> str | None:
    """The ``settings_hash`` of an existing frame file, or None if it is missing or unreadable."""
    return stored_string(path, "settings_hash", FRAME_FORMAT_VERSION)
