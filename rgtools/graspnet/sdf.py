"""``models/%03d/textured.sdf``: the dex-net signed distance field graspnetAPI's evaluator reads.

Format (SDFGen's, read by graspnetAPI's vendored ``meshpy.sdf_file.SdfFile._read_3d``), plain text::

    nx ny nz            grid dimensions (ints)
    ox oy oz            model-frame position of grid node (0, 0, 0), metres
    dx                  grid spacing, metres
    v_000               nx·ny·nz values, one per line, x fastest, then y, then z
    v_100
    ...

Node (i, j, k) lies at ``origin + dx·(i, j, k)``; values are signed distances in metres, **negative inside**
the object (SDFGen's convention, which dex-net's contact search relies on: a jaw closing along a line
stops where the interpolated value changes sign).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from rgtools import fileio
from rgtools.errors import DataError
from rgtools.graspnet.files import _read_bytes
from rgtools.graspnet.layout import PathLike, model_sdf_path

__all__ = [  # the public names, re-exported by rgtools.graspnet
    "SignedDistanceField",
    "read_model_sdf",
    "read_sdf",
    "write_model_sdf",
    "write_sdf",
]


@dataclass(frozen=True)
class SignedDistanceField:
    """A dex-net SDF grid.

    Attributes
    ----------
    values : (nx, ny, nz) float32
        Signed distance (m) at each node, negative inside.
    origin : (3,) float64
        Model-frame position of node (0, 0, 0), metres.
    resolution : float
        Grid spacing, metres.
    """

    values: np.ndarray
    origin: np.ndarray
    resolution: float

    @property
    def dims(self) -> tuple[int, int, int]:
        return tuple(int(n) for n in self.values.shape)  # type: ignore[return-value]

    def node_points(self) -> np.ndarray:
        """Model-frame position of every node, (nx, ny, nz, 3) float64, metres."""
        axes = [self.origin[a] + self.resolution * np.arange(n) for a, n in enumerate(self.values.shape)]
        return np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1)

    def sample(self, points: np.ndarray) -> np.ndarray:
        """Trilinear interpolation at model-frame ``points`` (N, 3) -> (N,) float64 (clamped to the grid)."""
        g = (np.asarray(points, dtype=np.float64) - self.origin) / self.resolution
        dims = np.asarray(self.values.shape)
        g = np.clip(g, 0, dims - 1 - 1e-9)
        i0 = np.floor(g).astype(np.int64)
        f = g - i0
        out = np.zeros(len(g))
        for corner in np.ndindex(2, 2, 2):
            c = np.asarray(corner)
            w = np.prod(np.where(c, f, 1 - f), axis=1)
            idx = np.minimum(i0 + c, dims - 1)
            out += w * self.values[idx[:, 0], idx[:, 1], idx[:, 2]]
        return out


def format_sdf(sdf: SignedDistanceField) -> str:
    """The ``.sdf`` text of ``sdf`` (values to the micrometre, which is 1/1000 of GraspNet's grid spacing)."""
    values = np.asarray(sdf.values)
    if values.ndim != 3 or min(values.shape) < 2:
        raise ValueError(f"values must be (nx, ny, nz) with every dimension ≥ 2, got {values.shape}")
    if not np.all(np.isfinite(values)):
        raise ValueError("values must be finite")
    if not (np.isfinite(sdf.resolution) and sdf.resolution > 0):
        raise ValueError(f"resolution must be > 0, got {sdf.resolution}")
    nx, ny, nz = values.shape
    ox, oy, oz = (float(v) for v in sdf.origin)
    header = f"{nx} {ny} {nz}\n{ox!r} {oy!r} {oz!r}\n{float(sdf.resolution)!r}\n"
    # x fastest: Fortran order of the (nx, ny, nz) array
    body = "\n".join(map("{:.6f}".format, values.ravel(order="F").tolist()))
    return header + body + "\n"


def write_sdf(path: PathLike, sdf: SignedDistanceField) -> None:
    """Write ``sdf`` to ``path`` atomically (see the module docstring for the format)."""
    fileio.write_text(path, format_sdf(sdf))


def read_sdf(path: PathLike) -> SignedDistanceField:
    """Read a ``.sdf`` file (dims, origin, resolution, values x fastest).

    Raises
    ------
    DataError
        One line naming the file for a malformed header or a value count that does not match the dims.
    """
    from pathlib import Path

    path = Path(path)
    text = _read_bytes(path, "a dex-net .sdf file").decode("ascii", errors="replace")
    lines = text.split("\n", 3)
    if len(lines) < 4:
        raise DataError(path, "truncated: expected 3 header lines (dims, origin, resolution) and values")
    try:
        dims = [int(v) for v in lines[0].split()]
        origin = np.array([float(v) for v in lines[1].split()])
        resolution = float(lines[2])
    except ValueError as exc:
        raise DataError(path, f"malformed header ({exc})") from None
    if len(dims) != 3 or min(dims) < 1 or origin.shape != (3,):
        raise DataError(path, f"header: expected 'nx ny nz' and 'ox oy oz', got {lines[0]!r} and {lines[1]!r}")
    if not (np.isfinite(resolution) and resolution > 0):
        raise DataError(path, f"resolution must be > 0, got {lines[2]!r}")
    try:
        values = np.array(lines[3].split(), dtype=np.float64)
    except ValueError as exc:
        raise DataError(path, f"malformed value ({exc})") from None
    expected = dims[0] * dims[1] * dims[2]
    if values.size != expected:
        raise DataError(path, f"has {values.size} values, dims {dims[0]}×{dims[1]}×{dims[2]} need {expected}")
    grid = values.reshape(dims[2], dims[1], dims[0]).transpose(2, 1, 0).astype(np.float32)
    return SignedDistanceField(np.ascontiguousarray(grid), origin, resolution)


def write_model_sdf(root: PathLike, obj_id: int, sdf: SignedDistanceField) -> None:
    """Write ``models/%03d/textured.sdf``."""
    write_sdf(model_sdf_path(root, obj_id), sdf)


def read_model_sdf(root: PathLike, obj_id: int) -> SignedDistanceField:
    """Read ``models/%03d/textured.sdf``."""
    return read_sdf(model_sdf_path(root, obj_id))
