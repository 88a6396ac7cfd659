"""Low-level file access for the layout: existence, npy/npz/PNG headers, verified npz and PNG reading and writing."""


from __future__ import annotations

import io
import logging
import os
import struct
import zipfile
import zlib
from collections.abc import Iterable
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np

from rgtools import fileio
from rgtools.errors import DataError
from rgtools.graspnet.layout import _PNG_IEND, _PNG_SIGNATURE, PathLike

__all__ = [  # the public names, re-exported by rgtools.graspnet
    "npy_header",
    "npz_headers",
    "png_header",
    "verify_npz",
]

log = logging.getLogger(__name__)

# Low-level helpers: existence, npy/npz headers, PNG headers
# ---------------------------------------------------------------------------------------------------


def _require_file(path: Path, what: str) -> None:
    if not path.is_file():
        if path.is_symlink():
            raise DataError(path, f"broken or looping symbolic link (expected {what})")
        raise DataError(path, f"missing file (expected {what})")


def _read_bytes(path: Path, what: str) -> bytes:
    _require_file(path, what)
    try:
        return path.read_bytes()
    except OSError as exc:
        raise DataError(path, f"cannot read ({exc.strerror})") from exc


def _describe(arr: np.ndarray) -> str:
    return f"{arr.dtype} {tuple(arr.shape)}"


def _shape_ok(shape: tuple[int, ...], expected: tuple[int | None, ...]) -> bool:
    return len(shape) == len(expected) and all(e is None or s == e for s, e in zip(shape, expected, strict=True))


def _fmt_shape(expected: tuple[int | None, ...], names: str = "NMKLJ") -> str:
    it = iter(names)
    return "(" + ", ".join(str(e) if e is not None else next(it) for e in expected) + ")"


def _npy_header(fp: io.BufferedIOBase) -> tuple[tuple[int, ...], np.dtype, bool]:
    """(shape, dtype, fortran_order) of the npy stream at ``fp``; leaves ``fp`` at the data."""
    version = np.lib.format.read_magic(fp)
    if version == (1, 0):
        shape, fortran, dtype = np.lib.format.read_array_header_1_0(fp)
    elif version in ((2, 0), (3, 0)):
        shape, fortran, dtype = np.lib.format.read_array_header_2_0(fp)
    else:
        raise ValueError(f"unsupported npy version {version}")
    return tuple(shape), dtype, fortran


def npy_header(path: PathLike) -> tuple[tuple[int, ...], np.dtype]:
    """Shape and dtype of a ``.npy`` file, read from its header only."""
    path = Path(path)
    _require_file(path, "a .npy array")
    try:
        with open(path, "rb") as f:
            shape, dtype, _ = _npy_header(f)
            data_start = f.tell()
    except (ValueError, OSError, SyntaxError) as exc:
        raise DataError(path, f"not a valid .npy file ({exc})") from exc
    expected = data_start + int(np.prod(shape, dtype=np.int64)) * dtype.itemsize
    if not dtype.hasobject and path.stat().st_size < expected:
        raise DataError(path, f"truncated .npy file ({path.stat().st_size} bytes, expected {expected})")
    return tuple(shape), dtype


def npz_headers(path: PathLike) -> dict[str, tuple[tuple[int, ...], np.dtype]]:
    """Shape and dtype of every array in a ``.npz`` file, without decompressing the arrays.

    Only the first bytes of each member are inflated (the npy header). A file cut short loses its
    zip central directory and raises :class:`DataError`.
    """
    path = Path(path)
    _require_file(path, "a .npz archive")
    out: dict[str, tuple[tuple[int, ...], np.dtype]] = {}
    try:
        with zipfile.ZipFile(path) as zf:
            for info in zf.infolist():
                if not info.filename.endswith(".npy"):
                    continue
                with zf.open(info) as member:
                    shape, dtype, _ = _npy_header(member)
                out[info.filename[:-4]] = (tuple(shape), dtype)
    except (zipfile.BadZipFile, zlib.error, ValueError, OSError, EOFError, SyntaxError, NotImplementedError) as exc:
        raise DataError(path, f"truncated or malformed .npz archive ({exc})") from exc
    return out


def verify_npz(path: PathLike) -> int:
    """Check every member's CRC (reads and inflates the whole archive); returns the number of arrays.

    The memory-mapped read of stored members skips the CRC, so ``rgtools check --deep`` calls this.
    """
    path = Path(path)
    _require_file(path, "a .npz archive")
    try:
        with zipfile.ZipFile(path) as zf:
            bad = zf.testzip()
            count = len(zf.infolist())
    except (zipfile.BadZipFile, zlib.error, OSError, EOFError, NotImplementedError) as exc:
        raise DataError(path, f"truncated or malformed .npz archive ({exc})") from exc
    if bad is not None:
        raise DataError(path, f"member {bad} fails its CRC check (corrupt data)")
    return count


def _load_npz(path: Path, keys: Iterable[str] | None = None, mmap: bool = False) -> dict[str, np.ndarray]:
    """Load arrays of an npz.

    Uncompressed (stored) members are memory-mapped read-only when ``mmap`` is set, else read with one
    sequential read. Compressed members are inflated; several large members are inflated on threads
    (zlib releases the GIL).
    """
    _require_file(path, "a .npz archive")
    try:
        with zipfile.ZipFile(path) as zf:
            infos = {i.filename[:-4]: i for i in zf.infolist() if i.filename.endswith(".npy")}
        wanted = list(infos) if keys is None else list(keys)
        for key in wanted:
            if key not in infos:
                raise DataError(path, f"missing array {key!r} (found {', '.join(sorted(infos)) or 'none'})")
        members = [infos[k] for k in wanted]

        def load(info: zipfile.ZipInfo) -> np.ndarray:
            if info.compress_type == zipfile.ZIP_STORED:
                arr = _memmap_member(path, info)
                return arr if mmap else np.array(arr)
            with zipfile.ZipFile(path) as zf, zf.open(info) as member:
                return np.lib.format.read_array(member, allow_pickle=False)

        compressed = [i for i in members if i.compress_type != zipfile.ZIP_STORED]
        if len(compressed) > 1 and sum(i.file_size for i in compressed) > 64 * 2**20:
            with ThreadPoolExecutor(min(len(members), os.cpu_count() or 1)) as pool:
                arrays = list(pool.map(load, members))
        else:
            arrays = [load(i) for i in members]
    except DataError:
        raise
    except (zipfile.BadZipFile, zlib.error, ValueError, OSError, EOFError, SyntaxError, NotImplementedError) as exc:
        raise DataError(path, f"truncated or malformed .npz archive ({exc})") from exc
    return dict(zip(wanted, arrays, strict=True))


def _memmap_member(path: Path, info: zipfile.ZipInfo) -> np.ndarray:
    """Memory-map an uncompressed npz member (read-only)."""
    with open(path, "rb") as f:
        f.seek(info.header_offset)
        local = f.read(30)
        if local[:4] != b"PK\x03\x04":
            raise ValueError(f"bad local header for {info.filename}")
        name_len, extra_len = struct.unpack("<HH", local[26:30])
        f.seek(info.header_offset + 30 + name_len + extra_len)
        start = f.tell()
        shape, dtype, fortran = _npy_header(f)
        offset = f.tell()
    if dtype.hasobject:
        raise ValueError(f"member {info.filename} holds Python objects (not allowed)")
    count = int(np.prod(shape, dtype=np.int64))
    if offset - start + count * dtype.itemsize > info.file_size:
        raise ValueError(f"member {info.filename} is shorter than its header says")
    if count == 0:
        return np.zeros(shape, dtype=dtype)
    return np.memmap(path, dtype=dtype, mode="r", offset=offset, shape=shape, order="F" if fortran else "C")


def _write_npz(path: PathLike, arrays: dict[str, np.ndarray], compress_level: int | None) -> None:
    """Write an npz (what ``np.savez[_compressed]`` writes) atomically; ``compress_level`` None = stored,
    else the zlib level 1..9 (numpy's ``savez_compressed`` uses 6)."""
    if compress_level is not None and not 0 <= compress_level <= 9:
        raise ValueError(f"compress_level must be in 0..9, got {compress_level}")

    def writer(f) -> None:
        method = zipfile.ZIP_STORED if compress_level is None else zipfile.ZIP_DEFLATED
        with zipfile.ZipFile(f, "w", compression=method, compresslevel=compress_level, allowZip64=True) as zf:
            for name, arr in arrays.items():
                with zf.open(f"{name}.npy", "w", force_zip64=True) as member:
                    np.lib.format.write_array(member, np.asanyarray(arr), allow_pickle=False)

    fileio.write_with(path, writer)


def _load_npy(path: Path, what: str) -> np.ndarray:
    _require_file(path, what)
    try:
        return np.load(path, allow_pickle=False)
    except (ValueError, OSError, EOFError) as exc:
        raise DataError(path, f"truncated or malformed .npy file ({exc})") from exc


def png_header(path: PathLike) -> tuple[int, int, int, int]:
    """(width, height, bit_depth, color_type) from a PNG's IHDR; also checks that IEND is present.

    color_type: 0 = gray, 2 = RGB, 3 = palette, 4 = gray + alpha, 6 = RGBA.
    """
    path = Path(path)
    _require_file(path, "a PNG image")
    try:
        with open(path, "rb") as f:
            head = f.read(33)
            size = os.fstat(f.fileno()).st_size
            f.seek(max(size - 12, 0))
            tail = f.read(12)
            if tail != _PNG_IEND and size > 45:  # tolerate bytes after IEND (some writers append metadata)
                f.seek(max(size - 65536, 33))
                tail = _PNG_IEND if _PNG_IEND in f.read() else tail
    except OSError as exc:
        raise DataError(path, f"cannot read ({exc.strerror})") from exc
    if head[:8] != _PNG_SIGNATURE or head[12:16] != b"IHDR":
        raise DataError(path, "not a PNG file (bad signature)")
    width, height, bit_depth, color_type = struct.unpack(">IIBB", head[16:26])
    if tail != _PNG_IEND:
        raise DataError(path, f"truncated PNG ({size} bytes, no IEND chunk at the end)")
    return width, height, bit_depth, color_type


_COLOR_TYPES = {0: "gray", 2: "RGB", 3: "palette", 4: "gray+alpha", 6: "RGBA"}


def _decode_png(path: Path, what: str) -> np.ndarray:
    import cv2

    data = _read_bytes(path, what)
    if data[:8] != _PNG_SIGNATURE:
        raise DataError(path, "not a PNG file (bad signature)")
    if not data.endswith(_PNG_IEND) and _PNG_IEND not in data[-65536:]:
        raise DataError(path, f"truncated PNG ({len(data)} bytes, no IEND chunk at the end)")
    img = cv2.imdecode(np.frombuffer(data, np.uint8), cv2.IMREAD_UNCHANGED)
    if img is None:
        raise DataError(path, "corrupt PNG (the decoder failed)")
    return img


def _encode_png(path: Path, img: np.ndarray) -> None:
    import cv2

    ok, buf = cv2.imencode(".png", img)
    if not ok:
        raise DataError(path, "PNG encoding failed")
    fileio.write_bytes(path, buf.tobytes())


# ---------------------------------------------------------------------------------------------------
