"""Constants every stage shares: depth units, the four evaluation scenarios, the (object, part) pixel key."""

from __future__ import annotations

import numpy as np

#: Depth PNG units per metre: GraspNet-1Billion stores millimetres (``factor_depth`` in meta.mat).
DEPTH_SCALE = 1000.0

#: The paper's four evaluation scenarios (Table III), in its column order.
SCENARIOS: tuple[str, ...] = ("object/explicit", "object/implicit", "part/explicit", "part/implicit")

#: Part indices fit a uint8 part mask: 1..255 (0 = unlabelled).
MAX_PARTS = 255


def part_key(obj_ids: np.ndarray | int, parts: np.ndarray | int) -> np.ndarray:
    """One int64 per (object, part): ``(obj_id + 1) · 256 + part``.

    ``obj_id + 1`` is the label PNG's value, so ``part_key(label - 1, part_mask)`` keys every pixel the same
    way as an (object, part) table row; part 0 (unlabelled) gets its own key per object.
    """
    return (np.asarray(obj_ids, np.int64) + 1) * (MAX_PARTS + 1) + np.asarray(parts, np.int64)
