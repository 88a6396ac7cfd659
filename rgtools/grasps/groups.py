"""``GraspGroup`` and ``RectGraspGroup``: thin wrappers over (N, 17) and (N, 7) arrays.

They name the columns and chain the module functions; the arrays stay available as ``.array`` and files
are plain ``np.save`` of them, as in graspnetAPI (``GraspGroup(np.load(path))`` reads its dumps).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any, Self

import numpy as np
from numpy.typing import ArrayLike

from rgtools.errors import DataError
from rgtools.fileio import atomic_path
from rgtools.grasps import rects as _rects
from rgtools.grasps.columns import (
    APPROACH_THRESH,
    DEPTH,
    GRASP_ARRAY_LEN,
    HEIGHT,
    NMS_ROTATION_THRESH,
    NMS_TRANSLATION_THRESH,
    RECT_ARRAY_LEN,
    RECT_CENTER,
    RECT_HEIGHT,
    RECT_OPEN,
    RECT_SCORE,
    ROTATION,
    SCORE,
    TRANSLATION,
    WIDTH,
)
from rgtools.grasps.nms import nms_grasps


def _column(index: int | slice, doc: str) -> property:
    """A read-only property: the view ``array[:, index]`` (one column or a block of columns)."""
    return property(lambda self: self.array[:, index], doc=doc)


class _ArrayGroup:
    """Shared behaviour: a float (N, columns) array, indexing that returns the same type, npy files."""

    columns: int = 0
    kind: str = ""
    score_column: int = 0
    __slots__ = ("array",)

    def __init__(self, array: ArrayLike | str | Path | None = None):
        """Wrap an (N, columns) float array (not copied), or read an ``.npy`` path like graspnetAPI."""
        if isinstance(array, str | Path):
            array = self.from_npy(array).array
        arr = np.zeros((0, self.columns), dtype=np.float32) if array is None else np.asarray(array)
        if arr.ndim != 2 or arr.shape[1] != self.columns:
            raise ValueError(
                f"{type(self).__name__} needs an (N, {self.columns}) array, found shape {arr.shape}"
            )
        if not np.issubdtype(arr.dtype, np.floating):
            arr = arr.astype(np.float32)
        self.array: np.ndarray = arr

    def __len__(self) -> int:
        return len(self.array)

    def __getitem__(self, index: Any) -> Self:
        """An int (Python or NumPy) gives a one-row group; slices, masks and index arrays a sub-group."""
        if isinstance(index, int | np.integer):
            return type(self)(self.array[[index]])
        return type(self)(self.array[index])

    def __repr__(self) -> str:
        return f"{type(self).__name__}({len(self)} {self.kind} grasps, {self.array.dtype})"

    @property
    def scores(self) -> np.ndarray:
        """(N,) score 1.1 − μ."""
        return self.array[:, self.score_column]

    @property
    def object_ids(self) -> np.ndarray:
        """(N,) int32, the object-id column rounded."""
        return np.rint(self.array[:, -1]).astype(np.int32)

    def sort_by_score(self, descending: bool = True) -> Self:
        """A copy sorted by score (stable: ties keep their order)."""
        key = -self.scores if descending else self.scores
        return type(self)(self.array[np.argsort(key, kind="stable")])

    @classmethod
    def concatenate(cls, groups: list[Self]) -> Self:
        if not groups:
            return cls()
        return cls(np.concatenate([g.array for g in groups], axis=0))

    @classmethod
    def from_npy(cls, path: str | Path) -> Self:
        """Read an ``np.save``'d (N, columns) array (graspnetAPI's ``save_npy`` files)."""
        path = Path(path)
        expected = f"an (N, {cls.columns}) {cls.kind} grasp array (.npy)"
        if not path.is_file():
            raise DataError(path, f"file not found; expected {expected}")
        try:
            arr = np.load(path, allow_pickle=False)
        except (ValueError, OSError, EOFError) as exc:
            raise DataError(path, f"unreadable or truncated npy ({exc}); expected {expected}") from None
        if arr.ndim != 2 or arr.shape[1] != cls.columns or not np.issubdtype(arr.dtype, np.floating):
            raise DataError(path, f"array has shape {arr.shape} and dtype {arr.dtype}; expected {expected}")
        return cls(arr)

    def save_npy(self, path: str | Path) -> None:
        """Write the array with ``np.save``, atomically."""
        with atomic_path(path) as tmp:
            np.save(tmp, self.array)


class GraspGroup(_ArrayGroup):
    """6D grasps, an (N, 17) array in the camera frame (graspnetAPI ``GraspGroup``).

    Columns: score, width, height, depth (m), rotation (9, row-major), translation (3, m), object id.
    """

    columns = GRASP_ARRAY_LEN
    kind = "6D"
    score_column = SCORE
    __slots__ = ()

    widths = _column(WIDTH, "(N,) jaw opening, metres.")
    heights = _column(HEIGHT, "(N,) finger height, metres.")
    depths = _column(DEPTH, "(N,) approach depth, metres.")
    translations = _column(TRANSLATION, "(N, 3) view: grasp points, metres.")

    @property
    def rotations(self) -> np.ndarray:
        """(N, 3, 3) view: columns are the approach, closing and height axes."""
        return self.array[:, ROTATION].reshape(-1, 3, 3)

    def transform(self, T: ArrayLike) -> GraspGroup:
        """Grasps moved by a 4×4 transform: ``t ← R_T·t + t_T``, ``R ← R_T·R``."""
        T = np.asarray(T, dtype=np.float64)
        if T.shape != (4, 4):
            raise ValueError(f"transform must be (4, 4), found shape {T.shape}")
        out = self.array.copy()
        rotations = np.matmul(T[:3, :3], self.rotations.astype(np.float64))
        out[:, ROTATION] = rotations.reshape(-1, 9)
        out[:, TRANSLATION] = self.translations.astype(np.float64) @ T[:3, :3].T + T[:3, 3]
        return GraspGroup(out)

    def nms(
        self, translation_thresh: float = NMS_TRANSLATION_THRESH, rotation_thresh: float = NMS_ROTATION_THRESH
    ) -> GraspGroup:
        """:func:`rgtools.grasps.nms_grasps`: kept grasps, sorted by score."""
        return GraspGroup(nms_grasps(self.array, translation_thresh, rotation_thresh)[0])

    def to_rect(
        self,
        camera: str | ArrayLike,
        approach_thresh: float = APPROACH_THRESH,
        hardcoded_intrinsics: bool = False,
    ) -> RectGraspGroup:
        """:func:`rgtools.grasps.grasps_to_rects` (an empty group where graspnetAPI returns None)."""
        return RectGraspGroup(
            _rects.grasps_to_rects(self.array, camera, approach_thresh, hardcoded_intrinsics)[0]
        )


class RectGraspGroup(_ArrayGroup):
    """Rectangle grasps, an (N, 7) array in pixels (graspnetAPI ``RectGraspGroup``).

    Columns: center x, center y, open x, open y, height (px), score, object id.
    """

    columns = RECT_ARRAY_LEN
    kind = "rect"
    score_column = RECT_SCORE
    __slots__ = ()

    centers = _column(RECT_CENTER, "(N, 2) view, pixels (x = column, y = row).")
    opens = _column(RECT_OPEN, "(N, 2) view, pixels: where one jaw sits.")
    heights = _column(RECT_HEIGHT, "(N,) thickness, pixels.")

    @property
    def widths(self) -> np.ndarray:
        """(N,) opening ``2·|open − center|``, pixels."""
        return _rects.rect_widths(self.array)

    @property
    def angles(self) -> np.ndarray:
        """(N,) radians in (−π/2, π/2]."""
        return _rects.rect_angles(self.array)

    def corners(self) -> np.ndarray:
        """(N, 4, 2) float64 corners, pixels."""
        return _rects.rect_corners(self.array)

    def to_grasps(
        self, depth_mm: ArrayLike, camera: str | ArrayLike, hardcoded_intrinsics: bool = False
    ) -> GraspGroup:
        """:func:`rgtools.grasps.rects_to_grasps` (an empty group where graspnetAPI returns None)."""
        return GraspGroup(_rects.rects_to_grasps(self.array, depth_mm, camera, hardcoded_intrinsics)[0])
