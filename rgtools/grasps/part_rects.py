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

    def validate(self) -> None:
        if self.name not in RECT_RULES:
            raise ConfigError(f"--rect-rule {self.name!r}: expected one of {', '.join(RECT_RULES)}")
        if not 0 < self.cone_deg < 90:
            raise ConfigError(f"--rect-cone-deg {self.cone_deg}: expected an angle in (0, 90) degrees")
        if not 0 < self.closing_tilt_deg <= 90:
            raise ConfigError(f"--rect-closing-tilt-deg {self.closing_tilt_deg}: expected an angle in (0, 90]")
        if self.part_rule not in PART_RULES:
            raise ConfigError(f"--rect-part-rule {self.part_rule!r}: expected one of {', '.join(PART_RULES)}")

    def settings(self) -> dict:
        """What changes the rects (for the settings hash); the unused angles are left out."""
        if self.name == "graspnet":
            return {"rect_rule": "graspnet", "approach_thresh": self.approach_thresh,
                    "rect_part_rule": self.part_rule}
        return {"rect_rule": "cone", "rect_cone_deg": self.cone_deg, "rect_closing_tilt_deg": self.closing_tilt_deg,
                "rect_part_rule": self.part_rule}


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
