"""Template views and the view + in-plane angle → rotation map of the GraspNet labels.

A grasp label indexes (point, view, angle, depth). The view is one of 300 Fibonacci-lattice directions on
the unit sphere pointing from the grasp point towards the viewpoint; the approach is −view. The rotation of
(approach a, angle θ) is ``R = R2·R1`` with ``R2 = [x̂ ŷ ẑ]``, ``x̂ = a/|a|``, ``ŷ ∝ (−a_y, a_x, 0)`` (or
(0, 1, 0) when that is zero), ``ẑ = x̂ × ŷ``, and ``R1`` the rotation by θ about x (graspnetAPI
``batch_viewpoint_params_to_matrix``).
"""

from __future__ import annotations

import functools

import numpy as np
from numpy.typing import ArrayLike

from rgtools.grasps.columns import NUM_ANGLES, NUM_VIEWS


def generate_views(num_views: int = NUM_VIEWS) -> np.ndarray:
    """The Fibonacci-lattice template views (graspnetAPI ``generate_views``).

    ``z_i = (2i + 1)/N − 1``, ``x_i = √(1 − z_i²)·cos(2π·i·φ)``, ``y_i = √(1 − z_i²)·sin(2π·i·φ)``,
    ``φ = (√5 − 1)/2``.

    Returns
    -------
    views : (num_views, 3) float64
        Unit vectors, object (model) frame, from the grasp point towards the viewpoint.
    """
    i = np.arange(num_views, dtype=np.float64)
    phi = (np.sqrt(5.0) - 1.0) / 2.0
    z = (2.0 * i + 1.0) / num_views - 1.0
    r = np.sqrt(1.0 - z * z)
    views = np.empty((num_views, 3))
    views[:, 0] = r * np.cos(2.0 * np.pi * i * phi)
    views[:, 1] = r * np.sin(2.0 * np.pi * i * phi)
    views[:, 2] = z
    return views


def viewpoint_to_matrix(towards: ArrayLike, angles: ArrayLike) -> np.ndarray:
    """Rotations of approach vectors and in-plane angles, ``R = R2·R1``.

    Parameters
    ----------
    towards : (N, 3) float
        Approach vectors (need not be unit length; must be non-zero), e.g. ``−views``.
    angles : (N,) float
        In-plane rotation about the approach, radians.

    Returns
    -------
    rotations : (N, 3, 3) float32
        Columns are the gripper x (approach), y (closing) and z (height) axes. Computed in float32 for
        float32 input, float64 otherwise.
    """
    a = np.asarray(towards)
    theta = np.asarray(angles)
    if a.ndim != 2 or a.shape[1] != 3:
        raise ValueError(f"towards must be (N, 3), found shape {a.shape}")
    if theta.shape != a.shape[:1]:
        raise ValueError(f"angles must be ({len(a)},), found shape {theta.shape}")
    dtype = np.float32 if a.dtype == np.float32 else np.float64
    out = np.empty((len(a), 3, 3), dtype=np.float32)
    for start in range(0, len(a), _CHUNK):  # chunks keep the temporaries in cache
        stop = start + _CHUNK
        _rotations_into(
            out[start:stop], a[start:stop].astype(dtype, copy=False), theta[start:stop].astype(dtype)
        )
    return out


_CHUNK = 1 << 14


def _rotations_into(out: np.ndarray, a: np.ndarray, theta: np.ndarray) -> None:
    ax, ay, az = a.T.copy()  # contiguous columns: fast arithmetic
    rho2 = ax * ax + ay * ay  # |(-a_y, a_x, 0)|², zero for a vertical approach
    inv_na = 1 / np.sqrt(rho2 + az * az)
    rho = np.sqrt(rho2)
    vertical = rho == 0
    # x̂ = a/|a|; ŷ = (-a_y, a_x, 0)/ρ; ẑ = x̂ × ŷ = (-x_z ŷ_y, x_z ŷ_x, x_x ŷ_y - x_y ŷ_x)
    xx, xy, xz = ax * inv_na, ay * inv_na, az * inv_na
    with np.errstate(divide="ignore", invalid="ignore"):
        inv_rho = 1 / rho
        yx = -ay * inv_rho
        yy = ax * inv_rho
    if vertical.any():  # ŷ = (0, 1, 0), so ẑ = (-x_z, 0, x_x)
        yx[vertical] = 0
        yy[vertical] = 1
    zx = -xz * yy
    zy = xz * yx
    zz = xx * yy - xy * yx

    c = np.cos(theta)
    s = np.sin(theta)
    rows = np.empty((9, len(theta)), dtype=theta.dtype)  # R entries, row-major, one per row
    rows[0], rows[3], rows[6] = xx, xy, xz
    # column 1 = c·ŷ + s·ẑ, column 2 = −s·ŷ + c·ẑ   (ŷ_z = 0)
    rows[1] = c * yx + s * zx
    rows[4] = c * yy + s * zy
    rows[7] = s * zz
    rows[2] = c * zx - s * yx
    rows[5] = c * zy - s * yy
    rows[8] = c * zz
    out.reshape(-1, 9)[:] = rows.T


@functools.lru_cache(maxsize=8)
def template_rotations(num_views: int = NUM_VIEWS, num_angles: int = NUM_ANGLES) -> np.ndarray:
    """Rotation of every (view, angle) pair of the label grid, computed once and cached.

    The angles are ``k·π/num_angles``; the approach of view v is ``−generate_views(num_views)[v]``.

    Returns
    -------
    rotations : (num_views, num_angles, 3, 3) float32, read-only
        Object (model) frame.
    """
    views = generate_views(num_views)
    towards = np.repeat(-views, num_angles, axis=0)
    angles = np.tile(np.arange(num_angles) * (np.pi / num_angles), num_views)
    rotations = viewpoint_to_matrix(towards, angles).reshape(num_views, num_angles, 3, 3)
    rotations.flags.writeable = False
    return rotations


def rotation_angles(rotations_a: ArrayLike, rotations_b: ArrayLike) -> np.ndarray:
    """Geodesic angle between rotations, ``arccos(clip((tr(A·Bᵀ) − 1)/2, −1, 1))``.

    Parameters
    ----------
    rotations_a, rotations_b : (..., 3, 3) float
        Broadcast against each other.

    Returns
    -------
    angles : (...) float64
        Radians in [0, π].
    """
    a = np.asarray(rotations_a, dtype=np.float64)
    b = np.asarray(rotations_b, dtype=np.float64)
    trace = np.sum(a * b, axis=(-2, -1))
    return np.arccos(np.clip((trace - 1.0) / 2.0, -1.0, 1.0))
