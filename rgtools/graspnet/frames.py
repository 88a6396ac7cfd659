"""Per-frame and per-scene files: images, meta.mat, annotation XML, camera matrices, rect labels, and one frame."""


from __future__ import annotations

import io
import logging
import xml.dom.minidom
import xml.etree.ElementTree as ET
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from rgtools import fileio
from rgtools.errors import DataError
from rgtools.graspnet.files import (
    _decode_png,
    _describe,
    _encode_png,
    _fmt_shape,
    _load_npy,
    _read_bytes,
    _require_file,
    _shape_ok,
)
from rgtools.graspnet.layout import FACTOR_DEPTH, PathLike, camera_file, frame_path
from rgtools.validate import MAX_METRES, iter_text_lines, require_finite, require_poses, require_range

__all__ = [  # the public names, re-exported by rgtools.graspnet
    "Frame",
    "Meta",
    "check_frame_arrays",
    "load_frame",
    "matrix_to_quat_wxyz",
    "quat_wxyz_to_matrix",
    "read_annotation",
    "read_annotation_objects",
    "read_cam0_wrt_table",
    "read_camera_poses",
    "read_camK",
    "read_depth",
    "read_label",
    "read_meta",
    "read_object_id_list",
    "read_rect_labels",
    "read_rgb",
    "read_rs_wrt_kn",
    "write_annotation",
    "write_cam0_wrt_table",
    "write_camera_poses",
    "write_camK",
    "write_depth",
    "write_label",
    "write_meta",
    "write_object_id_list",
    "write_rect_labels",
    "write_rgb",
    "write_rs_wrt_kn",
]

log = logging.getLogger(__name__)

# Images
# ---------------------------------------------------------------------------------------------------


def read_rgb(path: PathLike) -> np.ndarray:
    """Read ``rgb/%04d.png``.

    Returns
    -------
    rgb : (H, W, 3) uint8
        Channels in R, G, B order.
    """
    path = Path(path)
    img = _decode_png(path, "an 8-bit RGB PNG")
    if img.ndim != 3 or img.shape[2] != 3 or img.dtype != np.uint8:
        raise DataError(path, f"expected an 8-bit RGB image (H, W, 3) uint8, found {_describe(img)}")
    return np.ascontiguousarray(img[:, :, ::-1])


def write_rgb(path: PathLike, rgb: np.ndarray) -> None:
    """Write ``rgb`` : (H, W, 3) uint8, R, G, B order, as an 8-bit RGB PNG."""
    rgb = np.asarray(rgb)
    if rgb.ndim != 3 or rgb.shape[2] != 3 or rgb.dtype != np.uint8:
        raise ValueError(f"rgb must be (H, W, 3) uint8, got {_describe(rgb)}")
    _encode_png(Path(path), np.ascontiguousarray(rgb[:, :, ::-1]))


def read_depth(path: PathLike) -> np.ndarray:
    """Read ``depth/%04d.png``.

    Returns
    -------
    depth_mm : (H, W) uint16
        Millimetres; 0 = invalid.
    """
    path = Path(path)
    img = _decode_png(path, "a 16-bit depth PNG")
    if img.ndim != 2 or img.dtype != np.uint16:
        raise DataError(path, f"expected a 16-bit single-channel depth image (H, W) uint16, found {_describe(img)}")
    return img


def write_depth(path: PathLike, depth_mm: np.ndarray) -> None:
    """Write ``depth_mm`` : (H, W) uint16 millimetres (or integers in [0, 65535]) as a 16-bit PNG."""
    depth_mm = np.asarray(depth_mm)
    if depth_mm.ndim != 2 or not np.issubdtype(depth_mm.dtype, np.integer):
        raise ValueError(f"depth must be (H, W) integer millimetres, got {_describe(depth_mm)}")
    if depth_mm.dtype != np.uint16:
        if depth_mm.size and (depth_mm.min() < 0 or depth_mm.max() > 65535):
            raise ValueError("depth values must lie in [0, 65535] mm")
        depth_mm = depth_mm.astype(np.uint16)
    _encode_png(Path(path), depth_mm)


def read_label(path: PathLike) -> np.ndarray:
    """Read ``label/%04d.png`` (8- or 16-bit).

    Returns
    -------
    label : (H, W) uint16
        obj_id + 1 per pixel; 0 = background.
    """
    path = Path(path)
    img = _decode_png(path, "a single-channel label PNG")
    if img.ndim != 2 or img.dtype not in (np.uint8, np.uint16):
        raise DataError(path, f"expected a single-channel 8- or 16-bit label image (H, W), found {_describe(img)}")
    return img.astype(np.uint16, copy=False)


def write_label(path: PathLike, label: np.ndarray) -> None:
    """Write ``label`` : (H, W) int, obj_id + 1 per pixel (0 = background).

    The PNG is 8-bit when every value is ≤ 255 (object ids ≤ 254, as in GraspNet-1Billion), else 16-bit.
    """
    label = np.asarray(label)
    if label.ndim != 2 or not np.issubdtype(label.dtype, np.integer):
        raise ValueError(f"label must be (H, W) integers, got {_describe(label)}")
    top = int(label.max()) if label.size else 0
    if label.size and int(label.min()) < 0 or top > 65535:
        raise ValueError("label values must lie in [0, 65535]")
    _encode_png(Path(path), label.astype(np.uint8 if top <= 255 else np.uint16))


# ---------------------------------------------------------------------------------------------------
# Poses: meta.mat and annotation XML
# ---------------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Meta:
    """Contents of ``meta/%04d.mat``.

    Attributes
    ----------
    poses : (N, 4, 4) float64
        ``T_cam_i<-obj`` of each object, metres.
    obj_ids : (N,) int64
        0-based object ids (``cls_indexes - 1``), same order as ``poses``.
    intrinsics : (3, 3) float64
        Camera matrix K.
    factor_depth : float
        Depth png units per metre (1000).
    """

    poses: np.ndarray
    obj_ids: np.ndarray
    intrinsics: np.ndarray
    factor_depth: float


def _homogeneous(rt: np.ndarray) -> np.ndarray:
    """(N, 3, 4) [R | t] -> (N, 4, 4) float64."""
    out = np.zeros((rt.shape[0], 4, 4))
    out[:, :3, :] = rt
    out[:, 3, 3] = 1.0
    return out


def read_meta(path: PathLike) -> Meta:
    """Read ``meta/%04d.mat`` (keys ``poses`` (3, 4, N), ``cls_indexes`` (1, N), ``intrinsic_matrix``,
    ``factor_depth``)."""
    import scipy.io

    path = Path(path)
    _require_file(path, "a MATLAB meta file")
    try:
        mat = scipy.io.loadmat(path)
    except Exception as exc:  # scipy raises ValueError, TypeError, OSError, MatReadError...
        raise DataError(path, f"truncated or malformed .mat file ({type(exc).__name__}: {exc})") from exc
    missing = [k for k in ("poses", "cls_indexes", "intrinsic_matrix", "factor_depth") if k not in mat]
    if missing:
        raise DataError(path, f"missing key(s) {', '.join(missing)}")
    cls = np.asarray(mat["cls_indexes"])
    if cls.ndim > 2 or (cls.ndim == 2 and min(cls.shape) > 1) or not np.issubdtype(cls.dtype, np.number):
        raise DataError(path, f"cls_indexes has shape {cls.shape}, expected (1, N)")
    cls = cls.reshape(-1)
    if cls.size and not np.all(cls == np.round(cls)):
        raise DataError(path, "cls_indexes are not integers")
    n = cls.size
    poses = np.asarray(mat["poses"])
    if poses.ndim == 2 and n == 1:
        poses = poses[:, :, None]
    if poses.shape != (3, 4, n) or not np.issubdtype(poses.dtype, np.number):
        raise DataError(path, f"poses is {_describe(poses)}, expected float (3, 4, {n}) for {n} objects")
    K = np.asarray(mat["intrinsic_matrix"])
    if K.shape != (3, 3) or not np.issubdtype(K.dtype, np.number):
        raise DataError(path, f"intrinsic_matrix is {_describe(K)}, expected float (3, 3)")
    fd = np.asarray(mat["factor_depth"]).reshape(-1)
    if fd.size != 1 or not np.issubdtype(fd.dtype, np.number):
        raise DataError(path, f"factor_depth is {_describe(fd)}, expected one number")
    poses = np.moveaxis(poses.astype(np.float64), 2, 0)
    require_poses(path, "poses", poses)
    if cls.size and cls.min() < 1:
        raise DataError(path, f"cls_indexes must be ≥ 1 (obj_id + 1), found {int(cls.min())}")
    K = K.astype(np.float64)
    _check_intrinsics(path, "intrinsic_matrix", K)
    if not (np.isfinite(fd[0]) and fd[0] > 0):
        raise DataError(path, f"factor_depth must be a positive number, found {fd[0]}")
    return Meta(
        poses=_homogeneous(poses),
        obj_ids=cls.astype(np.int64) - 1,
        intrinsics=K,
        factor_depth=float(fd[0]),
    )


def _check_intrinsics(path: Path, name: str, K: np.ndarray) -> None:
    """A pinhole camera matrix: finite, fx and fy > 0 (a zero focal length divides by zero downstream)."""
    require_finite(path, name, K)
    if not (K[0, 0] > 0 and K[1, 1] > 0):
        raise DataError(path, f"{name}: focal lengths fx = {K[0, 0]:g}, fy = {K[1, 1]:g}, expected > 0")


def _check_poses(poses: np.ndarray, n: int | None = None) -> np.ndarray:
    poses = np.asarray(poses, dtype=np.float64)
    if poses.ndim != 3 or poses.shape[1:] != (4, 4) or (n is not None and poses.shape[0] != n):
        want = f"({n}, 4, 4)" if n is not None else "(N, 4, 4)"
        raise ValueError(f"poses must be {want}, got {poses.shape}")
    return poses


def write_meta(path: PathLike, poses: np.ndarray, obj_ids: Sequence[int] | np.ndarray,
               intrinsics: np.ndarray, factor_depth: float = FACTOR_DEPTH) -> None:
    """Write ``meta/%04d.mat`` exactly as GraspNet-1Billion stores it.

    Parameters
    ----------
    poses : (N, 4, 4) float
        ``T_cam_i<-obj``; stored as ``poses`` (3, 4, N) float32.
    obj_ids : (N,) int
        0-based ids; stored as ``cls_indexes`` (1, N) int64 = obj_ids + 1.
    intrinsics : (3, 3) float
        Stored as ``intrinsic_matrix`` float64.
    factor_depth : float
        Stored as ``factor_depth`` (1, 1) float64.
    """
    import scipy.io

    obj_ids = np.asarray(obj_ids, dtype=np.int64).reshape(-1)
    poses = _check_poses(poses, obj_ids.size)
    K = np.asarray(intrinsics, dtype=np.float64)
    if K.shape != (3, 3):
        raise ValueError(f"intrinsics must be (3, 3), got {K.shape}")
    mat = {
        "poses": np.ascontiguousarray(np.moveaxis(poses[:, :3, :], 0, 2).astype(np.float32)),
        "cls_indexes": (obj_ids + 1).reshape(1, -1),
        "intrinsic_matrix": K,
        "factor_depth": np.array([[float(factor_depth)]], dtype=np.float64),
    }
    buf = io.BytesIO()
    scipy.io.savemat(buf, mat)
    fileio.write_bytes(path, _MAT_HEADER + buf.getvalue()[len(_MAT_HEADER):])


#: The 116-byte descriptive text of a MAT 5 header. scipy writes "Created on: <now>" there, so two runs
#: of ``rgtools synth`` would differ in every meta.mat; a fixed text makes the files byte-reproducible.
_MAT_HEADER = b"MATLAB 5.0 MAT-file Platform: posix, Created by: rgtools".ljust(116, b" ")


def quat_wxyz_to_matrix(quats: np.ndarray) -> np.ndarray:
    """Rotation matrices of quaternions, normalised first.

    Parameters
    ----------
    quats : (N, 4) float
        w, x, y, z; need not be unit length (not zero).

    Returns
    -------
    rotations : (N, 3, 3) float64
    """
    from scipy.spatial.transform import Rotation

    q = np.asarray(quats, dtype=np.float64).reshape(-1, 4)
    if len(q) == 0:
        return np.zeros((0, 3, 3))
    return Rotation.from_quat(q[:, [1, 2, 3, 0]]).as_matrix()  # scipy: x y z w, normalised by from_quat


def matrix_to_quat_wxyz(rotations: np.ndarray) -> np.ndarray:
    """Unit quaternions (w, x, y, z) with w ≥ 0 of rotation matrices ``(N, 3, 3)`` -> ``(N, 4)`` float64."""
    from scipy.spatial.transform import Rotation

    rotations = np.asarray(rotations, dtype=np.float64)
    if len(rotations) == 0:
        return np.zeros((0, 4))
    xyzw = Rotation.from_matrix(rotations).as_quat()
    q = xyzw[:, [3, 0, 1, 2]]
    q[q[:, 0] < 0] *= -1.0
    return q


def _floats(text: str | None, n: int) -> list[float]:
    parts = (text or "").split()
    if len(parts) != n:
        raise ValueError(f"expected {n} numbers, found {len(parts)}")
    return [float(p) for p in parts]


def read_annotation_objects(path: PathLike) -> tuple[np.ndarray, np.ndarray, list[str], list[str]]:
    """Like :func:`read_annotation`, also returning each object's ``obj_name`` and ``obj_path`` text."""
    path = Path(path)
    data = _read_bytes(path, "an annotation XML file")
    try:
        top = ET.fromstring(data)
    except ET.ParseError as exc:
        raise DataError(path, f"truncated or malformed XML ({exc})") from exc
    ids, positions, quats, names, paths = [], [], [], [], []
    for i, obj in enumerate(top):
        # graspnetAPI reads the children by position: obj_id, obj_name, obj_path, pos_in_world, ori_in_world
        if len(obj) < 5:
            raise DataError(path, f"object {i} has {len(obj)} children, expected 5 "
                                  "(obj_id, obj_name, obj_path, pos_in_world, ori_in_world)")
        try:
            ids.append(int((obj[0].text or "").strip()))
            positions.append(_floats(obj[3].text, 3))
            quats.append(_floats(obj[4].text, 4))
        except ValueError as exc:
            raise DataError(path, f"object {i}: malformed values ({exc})") from exc
        names.append((obj[1].text or "").strip())
        paths.append((obj[2].text or "").strip())
    q = np.array(quats, dtype=np.float64).reshape(-1, 4)
    t = np.array(positions, dtype=np.float64).reshape(-1, 3)
    finite = np.isfinite(q).all(axis=1) & np.isfinite(t).all(axis=1)
    if not finite.all():
        raise DataError(path, f"object {int(np.argmin(finite))}: NaN or inf in pos_in_world / ori_in_world")
    norms = np.linalg.norm(q, axis=1)
    if np.any(norms < 1e-6):
        raise DataError(path, f"object {int(np.argmax(norms < 1e-6))}: zero quaternion in ori_in_world")
    require_range(path, "pos_in_world", t, -MAX_METRES, MAX_METRES, "m")
    if len(ids) and min(ids) < 0:
        raise DataError(path, f"object {ids.index(min(ids))}: negative obj_id {min(ids)}")
    poses = np.tile(np.eye(4), (len(ids), 1, 1))
    poses[:, :3, :3] = quat_wxyz_to_matrix(q)
    poses[:, :3, 3] = t
    return np.array(ids, dtype=np.int64), poses, names, paths


def read_annotation(path: PathLike) -> tuple[np.ndarray, np.ndarray]:
    """Read ``annotations/%04d.xml``.

    Children of each ``<obj>`` are read by position (as graspnetAPI does); the quaternion (w x y z)
    is normalised.

    Returns
    -------
    obj_ids : (N,) int64
        0-based object ids, file order.
    poses : (N, 4, 4) float64
        ``T_cam_i<-obj``, metres.
    """
    obj_ids, poses, _, _ = read_annotation_objects(path)
    return obj_ids, poses


def write_annotation(path: PathLike, obj_ids: Sequence[int] | np.ndarray, poses: np.ndarray,
                     names: Sequence[str] | None = None, paths: Sequence[str] | None = None) -> None:
    """Write ``annotations/%04d.xml`` as graspnetAPI's ``xmlWriter`` does.

    Each ``<obj>`` gets ``obj_id``, ``obj_name``, ``obj_path``, ``pos_in_world`` (x y z, '%.4f') and
    ``ori_in_world`` (w x y z, '%.4f', w ≥ 0) in that order; minidom pretty-print, 4-space indent, no
    blank lines.

    Parameters
    ----------
    obj_ids : (N,) int
        0-based object ids.
    poses : (N, 4, 4) float
        ``T_cam_i<-obj``, metres.
    names, paths : N str, optional
        Defaults ``"%03d.ply"`` and ``"models/%03d/nontextured.ply"``.
    """
    obj_ids = [int(i) for i in np.asarray(obj_ids).reshape(-1)]
    poses = _check_poses(poses, len(obj_ids))
    names = list(names) if names is not None else [f"{i:03d}.ply" for i in obj_ids]
    paths = list(paths) if paths is not None else [f"models/{i:03d}/nontextured.ply" for i in obj_ids]
    if len(names) != len(obj_ids) or len(paths) != len(obj_ids):
        raise ValueError("names and paths must have one entry per object")
    quats = matrix_to_quat_wxyz(poses[:, :3, :3])
    top = ET.Element("scene")
    for k, obj_id in enumerate(obj_ids):
        obj = ET.SubElement(top, "obj")
        ET.SubElement(obj, "obj_id").text = str(obj_id)
        ET.SubElement(obj, "obj_name").text = names[k]
        ET.SubElement(obj, "obj_path").text = paths[k]
        t = poses[k, :3, 3]
        ET.SubElement(obj, "pos_in_world").text = "{:.4f} {:.4f} {:.4f}".format(*t)
        ET.SubElement(obj, "ori_in_world").text = "{:.4f} {:.4f} {:.4f} {:.4f}".format(*quats[k])
    pretty = xml.dom.minidom.parseString(ET.tostring(top)).toprettyxml(indent="    ")
    text = "".join(line for line in pretty.splitlines(True) if line.strip())
    fileio.write_text(path, text)


# ---------------------------------------------------------------------------------------------------
# Per-scene files: camera matrices and poses, object list
# ---------------------------------------------------------------------------------------------------


def _read_matrix_npy(path: Path, expected: tuple[int | None, ...], what: str) -> np.ndarray:
    arr = _load_npy(path, what)
    if not _shape_ok(arr.shape, expected) or not np.issubdtype(arr.dtype, np.number):
        raise DataError(path, f"expected {what} {_fmt_shape(expected, 'F')} float, found {_describe(arr)}")
    arr = arr.astype(np.float64, copy=False)
    if not np.all(np.isfinite(arr)):
        raise DataError(path, f"{what} contain NaN or inf")
    if arr.shape[-2:] == (4, 4) and not np.allclose(arr[..., 3, :], [0, 0, 0, 1], atol=1e-6):
        bad = int(np.argmax(~np.isclose(arr.reshape(-1, 4, 4)[:, 3, :], [0, 0, 0, 1], atol=1e-6).all(axis=1)))
        raise DataError(path, f"{what}: matrix {bad} has last row {arr.reshape(-1, 4, 4)[bad, 3].tolist()}, "
                              "expected [0, 0, 0, 1] (homogeneous transforms)")
    if arr.shape[-2:] == (4, 4):
        require_poses(path, what, arr)
    elif arr.shape == (3, 3):
        _check_intrinsics(path, what, arr)
    return arr


def _write_npy(path: PathLike, arr: np.ndarray) -> None:
    fileio.write_with(path, lambda f: np.save(f, arr, allow_pickle=False))


def _write_matrix_npy(path: PathLike, arr: np.ndarray, shape: tuple[int, int], name: str) -> None:
    """Write one float64 matrix of ``shape``; a wrong shape is a ValueError naming ``name``."""
    arr = np.asarray(arr, dtype=np.float64)
    if arr.shape != shape:
        raise ValueError(f"{name} must be {shape}, got {arr.shape}")
    _write_npy(path, arr)


def read_camK(path: PathLike) -> np.ndarray:
    """Read ``camK.npy`` -> (3, 3) float64 ``[[fx, 0, cx], [0, fy, cy], [0, 0, 1]]``."""
    return _read_matrix_npy(Path(path), (3, 3), "camera matrix")


def write_camK(path: PathLike, K: np.ndarray) -> None:
    """Write ``camK.npy``: (3, 3) float64."""
    _write_matrix_npy(path, K, (3, 3), "K")


def read_camera_poses(path: PathLike) -> np.ndarray:
    """Read ``camera_poses.npy`` -> (F, 4, 4) float64, ``C_i = T_cam0<-cam_i`` (C_0 = I)."""
    return _read_matrix_npy(Path(path), (None, 4, 4), "camera poses")


def write_camera_poses(path: PathLike, camera_poses: np.ndarray) -> None:
    """Write ``camera_poses.npy``: (F, 4, 4) float64, ``T_cam0<-cam_i``."""
    _write_npy(path, _check_poses(camera_poses))


def read_cam0_wrt_table(path: PathLike) -> np.ndarray:
    """Read ``cam0_wrt_table.npy`` -> (4, 4) float64, ``A = T_table<-cam0``."""
    return _read_matrix_npy(Path(path), (4, 4), "table pose")


def write_cam0_wrt_table(path: PathLike, pose: np.ndarray) -> None:
    """Write ``cam0_wrt_table.npy``: (4, 4) float64, ``T_table<-cam0``."""
    _write_matrix_npy(path, pose, (4, 4), "pose")


def read_rs_wrt_kn(path: PathLike) -> np.ndarray:
    """Read ``rs_wrt_kn.npy`` -> (F, 4, 4) float64 (realsense pose w.r.t. the kinect, per frame)."""
    return _read_matrix_npy(Path(path), (None, 4, 4), "realsense-to-kinect poses")


def write_rs_wrt_kn(path: PathLike, poses: np.ndarray) -> None:
    """Write ``rs_wrt_kn.npy``: (F, 4, 4) float64."""
    _write_npy(path, _check_poses(poses))


def read_object_id_list(path: PathLike) -> np.ndarray:
    """Read ``object_id_list.txt`` -> (N,) int64 0-based ids, file order (= collision label order)."""
    path = Path(path)
    ids = []
    for lineno, line in iter_text_lines(path, "a text file of object ids, one per line"):
        if not line.strip():
            continue
        try:
            ids.append(int(line.strip()))
        except ValueError:
            raise DataError(path, f"line {lineno}: expected an integer object id, found {line.strip()!r}") from None
        if ids[-1] < 0:
            raise DataError(path, f"line {lineno}: negative object id {ids[-1]}")
    return np.array(ids, dtype=np.int64)


def write_object_id_list(path: PathLike, obj_ids: Sequence[int] | np.ndarray) -> None:
    """Write ``object_id_list.txt``: one 0-based id per line."""
    fileio.write_text(path, "".join(f"{int(i)}\n" for i in np.asarray(obj_ids).reshape(-1)))


# ---------------------------------------------------------------------------------------------------
# Rectangle grasps
# ---------------------------------------------------------------------------------------------------


def read_rect_labels(path: PathLike) -> np.ndarray:
    """Read ``rect/%04d.npy``.

    Detects the legacy 6-column format (``rectangle_grasp/``: col 5 = μ, no object id) and converts it:
    score = 1.1 − μ, object id = −1.

    Returns
    -------
    rects : (N, 7) float32
        center x, center y, open x, open y, height (px), score, object id.
    """
    path = Path(path)
    arr = _load_npy(path, "an (N, 7) rectangle-grasp array")
    if arr.ndim == 1 and arr.size == 0:
        arr = arr.reshape(0, 7)
    if arr.ndim != 2 or arr.shape[1] not in (6, 7) or not np.issubdtype(arr.dtype, np.number):
        raise DataError(path, f"expected rectangle grasps (N, 7) float32 (or legacy (N, 6)), found {_describe(arr)}")
    rects = require_finite(path, "rect grasps", arr.astype(np.float32))
    if rects.shape[1] == 6:
        legacy = rects
        rects = np.empty((len(legacy), 7), dtype=np.float32)
        rects[:, :5] = legacy[:, :5]
        rects[:, 5] = np.float32(1.1) - legacy[:, 5]
        rects[:, 6] = -1.0
    return rects


def write_rect_labels(path: PathLike, rects: np.ndarray) -> None:
    """Write ``rect/%04d.npy``: ``rects`` (N, 7) float, stored as float32."""
    rects = np.asarray(rects)
    if rects.ndim != 2 or rects.shape[1] != 7:
        raise ValueError(f"rects must be (N, 7), got {rects.shape}")
    _write_npy(path, rects.astype(np.float32))


# ---------------------------------------------------------------------------------------------------
# One frame
# ---------------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Frame:
    """Everything about one frame of one camera: the one frame type of every stage.

    Poses come from ``meta.mat`` (float32, the precision the stages need; the annotation XML rounds
    them to 4 decimals, which moves part boundaries at grazing angles by a pixel or more). The XML is
    checked against them by ``rgtools check --poses`` and read with :func:`read_annotation`.

    Attributes
    ----------
    rgb : (H, W, 3) uint8, or None when not loaded
    depth : (H, W) uint16, millimetres (0 = invalid), or None when not loaded
    label : (H, W) uint8/uint16, obj_id + 1 (0 = background), or None when not loaded
    meta : Meta
    K : (3, 3) float64, from ``camK.npy``
    obj_ids : (N,) int64, from ``meta.mat`` (``cls_indexes - 1``; the XML's objects, in its order)
    poses : (N, 4, 4) float64, ``T_cam_i<-obj`` from ``meta.mat``
    camera_pose : (4, 4) float64, ``C_i = T_cam0<-cam_i``
    """

    scene_id: int
    camera: str
    ann_id: int
    rgb: np.ndarray | None
    depth: np.ndarray | None
    label: np.ndarray | None
    meta: Meta
    K: np.ndarray
    obj_ids: np.ndarray
    poses: np.ndarray
    camera_pose: np.ndarray


#: The images :func:`load_frame` can read.
FRAME_IMAGES: tuple[str, ...] = ("rgb", "depth", "label")


def load_frame(root: PathLike, scene_id: int, camera: str, ann_id: int,
               images: Sequence[str] = FRAME_IMAGES) -> Frame:
    """Read one frame: the ``images`` asked for (others are None), meta.mat, camK and the camera pose; the
    images read are checked together (:func:`check_frame_arrays`)."""
    unknown = set(images) - set(FRAME_IMAGES)
    if unknown:
        raise ValueError(f"images: unknown {sorted(unknown)}, expected some of {FRAME_IMAGES}")
    cam_poses_path = camera_file(root, scene_id, camera, "camera_poses")
    cam_poses = read_camera_poses(cam_poses_path)
    if not 0 <= ann_id < len(cam_poses):
        raise DataError(cam_poses_path, f"has {len(cam_poses)} poses, frame {ann_id} needs {ann_id + 1}")
    readers = {"rgb": read_rgb, "depth": read_depth, "label": read_label}
    loaded = {k: readers[k](frame_path(root, scene_id, camera, k, ann_id)) if k in images else None
              for k in FRAME_IMAGES}
    meta = read_meta(frame_path(root, scene_id, camera, "meta", ann_id))
    if loaded["label"] is not None:
        check_frame_arrays(root, scene_id, camera, ann_id, label=loaded["label"], depth=loaded["depth"],
                           rgb=loaded["rgb"], obj_ids=meta.obj_ids)
    return Frame(scene_id=int(scene_id), camera=camera, ann_id=int(ann_id), **loaded, meta=meta,
                 K=read_camK(camera_file(root, scene_id, camera, "camK")), obj_ids=meta.obj_ids,
                 poses=meta.poses, camera_pose=cam_poses[ann_id])


def check_frame_arrays(root: PathLike, scene_id: int, camera: str, ann_id: int, *, label: np.ndarray,
                       depth: np.ndarray | None = None, rgb: np.ndarray | None = None,
                       obj_ids: np.ndarray | Sequence[int] | None = None) -> None:
    """The images of one frame agree: depth and RGB have the label's size, and every label value is 0 or
    ``obj_id + 1`` of an object of the frame (a stray value would silently drop or misplace an object mask).

    Raises :class:`DataError` naming the offending file.
    """
    shape = label.shape[:2]
    for kind, img in (("depth", depth), ("rgb", rgb)):
        if img is not None and img.shape[:2] != shape:
            raise DataError(frame_path(root, scene_id, camera, kind, ann_id),
                            f"image is {img.shape[1]}×{img.shape[0]}, the label image is {shape[1]}×{shape[0]}")
    if obj_ids is not None:
        allowed = np.zeros(max(int(label.max(initial=0)), int(np.max(obj_ids, initial=-1)) + 1) + 1, bool)
        allowed[0] = True
        allowed[np.asarray(obj_ids, dtype=np.int64) + 1] = True
        present = np.flatnonzero(np.bincount(label.ravel().astype(np.int64), minlength=len(allowed)))
        extra = present[~allowed[present]]
        if extra.size:
            raise DataError(frame_path(root, scene_id, camera, "label", ann_id),
                            f"label values {extra.tolist()[:5]} are not obj_id + 1 of any object of the frame "
                            f"(objects {np.asarray(obj_ids).tolist()})")


# ---------------------------------------------------------------------------------------------------
