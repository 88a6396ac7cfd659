"""Deterministic encoders for shard members, and the byte-reproducible tar writer.

Every member of a shard is encoded here into ``bytes`` before it reaches the tar, so the shard's bytes
depend only on the input arrays and on the pinned encoder libraries (OpenCV's libpng/libjpeg, NumPy's
``.npy`` format):

- PNG through ``cv2.imencode`` with a fixed compression level; 8- and 16-bit single-channel images are
  stored unchanged (depth stays uint16 millimetres).
- JPEG through ``cv2.imencode`` with a fixed quality.
- ``.npy`` through ``numpy.lib.format.write_array`` (format 1.0, C order).
- JSON as canonical UTF-8 (sorted keys, compact separators, no NaN).

Tar members (:func:`write_tar`) are USTAR with mtime 0, uid/gid 0, fixed user/group names and mode 0o444;
samples are written in the order given, each sample's fields sorted by name (WebDataset's convention).
"""

from __future__ import annotations

import io
import json
import tarfile
from collections.abc import Iterable, Mapping
from typing import IO, Any

import cv2
import numpy as np

#: PNG zlib level for every PNG member (fixed: the level changes the bytes).
PNG_COMPRESSION = 1
#: Default JPEG quality of the RGB member.
JPEG_QUALITY = 95
#: Fixed tar metadata of every member.
TAR_USER = "rgtools"
TAR_MODE = 0o444


def encode_png(image: np.ndarray, *, rgb: bool = False) -> bytes:
    """PNG bytes of an image.

    Parameters
    ----------
    image : (H, W) uint8 or uint16, or (H, W, 3) uint8
        Single-channel images keep their bit depth; 3-channel images are RGB when ``rgb`` is set.
    rgb : bool
        The array is RGB (OpenCV writes BGR, so the channels are swapped before encoding).
    """
    image = np.ascontiguousarray(image)
    if image.dtype not in (np.uint8, np.uint16):
        raise ValueError(f"PNG members must be uint8 or uint16, got {image.dtype}")
    if rgb:
        image = cv2.cvtColor(image, cv2.COLOR_RGB2BGR)
    ok, buf = cv2.imencode(".png", image, [cv2.IMWRITE_PNG_COMPRESSION, PNG_COMPRESSION])
    if not ok:
        raise ValueError(f"PNG encoding failed for an array of shape {image.shape}")
    return buf.tobytes()


def encode_jpg(rgb: np.ndarray, quality: int = JPEG_QUALITY) -> bytes:
    """JPEG bytes of an (H, W, 3) uint8 RGB image at a fixed ``quality``."""
    bgr = cv2.cvtColor(np.ascontiguousarray(rgb, dtype=np.uint8), cv2.COLOR_RGB2BGR)
    ok, buf = cv2.imencode(".jpg", bgr, [cv2.IMWRITE_JPEG_QUALITY, int(quality)])
    if not ok:
        raise ValueError(f"JPEG encoding failed for an array of shape {rgb.shape}")
    return buf.tobytes()


def encode_npy(array: np.ndarray) -> bytes:
    """``.npy`` bytes (format 1.0) of a C-contiguous copy of ``array``."""
    out = io.BytesIO()
    np.lib.format.write_array(out, np.ascontiguousarray(array), version=(1, 0), allow_pickle=False)
    return out.getvalue()


def encode_json(obj: Any) -> bytes:
    """Canonical JSON bytes: sorted keys, compact separators, UTF-8, NaN rejected."""
    return json.dumps(obj, sort_keys=True, separators=(",", ":"), ensure_ascii=False,
                      allow_nan=False).encode("utf-8")


def decode_image(data: bytes) -> np.ndarray:
    """Decode PNG/JPEG bytes without changing the bit depth: (H, W) uint8/uint16 or (H, W, 3) RGB uint8."""
    image = cv2.imdecode(np.frombuffer(data, dtype=np.uint8), cv2.IMREAD_UNCHANGED)
    if image is None:
        raise ValueError("not a decodable PNG/JPEG image")
    if image.ndim == 3:
        image = cv2.cvtColor(image, cv2.COLOR_BGR2RGB)
    return image


def decode_npy(data: bytes) -> np.ndarray:
    """Decode ``.npy`` bytes (no pickles)."""
    return np.lib.format.read_array(io.BytesIO(data), allow_pickle=False)


def _member(name: str, size: int) -> tarfile.TarInfo:
    info = tarfile.TarInfo(name)
    info.size = size
    info.mtime = 0
    info.mode = TAR_MODE
    info.uid = info.gid = 0
    info.uname = info.gname = TAR_USER
    info.type = tarfile.REGTYPE
    return info


def write_tar(fileobj: IO[bytes], samples: Iterable[tuple[str, Mapping[str, bytes]]]) -> int:
    """Write WebDataset samples to an uncompressed USTAR tar; return the number of samples.

    Parameters
    ----------
    fileobj : binary file
        Opened for writing.
    samples : iterable of (key, {field: bytes})
        ``key`` has no dots (WebDataset splits member names at the first dot of the basename); each
        field becomes the member ``<key>.<field>``, fields in sorted order.
    """
    count = 0
    with tarfile.open(fileobj=fileobj, mode="w", format=tarfile.USTAR_FORMAT) as tar:
        for key, fields in samples:
            if "." in key.rsplit("/", 1)[-1]:
                raise ValueError(f"sample key {key!r} contains a dot")
            for field in sorted(fields):
                data = fields[field]
                tar.addfile(_member(f"{key}.{field}", len(data)), io.BytesIO(data))
            count += 1
    return count


def read_tar(fileobj: IO[bytes]) -> list[tuple[str, dict[str, bytes]]]:
    """Read the samples of a tar written by :func:`write_tar` (in order) as (key, {field: bytes})."""
    samples: list[tuple[str, dict[str, bytes]]] = []
    with tarfile.open(fileobj=fileobj, mode="r:") as tar:
        for info in tar:
            if not info.isfile():
                continue
            base = info.name.rsplit("/", 1)[-1]
            prefix = info.name[: len(info.name) - len(base)]
            key, _, field = base.partition(".")
            key = prefix + key
            data = tar.extractfile(info).read()  # type: ignore[union-attr]
            if not samples or samples[-1][0] != key:
                samples.append((key, {}))
            samples[-1][1][field] = data
    return samples
