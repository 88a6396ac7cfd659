"""Rectangle grasps: 6D ↔ rect conversion, corners, angles, and exact polygon IoU.

A rect row is ``[center_x, center_y, open_x, open_y, height, score, object_id]`` in pixels (x = column,
y = row): ``open`` is where one jaw sits, so the opening is ``2·|open − center|`` px and the jaw edges are
perpendicular to ``open − center``; ``height`` is the jaw thickness in px.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from rgtools.constants import DEPTH_SCALE
from rgtools.grasps.camera import camera_matrix
from rgtools.grasps.columns import (
    APPROACH_THRESH,
    DEPTH,
    DEPTH_BASE,
    GRASP_ARRAY_LEN,
    GRASP_HEIGHT,
    HEIGHT,
    OBJECT_ID,
    RECT_ARRAY_LEN,
    RECT_GRASP_DEPTH,
    RECT_HEIGHT,
    RECT_OBJECT_ID,
    RECT_SCORE,
    ROTATION,
    SCORE,
    TRANSLATION,
    WIDTH,
)

_EPS = 1e-8


def _r(row: int, col: int) -> int:
    """Column of rotation entry R[row, col] in a 6D grasp row."""
    return ROTATION.start + 3 * row + col


_T = TRANSLATION.start


def _grasp_array(grasps: ArrayLike) -> np.ndarray:
    g = np.asarray(getattr(grasps, "array", grasps))
    if g.ndim != 2 or g.shape[1] != GRASP_ARRAY_LEN:
        raise ValueError(f"grasps must be (N, {GRASP_ARRAY_LEN}), found shape {g.shape}")
    return g


def _rect_array(rects: ArrayLike) -> np.ndarray:
    r = np.asarray(getattr(rects, "array", rects))
    if r.shape[-1:] != (RECT_ARRAY_LEN,):
        raise ValueError(f"rects must be (..., {RECT_ARRAY_LEN}), found shape {r.shape}")
    return r


def grasps_to_rects(
    grasps: ArrayLike,
    camera: str | ArrayLike,
    approach_thresh: float = APPROACH_THRESH,
    hardcoded_intrinsics: bool = False,
) -> tuple[np.ndarray, np.ndarray]:
    """Project 6D grasps to rectangle grasps (graspnetAPI ``to_rect_grasp_group``).

    Keeps grasps with ``R[2, 0] > approach_thresh`` (approach close to the camera +z). Key points in the
    gripper frame ``k0 = (−0.02, 0, 0)``, ``k1 = (−0.02, −w/2, 0)``, ``k2/k3 = (−0.02, −w/2, ±0.01)`` are
    moved to the camera (``R·k + t``) and projected: ``center = π(k0)``, ``open = π(k1)``,
    ``height = |π(k2) − π(k3)|``. Nothing is clipped to the image.

    Parameters
    ----------
    grasps : (N, 17) float or GraspGroup
        Camera frame.
    camera : (3, 3) float or camera name
        Intrinsics; a name uses its real ``camK`` values (see :func:`camera_matrix`).
    approach_thresh : float
    hardcoded_intrinsics : bool
        With a camera name, use graspnetAPI's hard-coded intrinsics (bit-compatible with its rect labels).

    Returns
    -------
    rects : (M, 7) float32
        Pixels; score and object id copied.
    kept : (M,) int64
        Index of each rect's grasp in ``grasps``.
    """
    g = _grasp_array(grasps)
    if g.dtype not in (np.float32, np.float64):
        g = g.astype(np.float64)
    K = camera_matrix(camera, hardcoded_intrinsics)
    dtype = g.dtype.type
    intrinsics = tuple(dtype(v) for v in (K[0, 0], K[1, 1], K[0, 2], K[1, 2]))
    num = len(g)
    chunk = max(1, min(_CHUNK, num))
    work = np.empty((10, chunk), dtype=dtype)
    picked = np.empty((chunk, GRASP_ARRAY_LEN), dtype=dtype)  # the kept rows of a chunk
    approach = g[:, _r(2, 0)]
    if not (approach[:chunk] > approach_thresh).all():
        # Filtered grasps (most real ones): find the kept rows first, then convert only those, gathered
        # chunk by chunk (no copy of all kept grasps).
        kept = np.flatnonzero(approach > approach_thresh)
        rects = np.empty((len(kept), RECT_ARRAY_LEN), dtype=np.float32)
        for start in range(0, len(kept), chunk):
            rows = kept[start : start + chunk]
            block = np.take(g, rows, axis=0, out=picked[: len(rows)], mode="clip")
            _grasps_to_rects_into(rects[start : start + len(rows)], block, intrinsics, work[:, : len(rows)])
        return rects, kept
    # The first chunk is all kept, so probably all are: one pass, each chunk filtered as it is converted
    # (reading the filter column brings the chunk into cache; a separate filter pass would read all of the
    # grasps from memory twice). A chunk with rejected rows converts only its kept rows, and the rects are
    # cut to size at the end (in place).
    rects = np.empty((num, RECT_ARRAY_LEN), dtype=np.float32)
    keep = np.empty(chunk, dtype=bool)
    parts = []
    done = 0
    for start in range(0, num, chunk):
        block = g[start : start + chunk]
        np.greater(approach[start : start + chunk], approach_thresh, out=keep[: len(block)])
        if keep[: len(block)].all():
            parts.append(np.arange(start, start + len(block)))
        else:
            rows = np.flatnonzero(keep[: len(block)])
            block = np.take(block, rows, axis=0, out=picked[: len(rows)], mode="clip")
            parts.append(rows + start)
        _grasps_to_rects_into(rects[done : done + len(block)], block, intrinsics, work[:, : len(block)])
        done += len(block)
    if done < num:
        rects.resize((done, RECT_ARRAY_LEN), refcheck=False)  # realloc to a smaller size: no copy
    kept = np.concatenate(parts) if len(parts) > 1 else (parts[0] if parts else np.arange(0))
    return rects, kept


_CHUNK = 1 << 15
"""Grasps per chunk: the chunk's rows (2.2 MB in float32) and temporaries (1.3 MB) stay in cache."""


def _grasps_to_rects_into(rects: np.ndarray, g: np.ndarray, intrinsics: tuple, work: np.ndarray) -> None:
    """Rects (n, 7) of the grasp rows ``g`` (n, 17), computed in the dtype of ``g`` and ``work`` (10, n).

    Each grasp column is read once, straight from the rows (a transposed copy would cost as much as
    these strided reads, ~1 ns per value, and then be read again); everything else is contiguous
    arithmetic into ``work`` or straight into a rect column, with no temporary arrays.
    """
    fx, fy, cx, cy = intrinsics
    dtype = g.dtype.type
    x0, y0, z0, x1, y1, z1, t0, t1, du, dv = work
    base = dtype(DEPTH_BASE)
    half_h = dtype(GRASP_HEIGHT / 2)

    def project(x: np.ndarray, z: np.ndarray, f: np.generic, c: np.generic, out: np.ndarray) -> None:
        """``out = x / z · f + c``."""
        np.divide(x, z, out=t0)
        np.multiply(t0, f, out=t0)
        np.add(t0, c, out=out)

    # k0 = t − 0.02·a (a = R[:, 0], the approach)
    np.subtract(g[:, _T], np.multiply(base, g[:, _r(0, 0)], out=t0), out=x0)
    np.subtract(g[:, _T + 1], np.multiply(base, g[:, _r(1, 0)], out=t0), out=y0)
    np.subtract(g[:, _T + 2], np.multiply(base, g[:, _r(2, 0)], out=t0), out=z0)
    project(x0, z0, fx, cx, rects[:, 0])
    project(y0, z0, fy, cy, rects[:, 1])
    # k1 = k0 − w/2·b (b = R[:, 1], the closing direction)
    half_w = np.multiply(g[:, WIDTH], dtype(0.5), out=t1)
    np.subtract(x0, np.multiply(half_w, g[:, _r(0, 1)], out=t0), out=x1)
    np.subtract(y0, np.multiply(half_w, g[:, _r(1, 1)], out=t0), out=y1)
    np.subtract(z0, np.multiply(half_w, g[:, _r(2, 1)], out=t0), out=z1)
    project(x1, z1, fx, cx, rects[:, 2])
    project(y1, z1, fy, cy, rects[:, 3])
    # height = |π(k1 + d) − π(k1 − d)|, d = 0.01·ẑ (ẑ = R[:, 2]), in closed form (fewer operations, less
    # float32 rounding): x2/z2 − x3/z3 = 2(d_x·z1 − x1·d_z)/(z1² − d_z²), the same for y
    dz = np.multiply(half_h, g[:, _r(2, 2)], out=x0)
    np.multiply(np.multiply(half_h, g[:, _r(0, 2)], out=t0), z1, out=du)
    du -= np.multiply(x1, dz, out=t0)
    du *= fx
    np.multiply(np.multiply(half_h, g[:, _r(1, 2)], out=t0), z1, out=dv)
    dv -= np.multiply(y1, dz, out=t0)
    dv *= fy
    height = np.multiply(du, du, out=du)
    height += np.multiply(dv, dv, out=dv)
    np.sqrt(height, out=height)
    np.multiply(z1, z1, out=t0)
    t0 -= np.multiply(dz, dz, out=t1)
    np.abs(t0, out=t0)
    np.divide(2, t0, out=t0)
    np.multiply(height, t0, out=rects[:, RECT_HEIGHT])
    rects[:, RECT_SCORE] = g[:, SCORE]
    rects[:, RECT_OBJECT_ID] = g[:, OBJECT_ID]


def rects_to_grasps(
    rects: ArrayLike,
    depth_mm: ArrayLike,
    camera: str | ArrayLike,
    hardcoded_intrinsics: bool = False,
    depth_scale: float = DEPTH_SCALE,
) -> tuple[np.ndarray, np.ndarray]:
    """Top-down 6D grasps from rectangles and a depth image (graspnetAPI ``RectGraspGroup.to_grasp_group``).

    The depth ``d`` is the depth image at the rounded centre pixel. Centre, open point and the upper point
    ``center + rot90(unit(open − center))·height/2`` are back-projected at depth ``d``; then
    ``t = C``, ``width = 2|O − C|``, ``height = 2|U − C|``, ``depth = 0.02`` and
    ``R = [(0, 0, 1), unit(O − C), unit(U − C)]`` (columns). A 6D → rect → 6D round trip gives the grasp
    turned 180° about its approach, with its point moved to the depth surface at the finger base.

    Parameters
    ----------
    rects : (N, 7) float or RectGraspGroup
        Pixels.
    depth_mm : (H, W) uint16
        Depth image, millimetres (``depth_scale`` units per metre), 0 = invalid.
    camera : (3, 3) float or camera name
    hardcoded_intrinsics : bool
        With a camera name, use graspnetAPI's hard-coded intrinsics.

    Returns
    -------
    grasps : (M, 17) float32
        Camera frame. Rects whose centre pixel is outside the image or has no depth, or whose width or
        height is zero, are dropped.
    kept : (M,) int64
        Index of each grasp's rect in ``rects``.
    """
    r = _rect_array(rects).astype(np.float64)
    if r.ndim != 2:
        raise ValueError(f"rects must be (N, {RECT_ARRAY_LEN}), found shape {r.shape}")
    depth = np.asarray(depth_mm)
    if depth.ndim != 2:
        raise ValueError(f"depth image must be (H, W), found shape {depth.shape}")
    K = camera_matrix(camera, hardcoded_intrinsics)
    fx, fy, cx, cy = K[0, 0], K[1, 1], K[0, 2], K[1, 2]
    center, open_ = r[:, 0:2], r[:, 2:4]
    half_h = r[:, RECT_HEIGHT] / 2
    axis = open_ - center
    axis_len = np.linalg.norm(axis, axis=1)
    with np.errstate(divide="ignore", invalid="ignore"):
        unit = axis / axis_len[:, None]
    upper = center + np.stack([-unit[:, 1], unit[:, 0]], axis=1) * half_h[:, None]
    col = np.round(center[:, 0])
    row = np.round(center[:, 1])
    inside = (col >= 0) & (col < depth.shape[1]) & (row >= 0) & (row < depth.shape[0])
    d = np.zeros(len(r))
    d[inside] = depth[row[inside].astype(np.intp), col[inside].astype(np.intp)] / depth_scale
    valid = inside & (np.abs(d) > _EPS) & (axis_len > _EPS) & (half_h > _EPS)
    valid &= np.linalg.norm(upper - open_, axis=1) > _EPS
    kept = np.flatnonzero(valid)
    d, center, open_, upper, r = d[kept], center[kept], open_[kept], upper[kept], r[kept]

    def back_project(uv: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        return d * (uv[:, 0] - cx) / fx, d * (uv[:, 1] - cy) / fy

    c_x, c_y = back_project(center)
    o_x, o_y = back_project(open_)
    u_x, u_y = back_project(upper)
    o_x, o_y, u_x, u_y = o_x - c_x, o_y - c_y, u_x - c_x, u_y - c_y  # O − C and U − C (same depth, z = 0)
    o_len = np.hypot(o_x, o_y)
    u_len = np.hypot(u_x, u_y)

    grasps = np.zeros((len(kept), GRASP_ARRAY_LEN), dtype=np.float32)
    grasps[:, SCORE] = r[:, RECT_SCORE]
    grasps[:, WIDTH] = 2 * o_len
    grasps[:, HEIGHT] = 2 * u_len
    grasps[:, DEPTH] = RECT_GRASP_DEPTH
    rot = np.zeros((len(kept), 3, 3))
    rot[:, 2, 0] = 1.0
    rot[:, 0, 1], rot[:, 1, 1] = o_x / o_len, o_y / o_len
    rot[:, 0, 2], rot[:, 1, 2] = u_x / u_len, u_y / u_len
    grasps[:, ROTATION] = rot.reshape(-1, 9)
    grasps[:, TRANSLATION] = np.stack([c_x, c_y, d], axis=1)
    grasps[:, OBJECT_ID] = r[:, RECT_OBJECT_ID]
    return grasps, kept


# --- corners and angles ----------------------------------------------------------------------------------


def rect_corners(rects: ArrayLike) -> np.ndarray:
    """Corners of rectangle grasps (graspnetAPI ``to_opencv_image``).

    ``a = open − center``, ``n = (−a_y, a_x)/|a|·height/2``; corners ``c+n+a, c+n−a, c−n−a, c−n+a``. The jaw
    edges are corners 1–2 and 3–0. A rect with ``open == center`` gives four copies of the centre.

    Parameters
    ----------
    rects : (..., 7) float

    Returns
    -------
    corners : (..., 4, 2) float64
        Pixels (x, y).
    """
    r = _rect_array(rects).astype(np.float64)
    c = r[..., 0:2]
    a = r[..., 2:4] - c
    length = np.linalg.norm(a, axis=-1, keepdims=True)
    scale = np.divide(r[..., 4:5] / 2, length, out=np.zeros_like(length), where=length > 0)
    n = np.stack([-a[..., 1], a[..., 0]], axis=-1) * scale
    return np.stack([c + n + a, c + n - a, c - n - a, c - n + a], axis=-2)


def wrap_angle(angles: ArrayLike) -> np.ndarray:
    """Map angles to (−π/2, π/2] with period π (a rectangle and its 180° turn are the same grasp).

    Parameters
    ----------
    angles : (...) float
        Radians.

    Returns
    -------
    wrapped : (...) float64
    """
    a = np.asarray(angles, dtype=np.float64)
    wrapped = np.pi / 2 - np.mod(np.pi / 2 - a, np.pi)
    return np.where(wrapped <= -np.pi / 2, wrapped + np.pi, wrapped)


def rect_angles(rects: ArrayLike) -> np.ndarray:
    """Rectangle angle ``atan2(open_y − center_y, open_x − center_x)`` wrapped to (−π/2, π/2].

    Returns
    -------
    angles : (...) float64
        Radians; pixel y points down, so a positive angle turns clockwise on screen.
    """
    r = _rect_array(rects).astype(np.float64)
    return wrap_angle(np.arctan2(r[..., 3] - r[..., 1], r[..., 2] - r[..., 0]))


def angle_difference(a: ArrayLike, b: ArrayLike) -> np.ndarray:
    """π-periodic absolute difference between rectangle angles.

    Returns
    -------
    difference : (...) float64
        Radians in [0, π/2] (broadcast of ``a`` and ``b``).
    """
    d = np.mod(np.asarray(a, dtype=np.float64) - np.asarray(b, dtype=np.float64), np.pi)
    return np.minimum(d, np.pi - d)


def rect_widths(rects: ArrayLike) -> np.ndarray:
    """Jaw opening ``2·|open − center|`` in pixels, (...) float64."""
    r = _rect_array(rects).astype(np.float64)
    return 2 * np.hypot(r[..., 2] - r[..., 0], r[..., 3] - r[..., 1])


def rect_from_center_angle(
    cx: ArrayLike,
    cy: ArrayLike,
    angle: ArrayLike,
    width_px: ArrayLike,
    height_px: ArrayLike,
    score: ArrayLike = 1.0,
    obj_id: ArrayLike = -1,
) -> np.ndarray:
    """Rect rows from a centre, an angle and sizes (what 2D grasp detectors predict).

    ``open = center + (cos θ, sin θ)·width/2``. All arguments broadcast to a common (N,) shape.

    Returns
    -------
    rects : (N, 7) float32
    """
    cx, cy, angle, width_px, height_px, score, obj_id = np.broadcast_arrays(
        *(
            np.atleast_1d(np.asarray(v, dtype=np.float64))
            for v in (cx, cy, angle, width_px, height_px, score, obj_id)
        )
    )
    if cx.ndim != 1:
        raise ValueError(f"rect_from_center_angle takes scalars or (N,) arrays, found shape {cx.shape}")
    half = width_px / 2
    return np.stack(
        [cx, cy, cx + np.cos(angle) * half, cy + np.sin(angle) * half, height_px, score, obj_id], axis=1
    ).astype(np.float32)


# --- polygon intersection over union ------------------------------------------------------------------


def _cross(ax: np.ndarray, ay: np.ndarray, bx: np.ndarray, by: np.ndarray) -> np.ndarray:
    return ax * by - ay * bx


def _signed_area(poly: np.ndarray) -> np.ndarray:
    x, y = poly[..., 0], poly[..., 1]
    return 0.5 * np.sum(x * np.roll(y, -1, axis=-1) - np.roll(x, -1, axis=-1) * y, axis=-1)


def _points_in_convex(points: np.ndarray, poly: np.ndarray, tol: np.ndarray) -> np.ndarray:
    """(P, Q) bool: point q of ``points`` (P, Q, 2) lies in the CCW convex ``poly`` (P, V, 2) (boundary incl.)."""
    start = poly[:, None, :, :]  # (P, 1, V, 2)
    edge = np.roll(poly, -1, axis=1)[:, None] - start
    rel = points[:, :, None, :] - start  # (P, Q, V, 2)
    side = _cross(edge[..., 0], edge[..., 1], rel[..., 0], rel[..., 1])
    return np.all(side >= -tol[:, None, None], axis=-1)


def _intersection_area(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Area of the intersection of CCW convex polygons a, b (P, V, 2) float64."""
    num = len(a)
    scale = np.maximum(np.abs(a).max(axis=(1, 2)), np.abs(b).max(axis=(1, 2))) + 1.0
    tol = 1e-9 * scale * scale
    a_in_b = _points_in_convex(a, b, tol)
    b_in_a = _points_in_convex(b, a, tol)
    # every edge of a against every edge of b: a_i + s·ea_i = b_j + t·eb_j with s, t in [0, 1]
    ea = np.roll(a, -1, axis=1) - a
    eb = np.roll(b, -1, axis=1) - b
    pa, da = a[:, :, None, :], ea[:, :, None, :]  # (P, V, 1, 2)
    pb, db = b[:, None, :, :], eb[:, None, :, :]  # (P, 1, V, 2)
    denom = _cross(da[..., 0], da[..., 1], db[..., 0], db[..., 1])
    w = pb - pa
    with np.errstate(divide="ignore", invalid="ignore"):
        s = _cross(w[..., 0], w[..., 1], db[..., 0], db[..., 1]) / denom
        t = _cross(w[..., 0], w[..., 1], da[..., 0], da[..., 1]) / denom
    e = 1e-12
    hit = (np.abs(denom) > tol[:, None, None]) & (s >= -e) & (s <= 1 + e) & (t >= -e) & (t <= 1 + e)
    s = np.where(hit, s, 0.0)
    crossings = (pa + s[..., None] * da).reshape(num, -1, 2)
    points = np.concatenate([a, b, crossings], axis=1)  # (P, 2V + V², 2)
    valid = np.concatenate([a_in_b, b_in_a, hit.reshape(num, -1)], axis=1)
    points = np.where(valid[..., None], points, 0.0)
    count = valid.sum(axis=1)
    centroid = points.sum(axis=1) / np.maximum(count, 1)[:, None]
    rel = points - centroid[:, None, :]
    angle = np.where(valid, np.arctan2(rel[..., 1], rel[..., 0]), np.inf)
    order = np.argsort(angle, axis=1)
    ordered = np.take_along_axis(points, order[..., None], axis=1)
    # invalid slots (sorted last) repeat the last valid point: zero-length edges add no area
    last = np.minimum(np.arange(points.shape[1])[None, :], np.maximum(count - 1, 0)[:, None])
    ordered = np.take_along_axis(ordered, last[..., None], axis=1)
    area = np.abs(_signed_area(ordered))
    return np.where(count >= 3, area, 0.0)


def polygon_iou(polygons_a: ArrayLike, polygons_b: ArrayLike, chunk: int = 1 << 15) -> np.ndarray:
    """Exact intersection over union of convex polygons (e.g. rectangle corners), pair by pair.

    The intersection of two convex polygons is the convex hull of the vertices of each that lie in the
    other plus the crossings of their edges; these points are ordered by angle about their centroid and the
    area is the shoelace sum. Pairs whose bounding boxes do not overlap are 0 without further work.

    Parameters
    ----------
    polygons_a, polygons_b : (..., V, 2) float
        Convex polygons with vertices in order (either orientation); the leading shapes broadcast.
    chunk : int
        Pairs computed at once (bounds temporary memory).

    Returns
    -------
    iou : (...) float64
        In [0, 1]; 0 where the union has no area.
    """
    a = np.asarray(polygons_a, dtype=np.float64)
    b = np.asarray(polygons_b, dtype=np.float64)
    if a.shape[-1:] != (2,) or b.shape[-1:] != (2,) or a.ndim < 2 or b.ndim < 2:
        raise ValueError(f"polygons must be (..., V, 2), found shapes {a.shape} and {b.shape}")
    a, b = np.broadcast_arrays(a, b)
    out_shape = a.shape[:-2]
    a = a.reshape(-1, *a.shape[-2:])
    b = b.reshape(-1, *b.shape[-2:])
    area_a = _signed_area(a)
    area_b = _signed_area(b)
    a = np.where((area_a < 0)[:, None, None], a[:, ::-1], a)  # counter-clockwise
    b = np.where((area_b < 0)[:, None, None], b[:, ::-1], b)
    area_a, area_b = np.abs(area_a), np.abs(area_b)
    overlap = np.all((a.min(axis=1) <= b.max(axis=1)) & (b.min(axis=1) <= a.max(axis=1)), axis=1)
    overlap &= (area_a > 0) & (area_b > 0)
    inter = np.zeros(len(a))
    pairs = np.flatnonzero(overlap)
    for start in range(0, len(pairs), chunk):
        sel = pairs[start : start + chunk]
        inter[sel] = _intersection_area(a[sel], b[sel])
    inter = np.minimum(inter, np.minimum(area_a, area_b))
    union = area_a + area_b - inter
    iou = np.divide(inter, union, out=np.zeros_like(union), where=union > 0)
    return iou.reshape(out_shape)


def rect_iou(rects_a: ArrayLike, rects_b: ArrayLike) -> np.ndarray:
    """Exact IoU of rectangle grasps as rotated rectangles (:func:`rect_corners` + :func:`polygon_iou`).

    Pairs broadcast: ``rect_iou(a, b)`` for (N, 7) and (N, 7) gives (N,); ``rect_iou(a[:, None], b[None])``
    gives the (N, M) matrix.

    Parameters
    ----------
    rects_a, rects_b : (..., 7) float

    Returns
    -------
    iou : (...) float64
    """
    return polygon_iou(rect_corners(rects_a), rect_corners(rects_b))
