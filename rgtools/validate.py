"""The validation layer shared by every reader and every stage's output folder.

Readers call these helpers at the boundary (right after decoding a file) so that a malformed value is
reported as one :class:`~rgtools.errors.DataError` naming the file and the problem, never as a NumPy or
library traceback several calls later, and never passed on silently to a downstream stage.

- text: :func:`read_text` / :func:`iter_text_lines` (strict UTF-8, the line of the first bad byte, NUL bytes)
- JSON: :func:`read_json`
- arrays: :func:`require_finite`, :func:`require_range`, :func:`rotation_error`, :func:`require_rotations`
- output folders: :func:`guard_output_dir` (refuse to write into a dataset root, another stage's output
  or a folder inside an input unless ``--overwrite``)
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from rgtools.errors import ConfigError, DataError

#: Largest |coordinate| (metres) accepted in a model, pose or grasp: a table-top scene is ~1 m across; a
#: value beyond this is a unit error (mm read as m) or corrupt data that would wreck every downstream step.
MAX_METRES = 100.0
#: Tolerance of ``R·Rᵀ = I`` and ``det R = 1`` for stored rotations (float32 storage rounds to ~1e-7).
ROTATION_TOL = 1e-3


# ---------------------------------------------------------------------------------------------------
# Text
# ---------------------------------------------------------------------------------------------------


def _decode(path: Path, data: bytes, *, allow_nul: bool = False) -> str:
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as exc:
        line = data.count(b"\n", 0, exc.start) + 1
        col = exc.start - (data.rfind(b"\n", 0, exc.start) + 1) + 1
        raise DataError(f"{path}:{line}", f"not UTF-8 text (byte 0x{data[exc.start]:02x} at column {col}: "
                                          f"{exc.reason}); save the file as UTF-8") from None
    if not allow_nul and "\x00" in text:
        pos = text.index("\x00")
        line = text.count("\n", 0, pos) + 1
        raise DataError(f"{path}:{line}", "contains a NUL byte (binary data or a corrupt file, not text)")
    return text


def read_text(path: str | Path, what: str = "a UTF-8 text file") -> str:
    """The whole of a UTF-8 text file; DataError naming the file (and line) when missing, unreadable or not
    UTF-8. A leading byte-order mark is dropped."""
    path = Path(path)
    if not path.exists():
        raise DataError(path, f"missing file (expected {what})")
    if path.is_dir():
        raise DataError(path, f"is a folder (expected {what})")
    try:
        data = path.read_bytes()
    except OSError as exc:
        raise DataError(path, f"cannot read ({exc.strerror or exc})") from exc
    return _decode(path, data).removeprefix("\ufeff")


def iter_text_lines(path: str | Path, what: str = "a UTF-8 text file") -> list[tuple[int, str]]:
    """``(1-based line number, line without its newline)`` of a UTF-8 text file (see :func:`read_text`).

    Lines end at ``\n`` only (``str.splitlines`` would also split at form feeds and U+2028, shifting the
    line numbers reported against an editor's)."""
    text = read_text(path, what)
    lines = text.split("\n")
    if lines and lines[-1] == "":
        lines.pop()
    return [(n, line.removesuffix("\r")) for n, line in enumerate(lines, start=1)]


def read_json(path: str | Path, what: str = "a JSON file") -> Any:
    """A decoded JSON document; DataError ``file:line: not valid JSON (...)`` otherwise."""
    text = read_text(path, what)
    try:
        return json.loads(text)
    except json.JSONDecodeError as exc:
        raise DataError(f"{path}:{exc.lineno}", f"not valid JSON ({exc.msg} at column {exc.colno}; "
                                                f"expected {what})") from None


# ---------------------------------------------------------------------------------------------------
# Arrays
# ---------------------------------------------------------------------------------------------------


def require_finite(path: str | Path, name: str, arr: np.ndarray) -> np.ndarray:
    """``arr`` unchanged when every value is finite, else DataError with the count of NaN / inf values."""
    arr = np.asarray(arr)
    if arr.dtype.kind in "fc":
        bad = ~np.isfinite(arr)
        if bad.any():
            first = np.unravel_index(int(np.argmax(bad)), arr.shape) if arr.ndim else ()
            raise DataError(path, f"{name}: {int(bad.sum())} of {arr.size} values are NaN or inf "
                                  f"(first at index {tuple(int(i) for i in first)})")
    return arr


def require_range(path: str | Path, name: str, arr: np.ndarray, lo: float | None = None,
                  hi: float | None = None, unit: str = "") -> np.ndarray:
    """``arr`` unchanged when finite and within ``[lo, hi]``, else DataError with the count outside."""
    arr = require_finite(path, name, arr)
    if arr.size == 0:
        return arr
    bad = np.zeros(arr.shape, bool)
    if lo is not None:
        bad |= arr < lo
    if hi is not None:
        bad |= arr > hi
    if bad.any():
        span = f"[{'-inf' if lo is None else lo}, {'inf' if hi is None else hi}]{' ' + unit if unit else ''}"
        raise DataError(path, f"{name}: {int(bad.sum())} of {arr.size} values outside {span} "
                              f"(found {float(arr.min()):.4g} .. {float(arr.max()):.4g})")
    return arr


def rotation_error(rotations: np.ndarray) -> np.ndarray:
    """Per matrix of ``rotations`` (..., 3, 3): max |R·Rᵀ − I| plus |det R − 1| (0 for a proper rotation)."""
    R = np.asarray(rotations, dtype=np.float64)
    gram = np.einsum("...ij,...kj->...ik", R, R) - np.eye(3)
    return np.abs(gram).max(axis=(-2, -1)) + np.abs(np.linalg.det(R) - 1.0)


def require_rotations(path: str | Path, name: str, rotations: np.ndarray, tol: float = ROTATION_TOL) -> None:
    """DataError unless every (3, 3) matrix of ``rotations`` (..., 3, 3) is orthonormal with det +1."""
    require_finite(path, name, rotations)
    err = rotation_error(rotations).reshape(-1)
    bad = err > tol
    if bad.any():
        first = int(np.argmax(bad))
        scale = float(np.cbrt(abs(np.linalg.det(np.asarray(rotations, np.float64).reshape(-1, 3, 3)[first]))))
        raise DataError(path, f"{name}: {int(bad.sum())} of {err.size} rotation(s) are not orthonormal "
                              f"(first: matrix {first}, error {err[first]:.3g}, scale ≈ {scale:.3g}; "
                              "a pose must be a rigid transform)")


def require_poses(path: str | Path, name: str, poses: np.ndarray, max_metres: float = MAX_METRES) -> None:
    """Rigid transforms (..., 4, 4) or (..., 3, 4): finite, orthonormal rotation, translation ≤ ``max_metres``."""
    poses = np.asarray(poses)
    require_rotations(path, name, poses[..., :3, :3])
    require_range(path, f"{name} translations", poses[..., :3, 3], -max_metres, max_metres, "m")


# ---------------------------------------------------------------------------------------------------
# Output folders
# ---------------------------------------------------------------------------------------------------

#: Entries that mark a folder as a GraspNet-1Billion dataset root.
_ROOT_MARKERS = ("scenes", "grasp_label", "collision_label")


def _inside(child: Path, parent: Path) -> bool:
    try:
        child.resolve().relative_to(parent.resolve())
    except (ValueError, OSError, RuntimeError):  # RuntimeError: a symlink loop on old Pythons
        return False
    return True


def require_dataset_root(root: str | Path) -> None:
    """A stage's ``--root`` must be an existing folder (ConfigError naming it otherwise)."""
    if not Path(root).is_dir():
        raise ConfigError(f"--root {root}: expected a dataset folder, found none")


def guard_output_dir(out: str | Path, *, option: str, stage: str, inputs: Sequence[str | Path] = (),
                     owns: Sequence[str] = (), overwrite: bool = False) -> Path:
    """Refuse an output folder that would destroy or corrupt something else; returns ``out`` as a Path.

    Refused (ConfigError naming ``option``): ``out`` is a file; ``out`` is or lies inside one of ``inputs``
    (a dataset root, a shard folder...) or contains one; and, unless ``overwrite``, ``out`` is a
    GraspNet-1Billion root or holds entries none of which are ``owns`` (the names this stage writes) —
    another stage's output or unrelated files. An empty or missing folder, or one this stage wrote before
    (a resume), is accepted.
    """
    out = Path(out)
    if out.exists() and not out.is_dir():
        raise ConfigError(f"{option} {out}: exists and is not a folder")
    for inp in inputs:
        inp = Path(inp)
        if not inp.exists():
            continue
        if _inside(out, inp):
            raise ConfigError(f"{option} {out}: is inside the input {inp}; write {stage} output elsewhere "
                              "(inputs are never modified)")
        if inp.is_dir() and _inside(inp, out):
            raise ConfigError(f"{option} {out}: contains the input {inp}; write {stage} output elsewhere")
    if not out.is_dir() or overwrite:
        return out
    entries = {p.name for p in out.iterdir()} - {".rgtools.lock"}
    if any((out / m).is_dir() for m in _ROOT_MARKERS):
        raise ConfigError(f"{option} {out}: is a GraspNet-1Billion dataset root; refusing to write {stage} "
                          "output into it (--overwrite to force)")
    if entries and owns and not entries & set(owns):
        shown = ", ".join(sorted(entries)[:3]) + (", ..." if len(entries) > 3 else "")
        raise ConfigError(f"{option} {out}: holds other files ({shown}), not a previous {stage} output; "
                          "choose an empty folder (--overwrite to write there anyway)")
    return out
