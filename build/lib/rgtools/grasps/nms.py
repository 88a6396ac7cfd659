"""6D grasp non-maximum suppression (the semantics of graspnetAPI's ``grasp_nms.nms_grasp``).

Sort by score, descending; keep grasp i and drop every later j with ``|t_i − t_j| < translation_thresh``
**and** ``arccos(clip((tr(R_i R_jᵀ) − 1)/2)) < rotation_thresh`` (both strict). Candidates of a kept grasp are
looked up in a voxel grid of cell size ``translation_thresh`` (its 27 neighbouring cells hold every grasp
closer than the threshold), so each kept grasp costs work proportional to its neighbourhood only.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from rgtools.grasps.columns import (
    GRASP_ARRAY_LEN,
    NMS_ROTATION_THRESH,
    NMS_TRANSLATION_THRESH,
    ROTATION,
    SCORE,
    TRANSLATION,
)


def nms_grasps(
    grasps: ArrayLike,
    translation_thresh: float = NMS_TRANSLATION_THRESH,
    rotation_thresh: float = NMS_ROTATION_THRESH,
) -> tuple[np.ndarray, np.ndarray]:
    """Greedy 6D grasp NMS.

    Parameters
    ----------
    grasps : (N, 17) float or GraspGroup
    translation_thresh : float
        Metres.
    rotation_thresh : float
        Radians.

    Returns
    -------
    kept_grasps : (K, 17), dtype of ``grasps``
        Sorted by score, descending (ties keep input order).
    kept : (K,) int64
        Their indices in ``grasps``.
    """
    g = np.asarray(getattr(grasps, "array", grasps))
    if g.ndim != 2 or g.shape[1] != GRASP_ARRAY_LEN:
        raise ValueError(f"grasps must be (N, {GRASP_ARRAY_LEN}), found shape {g.shape}")
    order = np.argsort(-g[:, SCORE].astype(np.float64), kind="stable")
    if len(g) == 0 or translation_thresh <= 0 or rotation_thresh <= 0:
        return g[order], order
    num = len(g)
    poses = np.empty((num, 12))  # translation, then rotation (row-major), in score order
    poses[:, :3] = g[order, TRANSLATION]
    poses[:, 3:] = g[order, ROTATION]

    # Grid cells at least translation_thresh wide (wider only for huge extents, to keep keys in int64);
    # non-finite points (never within any distance) get a cell of their own.
    finite = np.isfinite(poses[:, :3]).all(axis=1)
    lo = poses[finite, :3].min(axis=0) if finite.any() else np.zeros(3)
    extent = float((poses[finite, :3].max(axis=0) - lo).max()) if finite.any() else 0.0
    cell_size = max(translation_thresh, extent / 2**20)
    cells = np.zeros((num, 3), dtype=np.int64)
    cells[finite] = np.floor((poses[finite, :3] - lo) / cell_size).astype(np.int64) + 1  # ≥ 1: neighbours ≥ 0
    cells[~finite] = cells.max(axis=0) + 2
    dims = cells.max(axis=0) + 2
    keys = (cells[:, 0] * dims[1] + cells[:, 1]) * dims[2] + cells[:, 2]
    by_cell = np.argsort(keys, kind="stable")  # positions in score order, grouped by cell
    cell_keys, starts = np.unique(keys[by_cell], return_index=True)
    ends = np.append(starts[1:], num)
    d = np.array([-1, 0, 1])
    deltas = ((d[:, None, None] * dims[1] + d[None, :, None]) * dims[2] + d[None, None, :]).ravel()

    suppressed = np.zeros(num, dtype=bool)
    neighbourhood: dict[int, np.ndarray] = {}  # cell key → sorted candidates of its 27 cells still to visit
    keep = []
    for i in range(num):
        if suppressed[i]:
            continue
        keep.append(i)
        key = int(keys[i])
        cand = neighbourhood.get(key)
        if cand is None:
            wanted = key + deltas
            loc = np.minimum(np.searchsorted(cell_keys, wanted), len(cell_keys) - 1)
            loc = loc[cell_keys[loc] == wanted]
            cand = np.sort(np.concatenate([by_cell[starts[c] : ends[c]] for c in loc]))
        cand = cand[np.searchsorted(cand, i, side="right") :]  # only later grasps
        cand = cand[~suppressed[cand]]
        neighbourhood[key] = cand
        if cand.size == 0:
            continue
        near = poses[cand]
        dt = near[:, :3] - poses[i, :3]
        close = np.flatnonzero(np.sqrt(np.einsum("ij,ij->i", dt, dt)) < translation_thresh)
        if close.size == 0:
            continue
        trace = near[close, 3:] @ poses[i, 3:]  # tr(R_i R_jᵀ)
        similar = np.arccos(np.clip((trace - 1.0) / 2.0, -1.0, 1.0)) < rotation_thresh
        suppressed[cand[close[similar]]] = True
    kept = order[np.asarray(keep, dtype=np.int64)]
    return g[kept], kept
