"""Antipodal 6D grasp labels on a mesh, in GraspNet-1Billion's ``grasp_label`` layout.

For every grasp point p (evenly spread surface points), every template rotation R (300 views × 12
in-plane angles, :func:`rgtools.grasps.rotations.template_rotations`) and every depth d (0.01–0.04 m):

- **Contacts.** The jaws close along the gripper's y axis on the line through ``p + d·R[:, 0]`` (the
  fingertip line; graspnetAPI's evaluation closes the jaws there too). Two rays from ±(max width / 2 +
  5 mm) towards the line give the first surface each jaw meets. A first hit on a back face means the
  jaw started inside the object (the object is too wide).
- **Score.** μ_min = tan(max contact angle between the closing line and each contact's inward normal);
  the label is the smallest value of :data:`~rgtools.grasps.columns.FRICTION_LADDER` ≥ μ_min, or −1
  when μ_min > 1, there is no contact pair or the width exceeds the gripper's maximum.
- **Width.** Contact distance + :data:`WIDTH_MARGIN` (the gripper's fully open width where there is no
  contact pair).
- **Collision.** The gripper (two fingers and a palm as boxes, graspnetAPI's evaluation model) against
  a surface point cloud, vectorised over all rotations and depths of a grasp point, with a
  ``cKDTree`` ball query around the grasp point as prefilter; the table is tested analytically.

All arrays are in the object (model) frame, metres.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass

import numpy as np
from scipy.spatial import cKDTree

from rgtools.grasps.columns import (
    ANGLES,
    DEPTH_BASE,
    DEPTHS,
    FRICTION_LADDER,
    GRASP_HEIGHT,
    NUM_ANGLES,
    NUM_VIEWS,
)
from rgtools.grasps.rotations import template_rotations

log = logging.getLogger(__name__)

#: Largest jaw opening (m).
MAX_WIDTH = 0.1
#: Added to the contact distance to get the stored width (m): 5 mm of clearance per jaw.
WIDTH_MARGIN = 0.01
#: Finger thickness along the closing axis and palm thickness along the approach (m).
FINGER_WIDTH = 0.01
#: Spacing of the surface point cloud used for gripper collisions (m).
CLOUD_SPACING = 0.005


@dataclass(frozen=True)
class GraspLabels:
    """Grasp labels of one object (what ``grasp_label/%03d_labels.npz`` stores).

    Attributes
    ----------
    points : (Np, 3) float32
        Grasp points, metres, model frame.
    offsets : (Np, 300, 12, 4, 3) float32
        (in-plane angle rad, depth m, width m).
    scores : (Np, 300, 12, 4) float32
        μ on the friction ladder (lower is better), −1 = no force closure.
    collision : (Np, 300, 12, 4) bool
        The gripper collides with the object itself.
    """

    points: np.ndarray
    offsets: np.ndarray
    scores: np.ndarray
    collision: np.ndarray


def sample_surface(vertices: np.ndarray, faces: np.ndarray, count: int, rng: np.random.Generator) -> np.ndarray:
    """Area-weighted random points on a triangle mesh.

    Parameters
    ----------
    vertices : (V, 3) float
    faces : (F, 3) int
    count : int

    Returns
    -------
    points : (count, 3) float64
    """
    return sample_surface_faces(vertices, faces, count, rng)[0]


def sample_surface_faces(vertices: np.ndarray, faces: np.ndarray, count: int,
                         rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    """Area-weighted random points on a mesh with the face of each: (count, 3) float64, (count,) int64."""
    tri = np.asarray(vertices, dtype=np.float64)[faces]
    area = 0.5 * np.linalg.norm(np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]), axis=1)
    face = rng.choice(len(faces), size=count, p=area / area.sum())
    u, v = rng.random(count), rng.random(count)
    flip = u + v > 1
    u[flip], v[flip] = 1 - u[flip], 1 - v[flip]
    t = tri[face]
    return t[:, 0] + u[:, None] * (t[:, 1] - t[:, 0]) + v[:, None] * (t[:, 2] - t[:, 0]), face


def surface_area(vertices: np.ndarray, faces: np.ndarray) -> float:
    tri = np.asarray(vertices, dtype=np.float64)[faces]
    return float(0.5 * np.linalg.norm(np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]), axis=1).sum())


def farthest_indices(candidates: np.ndarray, count: int, existing: np.ndarray | None = None) -> np.ndarray:
    """Greedy farthest-point subset of ``candidates`` (N, 3): (count,) int64 indices in pick order.

    Starts from the first candidate, or, with ``existing`` (E, 3) points, from the candidate farthest
    from them (the subset then fills the gaps between the existing points).
    """
    count = min(count, len(candidates))
    chosen = np.zeros(count, dtype=np.int64)
    if count == 0:
        return chosen
    if existing is not None and len(existing):
        dist = cKDTree(np.asarray(existing, np.float64)).query(candidates, k=1)[0]
        chosen[0] = int(np.argmax(dist))
        dist = np.minimum(dist, np.linalg.norm(candidates - candidates[chosen[0]], axis=1))
    else:
        dist = np.linalg.norm(candidates - candidates[0], axis=1)
    for k in range(1, count):
        chosen[k] = int(np.argmax(dist))
        dist = np.minimum(dist, np.linalg.norm(candidates - candidates[chosen[k]], axis=1))
    return chosen


def farthest_points(candidates: np.ndarray, count: int, existing: np.ndarray | None = None) -> np.ndarray:
    """The points of :func:`farthest_indices`: (count, 3)."""
    return candidates[farthest_indices(candidates, count, existing)]


def collision_cloud(vertices: np.ndarray, faces: np.ndarray, rng: np.random.Generator,
                    spacing: float = CLOUD_SPACING, max_points: int = 3000) -> np.ndarray:
    """Random surface points, about ``spacing`` apart on average, for gripper collision tests: (M, 3) float64."""
    count = int(np.clip(surface_area(vertices, faces) / spacing**2, 300, max_points))
    return sample_surface(vertices, faces, count, rng)


def _raycasting_scene(vertices: np.ndarray, faces: np.ndarray):
    import open3d as o3d

    scene = o3d.t.geometry.RaycastingScene()
    scene.add_triangles(o3d.core.Tensor(np.ascontiguousarray(vertices, dtype=np.float32)),
                        o3d.core.Tensor(np.ascontiguousarray(faces, dtype=np.uint32)))
    return scene


def antipodal_scores(vertices: np.ndarray, faces: np.ndarray, points: np.ndarray,
                     rotations: np.ndarray, depths: np.ndarray, nthreads: int = 0) -> tuple[np.ndarray, np.ndarray]:
    """Friction-ladder scores and widths of every (point, rotation, depth) candidate.

    Parameters
    ----------
    vertices : (V, 3) float
        Mesh vertices, metres, model frame.
    faces : (F, 3) int
        Outward-oriented triangles (a closed mesh).
    points : (Np, 3) float
        Grasp points.
    rotations : (R, 3, 3) float
        Gripper orientations (x approach, y closing).
    depths : (D,) float
        Gripper depths, metres.
    nthreads : int
        Ray-casting threads (0 = all cores).

    Returns
    -------
    scores : (Np, R, D) float32
        μ on :data:`FRICTION_LADDER`, −1 = not a force-closure grasp within ``MAX_WIDTH``.
    widths : (Np, R, D) float32
        Contact distance + ``WIDTH_MARGIN``; ``MAX_WIDTH`` where there is no contact pair.
    """
    import open3d as o3d

    points = np.asarray(points, dtype=np.float32)
    rot = np.asarray(rotations, dtype=np.float32)
    depths = np.asarray(depths, dtype=np.float32)
    approach, closing = rot[:, :, 0], rot[:, :, 1]  # (R, 3)
    centers = (points[:, None, None, :] + depths[None, None, :, None] * approach[None, :, None, :])  # Np,R,D,3
    reach = np.float32(MAX_WIDTH / 2 + 0.005)
    y = np.broadcast_to(closing[None, :, None, :], centers.shape)
    rays = np.empty((2, *centers.shape[:3], 6), dtype=np.float32)
    rays[0, ..., :3], rays[0, ..., 3:] = centers + reach * y, -y  # jaw on the +y side, closing towards -y
    rays[1, ..., :3], rays[1, ..., 3:] = centers - reach * y, y
    hits = _raycasting_scene(vertices, faces).cast_rays(o3d.core.Tensor(rays), nthreads=nthreads)
    t_hit = hits["t_hit"].numpy()  # (2, Np, R, D)
    normals = hits["primitive_normals"].numpy()  # (2, Np, R, D, 3), outward
    # cos of the angle between each contact's inward normal and the closing line towards the other jaw
    cos_pos = np.einsum("...k,...k->...", normals[0], y)
    cos_neg = -np.einsum("...k,...k->...", normals[1], y)
    gap = 2 * reach - t_hit[0] - t_hit[1]  # contact distance
    valid = np.isfinite(t_hit).all(axis=0) & (cos_pos > 0) & (cos_neg > 0) & (gap >= 0)
    widths = np.where(valid, gap + WIDTH_MARGIN, MAX_WIDTH).astype(np.float32)
    cos_min = np.clip(np.minimum(cos_pos, cos_neg), 1e-6, 1.0)
    mu_min = np.sqrt(1.0 - cos_min**2) / cos_min
    ladder = np.asarray(FRICTION_LADDER, dtype=np.float32)
    step = np.searchsorted(ladder, mu_min - 1e-6)  # smallest ladder value >= mu_min
    ok = valid & (step < len(ladder)) & (widths <= MAX_WIDTH)
    scores = np.where(ok, ladder[np.minimum(step, len(ladder) - 1)], np.float32(-1.0)).astype(np.float32)
    return scores, widths


def _gripper_boxes(widths: np.ndarray, depths: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Centres and half extents, gripper frame, of the left finger, right finger and palm.

    Returns (..., 3 boxes, 3) arrays for ``widths`` (...,D) and ``depths`` (D,).
    """
    w, d = np.broadcast_arrays(widths, depths)
    half_h, fw = GRASP_HEIGHT / 2, FINGER_WIDTH
    zeros = np.zeros_like(w)
    finger_cx, finger_ex = (d - DEPTH_BASE) / 2, (d + DEPTH_BASE) / 2
    centers = np.stack([
        np.stack([finger_cx, -(w / 2 + fw / 2), zeros], -1),
        np.stack([finger_cx, w / 2 + fw / 2, zeros], -1),
        np.stack([zeros - DEPTH_BASE - fw / 2, zeros, zeros], -1),
    ], -2)
    extents = np.stack([
        np.stack([finger_ex, zeros + fw / 2, zeros + half_h], -1),
        np.stack([finger_ex, zeros + fw / 2, zeros + half_h], -1),
        np.stack([zeros + fw / 2, w / 2 + fw, zeros + half_h], -1),
    ], -2)
    return centers, extents


def gripper_collisions(points: np.ndarray, rotations: np.ndarray, depths: np.ndarray, widths: np.ndarray,
                       cloud: np.ndarray, candidates: np.ndarray | None = None) -> np.ndarray:
    """Whether the gripper of each candidate contains a point of ``cloud``.

    Parameters
    ----------
    points : (Np, 3) float
        Grasp points (gripper origins), metres.
    rotations : (R, 3, 3) float
        Gripper orientations.
    depths : (D,) float
    widths : (Np, R, D) float
        Jaw openings; clipped to ``MAX_WIDTH``.
    cloud : (M, 3) float
        Obstacle points in the same frame.
    candidates : (Np, R, D) bool, optional
        Only these candidates are tested (the others come back False); default all.

    Returns
    -------
    collision : (Np, R, D) bool
    """
    points = np.asarray(points, dtype=np.float64)
    cloud = np.asarray(cloud, dtype=np.float64).reshape(-1, 3)
    num_rot, num_depths = len(rotations), len(depths)
    out = np.zeros((len(points), num_rot, num_depths), dtype=bool)
    if len(cloud) == 0:
        return out
    widths = np.minimum(widths, MAX_WIDTH)
    x_lo, x_hi = -DEPTH_BASE - FINGER_WIDTH, float(np.max(depths))
    y_hi, z_hi = MAX_WIDTH / 2 + FINGER_WIDTH, GRASP_HEIGHT / 2
    reach = float(np.linalg.norm([max(-x_lo, x_hi), y_hi, z_hi]))
    tree = cKDTree(cloud)
    neighbours = tree.query_ball_point(points, r=reach)
    rotations = np.asarray(rotations, dtype=np.float32)
    depths = np.asarray(depths, dtype=np.float32)
    for p, idx in enumerate(neighbours):
        todo = np.ones((num_rot, num_depths), bool) if candidates is None else candidates[p]
        rot_ids = np.nonzero(todo.any(axis=1))[0]
        if not idx or len(rot_ids) == 0:
            continue
        q = (cloud[idx] - points[p]).astype(np.float32)
        rot = rotations[rot_ids]  # (n, 3, 3); column 2 is the gripper's height axis
        # the 2 cm height slab is the most selective test: do it for every (neighbour, rotation) pair first
        k, j = np.nonzero(np.abs(q @ rot[:, :, 2].T) < z_hi)
        if len(k) == 0:
            continue
        xs = np.einsum("nk,nk->n", q[k], rot[j, :, 0])
        ys = np.abs(np.einsum("nk,nk->n", q[k], rot[j, :, 1]))
        keep = (xs > x_lo) & (xs < x_hi) & (ys < y_hi)
        k, j, xs, ys = k[keep], j[keep], xs[keep][:, None], ys[keep][:, None]
        r = rot_ids[j]
        half = widths[p, r] / 2  # (n, D)
        inside = (xs < depths) & (ys < half + FINGER_WIDTH) & ((xs <= -DEPTH_BASE) | (ys > half))
        rr, dd = np.nonzero(inside & todo[r])
        out[p, r[rr], dd] = True
    return out


def table_collisions(points: np.ndarray, rotations: np.ndarray, depths: np.ndarray, widths: np.ndarray,
                     normal: np.ndarray, offset: float) -> np.ndarray:
    """Whether any gripper box reaches below a plane (the table top).

    The signed height of a point x is ``normal · x + offset`` (≥ 0 above the table).

    Parameters
    ----------
    points : (Np, 3) float
    rotations : (R, 3, 3) float
    depths : (D,) float
    widths : (Np, R, D) float
    normal : (3,) float
        Unit normal of the table top in the same frame.
    offset : float

    Returns
    -------
    collision : (Np, R, D) bool
    """
    normal = np.asarray(normal, dtype=np.float64)
    m = np.einsum("rji,j->ri", np.asarray(rotations, dtype=np.float64), normal)  # normal in gripper frames
    base = np.asarray(points, dtype=np.float64) @ normal + offset  # (Np,)
    centers, extents = _gripper_boxes(np.minimum(widths, MAX_WIDTH), np.asarray(depths, dtype=np.float64))
    # (Np, R, D, 3 boxes): height of each box's lowest corner
    low = (np.einsum("prdbk,rk->prdb", centers, m) - np.einsum("prdbk,rk->prdb", extents, np.abs(m)))
    return (base[:, None, None, None] + low).min(axis=-1) < 0.0


#: Grasp points each labelled part gets at least (the floor of :func:`grasp_point_groups`).
MIN_PART_POINTS = 24
#: Force-closure, self-collision-free grasps a labelled part should have; a part with fewer gets more
#: points (:func:`label_object`'s top-up rounds).
MIN_PART_GRASPS = 200
#: Top-up rounds per part (each adds as many points as the part has, on the same part).
TOP_UP_ROUNDS = 2


def grasp_point_groups(vertices: np.ndarray, faces: np.ndarray, face_labels: np.ndarray | None,
                       num_points: int, min_part_points: int, rng: np.random.Generator
                       ) -> tuple[np.ndarray, np.ndarray]:
    """Grasp points: a farthest-point subset of the whole surface, then a floor per part.

    1. ``num_points`` farthest-point picks from area-weighted surface samples (spatially even, so a
       protruding part gets points by its extent: a toy dog's legs get more than their area share).
    2. Every labelled part with fewer than ``min_part_points`` of them gets the missing ones: farthest-point
       picks among samples of its own faces, away from its points so far (a banana's stem, a toothpaste
       cap, a screwdriver shaft get the floor instead of the one or two points of step 1).

    Without ``face_labels`` (or with ``min_part_points`` = 0) this is step 1 only.

    Returns
    -------
    points : (Np, 3) float64
    groups : (Np,) int64
        The part index (0 = unlabelled face) of the face each point lies on.
    """
    faces = np.asarray(faces)
    labels = np.zeros(len(faces), np.int64) if face_labels is None else np.asarray(face_labels, np.int64)
    candidates, face = sample_surface_faces(vertices, faces, max(20 * num_points, 500), rng)
    pick = farthest_indices(candidates, num_points)
    points, groups = [candidates[pick]], [labels[face[pick]]]
    for k in np.unique(labels[labels > 0]).tolist() if min_part_points > 0 else []:
        have = groups[0] == k
        missing = min_part_points - int(have.sum())
        if missing <= 0:
            continue
        samples = sample_surface(vertices, faces[labels == k], max(20 * missing, 500), rng)
        points.append(farthest_points(samples, missing, existing=points[0][have]))
        groups.append(np.full(len(points[-1]), k, np.int64))
    return np.concatenate(points), np.concatenate(groups)


def _score_points(vertices, faces, points, rotations, depths, cloud, nthreads):
    scores, widths = antipodal_scores(vertices, faces, points, rotations, depths, nthreads=nthreads)
    collision = gripper_collisions(points, rotations, depths, widths, cloud, candidates=scores > 0)
    return scores, widths, collision


def good_grasps_per_part(points: np.ndarray, good: np.ndarray, rotations: np.ndarray, depths: np.ndarray,
                         part_tree: cKDTree, part_of_sample: np.ndarray, num_parts: int) -> np.ndarray:
    """Good grasps per part, each counted on the part of its grasp centre (as ``rgtools assign`` does).

    Parameters
    ----------
    points : (Np, 3) float
    good : (Np, V·A, D) bool
        Force-closure and collision-free candidates, rotations in view-major order.
    rotations : (V·A, 3, 3) float
        The template rotations (approach = column 0, the same for every angle of a view).
    depths : (D,) float
    part_tree : cKDTree
        Labelled surface samples; ``part_of_sample`` (S,) int their parts.
    num_parts : int

    Returns
    -------
    counts : (num_parts + 1,) int64
        Index 0 = centres nearest an unlabelled face.
    """
    per_view = good.reshape(len(points), NUM_VIEWS, -1, len(depths)).sum(axis=2)  # (Np, V, D)
    approach = np.asarray(rotations).reshape(NUM_VIEWS, -1, 3, 3)[:, 0, :, 0]  # (V, 3)
    p, v, d = np.nonzero(per_view)
    centres = points[p] + np.asarray(depths)[d, None] * approach[v]
    if len(centres) == 0:
        return np.zeros(num_parts + 1, np.int64)
    _, nearest = part_tree.query(centres, k=1)
    return np.bincount(part_of_sample[nearest], weights=per_view[p, v, d], minlength=num_parts + 1).astype(np.int64)


def label_object(vertices: np.ndarray, faces: np.ndarray, num_points: int, rng: np.random.Generator,
                 nthreads: int = 0, face_labels: np.ndarray | None = None,
                 min_part_points: int = MIN_PART_POINTS, min_part_grasps: int = MIN_PART_GRASPS,
                 top_up_rounds: int = TOP_UP_ROUNDS) -> GraspLabels:
    """GraspNet-style grasp labels of one object.

    Grasp points (:func:`grasp_point_groups`): ``num_points`` farthest-point picks over the whole
    surface, then, with ``face_labels``, a **floor per part**: every labelled part gets at least
    ``min_part_points`` (a small part such as a banana's stem or a toothpaste cap would otherwise get
    the one or two points of a uniform spread). A part whose grasp centres (point + depth · approach,
    the centre ``rgtools assign`` gives its part to) hold fewer than ``min_part_grasps`` force-closure
    (μ ≤ 1), self-collision-free grasps then gets as many points again on its faces, up to
    ``top_up_rounds`` times (thin parts have force closure from few approaches); a part still at zero
    after a round is not tried again, and is named in a warning.

    Parameters
    ----------
    vertices : (V, 3) float
        Metres, model frame.
    faces : (F, 3) int
        Closed, outward-oriented mesh.
    num_points : int
        Grasp points spread over the whole surface (farthest-point subset of surface samples).
    rng : numpy.random.Generator
        Source of the surface samples (labels depend only on it, the mesh and the options).
    face_labels : (F,) int, optional
        1-based part per face (0 = unlabelled); None = one group, the whole surface.
    min_part_points, min_part_grasps, top_up_rounds : int
        The per-part floor and top-up (above); 0 turns each off.

    Returns
    -------
    GraspLabels
        Np points (``num_points`` plus the floors and top-ups; points ordered by part), 300 views,
        12 angles, 4 depths.
    """
    points, groups = grasp_point_groups(vertices, faces, face_labels, num_points, min_part_points, rng)
    rotations = template_rotations(NUM_VIEWS, NUM_ANGLES).reshape(-1, 3, 3)
    depths = np.asarray(DEPTHS, dtype=np.float32)
    cloud = collision_cloud(vertices, faces, rng)
    scores, widths, collision = _score_points(vertices, faces, points, rotations, depths, cloud, nthreads)
    labels = None if face_labels is None else np.asarray(face_labels, np.int64)
    if labels is not None and min_part_grasps > 0 and top_up_rounds > 0:
        # good grasps are counted on the part of their grasp centre (point + depth · approach), the part
        # `rgtools assign` gives them: a dish's base gets the grasps that pinch the rim just above it
        lookup = sample_surface_faces(vertices, faces, 4000, rng)
        tree, sample_parts = cKDTree(lookup[0]), labels[lookup[1]]
        num_parts = int(labels.max())

        def per_part() -> np.ndarray:
            good = ((scores > 0) & ~collision)
            return good_grasps_per_part(points, good, rotations, depths, tree, sample_parts, num_parts)

        counts = per_part()
        tried: set[int] = set()
        for _ in range(top_up_rounds):
            short = [k for k in np.unique(groups[groups > 0]).tolist()
                     if counts[k] < min_part_grasps and not (k in tried and counts[k] == 0)]
            if not short:
                break
            extra = []
            for k in short:
                n = int((groups == k).sum())
                candidates = sample_surface(vertices, np.asarray(faces)[labels == k], max(20 * n, 500), rng)
                extra.append(farthest_points(candidates, n, existing=points[groups == k]))
                log.debug("part %d: %d good grasps on %d points; adding %d points", k, counts[k], n, n)
            new = np.concatenate(extra)
            s, w, c = _score_points(vertices, faces, new, rotations, depths, cloud, nthreads)
            new_groups = np.concatenate([np.full(len(e), k, np.int64) for e, k in zip(extra, short, strict=True)])
            points, groups = np.concatenate([points, new]), np.concatenate([groups, new_groups])
            scores, widths, collision = (np.concatenate([scores, s]), np.concatenate([widths, w]),
                                         np.concatenate([collision, c]))
            tried |= set(short)  # a part that stays at 0 after a round is not tried again
            counts = per_part()
        for k in np.flatnonzero(counts[1:] == 0) + 1:
            log.warning("part %d: no force-closure, collision-free grasp centre on it after %d points (the "
                        "gripper cannot close on it)", k, int((groups == k).sum()))
    order = np.argsort(groups, kind="stable")  # points ordered by part
    points, scores, widths, collision = points[order], scores[order], widths[order], collision[order]
    grid = (len(points), NUM_VIEWS, NUM_ANGLES, len(depths))
    angles = np.asarray(ANGLES, dtype=np.float32)
    offsets = np.empty((*grid, 3), dtype=np.float32)
    offsets[..., 0] = angles[None, None, :, None]
    offsets[..., 1] = depths[None, None, None, :]
    offsets[..., 2] = widths.reshape(grid)
    return GraspLabels(points.astype(np.float32), offsets, scores.reshape(grid), collision.reshape(grid))
