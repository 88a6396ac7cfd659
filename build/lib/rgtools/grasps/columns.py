"""Column layout of the grasp arrays and the fixed grids of the GraspNet-1Billion labels.

A 6D grasp array is (N, 17): ``score, width, height, depth, R (9, row-major), t (3), object id``; a rectangle
grasp array is (N, 7): ``center x, center y, open x, open y, height (px), score, object id``. Use the named
constants below instead of bare column numbers.
"""

from __future__ import annotations

import numpy as np

# --- 6D grasps, (N, 17) ---------------------------------------------------------------------------------
GRASP_ARRAY_LEN = 17
SCORE = 0
"""Column of the score, 1.1 − μ (higher is better)."""
WIDTH = 1
"""Column of the jaw opening width, metres."""
HEIGHT = 2
"""Column of the finger height, metres (0.02 for labels)."""
DEPTH = 3
"""Column of the approach depth past the grasp point, metres."""
ROTATION = slice(4, 13)
"""Columns of the 3×3 rotation, row-major; its columns are the gripper x (approach), y (closing), z axes."""
TRANSLATION = slice(13, 16)
"""Columns of the grasp point, metres, camera frame."""
OBJECT_ID = 16
"""Column of the 0-based object id (−1 = unknown)."""

# --- rectangle grasps, (N, 7) ---------------------------------------------------------------------------
RECT_ARRAY_LEN = 7
RECT_CENTER = slice(0, 2)
"""Columns of the rectangle centre (x = column, y = row), pixels."""
RECT_OPEN = slice(2, 4)
"""Columns of the point where one jaw sits, pixels; the opening width is 2·|open − center|."""
RECT_HEIGHT = 4
"""Column of the rectangle thickness, pixels."""
RECT_SCORE = 5
"""Column of the score, 1.1 − μ."""
RECT_OBJECT_ID = 6
"""Column of the 0-based object id."""

# --- label grids -----------------------------------------------------------------------------------------
NUM_VIEWS = 300
NUM_ANGLES = 12
NUM_DEPTHS = 4
GRASP_HEIGHT = 0.02
"""Finger height of every labelled grasp, metres."""
DEPTH_BASE = 0.02
"""Distance from the grasp point back to the finger base along the approach, metres."""
RECT_GRASP_DEPTH = 0.02
"""Depth given to a 6D grasp rebuilt from a rectangle, metres (graspnetAPI's value)."""
SCORE_BASE = 1.1
"""Loaded score = SCORE_BASE − μ."""

ANGLES = np.arange(NUM_ANGLES) * (np.pi / NUM_ANGLES)
"""(12,) float64: in-plane angles k·π/12, radians."""
DEPTHS = 0.01 * np.arange(1, NUM_DEPTHS + 1)
"""(4,) float64: approach depths 0.01 … 0.04 m."""
FRICTION_LADDER = np.round(0.1 * np.arange(1, 11), 1)
"""(10,) float64: the friction coefficients μ = 0.1 … 1.0 that labels take (−1 = no force closure)."""
for _constant in (ANGLES, DEPTHS, FRICTION_LADDER):
    _constant.flags.writeable = False

DEFAULT_FRIC_COEF_THRESH = 0.4
APPROACH_THRESH = 0.99
"""6D → rect keeps grasps with R[2, 0] above this (approach within ~8.1° of the camera +z)."""
NMS_TRANSLATION_THRESH = 0.03
"""Metres."""
NMS_ROTATION_THRESH = np.pi / 6
"""Radians (30°)."""
