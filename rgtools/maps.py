"""GR-ConvNet target maps from rectangle grasps, and decoding maps back to rectangles.

A planar grasp detector (GR-ConvNet, GG-CNN) predicts four per-pixel maps of an S×S crop:

===========  ====================================================================================
channel      meaning
===========  ====================================================================================
0 quality    1 inside the *compact* rectangle of a ground-truth grasp, 0 elsewhere
1 cos 2θ     cosine of twice the grasp angle (background: 1, i.e. θ = 0, as in GR-ConvNet)
2 sin 2θ     sine of twice the grasp angle (background: 0)
3 width      full jaw opening in pixels divided by :data:`WIDTH_SCALE` (clipped to [0, 1])
===========  ====================================================================================

Rectangles use the 7 columns of :mod:`rgtools.grasps` (``docs/conventions.md``): center x, center y,
open x, open y, height, score, object id, in crop pixels (x = column, y = row). ``open`` is where one
jaw sits, so the opening is ``2·|open − center|`` and the angle is ``θ = atan2(open_y − center_y,
open_x − center_x)`` (image axes, y down). θ and θ + π are the same grasp, hence cos 2θ / sin 2θ.

The compact rectangle (GR-ConvNet's ``compact_polygon_coords``) keeps the centre and angle, the middle
third of the opening and the full jaw height; a pixel (row r, column c) is inside when its centre
(x = c, y = r) is. Every half-extent is at least half a pixel, so even a tiny rectangle marks its
centre pixel. Overlapping rectangles: the later row wins, as in GR-ConvNet.

**One width normaliser**: :func:`encode_width` and :func:`decode_width` use the same
:data:`WIDTH_SCALE` (GR-ConvNet normalises by S/2 but de-normalises by 150, making widths 1.34× too
long at 224 px; rgtools does not replicate that).

Decoding (:func:`maps_to_rects`) follows GR-ConvNet's post-processing with one documented change: the
quality map is smoothed with a Gaussian (σ 2 px), the width map with σ 1 px, and the *cos/sin* maps
are smoothed (σ 2 px) before ``atan2`` instead of smoothing the angle map, which would smear across the
±π/2 wrap. Peaks are local maxima of the smoothed quality within ``min_distance`` pixels, away from
the border, sorted by quality. The jaw height is not predicted: ``height = height_ratio · width``
(GR-ConvNet uses ``width / 2``).
"""

from __future__ import annotations

import logging

import numpy as np
from scipy import ndimage

from rgtools.grasps import rect_from_center_angle

log = logging.getLogger(__name__)

#: Jaw openings (pixels) are divided by this for the width map and multiplied by it when decoding.
WIDTH_SCALE: float = 150.0

#: Map channels, in order.
CHANNELS: tuple[str, ...] = ("quality", "cos", "sin", "width")

_RECT_CHUNK = 256  # rectangles tested at once (memory: chunk × window pixels)


def encode_width(width_px: np.ndarray | float) -> np.ndarray:
    """Jaw opening in pixels → width-map value in [0, 1] (``clip(w, 0, WIDTH_SCALE) / WIDTH_SCALE``)."""
    return np.clip(np.asarray(width_px, dtype=np.float32), 0.0, WIDTH_SCALE) / np.float32(WIDTH_SCALE)


def decode_width(width_map: np.ndarray | float) -> np.ndarray:
    """Width-map value → jaw opening in pixels (``clip(v, 0, 1) · WIDTH_SCALE``)."""
    return np.clip(np.asarray(width_map, dtype=np.float32), 0.0, 1.0) * np.float32(WIDTH_SCALE)


def _check_rects(rects: np.ndarray) -> np.ndarray:
    rects = np.asarray(rects, dtype=np.float32)
    if rects.size == 0:
        return rects.reshape(0, 7)
    if rects.ndim != 2 or rects.shape[1] != 7:
        raise ValueError(f"rects must have shape (M, 7), got {rects.shape}")
    return rects


def rects_to_maps(rects: np.ndarray, size: int) -> np.ndarray:
    """Draw the four GR-ConvNet training targets of an S×S crop from its ground-truth rectangles.

    Parameters
    ----------
    rects : (M, 7) float32
        Rectangle grasps in crop pixels (columns of :mod:`rgtools.grasps`); M may be 0.
        Rows with a zero opening are ignored.
    size : int
        S, the side of the crop in pixels.

    Returns
    -------
    maps : (4, S, S) float32
        quality (0/1), cos 2θ, sin 2θ, width / WIDTH_SCALE; see the module docstring.
    """
    rects = _check_rects(rects)
    size = int(size)
    maps = np.zeros((4, size, size), dtype=np.float32)
    maps[1] = 1.0  # background angle 0 → cos 2θ = 1
    if len(rects) == 0:
        return maps

    center = rects[:, 0:2].astype(np.float64)
    axis = rects[:, 2:4].astype(np.float64) - center
    half_open = np.hypot(axis[:, 0], axis[:, 1])  # |open − center| = opening / 2
    keep = half_open > 1e-6
    if not keep.all():
        log.debug("ignoring %d rectangles with a zero opening", int((~keep).sum()))
    center, axis, half_open = center[keep], axis[keep], half_open[keep]
    heights = np.abs(rects[keep, 4].astype(np.float64))
    if len(center) == 0:
        return maps
    u_hat = axis / half_open[:, None]
    theta = np.arctan2(axis[:, 1], axis[:, 0])
    half_u = np.maximum(2.0 * half_open / 6.0, 0.5)  # middle third of the opening
    half_v = np.maximum(heights / 2.0, 0.5)

    # Each compact rectangle is tested only against the pixels of its own bounding box: a (M, H, W) window
    # per rectangle around its centre pixel, H × W the largest box (a few pixels at crop scale), instead of
    # every pixel of the union box against every rectangle.
    reach = np.abs(u_hat[:, 0]) * half_u + np.abs(u_hat[:, 1]) * half_v  # x half-extent
    reach_y = np.abs(u_hat[:, 1]) * half_u + np.abs(u_hat[:, 0]) * half_v
    x_lo = np.clip(np.floor(center[:, 0] - reach), 0, size).astype(np.int64)
    x_hi = np.clip(np.ceil(center[:, 0] + reach) + 1, 0, size).astype(np.int64)  # exclusive
    y_lo = np.clip(np.floor(center[:, 1] - reach_y), 0, size).astype(np.int64)
    y_hi = np.clip(np.ceil(center[:, 1] + reach_y) + 1, 0, size).astype(np.int64)
    width, height = int(max((x_hi - x_lo).max(), 0)), int(max((y_hi - y_lo).max(), 0))
    if width == 0 or height == 0:
        return maps
    winner = np.full(size * size, -1, dtype=np.int64)  # index of the last rectangle covering each pixel
    dyx = np.mgrid[0:height, 0:width].reshape(2, -1)
    for start in range(0, len(center), _RECT_CHUNK):
        sl = slice(start, start + _RECT_CHUNK)
        py = y_lo[sl, None] + dyx[0][None]  # (m, H·W) pixel rows and columns of each window
        px = x_lo[sl, None] + dyx[1][None]
        dx = px - center[sl, 0:1]
        dy = py - center[sl, 1:2]
        along = dx * u_hat[sl, 0:1] + dy * u_hat[sl, 1:2]
        across = -dx * u_hat[sl, 1:2] + dy * u_hat[sl, 0:1]
        inside = ((np.abs(along) <= half_u[sl, None]) & (np.abs(across) <= half_v[sl, None])
                  & (px < x_hi[sl, None]) & (py < y_hi[sl, None]))
        rect, cell = np.nonzero(inside)
        if len(rect) == 0:
            continue
        # later rectangles win: write in increasing rectangle order, keeping the last write per pixel
        pixel = py[rect, cell] * size + px[rect, cell]
        order = np.lexsort((rect, pixel))
        pixel, rect = pixel[order], rect[order]
        last = np.r_[pixel[1:] != pixel[:-1], True]
        winner[pixel[last]] = np.maximum(winner[pixel[last]], start + rect[last])

    covered = np.flatnonzero(winner >= 0)
    rows, cols = covered // size, covered % size
    idx = winner[covered]
    maps[0, rows, cols] = 1.0
    maps[1, rows, cols] = np.cos(2.0 * theta[idx])
    maps[2, rows, cols] = np.sin(2.0 * theta[idx])
    maps[3, rows, cols] = encode_width(2.0 * half_open[idx])
    return maps


def find_peaks(quality: np.ndarray, k: int, *, min_distance: int = 20, threshold: float | None = None,
               exclude_border: int | None = None) -> np.ndarray:
    """The top-k local maxima of a quality map.

    Parameters
    ----------
    quality : (S, S) float
        Smoothed quality map.
    k : int
        Number of peaks wanted.
    min_distance : int
        A peak is the maximum of its (2·min_distance + 1)² window.
    threshold : float or None
        Drop peaks with quality ≤ threshold (None keeps all, so the best k are always returned when
        the map has that many local maxima).
    exclude_border : int or None
        No peak within this many pixels of the border (default: ``min_distance``, as in
        ``skimage.feature.peak_local_max``; clipped so that the centre pixel stays eligible).

    Returns
    -------
    peaks : (n, 2) int64
        (row, column) of n ≤ k peaks, best first.
    """
    quality = np.asarray(quality, dtype=np.float32)
    if quality.ndim != 2:
        raise ValueError(f"quality must be 2-D, got shape {quality.shape}")
    h, w = quality.shape
    border = min_distance if exclude_border is None else exclude_border
    border = int(max(0, min(border, (min(h, w) - 1) // 2)))
    window = 2 * max(int(min_distance), 0) + 1
    local_max = quality == ndimage.maximum_filter(quality, size=window, mode="nearest")
    mask = np.zeros_like(local_max)
    mask[border:h - border, border:w - border] = True
    candidates = local_max & mask
    if threshold is not None:
        candidates &= quality > threshold
    # A plateau of equal maxima (e.g. an all-zero region) counts once: keep one pixel per connected
    # component of candidates.
    labels, num = ndimage.label(candidates, structure=np.ones((3, 3), dtype=bool))
    flat = labels.ravel()
    _, first = np.unique(flat, return_index=True)
    first = first[flat[first] > 0]
    rows, cols = np.unravel_index(first, labels.shape)
    if len(rows) == 0:
        # A constant map has no strict peak structure: fall back to the global maximum inside the mask.
        masked = np.where(mask, quality, -np.inf)
        r, c = np.unravel_index(int(np.argmax(masked)), quality.shape)
        if threshold is not None and not quality[r, c] > threshold:
            return np.zeros((0, 2), dtype=np.int64)
        return np.array([[r, c]], dtype=np.int64)[:k]
    order = np.argsort(-quality[rows, cols], kind="stable")[:k]
    return np.stack([rows[order], cols[order]], axis=1).astype(np.int64)


def maps_to_rects(quality: np.ndarray, cos: np.ndarray, sin: np.ndarray, width: np.ndarray, k: int = 3, *,
                  sigma_quality: float = 2.0, sigma_angle: float = 2.0, sigma_width: float = 1.0,
                  min_distance: int = 20, threshold: float | None = None, exclude_border: int | None = None,
                  height_ratio: float = 0.5, obj_id: float = -1.0) -> np.ndarray:
    """Decode predicted maps into the top-k rectangle grasps (GR-ConvNet post-processing).

    Parameters
    ----------
    quality, cos, sin, width : (S, S) float
        The four predicted maps (raw network outputs; width in units of :data:`WIDTH_SCALE`).
    k : int
        Number of grasps wanted.
    sigma_quality, sigma_angle, sigma_width : float
        Gaussian smoothing (pixels) of the quality map, of the cos/sin maps before ``atan2``, and of
        the width map; 0 disables.
    min_distance, threshold, exclude_border
        Peak finding, see :func:`find_peaks`.
    height_ratio : float
        Jaw height = height_ratio · opening (not predicted by the network).
    obj_id : float
        Value of the object-id column of every returned row.

    Returns
    -------
    rects : (n, 7) float32
        n ≤ k rectangles in crop pixels, best first: center x, center y, open x, open y, height,
        score (the smoothed quality at the peak), object id.
    """
    quality = np.asarray(quality, dtype=np.float32)
    if not (quality.shape == np.shape(cos) == np.shape(sin) == np.shape(width)) or quality.ndim != 2:
        raise ValueError(f"maps must be four (S, S) arrays, got {quality.shape}, {np.shape(cos)}, "
                         f"{np.shape(sin)}, {np.shape(width)}")

    def smooth(a: np.ndarray, sigma: float) -> np.ndarray:
        a = np.asarray(a, dtype=np.float32)
        return ndimage.gaussian_filter(a, sigma, mode="nearest") if sigma > 0 else a

    q = smooth(quality, sigma_quality)
    peaks = find_peaks(q, k, min_distance=min_distance, threshold=threshold, exclude_border=exclude_border)
    if len(peaks) == 0:
        return np.zeros((0, 7), dtype=np.float32)
    r, c = peaks[:, 0], peaks[:, 1]
    theta = 0.5 * np.arctan2(smooth(sin, sigma_angle)[r, c], smooth(cos, sigma_angle)[r, c])
    opening = decode_width(smooth(width, sigma_width)[r, c]).astype(np.float64)
    return rect_from_center_angle(c, r, theta, opening, height_ratio * opening, score=q[r, c], obj_id=obj_id)

