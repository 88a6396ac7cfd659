"""Rules that turn a frame's 6D grasps into the rect grasps of its part targets.

Two rules (``rgtools project --rect-rule``):

``graspnet``
    graspnetAPI's ``to_rect_grasp_group``, exactly :func:`rgtools.grasps.grasps_to_rects`: keep grasps
    whose approach is within ~8.1° of the camera +z axis (R[2, 0] > 0.99) and project its key points
    (centre = π(t − 0.02·a)). This is how GraspNet-1Billion's ``rect/%04d.npy`` was made and what
    ``rgtools synth`` writes there. Seen from 40–75° elevation, a thin part lying on the table (a blade,
    a shaft, a stem) rarely has a collision-free grasp that close to the line of sight, so most of its
    frames get no rect.

``cone`` (the default of ``rgtools project``)
    The rect a camera-axis grasp executes (graspnetAPI's ``RectGraspGroup.to_grasp_group``: approach
    along camera +z at the rect's centre, jaws closing along the rect's opening direction), kept for the
    6D grasps that such an execution reproduces closely:

    - the approach is within ``cone_deg`` of camera +z (R[2, 0] ≥ cos(cone_deg));
    - the closing axis is within ``closing_tilt_deg`` of the image plane (|R[2, 1]| ≤ sin(tilt)), so
      the opening drawn in the image is the direction the jaws really close along;
    - centre = π(c), the grasp centre c = t + depth·a between the fingertips (the centre ``rgtools
      assign`` gives its part to, so the mask under the rect centre is the part being grasped);
    - open = π(c − w/2·b̂), b̂ the closing axis projected onto the image plane and normalised, so
      the opening is the full jaw width w at the centre's depth;
    - height = the 0.02 m finger height at the centre's depth, ``0.02·fx / c_z`` px.

    The 6D grasp stays force-closure and collision-free (the scene's labels); only its approach is
    tilted by up to ``cone_deg`` from the executed one. The rects of the ``graspnet`` rule are a subset
    of the grasps this rule keeps (their key points differ by the 0.02 m base offset).

A fallback for the parts a rule leaves without a rect (``rgtools project --rect-fallback``):

``topdown`` (the default)
    Thin or small parts lying on the table (a scissors blade, a screwdriver shaft, a banana stem) have
    few collision-free 6D grasps, and the camera looks at them from 40–75° elevation, so in many frames
    neither rule above gives them a rect although they are visible. For every visible part without a
    rect in the frame, its force-closure 6D grasps (scene collisions *not* applied) are re-executed the
    way a robot executes a tabletop rect: straight down along the table normal, closing horizontally
    through the same contact centre c (so the same contact pair, and the same μ). The executed gripper is
    checked against the frame's depth image: no observed point may lie in the column swept by either
    finger (|u| ∈ [w/2, w/2 + finger width], |v| ≤ height/2, higher than the fingertips by more than
    ``clearance``; every other depth pixel is used) or under the palm (|u| ≤ w/2 + finger width, higher
    than the tips by more than :data:`PALM_HEIGHT`, 0.06 m: GraspNet's longest fingers), u along the horizontal closing axis, v across it. Its rect is the image of that
    execution: centre π(c), opening towards π(c − w/2·b̂), b̂ the closing axis made horizontal, and the
    finger height at the centre's depth. Only grasps whose closing axis is within ``closing_tilt_deg`` of
    horizontal are used, and at most ``topdown_max`` rects per part and frame are kept (the best μ
    first). ``FrameLabels.rect_fallback`` marks these rects.

All arrays: 6D grasps (N, 17) in the camera frame (metres, ``rgtools.grasps`` columns), rects (M, 7)
float32 in pixels (centre x, centre y, open x, open y, height, score, object id).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from rgtools.errors import ConfigError
from rgtools.grasps.columns import (
    APPROACH_THRESH,
    DEPTH,
    DEPTH_BASE,
    GRASP_ARRAY_LEN,
    GRASP_HEIGHT,
    OBJECT_ID,
    RECT_ARRAY_LEN,
    ROTATION,
    SCORE,
    TRANSLATION,
    WIDTH,
)
from rgtools.grasps.rects import grasps_to_rects

#: The rect rules (``RectRule.name``).
RECT_RULES = ("graspnet", "cone")
#: Fallbacks for parts a rule leaves without a rect (``RectRule.fallback``).
RECT_FALLBACKS = ("topdown", "none")
#: Finger width (m) of the ``topdown`` execution check (graspnetAPI's evaluation collision model).
FINGER_WIDTH = 0.01
#: Default tolerance (m) of the ``topdown`` check: observed points at most this much above the fingertips
#: do not count as a collision (depth noise; the jaws close a little above the contact line).
TOPDOWN_CLEARANCE = 0.001
#: Height (m) of the palm above the fingertips in the ``topdown`` check: GraspNet's deepest grasp (0.04 m)
#: plus its 0.02 m base, i.e. its longest fingers (a robot executing a rect descends to the contact height
#: whatever the label's depth was).
PALM_HEIGHT = 0.04 + DEPTH_BASE
#: ``topdown`` grasps checked per part and frame at the most (a seeded random subset of the candidates).
TOPDOWN_CANDIDATES = 512
#: Default ``topdown`` rects kept per part and frame.
TOPDOWN_MAX = 32
#: How a rect gets its part (``RectRule.part_rule``): the part mask under its centre pixel, or the part
#: its 6D grasp was assigned (``rgtools assign``) when that part is visible and the centre is on its object.
PART_RULES = ("mask", "grasp")
#: Default approach cone of the ``cone`` rule, degrees from camera +z.
CONE_DEG = 45.0
#: Default tilt of the closing axis out of the image plane allowed by the ``cone`` rule, degrees.
CLOSING_TILT_DEG = 45.0
#: Grasps converted per block (bounds the temporaries to a few MB).
_BLOCK = 1 << 16


@dataclass(frozen=True)
class RectRule:
    """How a frame's 6D grasps become rect grasps (see the module docstring)."""

    name: str = "cone"
    """``graspnet`` (graspnetAPI's approach filter and key points) or ``cone``."""
    cone_deg: float = CONE_DEG
    """``cone``: largest angle between the approach and camera +z, degrees."""
    closing_tilt_deg: float = CLOSING_TILT_DEG
    """``cone``: largest angle between the closing axis and the image plane, degrees."""
    approach_thresh: float = APPROACH_THRESH
    """``graspnet``: keep R[2, 0] > this (graspnetAPI: 0.99)."""
    part_rule: str = "grasp"
    """``mask``: a rect's part is the part mask under its centre pixel (on the same object); ``grasp``:
    the part its 6D grasp was assigned, if that part is visible in the frame and the centre pixel shows
    the same object (the paper's order: assign in 3D, then project)."""
    fallback: str = "topdown"
    """For visible parts left without a rect: ``topdown`` (re-executed, depth-checked table-normal grasps;
    module docstring) or ``none``."""
    topdown_clearance: float = TOPDOWN_CLEARANCE
    """``topdown``: metres above the fingertips an observed point may lie in a finger column."""
    topdown_max: int = TOPDOWN_MAX
    """``topdown``: rects kept per part and frame."""

    def validate(self) -> None:
        if self.name not in RECT_RULES:
            raise ConfigError(f"--rect-rule {self.name!r}: expected one of {', '.join(RECT_RULES)}")
        if not 0 < self.cone_deg < 90:
            raise ConfigError(f"--rect-cone-deg {self.cone_deg}: expected an angle in (0, 90) degrees")
        if not 0 < self.closing_tilt_deg <= 90:
            raise ConfigError(f"--rect-closing-tilt-deg {self.closing_tilt_deg}: expected an angle in (0, 90]")
        if self.fallback not in RECT_FALLBACKS:
            raise ConfigError(f"--rect-fallback {self.fallback!r}: expected one of {', '.join(RECT_FALLBACKS)}")
        if not 0 <= self.topdown_clearance <= 0.02:
            raise ConfigError(f"--topdown-clearance {self.topdown_clearance}: expected metres in [0, 0.02]")
        if self.topdown_max < 1:
            raise ConfigError(f"--topdown-max {self.topdown_max}: expected ≥ 1 rect per part")
        if self.part_rule not in PART_RULES:
            raise ConfigError(f"--rect-part-rule {self.part_rule!r}: expected one of {', '.join(PART_RULES)}")

    def settings(self) -> dict:
        """What changes the rects (for the settings hash); the unused angles are left out."""
        if self.name == "graspnet":
            out = {"rect_rule": "graspnet", "approach_thresh": self.approach_thresh, "rect_part_rule": self.part_rule}
        else:
            out = {"rect_rule": "cone", "rect_cone_deg": self.cone_deg,
                   "rect_closing_tilt_deg": self.closing_tilt_deg, "rect_part_rule": self.part_rule}
        out["rect_fallback"] = self.fallback
        if self.fallback == "topdown":
            out.update(rect_closing_tilt_deg=self.closing_tilt_deg, topdown_clearance=self.topdown_clearance,
                       topdown_max=self.topdown_max)
        return out


def cone_rects(grasps: np.ndarray, K: np.ndarray, cone_deg: float = CONE_DEG,
               closing_tilt_deg: float = CLOSING_TILT_DEG) -> tuple[np.ndarray, np.ndarray]:
    """Rects of the ``cone`` rule.

    Parameters
    ----------
    grasps : (N, 17) float
        Camera frame.
    K : (3, 3) float
        Camera matrix.
    cone_deg, closing_tilt_deg : float
        Degrees (module docstring).

    Returns
    -------
    rects : (M, 7) float32
    kept : (M,) int64
        Index of each rect's grasp in ``grasps``.
    """
    g = np.asarray(grasps).reshape(-1, GRASP_ARRAY_LEN)
    K = np.asarray(K, np.float64)
    rot = ROTATION.start
    a_z, b_z = g[:, rot + 6], g[:, rot + 7]  # R[2, 0] (approach · z), R[2, 1] (closing · z)
    keep = (a_z >= np.cos(np.deg2rad(cone_deg))) & (np.abs(b_z) <= np.sin(np.deg2rad(closing_tilt_deg)))
    kept = np.flatnonzero(keep)
    rects = np.empty((len(kept), RECT_ARRAY_LEN), np.float32)
    fx, fy, cx, cy = K[0, 0], K[1, 1], K[0, 2], K[1, 2]
    for start in range(0, len(kept), _BLOCK):
        rows = g[kept[start:start + _BLOCK]].astype(np.float64)
        R = rows[:, ROTATION].reshape(-1, 3, 3)
        a, b = R[:, :, 0], R[:, :, 1]
        c = rows[:, TRANSLATION] + rows[:, DEPTH, None] * a  # grasp centre between the fingertips
        b_img = b[:, :2] / np.maximum(np.linalg.norm(b[:, :2], axis=1, keepdims=True), 1e-9)
        z = np.maximum(c[:, 2], 1e-6)
        out = rects[start:start + len(rows)]
        out[:, 0] = c[:, 0] / z * fx + cx
        out[:, 1] = c[:, 1] / z * fy + cy
        half = rows[:, WIDTH] / 2
        out[:, 2] = (c[:, 0] - half * b_img[:, 0]) / z * fx + cx
        out[:, 3] = (c[:, 1] - half * b_img[:, 1]) / z * fy + cy
        out[:, 4] = GRASP_HEIGHT * fx / z
        out[:, 5] = rows[:, SCORE]
        out[:, 6] = rows[:, OBJECT_ID]
    return rects, kept


def frame_rects(grasps: np.ndarray, K: np.ndarray, rule: RectRule | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Rect grasps of a frame's 6D grasps under ``rule`` (default: :class:`RectRule`'s defaults).

    Returns
    -------
    rects : (M, 7) float32
    kept : (M,) int64
        Index of each rect's grasp in ``grasps``.
    """
    rule = rule or RectRule()
    if rule.name == "graspnet":
        return grasps_to_rects(grasps, K, approach_thresh=rule.approach_thresh)
    if rule.name == "cone":
        return cone_rects(grasps, K, rule.cone_deg, rule.closing_tilt_deg)
    raise ConfigError(f"rect rule {rule.name!r}: expected one of {', '.join(RECT_RULES)}")


def topdown_rects(grasps: np.ndarray, K: np.ndarray, table_from_cam: np.ndarray, depth_m: np.ndarray,
                  closing_tilt_deg: float = CLOSING_TILT_DEG, clearance: float = TOPDOWN_CLEARANCE,
                  max_rects: int = TOPDOWN_MAX, seed: int | tuple[int, ...] = 0,
                  centre_mask: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Rects of the ``topdown`` fallback for one part's grasps (module docstring).

    Parameters
    ----------
    grasps : (N, 17) float
        The part's force-closure 6D grasps, camera frame (scene collisions need not be applied).
    K : (3, 3) float
        Camera matrix.
    table_from_cam : (4, 4) float
        ``T_table←cam`` of the frame (the table's top is z = 0, +z up).
    depth_m : (H, W) float
        The frame's depth, metres (0 = invalid).
    closing_tilt_deg, clearance, max_rects
        Largest tilt of the closing axis out of the horizontal (degrees), tolerance (m), rects kept.
    seed : int or tuple of ints
        Seeds the choice of the :data:`TOPDOWN_CANDIDATES` grasps checked when there are more.
    centre_mask : (H, W) bool, optional
        Only grasps whose centre pixel is True here are candidates (the object's visible pixels: a
        rect whose centre shows an occluder would not be the object's).

    Returns
    -------
    rects : (M, 7) float32, M ≤ max_rects
        Best μ first.
    kept : (M,) int64
        Index of each rect's grasp in ``grasps``.
    """
    from scipy.spatial import cKDTree

    empty = np.zeros((0, RECT_ARRAY_LEN), np.float32), np.zeros(0, np.int64)
    g = np.asarray(grasps, np.float64).reshape(-1, GRASP_ARRAY_LEN)
    K = np.asarray(K, np.float64)
    T = np.asarray(table_from_cam, np.float64)
    R = g[:, ROTATION].reshape(-1, 3, 3)
    c = g[:, TRANSLATION] + g[:, DEPTH, None] * R[:, :, 0]  # contact centre, camera frame
    c_t = c @ T[:3, :3].T + T[:3, 3]                         # ... and table frame
    b_t = R[:, :, 1] @ T[:3, :3].T                           # closing axis, table frame
    b_norm = np.linalg.norm(b_t[:, :2], axis=1)
    fx, fy, cx, cy = K[0, 0], K[1, 1], K[0, 2], K[1, 2]
    z = np.maximum(c[:, 2], 1e-6)
    u_px, v_px = c[:, 0] / z * fx + cx, c[:, 1] / z * fy + cy
    H, W = depth_m.shape
    ok = ((np.abs(b_t[:, 2]) <= np.sin(np.deg2rad(closing_tilt_deg))) & (b_norm > 1e-6) & (c_t[:, 2] > 0)
          & (c[:, 2] > 0) & (u_px >= 0) & (u_px <= W - 1) & (v_px >= 0) & (v_px <= H - 1))
    cand = np.flatnonzero(ok)
    if centre_mask is not None:
        cand = cand[np.asarray(centre_mask)[np.rint(v_px[cand]).astype(np.int64), np.rint(u_px[cand]).astype(np.int64)]]
    if len(cand) > TOPDOWN_CANDIDATES:
        cand = np.sort(np.random.default_rng(seed).choice(cand, TOPDOWN_CANDIDATES, replace=False))
    cand = cand[np.argsort(-g[cand, SCORE], kind="stable")]  # best μ first
    if len(cand) == 0:
        return empty
    b_hat = b_t[:, :2] / np.maximum(b_norm, 1e-9)[:, None]    # horizontal closing direction (x, y)

    # Observed points near the candidates (every other pixel of a box around them: a finger column is
    # still ≥ 5 samples wide at 1 m), in the table frame.
    reach = float(np.max(g[cand, WIDTH])) / 2 + FINGER_WIDTH + GRASP_HEIGHT
    pad = 1.5 * reach * max(fx, fy) / float(np.min(z[cand]))
    r0, r1 = int(max(np.min(v_px[cand]) - pad, 0)), int(min(np.max(v_px[cand]) + pad, H - 1)) + 1
    c0, c1 = int(max(np.min(u_px[cand]) - pad, 0)), int(min(np.max(u_px[cand]) + pad, W - 1)) + 1
    d = np.asarray(depth_m[r0:r1:2, c0:c1:2], np.float64)
    rows, cols = np.nonzero(d > 0)
    dz = d[rows, cols]
    rows, cols = 2 * rows + r0, 2 * cols + c0
    pts = np.column_stack([(cols - cx) / fx * dz, (rows - cy) / fy * dz, dz]) @ T[:3, :3].T + T[:3, 3]
    if len(pts) == 0:
        return empty

    # The fingers and palm sweep vertical columns, so the neighbours are found in the table plane.
    tree = cKDTree(pts[:, :2])
    radius = np.hypot(g[cand, WIDTH] / 2 + FINGER_WIDTH, GRASP_HEIGHT / 2)
    chosen: list[int] = []
    for i, near in _lazy_ball_queries(tree, c_t[cand, :2], radius, cand):
        q = pts[near]
        rel = q[:, :2] - c_t[i, :2]
        u = np.abs(rel @ b_hat[i])
        v = np.abs(rel[:, 0] * b_hat[i, 1] - rel[:, 1] * b_hat[i, 0])
        h = q[:, 2] - c_t[i, 2]                                  # height above the fingertips
        half = g[i, WIDTH] / 2
        band = (v <= GRASP_HEIGHT / 2) & (u <= half + FINGER_WIDTH)
        finger = band & (u >= half) & (h > clearance)
        palm = band & (h > PALM_HEIGHT)
        if not (finger | palm).any():
            chosen.append(int(i))
            if len(chosen) == max_rects:
                break  # the remaining candidates' neighbours are never queried
    kept = np.asarray(chosen, np.int64)
    if len(kept) == 0:
        return empty
    rects = np.empty((len(kept), RECT_ARRAY_LEN), np.float32)
    # The opening end, w/2 from the centre along the horizontal closing axis, back in the camera frame.
    b_cam = np.concatenate([b_hat[kept], np.zeros((len(kept), 1))], axis=1) @ T[:3, :3]
    open_pt = c[kept] - (g[kept, WIDTH] / 2)[:, None] * b_cam
    oz = np.maximum(open_pt[:, 2], 1e-6)
    rects[:, 0], rects[:, 1] = u_px[kept], v_px[kept]
    rects[:, 2] = open_pt[:, 0] / oz * fx + cx
    rects[:, 3] = open_pt[:, 1] / oz * fy + cy
    rects[:, 4] = GRASP_HEIGHT * fx / z[kept]
    rects[:, 5] = g[kept, SCORE]
    rects[:, 6] = g[kept, OBJECT_ID]
    return rects, kept


def _lazy_ball_queries(tree, centres: np.ndarray, radius: np.ndarray, ids: np.ndarray, block: int = 32):
    """Yield (id, neighbour indices) per centre, querying ``tree`` a block at a time (callers stop early)."""
    for start in range(0, len(ids), block):
        stop = start + block
        yield from zip(ids[start:stop], tree.query_ball_point(centres[start:stop], radius[start:stop]), strict=True)
