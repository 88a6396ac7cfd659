"""Per-object files: models (PLY/OBJ), grasp labels, collision labels and part ground truth."""


from __future__ import annotations

import logging
import re
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from rgtools import fileio
from rgtools.errors import DataError
from rgtools.graspnet.files import (
    _describe,
    _load_npz,
    _require_file,
    _shape_ok,
    _write_npz,
    npz_headers,
)
from rgtools.graspnet.layout import (
    GRASP_LABEL_KEYS,
    PathLike,
    collision_label_path,
    grasp_label_path,
    model_mesh_path,
    model_obj_path,
    part_ground_truth_path,
)
from rgtools.graspnet.sdf import SignedDistanceField, write_model_sdf
from rgtools.validate import MAX_METRES, require_range

__all__ = [  # the public names, re-exported by rgtools.graspnet
    "GraspLabel",
    "read_collision_label",
    "read_collision_labels",
    "read_grasp_label",
    "read_model_mesh",
    "read_model_points",
    "read_part_ground_truth",
    "write_collision_labels",
    "write_grasp_label",
    "write_model",
    "write_part_ground_truth",
]

if TYPE_CHECKING:
    import trimesh

log = logging.getLogger(__name__)

# Models
# ---------------------------------------------------------------------------------------------------


def read_model_mesh(root: PathLike, obj_id: int) -> trimesh.Trimesh:
    """Read ``models/%03d/nontextured.ply`` as a :class:`trimesh.Trimesh` (``process=False``: vertex and
    face order are those of the file, so per-face part labels stay aligned)."""
    import trimesh

    path = model_mesh_path(root, obj_id)
    _require_file(path, "a PLY mesh")
    try:
        mesh = trimesh.load(path, file_type="ply", process=False, force="mesh")
    except Exception as exc:  # trimesh's loaders raise many types
        raise DataError(path, f"malformed PLY mesh ({type(exc).__name__}: {exc})") from exc
    if not isinstance(mesh, trimesh.Trimesh) or len(mesh.vertices) == 0:
        raise DataError(path, "expected a triangle mesh with vertices")
    # metres in the model frame: NaN or a huge coordinate (1e30, a unit error) wrecks every later stage
    require_range(path, "vertices", np.asarray(mesh.vertices), -MAX_METRES, MAX_METRES, "m")
    faces = np.asarray(mesh.faces)
    if faces.size and (faces.min() < 0 or faces.max() >= len(mesh.vertices)):
        raise DataError(path, f"face indices span [{faces.min()}, {faces.max()}], the mesh has "
                              f"{len(mesh.vertices)} vertices")
    return mesh


def read_model_points(root: PathLike, obj_id: int) -> np.ndarray:
    """Vertices of ``models/%03d/nontextured.ply``: (N, 3) float32, metres, model frame."""
    return np.asarray(read_model_mesh(root, obj_id).vertices, dtype=np.float32)


def write_model(root: PathLike, obj_id: int, mesh: trimesh.Trimesh, sdf: SignedDistanceField | None = None) -> None:
    """Write ``models/%03d/nontextured.ply`` (binary PLY), ``textured.obj`` and, given ``sdf``, ``textured.sdf``.

    ``mesh`` is a :class:`trimesh.Trimesh` in metres, model frame. It is exported without processing,
    so vertex and face order are kept (part ground truth refers to face indices). graspnetAPI reads the
    PLY's vertices as the object's point cloud, so ``mesh`` should be dense (:mod:`rgtools.synth.remesh`).
    ``sdf`` (dex-net's signed distance field of the same surface, model frame) is what graspnetAPI's
    evaluator needs besides ``textured.obj``.
    """
    import trimesh

    if not isinstance(mesh, trimesh.Trimesh):
        raise ValueError(f"mesh must be a trimesh.Trimesh, got {type(mesh).__name__}")
    ply = trimesh.exchange.ply.export_ply(mesh, encoding="binary", include_attributes=False)
    obj = trimesh.exchange.obj.export_obj(mesh, include_normals=False, include_color=False,
                                          include_texture=False, write_texture=False)
    fileio.write_bytes(model_mesh_path(root, obj_id), ply)
    fileio.write_text(model_obj_path(root, obj_id), obj)
    if sdf is not None:
        write_model_sdf(root, obj_id, sdf)


# ---------------------------------------------------------------------------------------------------
# Grasp labels and collision labels
# ---------------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class GraspLabel:
    """Grasp labels of one object (``grasp_label/%03d_labels.npz``), model frame.

    Axes: point (Np) × view (V = 300) × in-plane angle (A = 12) × depth (D = 4).

    Attributes
    ----------
    points : (Np, 3) float32
        Grasp centre points, metres.
    offsets : (Np, V, A, D, 3) float32
        (in-plane angle θ rad, depth m, width m).
    scores : (Np, V, A, D) float32
        Raw friction coefficient μ (lower is better; −1 = no force closure).
    collision : (Np, V, A, D) bool or None
        Collision of the gripper with the object itself (None when not loaded).
    """

    obj_id: int
    points: np.ndarray
    offsets: np.ndarray
    scores: np.ndarray
    collision: np.ndarray | None

    @property
    def num_points(self) -> int:
        return int(self.points.shape[0])

    @property
    def grid_shape(self) -> tuple[int, int, int, int]:
        """(Np, V, A, D)."""
        return tuple(self.scores.shape)  # type: ignore[return-value]


def _check_grasp_label_shapes(path: Path, shapes: dict[str, tuple[int, ...]], keys: Sequence[str]) -> None:
    missing = [k for k in keys if k not in shapes]
    if missing:
        raise DataError(path, f"missing array(s) {', '.join(missing)} (found {', '.join(sorted(shapes)) or 'none'})")
    if "points" in shapes and not _shape_ok(shapes["points"], (None, 3)):
        raise DataError(path, f"points has shape {shapes['points']}, expected (Np, 3)")
    grid = shapes.get("scores")
    if grid is None and "offsets" in shapes:
        grid = shapes["offsets"][:-1]
    if grid is not None and len(grid) != 4:
        raise DataError(path, f"scores has shape {grid}, expected (Np, V, A, D)")
    if grid is None:
        return
    np_ = shapes["points"][0] if "points" in shapes else grid[0]
    if grid[0] != np_:
        raise DataError(path, f"scores has {grid[0]} points, points has {np_}")
    if "offsets" in shapes and tuple(shapes["offsets"]) != (*grid, 3):
        raise DataError(path, f"offsets has shape {shapes['offsets']}, expected {(*grid, 3)}")
    if "collision" in shapes and tuple(shapes["collision"]) != tuple(grid):
        raise DataError(path, f"collision has shape {shapes['collision']}, expected {tuple(grid)}")


def read_grasp_label(root: PathLike, obj_id: int, *, collision: bool = True, mmap: bool = True) -> GraspLabel:
    """Read the grasp labels of one object (one file at a time; never load all objects at once).

    Parameters
    ----------
    collision : bool
        Also load the self-collision array (graspnetAPI's ``loadGrasp`` does not use it).
    mmap : bool
        Memory-map arrays that are stored uncompressed in the npz and already have the target dtype
        (read-only views); compressed arrays are inflated into memory.
    """
    path = grasp_label_path(root, obj_id)
    keys = ["points", "offsets", "scores"] + (["collision"] if collision else [])
    headers = npz_headers(path)
    _check_grasp_label_shapes(path, {k: v[0] for k, v in headers.items()}, keys)
    for key in keys:  # dtypes from the headers, before anything large is read
        dtype = headers[key][1]
        if dtype.kind not in ("bu" if key == "collision" else "f"):
            raise DataError(path, f"{key} has dtype {dtype}, expected {'bool' if key == 'collision' else 'float'}")
    arrays = _load_npz(path, keys, mmap=mmap)
    check_grasp_label_values(path, arrays)
    return GraspLabel(
        obj_id=int(obj_id),
        points=arrays["points"].astype(np.float32, copy=False),
        offsets=arrays["offsets"].astype(np.float32, copy=False),
        scores=arrays["scores"].astype(np.float32, copy=False),
        collision=arrays["collision"].astype(bool, copy=False) if collision else None,
    )


def check_grasp_label_values(path: Path, arrays: dict[str, np.ndarray]) -> None:
    """Values a consumer relies on: finite points within reach, finite offsets and scores (NaN scores would
    silently drop every grasp of the object). One vectorised pass per array, in chunks so memory-mapped
    labels are not copied whole."""
    require_range(path, "points", np.asarray(arrays["points"]), -MAX_METRES, MAX_METRES, "m")
    for key in ("offsets", "scores"):
        if key not in arrays:
            continue
        flat = np.asarray(arrays[key]).reshape(-1)
        step = 1 << 24
        bad = sum(int(np.count_nonzero(~np.isfinite(flat[i:i + step]))) for i in range(0, flat.size, step))
        if bad:
            raise DataError(path, f"{key}: {bad} of {flat.size} values are NaN or inf")


def write_grasp_label(root: PathLike, obj_id: int, points: np.ndarray, offsets: np.ndarray,
                      scores: np.ndarray, collision: np.ndarray, *, compress: bool = True,
                      compress_level: int = 6) -> None:
    """Write ``grasp_label/%03d_labels.npz`` (keys points, offsets, scores, collision).

    Parameters
    ----------
    points : (Np, 3) float
        Metres, model frame; stored float32.
    offsets : (Np, V, A, D, 3) float
        (angle rad, depth m, width m); stored float32.
    scores : (Np, V, A, D) float
        Raw μ (−1 = invalid); stored float32.
    collision : (Np, V, A, D) bool
    compress : bool
        Deflate the archive (smaller; uncompressed files can be memory-mapped by the reader).
    compress_level : int
        zlib level when compressing: 6 (numpy's default) is about 3× slower to write than 1 and
        about 25 % smaller on realistic labels.
    """
    arrays = {
        "points": np.asarray(points, dtype=np.float32),
        "offsets": np.asarray(offsets, dtype=np.float32),
        "scores": np.asarray(scores, dtype=np.float32),
        "collision": np.asarray(collision, dtype=bool),
    }
    try:
        _check_grasp_label_shapes(Path("grasp label"), {k: v.shape for k, v in arrays.items()}, GRASP_LABEL_KEYS)
    except DataError as exc:
        raise ValueError(exc.problem) from None
    _write_npz(grasp_label_path(root, obj_id), arrays, compress_level if compress else None)


def _collision_keys(path: Path, names: Iterable[str]) -> list[str]:
    names = list(names)
    if any(not re.fullmatch(r"arr_\d+", n) for n in names):
        bad = next(n for n in names if not re.fullmatch(r"arr_\d+", n))
        raise DataError(path, f"unexpected array {bad!r}, expected arr_0 .. arr_{{n-1}}")
    idx = sorted(int(n[4:]) for n in names)
    if idx != list(range(len(idx))):
        raise DataError(path, f"arrays are not arr_0 .. arr_{len(idx) - 1} (found indices {idx})")
    return [f"arr_{i}" for i in idx]


def read_collision_labels(root: PathLike, scene_id: int) -> list[np.ndarray]:
    """Read ``collision_label/scene_%04d/collision_labels.npz``.

    Returns
    -------
    collisions : list of (Np_k, V, A, D) bool
        One per object, in ``object_id_list.txt`` order (``arr_0``, ``arr_1``, ...; True = collides).
    """
    path = collision_label_path(root, scene_id)
    headers = npz_headers(path)
    keys = _collision_keys(path, headers)
    for k in keys:
        if len(headers[k][0]) != 4:
            raise DataError(path, f"{k} has shape {headers[k][0]}, expected (Np, V, A, D)")
    arrays = _load_npz(path, keys)
    return [arrays[k].astype(bool, copy=False) for k in keys]


def read_collision_label(root: PathLike, scene_id: int, index: int) -> np.ndarray:
    """One object's scene collision array (``arr_<index>``): (Np, V, A, D) bool."""
    path = collision_label_path(root, scene_id)
    arr = _load_npz(path, [f"arr_{int(index)}"])[f"arr_{int(index)}"]
    if arr.ndim != 4:
        raise DataError(path, f"arr_{index} has shape {arr.shape}, expected (Np, V, A, D)")
    return arr.astype(bool, copy=False)


def write_collision_labels(root: PathLike, scene_id: int, collisions: Sequence[np.ndarray], *,
                           compress_level: int = 6) -> None:
    """Write ``collision_label/scene_%04d/collision_labels.npz``: ``arr_k`` = (Np_k, V, A, D) bool of the
    k-th object of ``object_id_list.txt`` (compressed at zlib ``compress_level``)."""
    arrays = [np.asarray(c, dtype=bool) for c in collisions]
    for k, a in enumerate(arrays):
        if a.ndim != 4:
            raise ValueError(f"collision {k} must be (Np, V, A, D), got {a.shape}")
    _write_npz(collision_label_path(root, scene_id), {f"arr_{k}": a for k, a in enumerate(arrays)}, compress_level)


# ---------------------------------------------------------------------------------------------------
# Part ground truth (rgtools extension)
# ---------------------------------------------------------------------------------------------------


def write_part_ground_truth(root: PathLike, obj_id: int, face_labels: np.ndarray, parts: Sequence[str]) -> None:
    """Write ``parts_gt/%03d.npz``.

    Parameters
    ----------
    face_labels : (F,) int
        1-based index into ``parts`` per face of ``nontextured.ply`` (0 = none); stored int16.
    parts : sequence of str
        Part names; stored as a unicode array.
    """
    face_labels = np.asarray(face_labels)
    parts = [str(p) for p in parts]
    if face_labels.ndim != 1 or not np.issubdtype(face_labels.dtype, np.integer):
        raise ValueError(f"face_labels must be (F,) integers, got {_describe(face_labels)}")
    if face_labels.size and (face_labels.min() < 0 or face_labels.max() > len(parts)):
        raise ValueError(f"face_labels must lie in [0, {len(parts)}] (0 = none, 1-based part index)")
    arrays = {"face_labels": face_labels.astype(np.int16),
              "parts": np.array(parts, dtype=str) if parts else np.zeros(0, dtype="<U1")}
    _write_npz(part_ground_truth_path(root, obj_id), arrays, 6)


def read_part_ground_truth(root: PathLike, obj_id: int) -> tuple[np.ndarray, list[str]] | None:
    """Read ``parts_gt/%03d.npz`` -> ``(face_labels (F,) int16, parts list[str])``, or None if absent."""
    path = part_ground_truth_path(root, obj_id)
    if not path.is_file():
        return None
    arrays = _load_npz(path, ["face_labels", "parts"])
    labels, parts = arrays["face_labels"], arrays["parts"]
    if labels.ndim != 1 or not np.issubdtype(labels.dtype, np.integer):
        raise DataError(path, f"face_labels: expected (F,) int16, found {_describe(labels)}")
    if parts.ndim != 1 or parts.dtype.kind != "U":
        raise DataError(path, f"parts: expected a 1-D unicode array, found {_describe(parts)}")
    if labels.size and (labels.min() < 0 or labels.max() > len(parts)):
        raise DataError(path, f"face_labels must lie in [0, {len(parts)}], found [{labels.min()}, {labels.max()}]")
    return labels.astype(np.int16, copy=False), [str(p) for p in parts]


# ---------------------------------------------------------------------------------------------------
