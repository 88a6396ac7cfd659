"""Pinhole camera helpers: intrinsics of the two GraspNet cameras, projection and back-projection.

OpenCV convention: x right, y down, z forward; ``u = fx·X/Z + cx`` is the column, ``v = fy·Y/Z + cy`` the row.
Depth images are uint16 millimetres with 0 = invalid.
"""

from __future__ import annotations

import cv2
import numpy as np
from numpy.typing import ArrayLike

from rgtools.constants import DEPTH_SCALE
from rgtools.errors import ConfigError

IMAGE_WIDTH = 1280
IMAGE_HEIGHT = 720
"""Depth image units per metre."""

CAMERA_INTRINSICS: dict[str, tuple[float, float, float, float]] = {
    "kinect": (631.54864502, 631.20751953, 638.43517329, 366.49904066),
    "realsense": (927.16973877, 927.36688232, 651.31506348, 349.62133789),
}
"""``fx, fy, cx, cy`` of each camera's ``camK.npy`` (what real frames were taken with)."""

HARDCODED_INTRINSICS: dict[str, tuple[float, float, float, float]] = {
    "kinect": (631.55, 631.21, 638.43, 366.50),
    "realsense": (927.17, 927.37, 651.32, 349.62),
}
"""``fx, fy, cx, cy`` hard-coded in graspnetAPI's ``get_camera_intrinsic`` (used by its rect conversions)."""


def camera_matrix(camera: str | ArrayLike, hardcoded_intrinsics: bool = False) -> np.ndarray:
    """The 3×3 intrinsic matrix for a camera name or a given matrix.

    Parameters
    ----------
    camera : str or (3, 3) float
        ``"kinect"`` / ``"realsense"``, or an intrinsic matrix ``[[fx, 0, cx], [0, fy, cy], [0, 0, 1]]``
        (e.g. from ``camK.npy``), returned as float64.
    hardcoded_intrinsics : bool
        With a camera name, use graspnetAPI's rounded hard-coded values instead of the real ``camK``.

    Returns
    -------
    K : (3, 3) float64
    """
    if isinstance(camera, str):
        table = HARDCODED_INTRINSICS if hardcoded_intrinsics else CAMERA_INTRINSICS
        if camera not in table:
            raise ConfigError(f"camera: expected one of {sorted(table)} or a (3, 3) matrix, found {camera!r}")
        fx, fy, cx, cy = table[camera]
        return np.array([[fx, 0.0, cx], [0.0, fy, cy], [0.0, 0.0, 1.0]])
    if hardcoded_intrinsics:
        raise ConfigError(
            "hardcoded_intrinsics=True needs a camera name ('kinect' or 'realsense'), not a matrix"
        )
    K = np.asarray(camera, dtype=np.float64)
    if K.shape != (3, 3):
        raise ValueError(f"camera matrix must be (3, 3), found shape {K.shape}")
    return K


def _fxfycxcy(K: np.ndarray) -> tuple[float, float, float, float]:
    return float(K[0, 0]), float(K[1, 1]), float(K[0, 2]), float(K[1, 2])


def project_points(points: ArrayLike, K: str | ArrayLike) -> np.ndarray:
    """Project camera-frame points to pixels.

    Parameters
    ----------
    points : (N, 3) float
        Metres, camera frame.
    K : (3, 3) float or camera name
        Intrinsics (see :func:`camera_matrix`).

    Returns
    -------
    uv : (N, 2) float, same float dtype as ``points`` (float64 for integer input)
        Column, row. Points with Z ≤ 0 give NaN.
    """
    p = np.asarray(points)
    if p.ndim != 2 or p.shape[1] != 3:
        raise ValueError(f"points must be (N, 3), found shape {p.shape}")
    if not np.issubdtype(p.dtype, np.floating):
        p = p.astype(np.float64)
    fx, fy, cx, cy = _fxfycxcy(camera_matrix(K))
    z = p[:, 2]
    with np.errstate(divide="ignore", invalid="ignore"):
        inv_z = np.where(z > 0, 1 / z, np.nan).astype(p.dtype)
    uv = np.empty((len(p), 2), dtype=p.dtype)
    uv[:, 0] = p[:, 0] * inv_z * fx + cx
    uv[:, 1] = p[:, 1] * inv_z * fy + cy
    return uv


def pixels_to_points(uv: ArrayLike, z: ArrayLike, K: str | ArrayLike) -> np.ndarray:
    """Back-project pixels at given depths: ``X = z(u − cx)/fx``, ``Y = z(v − cy)/fy``, ``Z = z``.

    Parameters
    ----------
    uv : (N, 2) float
        Column, row (pixels).
    z : (N,) float
        Depth along the optical axis, metres.
    K : (3, 3) float or camera name

    Returns
    -------
    points : (N, 3) float64
        Metres, camera frame.
    """
    uv = np.asarray(uv, dtype=np.float64)
    z = np.broadcast_to(np.asarray(z, dtype=np.float64), uv.shape[:1])
    fx, fy, cx, cy = _fxfycxcy(camera_matrix(K))
    points = np.empty((len(uv), 3))
    points[:, 0] = (uv[:, 0] - cx) * z / fx
    points[:, 1] = (uv[:, 1] - cy) * z / fy
    points[:, 2] = z
    return points


def depth_to_points(depth_mm: ArrayLike, K: str | ArrayLike, depth_scale: float = DEPTH_SCALE) -> np.ndarray:
    """Point cloud of a depth image (graspnetAPI ``loadScenePointCloud``).

    Parameters
    ----------
    depth_mm : (H, W) uint16
        Depth image in millimetres (``depth_scale`` units per metre); 0 = invalid.
    K : (3, 3) float or camera name

    Returns
    -------
    points : (H, W, 3) float32
        Metres, camera frame; invalid pixels give (0, 0, 0). ``points[v, u]`` is pixel column u, row v.
    """
    depth = np.asarray(depth_mm)
    if depth.ndim != 2:
        raise ValueError(f"depth image must be (H, W), found shape {depth.shape}")
    fx, fy, cx, cy = _fxfycxcy(camera_matrix(K))
    h, w = depth.shape
    z = depth.astype(np.float32) / np.float32(depth_scale)
    u = (np.arange(w, dtype=np.float32) - np.float32(cx)) / np.float32(fx)
    v = (np.arange(h, dtype=np.float32) - np.float32(cy)) / np.float32(fy)
    points = np.empty((h, w, 3), dtype=np.float32)
    np.multiply(z, u[None, :], out=points[..., 0])
    np.multiply(z, v[:, None], out=points[..., 1])
    points[..., 2] = z
    return points


def inpaint_depth(depth: np.ndarray) -> np.ndarray:
    """Fill the invalid pixels (0, negative or not finite) of a depth image as GR-ConvNet's reference does.

    The one inpainting of rgtools: the shard reader (``--depth-fill inpaint``) and the Cornell export use it.

    ``DepthImage.inpaint`` of skumra/robotic-grasping: a 1-pixel reflected border (OpenCV's inpainting
    mishandles the image edge), the image scaled into [-1, 1] as float32, ``cv2.inpaint`` with Navier-Stokes
    and radius 1, border removed, scale restored.

    Parameters
    ----------
    depth : (H, W) float, metres (any unit works: the result has the same unit)

    Returns
    -------
    (H, W) float32 with no invalid pixel left (valid pixels unchanged); all zeros when every pixel is invalid.
    """
    d = np.asarray(depth, dtype=np.float32)
    missing = ~(np.isfinite(d) & (d > 0))
    if not missing.any():
        return d.copy()
    if missing.all():
        return np.zeros_like(d)
    d = np.where(missing, np.float32(0), d)
    padded = cv2.copyMakeBorder(d, 1, 1, 1, 1, cv2.BORDER_DEFAULT)
    mask = cv2.copyMakeBorder(missing.astype(np.uint8), 1, 1, 1, 1, cv2.BORDER_DEFAULT)
    scale = float(np.abs(padded).max())
    filled = cv2.inpaint(padded / np.float32(scale), mask, 1, cv2.INPAINT_NS)
    # Valid pixels keep their exact value (the reference's scale round trip changes them by float rounding).
    return np.where(missing, filled[1:-1, 1:-1] * np.float32(scale), d).astype(np.float32)
