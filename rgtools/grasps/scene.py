"""Scene grasps of one frame from per-object grasp labels (graspnetAPI ``loadGrasp(format='6d')``).

For each object with pose ``X = T_cam←obj`` and labels over (point, view, angle, depth):

- keep ``0 < μ ≤ fric_coef_thresh`` and not in collision in this scene,
- ``t = X·p`` (the label point in the camera frame), ``R = X_R · R_template[view, angle]``,
- row = ``[1.1 − μ, width, 0.02, depth, R.ravel(), t, obj_id]``,

rows in C order over (point, view, angle, depth), objects in the order given. The output is float32 and is
filled in place object after object (it grows with ``ndarray.resize``), so at any time only the output and
one object's labels are held.

Speed (one frame is ~27M rows, 1.9 GB): rows are filled in blocks that stay in cache; each row starts as a
whole-row copy of its (view, angle) template (rotation, height), then gets its score, width and depth and,
in one 16-byte copy, its point's translation and the object id. The growing output is backed by
transparent huge pages on Linux (with 4 KiB pages, page faults were about half the time).
"""

from __future__ import annotations

import ctypes
import logging
import math
import mmap
import sys
from collections.abc import Callable, Iterable
from pathlib import Path
from typing import Protocol

import numpy as np
from numpy.typing import ArrayLike

from rgtools.errors import DataError
from rgtools.grasps.columns import (
    DEFAULT_FRIC_COEF_THRESH,
    DEPTH,
    GRASP_ARRAY_LEN,
    GRASP_HEIGHT,
    HEIGHT,
    OBJECT_ID,
    ROTATION,
    SCORE,
    SCORE_BASE,
    TRANSLATION,
    WIDTH,
)
from rgtools.grasps.groups import GraspGroup
from rgtools.grasps.rotations import generate_views, template_rotations, viewpoint_to_matrix

log = logging.getLogger(__name__)

_SELECT_CHUNK = 1 << 18
"""Candidates per chunk when masking (the chunk and its masks stay in cache; larger chunks, fewer calls)."""
_FILL_CHUNK = 1 << 14
"""Output rows per chunk when filling (~1 MiB of rows: the strided column writes of a chunk hit the cache)."""
_HUGE_PAGE_MIN_BYTES = 1 << 25
"""Output buffers from this size (32 MiB) are advised as transparent huge pages: glibc always gives blocks
this large a memory mapping of their own."""

_TAIL = slice(TRANSLATION.start, OBJECT_ID + 1)
"""Columns written per point in one 16-byte copy: translation (3) and object id."""
assert _TAIL.stop == GRASP_ARRAY_LEN and _TAIL.stop - _TAIL.start == 4
_ROW_TAIL = np.dtype(
    {"names": ["tail"], "formats": ["V16"], "offsets": [4 * _TAIL.start], "itemsize": 4 * GRASP_ARRAY_LEN}
)
"""A float32 grasp row seen as a record whose one field is its 16-byte tail (a 1-D strided copy is ~4×
faster than the same bytes as an (n, 4) float32 block)."""
ANGLE_TOLERANCE = 1e-5
"""Radians: an offsets angle this close to k·π/A uses the cached template rotation."""


class GraspLabelArrays(Protocol):
    """What :func:`object_grasps` reads from a label (``rgtools.graspnet.GraspLabel`` fits)."""

    points: np.ndarray
    """(Np, 3) float: grasp points, metres, object frame."""
    offsets: np.ndarray
    """(Np, V, A, D, 3) float: in-plane angle (rad), depth (m), width (m)."""
    scores: np.ndarray
    """(Np, V, A, D) float: friction coefficient μ (lower is better, −1 = no force closure)."""


def _check_label(label: GraspLabelArrays, collision: np.ndarray | None) -> tuple[int, int, int, int]:
    scores = label.scores
    if scores.ndim != 4:
        raise ValueError(f"label scores must be (Np, V, A, D), found shape {scores.shape}")
    shape = scores.shape
    if label.points.shape != (shape[0], 3):
        raise ValueError(f"label points must be ({shape[0]}, 3), found shape {label.points.shape}")
    if label.offsets.shape != (*shape, 3):
        raise ValueError(f"label offsets must be {(*shape, 3)}, found shape {label.offsets.shape}")
    if collision is not None and collision.shape != shape:
        raise ValueError(f"collision must have the label shape {shape}, found shape {collision.shape}")
    return shape  # type: ignore[return-value]


def select_label_grasps(
    scores: np.ndarray,
    collision: np.ndarray | None = None,
    fric_coef_thresh: float = DEFAULT_FRIC_COEF_THRESH,
) -> np.ndarray:
    """Flat indices of the label entries kept by ``0 < μ ≤ fric_coef_thresh`` and ``~collision``.

    Parameters
    ----------
    scores : (Np, V, A, D) float
        Friction coefficients μ.
    collision : (Np, V, A, D) bool or None
        True = the grasp collides in this scene. None keeps all.
    fric_coef_thresh : float
        Compared in the dtype of ``scores`` (as graspnetAPI does).

    Returns
    -------
    flat : (M,) int64
        Ascending C-order flat indices into ``scores`` (point, view, angle, depth).
    """
    parts = _selected_parts(scores, collision, fric_coef_thresh)
    return np.concatenate(parts) if parts else np.zeros(0, dtype=np.int64)


def _selected_parts(
    scores: np.ndarray, collision: np.ndarray | None, fric_coef_thresh: float
) -> list[np.ndarray]:
    """:func:`select_label_grasps` as per-chunk (M_i,) int64 parts (to concatenate where they go)."""
    mu = np.ascontiguousarray(scores).reshape(-1)
    coll = None if collision is None else np.ascontiguousarray(collision, dtype=bool).reshape(-1)
    if coll is not None and coll.size != mu.size:
        raise ValueError(f"collision must have {mu.size} entries like scores, found {coll.size}")
    chunk = min(_SELECT_CHUNK, max(mu.size, 1))
    keep = np.empty(chunk, dtype=bool)
    positive = np.empty(chunk, dtype=bool)
    parts = []
    for start in range(0, mu.size, chunk):
        stop = min(start + chunk, mu.size)
        m, p, s = keep[: stop - start], positive[: stop - start], mu[start:stop]
        np.less_equal(s, fric_coef_thresh, out=m)
        np.greater(s, 0, out=p)
        np.logical_and(m, p, out=m)
        if coll is not None:
            np.greater(m, coll[start:stop], out=m)  # m & ~collision
        idx = np.flatnonzero(m)
        idx += start
        parts.append(idx)
    return parts


Gather = Callable[[int, int, np.ndarray], tuple[np.ndarray, np.ndarray]]
"""``(start, stop, flat[start:stop])`` → μ ``(n,)`` and offsets ``(n, 3)`` (angle, depth, width) of the label
entries of those rows, in the label's dtypes (:func:`_fill_rows` asks chunk by chunk)."""


def _label_gather(label: GraspLabelArrays) -> Gather:
    """Gathers μ and offsets straight from the (Np, V, A, D) label arrays (a take over the whole grid)."""
    offsets = np.ascontiguousarray(label.offsets).reshape(-1, 3)
    mu = np.ascontiguousarray(label.scores).reshape(-1)
    # mode="clip": the indices are in range by construction, and with out= a "raise" take would copy.
    return lambda start, stop, f: (np.take(mu, f, mode="clip"), np.take(offsets, f, axis=0, mode="clip"))


def _fill_rows(out: np.ndarray, flat: np.ndarray, points: np.ndarray, label_shape: tuple[int, int, int, int],
               pose: np.ndarray, obj_id: int, gather: Gather, offsets_dtype: np.dtype) -> None:
    """Write the rows of the label entries ``flat`` into ``out``.

    Parameters
    ----------
    out : (len(flat), 17) float32, C-contiguous
    flat : (M,) int
        Flat (point, view, angle, depth) indices into the label grid ``label_shape`` (ascending).
    points : (Np, 3) float
        The label's grasp points, object frame.
    label_shape : (Np, V, A, D)
    pose, obj_id
        As in :func:`object_grasps`; ``pose`` (4, 4) float64.
    gather : Gather
        μ and offsets of each chunk of rows (from the label grid or from a :class:`GraspCandidateArrays`).
    offsets_dtype : dtype
        The dtype of the gathered offsets (the grid angles are compared in it).
    """
    num_points, num_views, num_angles, num_depths = label_shape
    num_view_angles = num_views * num_angles
    x_rot = pose[:3, :3].astype(np.float64)
    x_t = pose[:3, 3].astype(np.float64)
    templates = template_rotations(num_views, num_angles).reshape(-1, 3, 3)
    # One row per (view, angle) with the columns that do not vary per label entry; each output row starts
    # as a copy of its template row (a fast whole-row take), then gets its own head and tail.
    row_templates = np.zeros((num_view_angles, GRASP_ARRAY_LEN), dtype=np.float32)
    row_templates[:, ROTATION] = np.matmul(x_rot, templates).reshape(-1, 9)  # camera frame
    row_templates[:, HEIGHT] = GRASP_HEIGHT
    # One tail per label point: its camera-frame translation and the object id (columns 13–16).
    point_tails = np.empty((num_points, 4), dtype=np.float32)
    point_tails[:, :3] = np.asarray(points, dtype=np.float64) @ x_rot.T + x_t
    point_tails[:, 3] = obj_id
    grid_angle = np.arange(num_angles) * (np.pi / num_angles)
    grid_angles = np.tile(grid_angle, num_views).astype(offsets_dtype)  # indexed by view·A + angle
    tails = out.view(_ROW_TAIL).reshape(-1)["tail"]  # (M,) 16-byte fields, stride 68 bytes
    views = None
    # mode="clip" everywhere: the indices are in range by construction, and with out= a "raise" take
    # would first copy into a buffer.
    for start in range(0, len(flat), _FILL_CHUNK):
        f = flat[start : start + _FILL_CHUNK]
        stop = start + len(f)
        rows = out[start:stop]
        view_angle = f // num_depths  # (point·V + view)·A + angle
        point_idx = view_angle // num_view_angles
        view_angle -= point_idx * num_view_angles  # view·A + angle
        np.take(row_templates, view_angle, axis=0, out=rows, mode="clip")
        tails[start:stop] = np.take(point_tails, point_idx, axis=0, mode="clip").view("V16").reshape(-1)
        mu, off = gather(start, stop, f)  # (n,), (n, 3): angle, depth, width
        np.subtract(SCORE_BASE, mu, out=rows[:, SCORE])
        rows[:, WIDTH] = off[:, 2]
        rows[:, DEPTH] = off[:, 1]
        # The rotation uses the offsets' angle. Labels store k·π/A there, which the template has; any other
        # angle is computed directly.
        angle = off[:, 0] - np.take(grid_angles, view_angle, mode="clip")
        np.abs(angle, out=angle)
        off_grid = angle > ANGLE_TOLERANCE
        if off_grid.any():
            off_grid = np.flatnonzero(off_grid)
            if views is None:
                views = generate_views(num_views)
            towards = -views[view_angle[off_grid] // num_angles]
            direct = viewpoint_to_matrix(towards, off[off_grid, 0].astype(np.float64))
            rows[off_grid, ROTATION] = np.matmul(x_rot, direct).astype(np.float32).reshape(-1, 9)


def object_grasps(
    label: GraspLabelArrays,
    pose: ArrayLike,
    collision: np.ndarray | None = None,
    fric_coef_thresh: float = DEFAULT_FRIC_COEF_THRESH,
    obj_id: int = -1,
    return_label_index: bool = False,
) -> np.ndarray | tuple[np.ndarray, np.ndarray]:
    """6D grasps of one object in the camera frame.

    Parameters
    ----------
    label : GraspLabelArrays
        ``points (Np, 3)``, ``offsets (Np, V, A, D, 3)``, ``scores (Np, V, A, D)`` (e.g.
        ``rgtools.graspnet.read_grasp_label``); its self-collision flags are not used (as in graspnetAPI).
    pose : (4, 4) float
        ``T_cam←obj`` of this frame.
    collision : (Np, V, A, D) bool or None
        Scene collision flags of this object; None keeps all.
    fric_coef_thresh : float
        Keep ``0 < μ ≤ fric_coef_thresh``.
    obj_id : int
        Written into the object-id column.
    return_label_index : bool
        Also return each row's flat index into the label arrays.

    Returns
    -------
    grasps : (M, 17) float32
        Rows in C order over (point, view, angle, depth).
    label_index : (M,) int64, only with ``return_label_index``
        ``np.ravel_multi_index((point, view, angle, depth), scores.shape)`` of each row.
    """
    collision = None if collision is None else np.asarray(collision)
    _check_label(label, collision)
    pose = _check_pose(pose)
    flat = select_label_grasps(label.scores, collision, fric_coef_thresh)
    grasps = np.empty((len(flat), GRASP_ARRAY_LEN), dtype=np.float32)
    _fill_rows(grasps, flat, label.points, label.scores.shape, pose, obj_id, _label_gather(label),
               label.offsets.dtype)
    return (grasps, flat) if return_label_index else grasps


class GraspCandidateArrays(Protocol):
    """What :func:`candidate_grasps` reads: the label entries of one object that pass the friction filter
    (``rgtools.formats.GraspCandidates`` fits; :func:`label_candidates` makes the arrays)."""

    label_shape: tuple[int, int, int, int]
    """(Np, V, A, D) of the label grid."""
    points: np.ndarray
    """(Np, 3) float: grasp points, metres, object frame."""
    flat: np.ndarray
    """(M,) uint32 or int64: ascending C-order flat indices into the grid of the entries kept."""
    mu: np.ndarray
    """(M,) float: their friction coefficients μ (in the label's dtype)."""
    offsets: np.ndarray
    """(M, 3) float: their in-plane angle (rad), depth (m), width (m) (in the label's dtype)."""


def flat_index_dtype(size: int) -> np.dtype:
    """The smallest flat-index dtype for a grid of ``size`` entries: uint32 below 2**32, else int64."""
    return np.dtype(np.uint32) if size <= np.iinfo(np.uint32).max + 1 else np.dtype(np.int64)


def label_candidates(
    label: GraspLabelArrays, fric_coef_thresh: float = DEFAULT_FRIC_COEF_THRESH
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The entries of a label that :func:`object_grasps` can ever keep: ``0 < μ ≤ fric_coef_thresh``.

    One pass over the whole (Np, V, A, D) grid, done once per object; every frame then needs only these.

    Returns
    -------
    flat : (M,) uint32 or int64
        Ascending flat indices (:func:`flat_index_dtype` of the grid size).
    mu : (M,) float
        μ of each entry, in the dtype of ``label.scores``.
    offsets : (M, 3) float
        Angle, depth, width of each entry, in the dtype of ``label.offsets``.
    """
    shape = _check_label(label, None)
    parts = _selected_parts(label.scores, None, fric_coef_thresh)
    flat = np.concatenate(parts) if parts else np.zeros(0, dtype=np.int64)
    del parts
    mu, offsets = _label_gather(label)(0, len(flat), flat)
    return flat.astype(flat_index_dtype(math.prod(shape))), mu, offsets


def candidate_grasps(
    candidates: GraspCandidateArrays,
    pose: ArrayLike,
    collision: np.ndarray | None = None,
    obj_id: int = -1,
) -> tuple[np.ndarray, np.ndarray]:
    """:func:`object_grasps` (with ``return_label_index``) from an object's candidates instead of its label.

    The same rows, bit for bit, as ``object_grasps(label, pose, collision, fric_coef_thresh, obj_id)`` when
    the candidates are ``label_candidates(label, fric_coef_thresh)``; the collision flags are read only at
    the candidates' indices, so the cost grows with the candidates, not with the (Np, V, A, D) grid.

    Parameters
    ----------
    candidates : GraspCandidateArrays
    pose : (4, 4) float
        ``T_cam←obj`` of this frame.
    collision : (Np, V, A, D) bool or None
        Scene collision flags of this object; None keeps all candidates.
    obj_id : int
        Written into the object-id column.

    Returns
    -------
    grasps : (M, 17) float32
        Rows in C order over (point, view, angle, depth).
    label_index : (M,) int64
        Each row's flat index into the label grid.
    """
    shape = tuple(int(x) for x in candidates.label_shape)
    pose = _check_pose(pose)
    cand_flat, cand_mu, cand_offsets = candidates.flat, candidates.mu, candidates.offsets
    if collision is None:
        flat = cand_flat.astype(np.int64)

        def gather(start: int, stop: int, f: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
            return cand_mu[start:stop], cand_offsets[start:stop]
    else:
        collision = np.asarray(collision)
        if collision.shape != shape:
            raise ValueError(f"collision must have the label shape {shape}, found shape {collision.shape}")
        hit = np.take(np.ascontiguousarray(collision, dtype=bool).reshape(-1), cand_flat, mode="clip")
        keep = np.flatnonzero(~hit)  # (M,) int64: positions among the candidates
        del hit
        flat = np.take(cand_flat, keep).astype(np.int64)

        def gather(start: int, stop: int, f: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
            k = keep[start:stop]
            return np.take(cand_mu, k), np.take(cand_offsets, k, axis=0)
    grasps = np.empty((len(flat), GRASP_ARRAY_LEN), dtype=np.float32)
    _fill_rows(grasps, flat, candidates.points, shape, pose, obj_id, gather, cand_offsets.dtype)  # type: ignore[arg-type]
    return grasps, flat


def _check_pose(pose: ArrayLike) -> np.ndarray:
    pose = np.asarray(pose, dtype=np.float64)
    if pose.shape != (4, 4):
        raise ValueError(f"pose must be (4, 4), found shape {pose.shape}")
    return pose


def _load_madvise() -> Callable[[int, int, int], int] | None:
    """libc ``madvise`` on Linux (None elsewhere or when it cannot be loaded)."""
    if not sys.platform.startswith("linux") or not hasattr(mmap, "MADV_HUGEPAGE"):
        return None
    try:
        madvise = ctypes.CDLL(None, use_errno=True).madvise
    except (OSError, AttributeError):
        return None
    madvise.argtypes = [ctypes.c_void_p, ctypes.c_size_t, ctypes.c_int]
    madvise.restype = ctypes.c_int
    return madvise


_madvise = _load_madvise()


def _advise_huge_pages(array: np.ndarray) -> bool:
    """Advise the memory mappings that hold ``array``'s buffer as transparent huge pages (Linux).

    Only whole anonymous mappings are advised, never part of one: a mapping split by a partial advice
    could no longer be grown in place by realloc (mremap), so a later ``resize`` would copy the buffer and
    hold it twice. The advice carries over when the mapping grows. Returns whether it was given.
    """
    if _madvise is None or array.nbytes == 0:
        return False
    start = array.ctypes.data
    stop = start + array.nbytes
    first = last = None
    try:
        with open("/proc/self/maps") as maps:
            for line in maps:
                fields = line.split()
                low, high = (int(x, 16) for x in fields[0].split("-"))
                if high <= start:
                    continue
                if low >= stop:
                    break
                if len(fields) > 5 or (last is not None and low != last):  # named (heap, file) or a hole
                    return False
                first = low if first is None else first
                last = high
    except (OSError, ValueError, IndexError):
        return False
    if first is None or last is None or first > start or last < stop:
        return False
    return _madvise(first, last - first, mmap.MADV_HUGEPAGE) == 0


class _GrowingArray:
    """A C-contiguous array that grows along axis 0 in place, without ever holding two copies.

    ``ndarray.resize`` reallocates; for a block this large realloc moves its pages (mremap) instead of
    copying them. The buffer is advised as transparent huge pages once it is large (2 MiB pages: ~500×
    fewer page faults while the new rows are first written).
    """

    def __init__(self, row_shape: tuple[int, ...], dtype: type):
        self.array = np.empty((0, *row_shape), dtype=dtype)
        self._row_nbytes = self.array.itemsize * math.prod(row_shape)
        self._huge = False

    def grow(self, length: int) -> np.ndarray:
        """Grow to ``length`` rows; returns the new rows (zeros or uninitialised)."""
        start = len(self.array)
        shape = (length, *self.array.shape[1:])
        if start == 0 and length * self._row_nbytes >= _HUGE_PAGE_MIN_BYTES:
            # A fresh block, advised before its pages are touched; numpy's own advice on it leaves the
            # first page out, so without ours (False) drop it and let realloc make an unsplit one.
            fresh = np.empty(shape, dtype=self.array.dtype)
            if _advise_huge_pages(fresh):
                self.array, self._huge = fresh, True
                return fresh
            del fresh
        self.array.resize(shape, refcheck=False)
        if not self._huge and self.array.nbytes >= _HUGE_PAGE_MIN_BYTES:
            self._huge = _advise_huge_pages(self.array)  # for the rows still to come
        return self.array[start:]


SceneObject = tuple[int, GraspLabelArrays, ArrayLike, "np.ndarray | None"]
"""``(obj_id, label, pose T_cam←obj (4, 4), collision (Np, V, A, D) bool or None)``."""


def scene_grasps(
    objects: Iterable[SceneObject],
    fric_coef_thresh: float = DEFAULT_FRIC_COEF_THRESH,
    return_label_index: bool = False,
) -> GraspGroup | tuple[GraspGroup, np.ndarray]:
    """Concatenated :func:`object_grasps` of a stream of objects, holding one object's labels at a time.

    Parameters
    ----------
    objects : iterable of (obj_id, label, pose, collision)
        Consumed lazily; pass a generator that reads each label when asked so that only one is in memory.
    fric_coef_thresh : float
    return_label_index : bool
        Also return, per row, the flat index of the grasp in its object's label arrays.

    Returns
    -------
    grasps : GraspGroup
        (M, 17) float32, objects in the order given.
    label_index : (M,) int64, only with ``return_label_index``
        See :func:`object_grasps`; the object is the row's object-id column.
    """
    out = _GrowingArray((GRASP_ARRAY_LEN,), np.float32)
    index = _GrowingArray((), np.int64)
    for item in objects:
        obj_id, label, pose, collision = item
        del item
        collision = None if collision is None else np.asarray(collision)
        _check_label(label, collision)
        parts = _selected_parts(label.scores, collision, fric_coef_thresh)
        end = len(out.array) + sum(len(part) for part in parts)
        if return_label_index:  # the flat indices are the label index: concatenated straight into it
            flat = index.grow(end)
            if parts:
                np.concatenate(parts, out=flat)
        else:
            flat = np.concatenate(parts) if parts else np.zeros(0, dtype=np.int64)
        del parts
        _fill_rows(out.grow(end), flat, label.points, label.scores.shape, _check_pose(pose), int(obj_id),
                   _label_gather(label), label.offsets.dtype)
        log.debug("object %d: %d grasps", obj_id, len(flat))
        del label, collision, flat  # drop this object's labels before the next one is read
    group = GraspGroup(out.array)
    return (group, index.array) if return_label_index else group


def load_scene_grasps(
    root: str | Path,
    scene_id: int,
    camera: str,
    ann_id: int,
    fric_coef_thresh: float = DEFAULT_FRIC_COEF_THRESH,
    obj_ids: Iterable[int] | None = None,
    return_label_index: bool = False,
) -> GraspGroup | tuple[GraspGroup, np.ndarray]:
    """Scene grasps of one frame of a GraspNet-1Billion root (graspnetAPI ``loadGrasp(format='6d')``).

    Reads the frame's annotation (object ids and ``T_cam←obj``), then for each object in turn its grasp
    label and its scene collision array (object ``i`` of the annotation pairs with ``arr_i``, as in
    graspnetAPI), so that only one object's labels are in memory at a time.

    Parameters
    ----------
    root : path
        Dataset root.
    scene_id, camera, ann_id
        The frame (``camera`` is ``"kinect"`` or ``"realsense"``).
    fric_coef_thresh : float
        Keep ``0 < μ ≤ fric_coef_thresh``.
    obj_ids : iterable of int or None
        Only these objects (others in the frame are skipped); None = all.
    return_label_index : bool
        Also return each row's flat (point, view, angle, depth) index into its object's label arrays.

    Returns
    -------
    grasps : GraspGroup
        (M, 17) float32, camera frame of the frame, objects in annotation order.
    label_index : (M,) int64, only with ``return_label_index``
    """
    from rgtools import graspnet  # the format module; imported here so the maths never needs it

    annotation = graspnet.frame_path(root, scene_id, camera, "annotations", ann_id)
    frame_obj_ids, poses = graspnet.read_annotation(annotation)
    wanted = None if obj_ids is None else {int(i) for i in obj_ids}

    def objects():
        for i, obj_id in enumerate(np.asarray(frame_obj_ids).tolist()):
            if wanted is not None and obj_id not in wanted:
                continue
            label = graspnet.read_grasp_label(root, obj_id, collision=False)
            collision = graspnet.read_collision_label(root, scene_id, i)
            if collision.shape != label.scores.shape:
                raise DataError(
                    graspnet.collision_label_path(root, scene_id),
                    f"arr_{i} has shape {collision.shape}, expected {label.scores.shape} "
                    f"like the grasp label of object {obj_id} ({annotation.name} object {i})",
                )
            yield obj_id, label, poses[i], collision
            del label, collision

    return scene_grasps(objects(), fric_coef_thresh, return_label_index)
