"""Selection maths in pure NumPy: project points with the browser's camera, test them against a rectangle,
a lasso or a brush stroke, keep only the visible ones (z-buffer), and pick the point under a click.

Screen coordinates are viser's: normalised to [0, 1]², (0, 0) at the top-left, u to the right, v down, a
pixel centre at ``(px + 0.5) / width``. The camera is viser's client camera: ``wxyz`` = R_world←camera,
``position`` = camera centre, OpenCV axes (x right, y down, z forward), ``fov`` the vertical field of view
in radians, ``aspect`` = width / height. Points are in the world frame, metres.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

#: Selection modes of every tool: add to / subtract from / replace the current selection.
MODES = ("add", "subtract", "replace")


def quat_to_matrix(wxyz: np.ndarray) -> np.ndarray:
    """(3, 3) float64 rotation of a unit quaternion w x y z (normalised here)."""
    w, x, y, z = np.asarray(wxyz, dtype=np.float64) / np.linalg.norm(wxyz)
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
        [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
        [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
    ])


def matrix_to_quat(rotation: np.ndarray) -> np.ndarray:
    """(4,) w x y z of a (3, 3) rotation matrix (w ≥ 0)."""
    m = np.asarray(rotation, dtype=np.float64)
    t = np.trace(m)
    if t > 0:
        s = 2.0 * np.sqrt(1.0 + t)
        q = [0.25 * s, (m[2, 1] - m[1, 2]) / s, (m[0, 2] - m[2, 0]) / s, (m[1, 0] - m[0, 1]) / s]
    else:
        i = int(np.argmax(np.diag(m)))
        j, k = (i + 1) % 3, (i + 2) % 3
        s = 2.0 * np.sqrt(1.0 + m[i, i] - m[j, j] - m[k, k])
        q = [0.0] * 4
        q[0] = (m[k, j] - m[j, k]) / s
        q[1 + i] = 0.25 * s
        q[1 + j] = (m[j, i] + m[i, j]) / s
        q[1 + k] = (m[k, i] + m[i, k]) / s
    q = np.array(q)
    return q if q[0] >= 0 else -q


@dataclass(frozen=True)
class Camera:
    """A pinhole view as the browser sees it (viser client camera + canvas size).

    Attributes
    ----------
    wxyz : (4,) float
        R_world←camera as a quaternion w x y z (OpenCV camera axes).
    position : (3,) float
        Camera centre in the world, metres.
    fov : float
        Vertical field of view, radians.
    image_width, image_height : int
        Canvas size in pixels (aspect = width / height).
    """

    wxyz: tuple[float, float, float, float]
    position: tuple[float, float, float]
    fov: float
    image_width: int
    image_height: int

    @property
    def aspect(self) -> float:
        return self.image_width / self.image_height

    @property
    def rotation(self) -> np.ndarray:
        """(3, 3) R_world←camera."""
        return quat_to_matrix(np.asarray(self.wxyz))

    @property
    def pixel_angle(self) -> float:
        """Radians per pixel at the image centre (``2 tan(fov/2) / height``)."""
        return 2.0 * np.tan(self.fov / 2.0) / self.image_height

    @classmethod
    def from_viser(cls, handle) -> Camera:
        """Snapshot of a ``viser.CameraHandle`` (read it inside a callback, after the first camera message)."""
        return cls(tuple(float(x) for x in handle.wxyz), tuple(float(x) for x in handle.position),
                   float(handle.fov), int(handle.image_width), int(handle.image_height))

    @classmethod
    def looking_at(cls, eye, target, up=(0.0, 0.0, 1.0), fov: float = np.deg2rad(60.0),
                   image_width: int = 640, image_height: int = 480) -> Camera:
        """A camera at ``eye`` looking at ``target`` with ``up`` pointing up on screen (-y of OpenCV)."""
        eye, target, up = (np.asarray(v, dtype=np.float64) for v in (eye, target, up))
        z = target - eye
        z /= np.linalg.norm(z)
        x = np.cross(z, up)
        if np.linalg.norm(x) < 1e-9:  # looking along up: pick any perpendicular
            x = np.cross(z, [1.0, 0.0, 0.0] if abs(z[0]) < 0.9 else [0.0, 1.0, 0.0])
        x /= np.linalg.norm(x)
        y = np.cross(z, x)
        rotation = np.stack([x, y, z], axis=1)
        return cls(tuple(matrix_to_quat(rotation)), tuple(eye), float(fov), int(image_width), int(image_height))


def project(points: np.ndarray, camera: Camera) -> tuple[np.ndarray, np.ndarray]:
    """Project world points into normalised screen coordinates.

    Parameters
    ----------
    points : (N, 3) float
        World frame, metres.
    camera : Camera

    Returns
    -------
    uv : (N, 2) float32
        (u, v) in [0, 1]² for points in view (0,0 top-left); meaningless where ``depth <= 0``.
    depth : (N,) float32
        Camera-frame z, metres (> 0 in front of the camera).
    """
    pts = np.asarray(points, dtype=np.float32)
    return project_columns((pts[:, 0], pts[:, 1], pts[:, 2]), camera)


def project_columns(columns: tuple[np.ndarray, np.ndarray, np.ndarray], camera: Camera) -> tuple[np.ndarray, np.ndarray]:
    """:func:`project` for points given as three (N,) float32 coordinate arrays (contiguous is fastest).

    Written per column with in-place updates: no BLAS call (tiny inner dimension; BLAS threads hurt on
    busy CPUs) and few temporaries, so a million points take a few tens of milliseconds.
    """
    xs, ys, zs = columns
    r = camera.rotation.astype(np.float32)
    offset = np.asarray(camera.position, dtype=np.float32) @ r  # R^T t, so pc = R^T p - R^T t

    def row(j: int) -> np.ndarray:
        out = xs * r[0, j]
        out += ys * r[1, j]
        out += zs * r[2, j]
        out -= offset[j]
        return out

    x, y, depth = row(0), row(1), row(2)
    k = np.float32(np.tan(camera.fov / 2.0))
    uv = np.empty((len(depth), 2), dtype=np.float32)
    with np.errstate(divide="ignore", invalid="ignore"):
        inv = np.float32(0.5 / k) / depth
        x *= inv
        x *= np.float32(1.0 / camera.aspect)
        x += np.float32(0.5)
        y *= inv
        y += np.float32(0.5)
    uv[:, 0] = x
    uv[:, 1] = y
    return uv, depth


def rect_mask(uv: np.ndarray, depth: np.ndarray, screen_min, screen_max) -> np.ndarray:
    """(N,) bool: in front of the camera and inside the rectangle (inclusive; corners in any order)."""
    lo = np.minimum(screen_min, screen_max)
    hi = np.maximum(screen_min, screen_max)
    return ((depth > 0) & (uv[:, 0] >= lo[0]) & (uv[:, 0] <= hi[0])
            & (uv[:, 1] >= lo[1]) & (uv[:, 1] <= hi[1]))


def lasso_mask(uv: np.ndarray, depth: np.ndarray, polygon: np.ndarray, camera: Camera) -> np.ndarray:
    """(N,) bool: in front and inside the closed polygon (M, 2) of screen points (even-odd rule).

    The test runs in pixel units so that the aspect ratio does not distort the polygon.
    """
    from matplotlib.path import Path as MplPath

    poly = np.asarray(polygon, dtype=np.float64)
    out = np.zeros(len(uv), dtype=bool)
    if len(poly) < 3:
        return out
    scale = np.array([camera.image_width, camera.image_height], dtype=np.float64)
    lo, hi = poly.min(axis=0), poly.max(axis=0)
    cand = np.flatnonzero((depth > 0) & np.all(uv >= lo, axis=1) & np.all(uv <= hi, axis=1))
    if cand.size:
        out[cand] = MplPath(poly * scale).contains_points(uv[cand].astype(np.float64) * scale)
    return out


def brush_mask(uv: np.ndarray, depth: np.ndarray, stroke: np.ndarray, radius_px: float,
               camera: Camera) -> np.ndarray:
    """(N,) bool: in front and within ``radius_px`` pixels of the polyline ``stroke`` (M, 2) (screen coords)."""
    stroke = np.asarray(stroke, dtype=np.float64).reshape(-1, 2)
    out = np.zeros(len(uv), dtype=bool)
    if len(stroke) == 0:
        return out
    scale = np.array([camera.image_width, camera.image_height], dtype=np.float64)
    s = stroke * scale
    r = float(radius_px)
    lo, hi = s.min(axis=0) - r, s.max(axis=0) + r
    px = uv.astype(np.float64) * scale
    cand = np.flatnonzero((depth > 0) & np.all(px >= lo, axis=1) & np.all(px <= hi, axis=1))
    if cand.size == 0:
        return out
    p = px[cand]
    if len(s) == 1:
        s = np.vstack([s, s])
    best = np.full(len(p), np.inf)
    for a, b in zip(s[:-1], s[1:], strict=True):  # a stroke has few segments; the points are vectorised
        ab = b - a
        denom = float(ab @ ab)
        t = np.zeros(len(p)) if denom == 0 else np.clip((p - a) @ ab / denom, 0.0, 1.0)
        d2 = np.sum((p - (a + t[:, None] * ab)) ** 2, axis=1)
        np.minimum(best, d2, out=best)
    out[cand] = best <= r * r
    return out


def visible_mask(
    uv: np.ndarray,
    depth: np.ndarray,
    camera: Camera,
    candidates: np.ndarray | None = None,
    *,
    occluders: np.ndarray | None = None,
    point_size: float | None = None,
    cell_px: float = 2.0,
    tol_cells: float = 4.0,
    neighbour_tol_cells: float = 12.0,
) -> np.ndarray:
    """Z-buffer visibility of points as rendered by the browser.

    Occluders are rasterised into a grid of ``cell_px``-pixel cells keeping the nearest depth per cell;
    each point's splat (``point_size`` in world units, viser's perspective point size) is emulated by a
    minimum filter over the grid. A candidate is visible when its depth is within a tolerance (the world
    size of the filter window, doubled) of the nearest depth around its cell.

    Parameters
    ----------
    uv : (N, 2) float, depth : (N,) float
        From :func:`project`.
    camera : Camera
    candidates : (N,) bool or None
        Points to test (default: every point in front of the camera). Only they and the occluders near
        them are rasterised, so a small selection on a big cloud is cheap.
    occluders : (N,) bool or None
        Points that can hide others (default: all; pass ``~hidden`` when parts are hidden).
    point_size : float or None
        Rendered point size in metres; default assumes splats of about 2 pixels.

    Returns
    -------
    (N,) bool
        True for candidates that are visible.
    """
    from scipy.ndimage import minimum_filter

    n = len(depth)
    out = np.zeros(n, dtype=bool)
    idx = np.flatnonzero(depth > 0) if candidates is None else np.flatnonzero(candidates)
    u, v, zc = uv[idx, 0], uv[idx, 1], depth[idx]
    keep = (zc > 0) & (u >= 0) & (u <= 1) & (v >= 0) & (v <= 1)  # off-screen points are never visible
    idx, u, v, zc = idx[keep], u[keep], v[keep], zc[keep]
    if idx.size == 0:
        return out
    pix = camera.pixel_angle
    splat_px = 2.0 if point_size is None else float(point_size) / (float(np.median(zc)) * pix)
    cell_px = max(float(cell_px), min(splat_px, 16.0))  # a cell about one splat wide is covered by the surface
    radius_cells = 1
    gw = int(np.ceil(camera.image_width / cell_px))
    gh = int(np.ceil(camera.image_height / cell_px))
    # grid window covering the candidates plus the filter margin; occluders are looked for only there
    cx = np.floor(u * gw).astype(np.int64)
    cy = np.floor(v * gh).astype(np.int64)
    x0, x1 = int(cx.min()) - radius_cells, int(cx.max()) + radius_cells + 1
    y0, y1 = int(cy.min()) - radius_cells, int(cy.max()) + radius_cells + 1
    in_window = ((depth > 0) & (uv[:, 0] >= x0 / gw) & (uv[:, 0] < x1 / gw)
                 & (uv[:, 1] >= y0 / gh) & (uv[:, 1] < y1 / gh))
    if occluders is not None:
        in_window &= np.asarray(occluders, dtype=bool)
    occ_idx = np.flatnonzero(in_window)
    ocx = np.clip(np.floor(uv[occ_idx, 0] * gw).astype(np.int64), x0, x1 - 1)
    ocy = np.clip(np.floor(uv[occ_idx, 1] * gh).astype(np.int64), y0, y1 - 1)
    w, h = int(x1 - x0), int(y1 - y0)
    zbuf = np.full(w * h, np.inf, dtype=np.float32)
    cells = (ocy - y0) * w + (ocx - x0)
    np.minimum.at(zbuf, cells, depth[occ_idx])
    zbuf = zbuf.reshape(h, w)
    near = minimum_filter(zbuf, size=2 * radius_cells + 1, mode="constant", cval=np.inf)
    cell_m = cell_px * pix * zc
    own = zbuf[cy - y0, cx - x0]
    around = near[cy - y0, cx - x0]
    # near its own cell's front depth, and not far behind the neighbourhood's front depth (a back point
    # that fell into a cell no front point reached)
    out[idx] = (zc <= own + tol_cells * cell_m + 1e-6) & (zc <= around + neighbour_tol_cells * cell_m + 1e-6)
    return out


def facing_mask(points: np.ndarray, normals: np.ndarray, camera: Camera) -> np.ndarray:
    """(N,) bool: the outward normal faces the camera (back-face test for points sampled from meshes)."""
    view = np.asarray(camera.position, dtype=np.float32) - np.asarray(points, dtype=np.float32)
    return np.einsum("ij,ij->i", view, np.asarray(normals, dtype=np.float32)) > 0


def pick(uv: np.ndarray, depth: np.ndarray, screen_pos, camera: Camera, radius_px: float = 6.0,
         eligible: np.ndarray | None = None) -> int | None:
    """Index of the front-most point within ``radius_px`` of ``screen_pos`` (u, v), or None."""
    scale = np.array([camera.image_width, camera.image_height], dtype=np.float32)
    d2 = np.sum(((uv - np.asarray(screen_pos, dtype=np.float32)) * scale) ** 2, axis=1)
    ok = (depth > 0) & (d2 <= radius_px * radius_px)
    if eligible is not None:
        ok &= eligible
    idx = np.flatnonzero(ok)
    if idx.size == 0:
        return None
    return int(idx[np.argmin(depth[idx])])


def combine(selection: np.ndarray, mask: np.ndarray, mode: str) -> np.ndarray:
    """Apply ``mask`` to ``selection`` (both (N,) bool) in ``mode`` (add / subtract / replace)."""
    if mode == "add":
        return selection | mask
    if mode == "subtract":
        return selection & ~mask
    if mode == "replace":
        return mask.copy()
    raise ValueError(f"selection mode: expected one of {MODES}, found {mode!r}")
