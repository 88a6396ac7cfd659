"""Part masks by ray casting, and the part of each rect grasp.

The geometry of ``rgtools project`` (pure arrays in, arrays out): a part-labelled model
(:class:`PartModel`, one Open3D ``RaycastingScene`` per object), the rays of image pixels, the part of the
face each visible pixel's ray hits (:func:`render_part_mask`; pixels whose ray misses fall back to the
nearest annotation point of the depth back-projection), the part of a rect from the mask under its centre
or from its 6D grasp's assignment, and a seeded cap per (object, part) group.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from scipy.spatial import cKDTree

from rgtools.constants import DEPTH_SCALE, part_key

_MISS = np.iinfo(np.uint32).max




@dataclass
class PartModel:
    """One object's part-labelled model, in its model frame (metres).

    Attributes
    ----------
    obj_id : int
    parts : list of str
        Part names (index k ↔ ``parts[k - 1]``).
    vertices : (Nv, 3) float32 or None
    faces : (F, 3) int or None
        The model mesh (face order of ``nontextured.ply``), None for a point-cloud model.
    face_labels : (F,) int16 or None
        1-based part per face; None → the part of the nearest annotation point of the hit.
    points : (N, 3) float32
        Annotation points.
    point_labels : (N,) int16
        1-based part per annotation point (0 = unlabelled).
    """

    obj_id: int
    parts: list[str]
    vertices: np.ndarray | None
    faces: np.ndarray | None
    face_labels: np.ndarray | None
    points: np.ndarray
    point_labels: np.ndarray
    _scene: Any = field(default=None, repr=False, compare=False)
    _tree: Any = field(default=None, repr=False, compare=False)
    _tree_labels: Any = field(default=None, repr=False, compare=False)

    def raycasting_scene(self):
        """The Open3D scene of the mesh (built on first use, not pickled)."""
        if self._scene is None and self.faces is not None and len(self.faces):
            import open3d as o3d

            scene = o3d.t.geometry.RaycastingScene()
            scene.add_triangles(o3d.core.Tensor(np.ascontiguousarray(self.vertices, np.float32)),
                                o3d.core.Tensor(np.ascontiguousarray(self.faces, np.uint32)))
            self._scene = scene
        return self._scene

    def nearest_labels(self, points: np.ndarray, max_distance: float) -> np.ndarray:
        """(n,) int16 part of the nearest labelled annotation point within ``max_distance`` metres, else 0."""
        if self._tree is None:
            keep = self.point_labels > 0
            self._tree_labels = np.concatenate([self.point_labels[keep].astype(np.int16), np.zeros(1, np.int16)])
            self._tree = cKDTree(np.asarray(self.points, np.float64)[keep]) if keep.any() else False
        if self._tree is False or len(points) == 0:
            return np.zeros(len(points), np.int16)
        _, idx = self._tree.query(points, k=1, distance_upper_bound=max_distance)
        idx = np.minimum(idx, len(self._tree_labels) - 1)  # misses come back as n → the trailing 0
        return self._tree_labels[idx]

    def drop_caches(self) -> None:
        """Free the ray-casting scene and the KD-tree (rebuilt on next use): a dense model's BVH is tens of MB."""
        self._scene = self._tree = self._tree_labels = None

    def __getstate__(self):
        state = self.__dict__.copy()
        state.update(_scene=None, _tree=None, _tree_labels=None)
        return state


def pixel_rays(pixels_uv: np.ndarray, K: np.ndarray, pose: np.ndarray) -> np.ndarray:
    """Rays through pixel centres, expressed in the model frame of an object.

    Parameters
    ----------
    pixels_uv : (n, 2) float
        Pixel coordinates (u = column, v = row); integer values are pixel centres (OpenCV).
    K : (3, 3) float
        Camera matrix.
    pose : (4, 4) float
        ``T_cam←obj``.

    Returns
    -------
    rays : (n, 6) float32
        Origin (3) and direction (3, not normalised) in the model frame, as Open3D expects.
    """
    pixels_uv = np.asarray(pixels_uv, np.float64)
    K = np.asarray(K, np.float64)
    dirs_cam = np.stack([(pixels_uv[:, 0] - K[0, 2]) / K[0, 0], (pixels_uv[:, 1] - K[1, 2]) / K[1, 1],
                         np.ones(len(pixels_uv))], axis=1)
    rot, t = np.asarray(pose, np.float64)[:3, :3], np.asarray(pose, np.float64)[:3, 3]
    rays = np.empty((len(pixels_uv), 6), np.float32)
    rays[:, :3] = -rot.T @ t
    rays[:, 3:] = dirs_cam @ rot  # = (Rᵀ · d)ᵀ per row
    return rays


def object_pixel_parts(model: PartModel, pixels_uv: np.ndarray, K: np.ndarray, pose: np.ndarray,
                       depth_m: np.ndarray | None = None, fallback_distance: float = 0.01) -> np.ndarray:
    """Part index of the visible pixels of one object.

    Parameters
    ----------
    model : PartModel
    pixels_uv : (n, 2) int
        Pixels (column, row) where the label png shows this object.
    K : (3, 3) float
    pose : (4, 4) float
        ``T_cam←obj`` of the frame.
    depth_m : (n,) float or None
        Measured depth at those pixels, metres (0 = invalid), for rays that miss the mesh.
    fallback_distance : float
        Metres: the nearest annotation point must be this close for the depth fallback.

    Returns
    -------
    parts : (n,) int16
    """
    n = len(pixels_uv)
    parts = np.zeros(n, np.int16)
    if n == 0:
        return parts
    rays = pixel_rays(pixels_uv, K, pose)
    scene = model.raycasting_scene()
    missed = np.ones(n, bool)
    if scene is not None:
        import open3d as o3d

        hit = scene.cast_rays(o3d.core.Tensor(rays), nthreads=1)
        prim = hit["primitive_ids"].numpy()
        missed = prim == _MISS
        hits = ~missed
        if model.face_labels is not None:
            parts[hits] = np.asarray(model.face_labels, np.int16)[prim[hits].astype(np.int64)]
        else:
            t_hit = hit["t_hit"].numpy()[hits, None]
            points = rays[hits, :3] + t_hit * rays[hits, 3:]
            parts[hits] = model.nearest_labels(points, fallback_distance)
    if missed.any() and depth_m is not None:
        z = np.asarray(depth_m, np.float64)[missed]
        ok = z > 0
        if ok.any():
            # Rays have z = 1 in the camera frame, so the back-projected point is origin + z · direction.
            r = rays[missed][ok].astype(np.float64)
            points = r[:, :3] + z[ok, None] * r[:, 3:]
            sub = np.zeros(int(missed.sum()), np.int16)
            sub[ok] = model.nearest_labels(points, fallback_distance)
            parts[missed] = sub
    return parts


def render_part_mask(label: np.ndarray, K: np.ndarray, obj_ids: Sequence[int], poses: np.ndarray,
                     models: Mapping[int, PartModel], depth_mm: np.ndarray | None = None) -> np.ndarray:
    """Part mask of a frame: the part of the visible object under each pixel.

    Parameters
    ----------
    label : (H, W) int
        The frame's label png (obj_id + 1, 0 = background): the instance mask that resolves occlusion.
    K : (3, 3) float
    obj_ids : (K,) int
        Objects to render (others, and objects without a model in ``models``, stay 0).
    poses : (K, 4, 4) float
        ``T_cam←obj`` per object, parallel to ``obj_ids``.
    models : mapping obj_id → PartModel
    depth_mm : (H, W) uint16 or None
        The frame's depth, used only for rays that miss the mesh.

    Returns
    -------
    part_mask : (H, W) uint8
    """
    label = np.asarray(label)
    part_mask = np.zeros(label.shape, np.uint8)
    for obj_id, pose in zip(obj_ids, poses, strict=True):
        model = models.get(int(obj_id))
        if model is None:
            continue
        rows, cols = np.nonzero(label == int(obj_id) + 1)
        depth_m = None if depth_mm is None else np.asarray(depth_mm)[rows, cols] / DEPTH_SCALE
        parts = object_pixel_parts(model, np.stack([cols, rows], axis=1), K, pose, depth_m)
        part_mask[rows, cols] = parts.astype(np.uint8)
    return part_mask


def rect_parts_from_mask(rects: np.ndarray, label: np.ndarray, part_mask: np.ndarray) -> np.ndarray:
    """Part of each rect: the part mask at its centre pixel if that pixel shows the rect's object.

    Parameters
    ----------
    rects : (M, 7) float
        Rect grasps (centre x, centre y, ..., obj_id).
    label : (H, W) int
        Label png (obj_id + 1).
    part_mask : (H, W) uint8

    Returns
    -------
    rect_parts : (M,) int16
        0 where the centre is outside the image, on another object or on no part.
    """
    rects = np.asarray(rects)
    h, w = part_mask.shape
    cols = np.rint(rects[:, 0]).astype(np.int64)
    rows = np.rint(rects[:, 1]).astype(np.int64)
    inside = (cols >= 0) & (cols < w) & (rows >= 0) & (rows < h)
    out = np.zeros(len(rects), np.int16)
    r, c = rows[inside], cols[inside]
    same_obj = np.asarray(label)[r, c].astype(np.int64) == np.rint(rects[inside, 6]).astype(np.int64) + 1
    out[inside] = np.where(same_obj, part_mask[r, c], 0)
    return out


def rect_parts_from_grasps(rects: np.ndarray, rect_grasp_parts: np.ndarray, label: np.ndarray,
                           visible_keys: np.ndarray) -> np.ndarray:
    """Part of each rect: its 6D grasp's assigned part, if that part is visible and the centre is on its object.

    Parameters
    ----------
    rects : (M, 7) float
        Rect grasps, centres inside the image.
    rect_grasp_parts : (M,) int
        The assigned part of each rect's 6D grasp.
    label : (H, W) int
        Label png (obj_id + 1).
    visible_keys : (n,) int64
        ``part_key(obj_id, part)`` of the parts visible in the frame (after the minimum part area).

    Returns
    -------
    rect_parts : (M,) int16
        0 where the centre pixel shows another object or the background, or the part is not visible.
    """
    rects = np.asarray(rects)
    obj = np.rint(rects[:, 6]).astype(np.int64)
    r, c = np.rint(rects[:, 1]).astype(np.int64), np.rint(rects[:, 0]).astype(np.int64)
    same_obj = np.asarray(label)[r, c].astype(np.int64) == obj + 1
    parts = np.asarray(rect_grasp_parts, np.int64)
    ok = same_obj & (parts > 0) & np.isin(part_key(obj, parts), visible_keys)
    return np.where(ok, parts, 0).astype(np.int16)


def rects_inside(rects: np.ndarray, shape: tuple[int, int]) -> np.ndarray:
    """(M,) bool: the rect's centre pixel lies in an image of ``shape`` (H, W)."""
    cols = np.rint(rects[:, 0])
    rows = np.rint(rects[:, 1])
    return (cols >= 0) & (cols < shape[1]) & (rows >= 0) & (rows < shape[0])


def cap_per_group(groups: np.ndarray, cap: int, seed: int) -> np.ndarray:
    """Indices of a seeded random subset of at most ``cap`` items per group, in input order.

    Parameters
    ----------
    groups : (G,) int ≥ 0
        Group key per item.
    cap : int
        Maximum items per group (≤ 0 keeps everything).
    seed : int
        Seed of the random choice (the same seed and input give the same subset).

    Returns
    -------
    keep : (k,) int64
    """
    groups = np.asarray(groups, np.int64)
    if cap <= 0 or len(groups) == 0:
        return np.arange(len(groups))
    g = groups - groups.min()
    counts = np.bincount(g)
    big = np.flatnonzero(counts > cap)
    if len(big) == 0:
        return np.arange(len(groups))
    # Items sorted by group (a radix sort when the keys fit 16 bits), then `cap` random picks per big group.
    order = np.argsort(g.astype(np.uint16) if counts.size <= 1 << 16 else g, kind="stable")
    starts = np.concatenate([[0], np.cumsum(counts)[:-1]])
    rng = np.random.default_rng(seed)
    keep = counts[g] <= cap
    for b in big:  # a few (object, part) groups per frame
        picks = rng.choice(counts[b], size=cap, replace=False)
        keep[order[starts[b] + picks]] = True
    return np.flatnonzero(keep)


