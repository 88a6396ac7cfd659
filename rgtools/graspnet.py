"""graspnet: read, write and check the GraspNet-1Billion on-disk layout.

This module is the single place in rgtools that knows the layout's folder names, file names, zero
padding, dtypes and split table (``/work/shared/docs/GRASPNET_FORMAT.md``). Everything else asks it for
paths (:func:`frame_path`, :func:`model_dir`, ...) and arrays (:func:`read_depth`, :func:`read_meta`, ...).

Layout under a dataset root::

    scenes/scene_%04d/object_id_list.txt            0-based object ids, one per line
    scenes/scene_%04d/rs_wrt_kn.npy                 (F, 4, 4) realsense w.r.t. kinect
    scenes/scene_%04d/<camera>/rgb/%04d.png         8-bit RGB
    scenes/scene_%04d/<camera>/depth/%04d.png       16-bit, millimetres, 0 = invalid
    scenes/scene_%04d/<camera>/label/%04d.png       8- or 16-bit, obj_id + 1, 0 = background
    scenes/scene_%04d/<camera>/meta/%04d.mat        poses, cls_indexes, intrinsic_matrix, factor_depth
    scenes/scene_%04d/<camera>/annotations/%04d.xml object poses T_cam_i<-obj (quaternion w x y z)
    scenes/scene_%04d/<camera>/rect/%04d.npy        (N, 7) float32 rectangle grasps (optional)
    scenes/scene_%04d/<camera>/{camK,camera_poses,cam0_wrt_table}.npy
    models/%03d/{nontextured.ply,textured.obj}
    grasp_label/%03d_labels.npz                     points, offsets, scores, collision
    collision_label/scene_%04d/collision_labels.npz arr_0 .. arr_{n-1}, object_id_list order
    catalog.json                                    rgtools extension: object names, parts
    parts_gt/%03d.npz                               rgtools extension: face_labels, parts

Readers check shapes and dtypes and raise :class:`rgtools.errors.DataError` (one line naming the file)
for a missing, truncated or malformed file. Writers go through :mod:`rgtools.fileio` (temporary file,
then ``os.replace``), so a failed write never leaves a partial file under the final name.
:func:`check_root` (the ``rgtools check`` command) reports what is present, missing or malformed.
"""

from __future__ import annotations

import contextlib
import io
import logging
import os
import re
import struct
import threading
import xml.dom.minidom
import xml.etree.ElementTree as ET
import zipfile
import zlib
from collections.abc import Iterable, Sequence
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any, Literal

import numpy as np

from rgtools import fileio, progress
from rgtools.errors import ConfigError, DataError

if TYPE_CHECKING:
    import trimesh

log = logging.getLogger(__name__)

# ---------------------------------------------------------------------------------------------------
# Layout constants and splits
# ---------------------------------------------------------------------------------------------------

#: The two cameras of every scene.
CAMERAS: tuple[str, ...] = ("kinect", "realsense")

#: Scene ids of each official split (``graspnet.py`` in graspnetAPI 1.2.11).
SPLITS: dict[str, range] = {
    "train": range(0, 100),
    "test": range(100, 190),
    "test_seen": range(100, 130),
    "test_similar": range(130, 160),
    "test_novel": range(160, 190),
    "all": range(0, 190),
}

#: Per-frame file kinds: folder name and suffix under ``scenes/scene_%04d/<camera>/``.
FRAME_KINDS: dict[str, str] = {
    "rgb": ".png",
    "depth": ".png",
    "label": ".png",
    "meta": ".mat",
    "annotations": ".xml",
    "rect": ".npy",
}
#: The frame kinds every frame must have (``rect`` is an optional download).
REQUIRED_FRAME_KINDS: tuple[str, ...] = ("rgb", "depth", "label", "meta", "annotations")

#: Per-scene, per-camera files: kind -> file name.
CAMERA_FILES: dict[str, str] = {
    "camK": "camK.npy",
    "camera_poses": "camera_poses.npy",
    "cam0_wrt_table": "cam0_wrt_table.npy",
}

#: Keys of a grasp-label npz.
GRASP_LABEL_KEYS: tuple[str, ...] = ("points", "offsets", "scores", "collision")
#: Depth scale written to meta.mat (depth png units per metre).
FACTOR_DEPTH = 1000.0

Camera = Literal["kinect", "realsense"]
FrameKind = Literal["rgb", "depth", "label", "meta", "annotations", "rect"]
PathLike = str | os.PathLike

_SCENE_RE = re.compile(r"^scene_(\d{4,})$")
_FRAME_RES = {kind: re.compile(rf"^(\d{{4,}}){re.escape(suffix)}$") for kind, suffix in FRAME_KINDS.items()}
_PARTS_GT_RE = re.compile(r"^(\d{3,})\.npz$")
_MODEL_RE = re.compile(r"^(\d{3,})$")
_LABEL_RE = re.compile(r"^(\d{3,})_labels\.npz$")
_PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
_PNG_IEND = b"\x00\x00\x00\x00IEND\xaeB`\x82"


def split_scene_ids(split: str, root: PathLike | None = None) -> list[int]:
    """Scene ids of ``split`` (a key of :data:`SPLITS`), sorted.

    Parameters
    ----------
    split : str
        ``train``, ``test``, ``test_seen``, ``test_similar``, ``test_novel`` or ``all``.
    root : path, optional
        When given, only the scenes present under ``root`` are returned.
    """
    if split not in SPLITS:
        raise ConfigError(f"unknown split {split!r}; expected one of {', '.join(SPLITS)}")
    ids = list(SPLITS[split])
    if root is not None:
        present = set(list_scenes(root))
        ids = [i for i in ids if i in present]
    return ids


# ---------------------------------------------------------------------------------------------------
# Paths: the only place that knows file names and zero padding
# ---------------------------------------------------------------------------------------------------


def _check_camera(camera: str) -> None:
    if camera not in CAMERAS:
        raise ConfigError(f"unknown camera {camera!r}; expected one of {', '.join(CAMERAS)}")


def scenes_dir(root: PathLike) -> Path:
    """``<root>/scenes``."""
    return Path(root) / "scenes"


def scene_dir(root: PathLike, scene_id: int) -> Path:
    """``<root>/scenes/scene_%04d``."""
    return scenes_dir(root) / f"scene_{int(scene_id):04d}"


def camera_dir(root: PathLike, scene_id: int, camera: str) -> Path:
    """``<root>/scenes/scene_%04d/<camera>``."""
    _check_camera(camera)
    return scene_dir(root, scene_id) / camera


def frame_path(root: PathLike, scene_id: int, camera: str, kind: str, ann_id: int) -> Path:
    """Path of one per-frame file; ``kind`` is a key of :data:`FRAME_KINDS`."""
    if kind not in FRAME_KINDS:
        raise ConfigError(f"unknown frame file kind {kind!r}; expected one of {', '.join(FRAME_KINDS)}")
    _check_camera(camera)
    # one Path construction: this is called for every file of every frame
    return Path(root, "scenes", f"scene_{int(scene_id):04d}", camera, kind, f"{int(ann_id):04d}{FRAME_KINDS[kind]}")


def camera_file(root: PathLike, scene_id: int, camera: str, kind: str) -> Path:
    """Path of ``camK.npy``, ``camera_poses.npy`` or ``cam0_wrt_table.npy`` of one scene and camera."""
    if kind not in CAMERA_FILES:
        raise ConfigError(f"unknown camera file {kind!r}; expected one of {', '.join(CAMERA_FILES)}")
    return camera_dir(root, scene_id, camera) / CAMERA_FILES[kind]


def object_id_list_path(root: PathLike, scene_id: int) -> Path:
    """``<root>/scenes/scene_%04d/object_id_list.txt``."""
    return scene_dir(root, scene_id) / "object_id_list.txt"


def rs_wrt_kn_path(root: PathLike, scene_id: int) -> Path:
    """``<root>/scenes/scene_%04d/rs_wrt_kn.npy``."""
    return scene_dir(root, scene_id) / "rs_wrt_kn.npy"


def models_dir(root: PathLike) -> Path:
    """``<root>/models``."""
    return Path(root) / "models"


def model_dir(root: PathLike, obj_id: int) -> Path:
    """``<root>/models/%03d``."""
    return models_dir(root) / f"{int(obj_id):03d}"


def model_mesh_path(root: PathLike, obj_id: int) -> Path:
    """``models/%03d/nontextured.ply``: the mesh whose face order part labels refer to."""
    return model_dir(root, obj_id) / "nontextured.ply"


def model_obj_path(root: PathLike, obj_id: int) -> Path:
    """``models/%03d/textured.obj``."""
    return model_dir(root, obj_id) / "textured.obj"


def grasp_labels_dir(root: PathLike) -> Path:
    """``<root>/grasp_label``."""
    return Path(root) / "grasp_label"


def grasp_label_path(root: PathLike, obj_id: int) -> Path:
    """``<root>/grasp_label/%03d_labels.npz``."""
    return grasp_labels_dir(root) / f"{int(obj_id):03d}_labels.npz"


def collision_label_path(root: PathLike, scene_id: int) -> Path:
    """``<root>/collision_label/scene_%04d/collision_labels.npz``."""
    return Path(root) / "collision_label" / f"scene_{int(scene_id):04d}" / "collision_labels.npz"


def catalog_path(root: PathLike) -> Path:
    """``<root>/catalog.json`` (rgtools extension; read by :mod:`rgtools.catalog`)."""
    return Path(root) / "catalog.json"


def parts_gt_dir(root: PathLike) -> Path:
    """``<root>/parts_gt`` (rgtools extension)."""
    return Path(root) / "parts_gt"


def part_ground_truth_path(root: PathLike, obj_id: int) -> Path:
    """``<root>/parts_gt/%03d.npz`` (rgtools extension: part label per mesh face)."""
    return parts_gt_dir(root) / f"{int(obj_id):03d}.npz"


# ---------------------------------------------------------------------------------------------------
# Discovery: counts come from the data
# ---------------------------------------------------------------------------------------------------


def _ids_in(folder: Path, pattern: re.Pattern[str], want_dir: bool, width: int) -> list[int]:
    """Ids in the names of ``folder``'s entries that match ``pattern`` with canonical zero padding."""
    if not folder.is_dir():
        return []
    ids = []
    with os.scandir(folder) as it:
        for entry in it:
            m = pattern.match(entry.name)
            if m is None or m.group(1) != f"{int(m.group(1)):0{width}d}":
                continue
            if (entry.is_dir() if want_dir else entry.is_file()):
                ids.append(int(m.group(1)))
    return sorted(ids)


def list_scenes(root: PathLike) -> list[int]:
    """Ids of the ``scenes/scene_%04d`` folders present under ``root``, sorted."""
    return _ids_in(scenes_dir(root), _SCENE_RE, want_dir=True, width=4)


def list_frame_files(root: PathLike, scene_id: int, camera: str, kind: str) -> list[int]:
    """Ann ids of the files of one frame kind present for a scene and camera, sorted."""
    folder = frame_path(root, scene_id, camera, kind, 0).parent
    return _ids_in(folder, _FRAME_RES[kind], want_dir=False, width=4)


def list_frames(root: PathLike, scene_id: int, camera: str) -> list[int]:
    """Ann ids of the frames of one scene and camera: those with any required per-frame file."""
    ids: set[int] = set()
    for kind in REQUIRED_FRAME_KINDS:
        ids.update(list_frame_files(root, scene_id, camera, kind))
    return sorted(ids)


def list_models(root: PathLike) -> list[int]:
    """Object ids of the ``models/%03d`` folders present, sorted."""
    return _ids_in(models_dir(root), _MODEL_RE, want_dir=True, width=3)


def list_grasp_labels(root: PathLike) -> list[int]:
    """Object ids of the ``grasp_label/%03d_labels.npz`` files present, sorted."""
    return _ids_in(grasp_labels_dir(root), _LABEL_RE, want_dir=False, width=3)


def list_part_ground_truth(root: PathLike) -> list[int]:
    """Object ids of the ``parts_gt/%03d.npz`` files present, sorted."""
    return _ids_in(parts_gt_dir(root), _PARTS_GT_RE, want_dir=False, width=3)


# ---------------------------------------------------------------------------------------------------
# Low-level helpers: existence, npy/npz headers, PNG headers
# ---------------------------------------------------------------------------------------------------


def _require_file(path: Path, what: str) -> None:
    if not path.is_file():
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
# Images
# ---------------------------------------------------------------------------------------------------


def read_rgb(path: PathLike) -> np.ndarray:
    """Read ``rgb/%04d.png``.

    Returns
    -------
    rgb : (H, W, 3) uint8
        Channels in R, G, B order.
    """
    path = Path(path)
    img = _decode_png(path, "an 8-bit RGB PNG")
    if img.ndim != 3 or img.shape[2] != 3 or img.dtype != np.uint8:
        raise DataError(path, f"expected an 8-bit RGB image (H, W, 3) uint8, found {_describe(img)}")
    return np.ascontiguousarray(img[:, :, ::-1])


def write_rgb(path: PathLike, rgb: np.ndarray) -> None:
    """Write ``rgb`` : (H, W, 3) uint8, R, G, B order, as an 8-bit RGB PNG."""
    rgb = np.asarray(rgb)
    if rgb.ndim != 3 or rgb.shape[2] != 3 or rgb.dtype != np.uint8:
        raise ValueError(f"rgb must be (H, W, 3) uint8, got {_describe(rgb)}")
    _encode_png(Path(path), np.ascontiguousarray(rgb[:, :, ::-1]))


def read_depth(path: PathLike) -> np.ndarray:
    """Read ``depth/%04d.png``.

    Returns
    -------
    depth_mm : (H, W) uint16
        Millimetres; 0 = invalid.
    """
    path = Path(path)
    img = _decode_png(path, "a 16-bit depth PNG")
    if img.ndim != 2 or img.dtype != np.uint16:
        raise DataError(path, f"expected a 16-bit single-channel depth image (H, W) uint16, found {_describe(img)}")
    return img


def write_depth(path: PathLike, depth_mm: np.ndarray) -> None:
    """Write ``depth_mm`` : (H, W) uint16 millimetres (or integers in [0, 65535]) as a 16-bit PNG."""
    depth_mm = np.asarray(depth_mm)
    if depth_mm.ndim != 2 or not np.issubdtype(depth_mm.dtype, np.integer):
        raise ValueError(f"depth must be (H, W) integer millimetres, got {_describe(depth_mm)}")
    if depth_mm.dtype != np.uint16:
        if depth_mm.size and (depth_mm.min() < 0 or depth_mm.max() > 65535):
            raise ValueError("depth values must lie in [0, 65535] mm")
        depth_mm = depth_mm.astype(np.uint16)
    _encode_png(Path(path), depth_mm)


def read_label(path: PathLike) -> np.ndarray:
    """Read ``label/%04d.png`` (8- or 16-bit).

    Returns
    -------
    label : (H, W) uint16
        obj_id + 1 per pixel; 0 = background.
    """
    path = Path(path)
    img = _decode_png(path, "a single-channel label PNG")
    if img.ndim != 2 or img.dtype not in (np.uint8, np.uint16):
        raise DataError(path, f"expected a single-channel 8- or 16-bit label image (H, W), found {_describe(img)}")
    return img.astype(np.uint16, copy=False)


def write_label(path: PathLike, label: np.ndarray) -> None:
    """Write ``label`` : (H, W) int, obj_id + 1 per pixel (0 = background).

    The PNG is 8-bit when every value is ≤ 255 (object ids ≤ 254, as in GraspNet-1Billion), else 16-bit.
    """
    label = np.asarray(label)
    if label.ndim != 2 or not np.issubdtype(label.dtype, np.integer):
        raise ValueError(f"label must be (H, W) integers, got {_describe(label)}")
    top = int(label.max()) if label.size else 0
    if label.size and int(label.min()) < 0 or top > 65535:
        raise ValueError("label values must lie in [0, 65535]")
    _encode_png(Path(path), label.astype(np.uint8 if top <= 255 else np.uint16))


# ---------------------------------------------------------------------------------------------------
# Poses: meta.mat and annotation XML
# ---------------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Meta:
    """Contents of ``meta/%04d.mat``.

    Attributes
    ----------
    poses : (N, 4, 4) float64
        ``T_cam_i<-obj`` of each object, metres.
    obj_ids : (N,) int64
        0-based object ids (``cls_indexes - 1``), same order as ``poses``.
    intrinsics : (3, 3) float64
        Camera matrix K.
    factor_depth : float
        Depth png units per metre (1000).
    """

    poses: np.ndarray
    obj_ids: np.ndarray
    intrinsics: np.ndarray
    factor_depth: float


def _homogeneous(rt: np.ndarray) -> np.ndarray:
    """(N, 3, 4) [R | t] -> (N, 4, 4) float64."""
    out = np.zeros((rt.shape[0], 4, 4))
    out[:, :3, :] = rt
    out[:, 3, 3] = 1.0
    return out


def read_meta(path: PathLike) -> Meta:
    """Read ``meta/%04d.mat`` (keys ``poses`` (3, 4, N), ``cls_indexes`` (1, N), ``intrinsic_matrix``,
    ``factor_depth``)."""
    import scipy.io

    path = Path(path)
    _require_file(path, "a MATLAB meta file")
    try:
        mat = scipy.io.loadmat(path)
    except Exception as exc:  # scipy raises ValueError, TypeError, OSError, MatReadError...
        raise DataError(path, f"truncated or malformed .mat file ({type(exc).__name__}: {exc})") from exc
    missing = [k for k in ("poses", "cls_indexes", "intrinsic_matrix", "factor_depth") if k not in mat]
    if missing:
        raise DataError(path, f"missing key(s) {', '.join(missing)}")
    cls = np.asarray(mat["cls_indexes"])
    if cls.ndim > 2 or (cls.ndim == 2 and min(cls.shape) > 1) or not np.issubdtype(cls.dtype, np.number):
        raise DataError(path, f"cls_indexes has shape {cls.shape}, expected (1, N)")
    cls = cls.reshape(-1)
    if cls.size and not np.all(cls == np.round(cls)):
        raise DataError(path, "cls_indexes are not integers")
    n = cls.size
    poses = np.asarray(mat["poses"])
    if poses.ndim == 2 and n == 1:
        poses = poses[:, :, None]
    if poses.shape != (3, 4, n) or not np.issubdtype(poses.dtype, np.number):
        raise DataError(path, f"poses is {_describe(poses)}, expected float (3, 4, {n}) for {n} objects")
    K = np.asarray(mat["intrinsic_matrix"])
    if K.shape != (3, 3) or not np.issubdtype(K.dtype, np.number):
        raise DataError(path, f"intrinsic_matrix is {_describe(K)}, expected float (3, 3)")
    fd = np.asarray(mat["factor_depth"]).reshape(-1)
    if fd.size != 1 or not np.issubdtype(fd.dtype, np.number):
        raise DataError(path, f"factor_depth is {_describe(fd)}, expected one number")
    return Meta(
        poses=_homogeneous(np.moveaxis(poses.astype(np.float64), 2, 0)),
        obj_ids=cls.astype(np.int64) - 1,
        intrinsics=K.astype(np.float64),
        factor_depth=float(fd[0]),
    )


def _check_poses(poses: np.ndarray, n: int | None = None) -> np.ndarray:
    poses = np.asarray(poses, dtype=np.float64)
    if poses.ndim != 3 or poses.shape[1:] != (4, 4) or (n is not None and poses.shape[0] != n):
        want = f"({n}, 4, 4)" if n is not None else "(N, 4, 4)"
        raise ValueError(f"poses must be {want}, got {poses.shape}")
    return poses


def write_meta(path: PathLike, poses: np.ndarray, obj_ids: Sequence[int] | np.ndarray,
               intrinsics: np.ndarray, factor_depth: float = FACTOR_DEPTH) -> None:
    """Write ``meta/%04d.mat`` exactly as GraspNet-1Billion stores it.

    Parameters
    ----------
    poses : (N, 4, 4) float
        ``T_cam_i<-obj``; stored as ``poses`` (3, 4, N) float32.
    obj_ids : (N,) int
        0-based ids; stored as ``cls_indexes`` (1, N) int64 = obj_ids + 1.
    intrinsics : (3, 3) float
        Stored as ``intrinsic_matrix`` float64.
    factor_depth : float
        Stored as ``factor_depth`` (1, 1) float64.
    """
    import scipy.io

    obj_ids = np.asarray(obj_ids, dtype=np.int64).reshape(-1)
    poses = _check_poses(poses, obj_ids.size)
    K = np.asarray(intrinsics, dtype=np.float64)
    if K.shape != (3, 3):
        raise ValueError(f"intrinsics must be (3, 3), got {K.shape}")
    mat = {
        "poses": np.ascontiguousarray(np.moveaxis(poses[:, :3, :], 0, 2).astype(np.float32)),
        "cls_indexes": (obj_ids + 1).reshape(1, -1),
        "intrinsic_matrix": K,
        "factor_depth": np.array([[float(factor_depth)]], dtype=np.float64),
    }
    fileio.write_with(path, lambda f: scipy.io.savemat(f, mat))


def quat_wxyz_to_matrix(quats: np.ndarray) -> np.ndarray:
    """Rotation matrices of quaternions, normalised first.

    Parameters
    ----------
    quats : (N, 4) float
        w, x, y, z; need not be unit length (not zero).

    Returns
    -------
    rotations : (N, 3, 3) float64
    """
    q = np.asarray(quats, dtype=np.float64)
    q = q / np.linalg.norm(q, axis=1, keepdims=True)
    w, x, y, z = q.T
    return np.stack([
        np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)], axis=-1),
        np.stack([2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)], axis=-1),
        np.stack([2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)], axis=-1),
    ], axis=1)


def matrix_to_quat_wxyz(rotations: np.ndarray) -> np.ndarray:
    """Unit quaternions (w, x, y, z) with w ≥ 0 of rotation matrices ``(N, 3, 3)`` -> ``(N, 4)`` float64."""
    from scipy.spatial.transform import Rotation

    rotations = np.asarray(rotations, dtype=np.float64)
    if len(rotations) == 0:
        return np.zeros((0, 4))
    xyzw = Rotation.from_matrix(rotations).as_quat()
    q = xyzw[:, [3, 0, 1, 2]]
    q[q[:, 0] < 0] *= -1.0
    return q


def _floats(text: str | None, n: int) -> list[float]:
    parts = (text or "").split()
    if len(parts) != n:
        raise ValueError(f"expected {n} numbers, found {len(parts)}")
    return [float(p) for p in parts]


def read_annotation_objects(path: PathLike) -> tuple[np.ndarray, np.ndarray, list[str], list[str]]:
    """Like :func:`read_annotation`, also returning each object's ``obj_name`` and ``obj_path`` text."""
    path = Path(path)
    data = _read_bytes(path, "an annotation XML file")
    try:
        top = ET.fromstring(data)
    except ET.ParseError as exc:
        raise DataError(path, f"truncated or malformed XML ({exc})") from exc
    ids, positions, quats, names, paths = [], [], [], [], []
    for i, obj in enumerate(top):
        # graspnetAPI reads the children by position: obj_id, obj_name, obj_path, pos_in_world, ori_in_world
        if len(obj) < 5:
            raise DataError(path, f"object {i} has {len(obj)} children, expected 5 "
                                  "(obj_id, obj_name, obj_path, pos_in_world, ori_in_world)")
        try:
            ids.append(int((obj[0].text or "").strip()))
            positions.append(_floats(obj[3].text, 3))
            quats.append(_floats(obj[4].text, 4))
        except ValueError as exc:
            raise DataError(path, f"object {i}: malformed values ({exc})") from exc
        names.append((obj[1].text or "").strip())
        paths.append((obj[2].text or "").strip())
    q = np.array(quats, dtype=np.float64).reshape(-1, 4)
    t = np.array(positions, dtype=np.float64).reshape(-1, 3)
    finite = np.isfinite(q).all(axis=1) & np.isfinite(t).all(axis=1)
    if not finite.all():
        raise DataError(path, f"object {int(np.argmin(finite))}: NaN or inf in pos_in_world / ori_in_world")
    norms = np.linalg.norm(q, axis=1)
    if np.any(norms < 1e-6):
        raise DataError(path, f"object {int(np.argmax(norms < 1e-6))}: zero quaternion in ori_in_world")
    poses = np.tile(np.eye(4), (len(ids), 1, 1))
    poses[:, :3, :3] = quat_wxyz_to_matrix(q)
    poses[:, :3, 3] = t
    return np.array(ids, dtype=np.int64), poses, names, paths


def read_annotation(path: PathLike) -> tuple[np.ndarray, np.ndarray]:
    """Read ``annotations/%04d.xml``.

    Children of each ``<obj>`` are read by position (as graspnetAPI does); the quaternion (w x y z)
    is normalised.

    Returns
    -------
    obj_ids : (N,) int64
        0-based object ids, file order.
    poses : (N, 4, 4) float64
        ``T_cam_i<-obj``, metres.
    """
    obj_ids, poses, _, _ = read_annotation_objects(path)
    return obj_ids, poses


def write_annotation(path: PathLike, obj_ids: Sequence[int] | np.ndarray, poses: np.ndarray,
                     names: Sequence[str] | None = None, paths: Sequence[str] | None = None) -> None:
    """Write ``annotations/%04d.xml`` as graspnetAPI's ``xmlWriter`` does.

    Each ``<obj>`` gets ``obj_id``, ``obj_name``, ``obj_path``, ``pos_in_world`` (x y z, '%.4f') and
    ``ori_in_world`` (w x y z, '%.4f', w ≥ 0) in that order; minidom pretty-print, 4-space indent, no
    blank lines.

    Parameters
    ----------
    obj_ids : (N,) int
        0-based object ids.
    poses : (N, 4, 4) float
        ``T_cam_i<-obj``, metres.
    names, paths : N str, optional
        Defaults ``"%03d.ply"`` and ``"models/%03d/nontextured.ply"``.
    """
    obj_ids = [int(i) for i in np.asarray(obj_ids).reshape(-1)]
    poses = _check_poses(poses, len(obj_ids))
    names = list(names) if names is not None else [f"{i:03d}.ply" for i in obj_ids]
    paths = list(paths) if paths is not None else [f"models/{i:03d}/nontextured.ply" for i in obj_ids]
    if len(names) != len(obj_ids) or len(paths) != len(obj_ids):
        raise ValueError("names and paths must have one entry per object")
    quats = matrix_to_quat_wxyz(poses[:, :3, :3])
    top = ET.Element("scene")
    for k, obj_id in enumerate(obj_ids):
        obj = ET.SubElement(top, "obj")
        ET.SubElement(obj, "obj_id").text = str(obj_id)
        ET.SubElement(obj, "obj_name").text = names[k]
        ET.SubElement(obj, "obj_path").text = paths[k]
        t = poses[k, :3, 3]
        ET.SubElement(obj, "pos_in_world").text = "{:.4f} {:.4f} {:.4f}".format(*t)
        ET.SubElement(obj, "ori_in_world").text = "{:.4f} {:.4f} {:.4f} {:.4f}".format(*quats[k])
    pretty = xml.dom.minidom.parseString(ET.tostring(top)).toprettyxml(indent="    ")
    text = "".join(line for line in pretty.splitlines(True) if line.strip())
    fileio.write_text(path, text)


# ---------------------------------------------------------------------------------------------------
# Per-scene files: camera matrices and poses, object list
# ---------------------------------------------------------------------------------------------------


def _read_matrix_npy(path: Path, expected: tuple[int | None, ...], what: str) -> np.ndarray:
    arr = _load_npy(path, what)
    if not _shape_ok(arr.shape, expected) or not np.issubdtype(arr.dtype, np.number):
        raise DataError(path, f"expected {what} {_fmt_shape(expected, 'F')} float, found {_describe(arr)}")
    arr = arr.astype(np.float64, copy=False)
    if not np.all(np.isfinite(arr)):
        raise DataError(path, f"{what} contain NaN or inf")
    if arr.shape[-2:] == (4, 4) and not np.allclose(arr[..., 3, :], [0, 0, 0, 1], atol=1e-6):
        bad = int(np.argmax(~np.isclose(arr.reshape(-1, 4, 4)[:, 3, :], [0, 0, 0, 1], atol=1e-6).all(axis=1)))
        raise DataError(path, f"{what}: matrix {bad} has last row {arr.reshape(-1, 4, 4)[bad, 3].tolist()}, "
                              "expected [0, 0, 0, 1] (homogeneous transforms)")
    return arr


def _write_npy(path: PathLike, arr: np.ndarray) -> None:
    fileio.write_with(path, lambda f: np.save(f, arr, allow_pickle=False))


def read_camK(path: PathLike) -> np.ndarray:
    """Read ``camK.npy`` -> (3, 3) float64 ``[[fx, 0, cx], [0, fy, cy], [0, 0, 1]]``."""
    return _read_matrix_npy(Path(path), (3, 3), "camera matrix")


def write_camK(path: PathLike, K: np.ndarray) -> None:
    """Write ``camK.npy``: (3, 3) float64."""
    K = np.asarray(K, dtype=np.float64)
    if K.shape != (3, 3):
        raise ValueError(f"K must be (3, 3), got {K.shape}")
    _write_npy(path, K)


def read_camera_poses(path: PathLike) -> np.ndarray:
    """Read ``camera_poses.npy`` -> (F, 4, 4) float64, ``C_i = T_cam0<-cam_i`` (C_0 = I)."""
    return _read_matrix_npy(Path(path), (None, 4, 4), "camera poses")


def write_camera_poses(path: PathLike, camera_poses: np.ndarray) -> None:
    """Write ``camera_poses.npy``: (F, 4, 4) float64, ``T_cam0<-cam_i``."""
    _write_npy(path, _check_poses(camera_poses))


def read_cam0_wrt_table(path: PathLike) -> np.ndarray:
    """Read ``cam0_wrt_table.npy`` -> (4, 4) float64, ``A = T_table<-cam0``."""
    return _read_matrix_npy(Path(path), (4, 4), "table pose")


def write_cam0_wrt_table(path: PathLike, pose: np.ndarray) -> None:
    """Write ``cam0_wrt_table.npy``: (4, 4) float64, ``T_table<-cam0``."""
    pose = np.asarray(pose, dtype=np.float64)
    if pose.shape != (4, 4):
        raise ValueError(f"pose must be (4, 4), got {pose.shape}")
    _write_npy(path, pose)


def read_rs_wrt_kn(path: PathLike) -> np.ndarray:
    """Read ``rs_wrt_kn.npy`` -> (F, 4, 4) float64 (realsense pose w.r.t. the kinect, per frame)."""
    return _read_matrix_npy(Path(path), (None, 4, 4), "realsense-to-kinect poses")


def write_rs_wrt_kn(path: PathLike, poses: np.ndarray) -> None:
    """Write ``rs_wrt_kn.npy``: (F, 4, 4) float64."""
    _write_npy(path, _check_poses(poses))


def read_object_id_list(path: PathLike) -> np.ndarray:
    """Read ``object_id_list.txt`` -> (N,) int64 0-based ids, file order (= collision label order)."""
    path = Path(path)
    data = _read_bytes(path, "a text file of object ids, one per line")
    ids = []
    for lineno, line in enumerate(data.decode("utf-8", errors="replace").splitlines(), start=1):
        if not line.strip():
            continue
        try:
            ids.append(int(line.strip()))
        except ValueError:
            raise DataError(path, f"line {lineno}: expected an integer object id, found {line.strip()!r}") from None
    return np.array(ids, dtype=np.int64)


def write_object_id_list(path: PathLike, obj_ids: Sequence[int] | np.ndarray) -> None:
    """Write ``object_id_list.txt``: one 0-based id per line."""
    fileio.write_text(path, "".join(f"{int(i)}\n" for i in np.asarray(obj_ids).reshape(-1)))


# ---------------------------------------------------------------------------------------------------
# Rectangle grasps
# ---------------------------------------------------------------------------------------------------


def read_rect_labels(path: PathLike) -> np.ndarray:
    """Read ``rect/%04d.npy``.

    Detects the legacy 6-column format (``rectangle_grasp/``: col 5 = μ, no object id) and converts it:
    score = 1.1 − μ, object id = −1.

    Returns
    -------
    rects : (N, 7) float32
        center x, center y, open x, open y, height (px), score, object id.
    """
    path = Path(path)
    arr = _load_npy(path, "an (N, 7) rectangle-grasp array")
    if arr.ndim == 1 and arr.size == 0:
        arr = arr.reshape(0, 7)
    if arr.ndim != 2 or arr.shape[1] not in (6, 7) or not np.issubdtype(arr.dtype, np.number):
        raise DataError(path, f"expected rectangle grasps (N, 7) float32 (or legacy (N, 6)), found {_describe(arr)}")
    rects = arr.astype(np.float32)
    if rects.shape[1] == 6:
        legacy = rects
        rects = np.empty((len(legacy), 7), dtype=np.float32)
        rects[:, :5] = legacy[:, :5]
        rects[:, 5] = np.float32(1.1) - legacy[:, 5]
        rects[:, 6] = -1.0
    return rects


def write_rect_labels(path: PathLike, rects: np.ndarray) -> None:
    """Write ``rect/%04d.npy``: ``rects`` (N, 7) float, stored as float32."""
    rects = np.asarray(rects)
    if rects.ndim != 2 or rects.shape[1] != 7:
        raise ValueError(f"rects must be (N, 7), got {rects.shape}")
    _write_npy(path, rects.astype(np.float32))


# ---------------------------------------------------------------------------------------------------
# Models
# ---------------------------------------------------------------------------------------------------


def read_model_mesh(root: PathLike, obj_id: int) -> trimesh.Trimesh:
    """Read ``models/%03d/nontextured.ply`` as a :class:`trimesh.Trimesh` (``process=False``: vertex and
    face order are those of the file, so per-face part labels stay aligned)."""
    import trimesh

    path = model_mesh_path(root, obj_id)
    _require_file(path, "a PLY mesh")
    try:
        mesh = trimesh.load(path, file_type="ply", process=False, force="mesh")
    except Exception as exc:  # trimesh's loaders raise many types
        raise DataError(path, f"malformed PLY mesh ({type(exc).__name__}: {exc})") from exc
    if not isinstance(mesh, trimesh.Trimesh) or len(mesh.vertices) == 0:
        raise DataError(path, "expected a triangle mesh with vertices")
    return mesh


def read_model_points(root: PathLike, obj_id: int) -> np.ndarray:
    """Vertices of ``models/%03d/nontextured.ply``: (N, 3) float32, metres, model frame."""
    return np.asarray(read_model_mesh(root, obj_id).vertices, dtype=np.float32)


def write_model(root: PathLike, obj_id: int, mesh: trimesh.Trimesh) -> None:
    """Write ``models/%03d/nontextured.ply`` (binary PLY) and ``textured.obj``.

    ``mesh`` is a :class:`trimesh.Trimesh` in metres, model frame. It is exported without processing,
    so vertex and face order are kept (part ground truth refers to face indices).
    """
    import trimesh

    if not isinstance(mesh, trimesh.Trimesh):
        raise ValueError(f"mesh must be a trimesh.Trimesh, got {type(mesh).__name__}")
    ply = trimesh.exchange.ply.export_ply(mesh, encoding="binary", include_attributes=False)
    obj = trimesh.exchange.obj.export_obj(mesh, include_normals=False, include_color=False,
                                          include_texture=False, write_texture=False)
    fileio.write_bytes(model_mesh_path(root, obj_id), ply)
    fileio.write_text(model_obj_path(root, obj_id), obj)


# ---------------------------------------------------------------------------------------------------
# Grasp labels and collision labels
# ---------------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class GraspLabel:
    """Grasp labels of one object (``grasp_label/%03d_labels.npz``), model frame.

    Axes: point (Np) × view (V = 300) × in-plane angle (A = 12) × depth (D = 4).

    Attributes
    ----------
    points : (Np, 3) float32
        Grasp centre points, metres.
    offsets : (Np, V, A, D, 3) float32
        (in-plane angle θ rad, depth m, width m).
    scores : (Np, V, A, D) float32
        Raw friction coefficient μ (lower is better; −1 = no force closure).
    collision : (Np, V, A, D) bool or None
        Collision of the gripper with the object itself (None when not loaded).
    """

    obj_id: int
    points: np.ndarray
    offsets: np.ndarray
    scores: np.ndarray
    collision: np.ndarray | None

    @property
    def num_points(self) -> int:
        return int(self.points.shape[0])

    @property
    def grid_shape(self) -> tuple[int, int, int, int]:
        """(Np, V, A, D)."""
        return tuple(self.scores.shape)  # type: ignore[return-value]


def _check_grasp_label_shapes(path: Path, shapes: dict[str, tuple[int, ...]], keys: Sequence[str]) -> None:
    missing = [k for k in keys if k not in shapes]
    if missing:
        raise DataError(path, f"missing array(s) {', '.join(missing)} (found {', '.join(sorted(shapes)) or 'none'})")
    if "points" in shapes and not _shape_ok(shapes["points"], (None, 3)):
        raise DataError(path, f"points has shape {shapes['points']}, expected (Np, 3)")
    grid = shapes.get("scores")
    if grid is None and "offsets" in shapes:
        grid = shapes["offsets"][:-1]
    if grid is not None and len(grid) != 4:
        raise DataError(path, f"scores has shape {grid}, expected (Np, V, A, D)")
    if grid is None:
        return
    np_ = shapes["points"][0] if "points" in shapes else grid[0]
    if grid[0] != np_:
        raise DataError(path, f"scores has {grid[0]} points, points has {np_}")
    if "offsets" in shapes and tuple(shapes["offsets"]) != (*grid, 3):
        raise DataError(path, f"offsets has shape {shapes['offsets']}, expected {(*grid, 3)}")
    if "collision" in shapes and tuple(shapes["collision"]) != tuple(grid):
        raise DataError(path, f"collision has shape {shapes['collision']}, expected {tuple(grid)}")


def read_grasp_label(root: PathLike, obj_id: int, *, collision: bool = True, mmap: bool = True) -> GraspLabel:
    """Read the grasp labels of one object (one file at a time; never load all objects at once).

    Parameters
    ----------
    collision : bool
        Also load the self-collision array (graspnetAPI's ``loadGrasp`` does not use it).
    mmap : bool
        Memory-map arrays that are stored uncompressed in the npz and already have the target dtype
        (read-only views); compressed arrays are inflated into memory.
    """
    path = grasp_label_path(root, obj_id)
    keys = ["points", "offsets", "scores"] + (["collision"] if collision else [])
    headers = npz_headers(path)
    _check_grasp_label_shapes(path, {k: v[0] for k, v in headers.items()}, keys)
    for key in keys:  # dtypes from the headers, before anything large is read
        dtype = headers[key][1]
        if dtype.kind not in ("bu" if key == "collision" else "f"):
            raise DataError(path, f"{key} has dtype {dtype}, expected {'bool' if key == 'collision' else 'float'}")
    arrays = _load_npz(path, keys, mmap=mmap)
    return GraspLabel(
        obj_id=int(obj_id),
        points=arrays["points"].astype(np.float32, copy=False),
        offsets=arrays["offsets"].astype(np.float32, copy=False),
        scores=arrays["scores"].astype(np.float32, copy=False),
        collision=arrays["collision"].astype(bool, copy=False) if collision else None,
    )


def write_grasp_label(root: PathLike, obj_id: int, points: np.ndarray, offsets: np.ndarray,
                      scores: np.ndarray, collision: np.ndarray, *, compress: bool = True,
                      compress_level: int = 6) -> None:
    """Write ``grasp_label/%03d_labels.npz`` (keys points, offsets, scores, collision).

    Parameters
    ----------
    points : (Np, 3) float
        Metres, model frame; stored float32.
    offsets : (Np, V, A, D, 3) float
        (angle rad, depth m, width m); stored float32.
    scores : (Np, V, A, D) float
        Raw μ (−1 = invalid); stored float32.
    collision : (Np, V, A, D) bool
    compress : bool
        Deflate the archive (smaller; uncompressed files can be memory-mapped by the reader).
    compress_level : int
        zlib level when compressing: 6 (numpy's default) is about 3× slower to write than 1 and
        about 25 % smaller on realistic labels.
    """
    arrays = {
        "points": np.asarray(points, dtype=np.float32),
        "offsets": np.asarray(offsets, dtype=np.float32),
        "scores": np.asarray(scores, dtype=np.float32),
        "collision": np.asarray(collision, dtype=bool),
    }
    try:
        _check_grasp_label_shapes(Path("grasp label"), {k: v.shape for k, v in arrays.items()}, GRASP_LABEL_KEYS)
    except DataError as exc:
        raise ValueError(exc.problem) from None
    _write_npz(grasp_label_path(root, obj_id), arrays, compress_level if compress else None)


def _collision_keys(path: Path, names: Iterable[str]) -> list[str]:
    names = list(names)
    if any(not re.fullmatch(r"arr_\d+", n) for n in names):
        bad = next(n for n in names if not re.fullmatch(r"arr_\d+", n))
        raise DataError(path, f"unexpected array {bad!r}, expected arr_0 .. arr_{{n-1}}")
    idx = sorted(int(n[4:]) for n in names)
    if idx != list(range(len(idx))):
        raise DataError(path, f"arrays are not arr_0 .. arr_{len(idx) - 1} (found indices {idx})")
    return [f"arr_{i}" for i in idx]


def read_collision_labels(root: PathLike, scene_id: int) -> list[np.ndarray]:
    """Read ``collision_label/scene_%04d/collision_labels.npz``.

    Returns
    -------
    collisions : list of (Np_k, V, A, D) bool
        One per object, in ``object_id_list.txt`` order (``arr_0``, ``arr_1``, ...; True = collides).
    """
    path = collision_label_path(root, scene_id)
    headers = npz_headers(path)
    keys = _collision_keys(path, headers)
    for k in keys:
        if len(headers[k][0]) != 4:
            raise DataError(path, f"{k} has shape {headers[k][0]}, expected (Np, V, A, D)")
    arrays = _load_npz(path, keys)
    return [arrays[k].astype(bool, copy=False) for k in keys]


def read_collision_label(root: PathLike, scene_id: int, index: int) -> np.ndarray:
    """One object's scene collision array (``arr_<index>``): (Np, V, A, D) bool."""
    path = collision_label_path(root, scene_id)
    arr = _load_npz(path, [f"arr_{int(index)}"])[f"arr_{int(index)}"]
    if arr.ndim != 4:
        raise DataError(path, f"arr_{index} has shape {arr.shape}, expected (Np, V, A, D)")
    return arr.astype(bool, copy=False)


def write_collision_labels(root: PathLike, scene_id: int, collisions: Sequence[np.ndarray], *,
                           compress_level: int = 6) -> None:
    """Write ``collision_label/scene_%04d/collision_labels.npz``: ``arr_k`` = (Np_k, V, A, D) bool of the
    k-th object of ``object_id_list.txt`` (compressed at zlib ``compress_level``)."""
    arrays = [np.asarray(c, dtype=bool) for c in collisions]
    for k, a in enumerate(arrays):
        if a.ndim != 4:
            raise ValueError(f"collision {k} must be (Np, V, A, D), got {a.shape}")
    _write_npz(collision_label_path(root, scene_id), {f"arr_{k}": a for k, a in enumerate(arrays)}, compress_level)


# ---------------------------------------------------------------------------------------------------
# Part ground truth (rgtools extension)
# ---------------------------------------------------------------------------------------------------


def write_part_ground_truth(root: PathLike, obj_id: int, face_labels: np.ndarray, parts: Sequence[str]) -> None:
    """Write ``parts_gt/%03d.npz``.

    Parameters
    ----------
    face_labels : (F,) int
        1-based index into ``parts`` per face of ``nontextured.ply`` (0 = none); stored int16.
    parts : sequence of str
        Part names; stored as a unicode array.
    """
    face_labels = np.asarray(face_labels)
    parts = [str(p) for p in parts]
    if face_labels.ndim != 1 or not np.issubdtype(face_labels.dtype, np.integer):
        raise ValueError(f"face_labels must be (F,) integers, got {_describe(face_labels)}")
    if face_labels.size and (face_labels.min() < 0 or face_labels.max() > len(parts)):
        raise ValueError(f"face_labels must lie in [0, {len(parts)}] (0 = none, 1-based part index)")
    arrays = {"face_labels": face_labels.astype(np.int16),
              "parts": np.array(parts, dtype=str) if parts else np.zeros(0, dtype="<U1")}
    _write_npz(part_ground_truth_path(root, obj_id), arrays, 6)


def read_part_ground_truth(root: PathLike, obj_id: int) -> tuple[np.ndarray, list[str]] | None:
    """Read ``parts_gt/%03d.npz`` -> ``(face_labels (F,) int16, parts list[str])``, or None if absent."""
    path = part_ground_truth_path(root, obj_id)
    if not path.is_file():
        return None
    arrays = _load_npz(path, ["face_labels", "parts"])
    labels, parts = arrays["face_labels"], arrays["parts"]
    if labels.ndim != 1 or not np.issubdtype(labels.dtype, np.integer):
        raise DataError(path, f"face_labels: expected (F,) int16, found {_describe(labels)}")
    if parts.ndim != 1 or parts.dtype.kind != "U":
        raise DataError(path, f"parts: expected a 1-D unicode array, found {_describe(parts)}")
    if labels.size and (labels.min() < 0 or labels.max() > len(parts)):
        raise DataError(path, f"face_labels must lie in [0, {len(parts)}], found [{labels.min()}, {labels.max()}]")
    return labels.astype(np.int16, copy=False), [str(p) for p in parts]


# ---------------------------------------------------------------------------------------------------
# One frame
# ---------------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Frame:
    """Everything about one frame of one camera.

    Attributes
    ----------
    rgb : (H, W, 3) uint8
    depth : (H, W) uint16, millimetres
    label : (H, W) uint16, obj_id + 1
    meta : Meta
    K : (3, 3) float64, from ``camK.npy``
    obj_ids : (N,) int64, from the annotation XML
    poses : (N, 4, 4) float64, ``T_cam_i<-obj`` from the annotation XML
    camera_pose : (4, 4) float64, ``C_i = T_cam0<-cam_i``
    """

    scene_id: int
    camera: str
    ann_id: int
    rgb: np.ndarray
    depth: np.ndarray
    label: np.ndarray
    meta: Meta
    K: np.ndarray
    obj_ids: np.ndarray
    poses: np.ndarray
    camera_pose: np.ndarray


def load_frame(root: PathLike, scene_id: int, camera: str, ann_id: int) -> Frame:
    """Read the images, meta, annotation and camera files of one frame."""
    cam_poses_path = camera_file(root, scene_id, camera, "camera_poses")
    cam_poses = read_camera_poses(cam_poses_path)
    if ann_id >= len(cam_poses):
        raise DataError(cam_poses_path, f"has {len(cam_poses)} poses, frame {ann_id} needs {ann_id + 1}")
    obj_ids, poses = read_annotation(frame_path(root, scene_id, camera, "annotations", ann_id))
    return Frame(
        scene_id=int(scene_id), camera=camera, ann_id=int(ann_id),
        rgb=read_rgb(frame_path(root, scene_id, camera, "rgb", ann_id)),
        depth=read_depth(frame_path(root, scene_id, camera, "depth", ann_id)),
        label=read_label(frame_path(root, scene_id, camera, "label", ann_id)),
        meta=read_meta(frame_path(root, scene_id, camera, "meta", ann_id)),
        K=read_camK(camera_file(root, scene_id, camera, "camK")),
        obj_ids=obj_ids, poses=poses, camera_pose=cam_poses[ann_id],
    )


# ---------------------------------------------------------------------------------------------------
# rgtools check: what is present, missing or malformed under a root
# ---------------------------------------------------------------------------------------------------

Severity = Literal["error", "warning", "note"]


@dataclass(frozen=True)
class CheckConfig:
    """Options of :func:`check_root` (``rgtools check``)."""

    root: Path
    """Dataset root (the folder holding ``scenes/``, ``models/``, ``grasp_label/``, ...)."""
    scenes: tuple[int, ...] | None = None
    """Scene ids to check (and the objects they use); None = every scene present and every object."""
    deep: bool = False
    """Decode every file completely (images, mat, XML, npz arrays, meshes) instead of reading headers."""
    poses: bool = False
    """Also check pose invariants: C_0 = I, meta poses = XML poses, cls_indexes = ids + 1, C_i·X_i constant."""
    pose_tolerance: float = 2e-3
    """Absolute tolerance of the pose invariants (matrix entries; metres for translations)."""
    workers: int = 0
    """Threads that check frames in parallel; 0 = auto: one per CPU (up to 8) with ``deep`` (image decoding
    releases the GIL), else 1 (header reads are GIL-bound: threads only help on slow network disks)."""

    def validate(self) -> None:
        if not Path(self.root).is_dir():
            raise ConfigError(f"--root {self.root}: not a folder (expected a GraspNet-1Billion dataset root)")
        if self.scenes is not None and any(int(s) < 0 for s in self.scenes):
            raise ConfigError(f"--scenes: scene ids must be ≥ 0, got {list(self.scenes)}")
        if self.workers < 0:
            raise ConfigError(f"--workers must be ≥ 0, got {self.workers}")
        if not self.pose_tolerance > 0:
            raise ConfigError(f"pose_tolerance must be > 0, got {self.pose_tolerance}")


@dataclass(frozen=True)
class Problem:
    """One finding of :func:`check_root`: ``path`` is relative to the root."""

    severity: Severity
    path: str
    message: str

    def __str__(self) -> str:
        return f"{self.severity:<8} {self.path}: {self.message}"


@dataclass
class CheckReport:
    """Result of :func:`check_root`: counts of what is present and every problem found."""

    root: Path
    counts: dict[str, Any]
    problems: list[Problem]

    @property
    def errors(self) -> list[Problem]:
        return [p for p in self.problems if p.severity == "error"]

    @property
    def warnings(self) -> list[Problem]:
        return [p for p in self.problems if p.severity == "warning"]

    @property
    def ok(self) -> bool:
        """True when no error was found (warnings and notes do not count)."""
        return not self.errors

    def summary(self) -> str:
        c = self.counts
        frames = ", ".join(f"{cam} {n}" for cam, n in c["frames"].items())
        rects = ", ".join(f"{cam} {n}" for cam, n in c["rect_labels"].items())
        return (f"scenes {c['scenes']} · frames {frames} · models {c['models']} · grasp labels "
                f"{c['grasp_labels']} · collision labels {c['collision_labels']} · rect labels {rects} · "
                f"part ground truth {c['part_ground_truth']}")

    def to_json(self) -> dict[str, Any]:
        return {
            "root": str(self.root),
            "ok": self.ok,
            "counts": self.counts,
            "num_errors": len(self.errors),
            "num_warnings": len(self.warnings),
            "problems": [{"severity": p.severity, "path": p.path, "message": p.message} for p in self.problems],
        }


def _read_head(path: Path, num_bytes: int) -> bytes:
    with open(path, "rb") as f:
        return f.read(num_bytes)


#: What graspnetAPI hard-codes (its loaders and ``checkDataCompleteness`` assume these).
_GRASPNET_API_FRAMES = 256
_GRASPNET_API_OBJECTS = 88


class _Checker:
    """Collects problems while walking a root; one method per file kind."""

    def __init__(self, cfg: CheckConfig):
        self.cfg = cfg
        self.root = Path(cfg.root)
        self.problems: list[Problem] = []
        self.grids: dict[int, tuple[int, ...] | None] = {}  # obj_id -> grasp-label (Np, V, A, D)
        self.model_faces: dict[int, int] = {}
        self._local = threading.local()
        self.pool: ThreadPoolExecutor | None = None

    # -- recording -----------------------------------------------------------------------------------
    def rel(self, path: Path) -> str:
        try:
            return Path(path).relative_to(self.root).as_posix()
        except ValueError:
            return str(path)

    def add(self, severity: Severity, path: Path, message: str) -> None:
        sink = getattr(self._local, "sink", None)  # per-frame list inside a worker thread
        (self.problems if sink is None else sink).append(Problem(severity, self.rel(path), message))

    def map(self, fn, items: list, desc: str) -> list:
        """``[fn(x) for x in items]`` in order, on the thread pool when there is one."""
        if self.pool is None:
            return [fn(x) for x in progress.track(items, desc=desc, unit="frame")]
        return list(progress.track(self.pool.map(fn, items), desc=desc, total=len(items), unit="frame"))

    def guard(self, fn, *args, severity: Severity = "error"):
        """Run ``fn(*args)``; a DataError (or an unreadable file) becomes a problem and the result is None."""
        try:
            return fn(*args)
        except DataError as exc:
            self.add(severity, exc.path, exc.problem)
        except OSError as exc:
            self.add(severity, Path(exc.filename or self.root), f"cannot read ({exc.strerror or exc})")
        return None

    # -- objects ---------------------------------------------------------------------------------------
    def check_model(self, obj_id: int) -> None:
        ply = model_mesh_path(self.root, obj_id)
        if not ply.is_file():
            self.add("error", ply, "missing file (expected the object's PLY mesh)")
        elif self.cfg.deep:
            mesh = self.guard(read_model_mesh, self.root, obj_id)
            if mesh is not None:
                self.model_faces[obj_id] = len(mesh.faces)
        else:
            head = self.guard(_read_head, ply, 4)
            if head is not None and head[:3] != b"ply":
                self.add("error", ply, "not a PLY file (no 'ply' magic line)")
        obj = model_obj_path(self.root, obj_id)
        if not obj.is_file():
            self.add("error", obj, "missing file (graspnetAPI requires textured.obj)")
        elif obj.stat().st_size == 0:
            self.add("error", obj, "empty file")

    def grasp_grid(self, obj_id: int) -> tuple[int, ...] | None:
        """(Np, V, A, D) of an object's grasp labels (checked once), or None if missing/malformed."""
        if obj_id in self.grids:
            return self.grids[obj_id]
        path = grasp_label_path(self.root, obj_id)
        grid = None
        if not path.is_file():
            self.add("error", path, "missing file (expected the object's grasp labels)")
            self.grids[obj_id] = None
            return None
        headers = self.guard(npz_headers, path)
        if headers is not None:
            num_before = len(self.problems)
            self.guard(_check_grasp_label_shapes, path, {k: v[0] for k, v in headers.items()}, GRASP_LABEL_KEYS)
            if len(self.problems) == num_before:
                grid = headers["scores"][0]
            for key in ("points", "offsets", "scores"):
                if key in headers and headers[key][1].kind != "f":
                    self.add("error", path, f"{key} has dtype {headers[key][1]}, expected float")
            if "collision" in headers and headers["collision"][1].kind not in "bu":
                self.add("error", path, f"collision has dtype {headers['collision'][1]}, expected bool")
            if self.cfg.deep and grid is not None and self.guard(verify_npz, path) is not None:
                label = self.guard(read_grasp_label, self.root, obj_id)
                if label is not None:
                    self._check_label_values(path, label)
        self.grids[obj_id] = grid
        return grid

    def _check_label_values(self, path: Path, label: GraspLabel) -> None:
        if not np.all(np.isfinite(label.points)) or not np.all(np.isfinite(label.offsets)):
            self.add("error", path, "points or offsets contain NaN or inf")
        scores = np.asarray(label.scores)
        bad = ~((scores == -1) | (scores > 0)) | ~np.isfinite(scores)
        if bad.any():
            self.add("warning", path, f"{int(bad.sum())} scores are neither -1 nor a positive friction coefficient")

    def check_part_gt(self, obj_id: int) -> None:
        path = part_ground_truth_path(self.root, obj_id)
        if self.cfg.deep:
            gt = self.guard(read_part_ground_truth, self.root, obj_id) if self.guard(verify_npz, path) else None
            faces = self.model_faces.get(obj_id)
            if gt is not None and faces is not None and len(gt[0]) != faces:
                self.add("error", path, f"face_labels has {len(gt[0])} entries, nontextured.ply has {faces} faces")
            return
        headers = self.guard(npz_headers, path)
        if headers is None:
            return
        for key in ("face_labels", "parts"):
            if key not in headers:
                self.add("error", path, f"missing array {key!r}")
        if "face_labels" in headers and (len(headers["face_labels"][0]) != 1 or headers["face_labels"][1].kind not in "iu"):
            self.add("error", path, f"face_labels is {headers['face_labels'][1]} {headers['face_labels'][0]}, expected (F,) int16")

    # -- scenes ----------------------------------------------------------------------------------------
    def check_scene(self, scene_id: int, counts: dict[str, Any]) -> set[int]:
        """Check one scene; returns the object ids it uses."""
        sdir = scene_dir(self.root, scene_id)
        if not sdir.is_dir():
            self.add("error", sdir, "missing scene folder")
            return set()
        id_path = object_id_list_path(self.root, scene_id)
        obj_ids = self.guard(read_object_id_list, id_path)
        if obj_ids is not None and len(obj_ids) == 0:
            self.add("error", id_path, "no object ids")
        if obj_ids is not None and len(set(obj_ids.tolist())) != len(obj_ids):
            self.add("error", id_path, "duplicate object ids")
        rs = rs_wrt_kn_path(self.root, scene_id)
        if not rs.is_file():
            self.add("warning", rs, "missing file (graspnetAPI's completeness check requires rs_wrt_kn.npy)")
        else:
            self._npy_shape(rs, (None, 4, 4), "realsense-to-kinect poses")
        self.check_collision(scene_id, obj_ids, counts)
        for camera in CAMERAS:
            self.check_camera(scene_id, camera, obj_ids, counts)
        return set() if obj_ids is None else {int(i) for i in obj_ids}

    def check_collision(self, scene_id: int, obj_ids: np.ndarray | None, counts: dict[str, Any]) -> None:
        path = collision_label_path(self.root, scene_id)
        if not path.is_file():
            self.add("error", path, "missing file (expected the scene's collision labels)")
            return
        headers = self.guard(npz_headers, path)
        if headers is None:
            return
        keys = self.guard(_collision_keys, path, headers)
        if keys is None:
            return
        counts["collision_labels"] += 1
        if obj_ids is not None and len(keys) != len(obj_ids):
            self.add("error", path, f"has {len(keys)} arrays, object_id_list.txt lists {len(obj_ids)} objects")
        for k, key in enumerate(keys):
            shape, dtype = headers[key]
            if dtype.kind not in "bu":
                self.add("error", path, f"{key} has dtype {dtype}, expected bool")
            if len(shape) != 4:
                self.add("error", path, f"{key} has shape {shape}, expected (Np, V, A, D)")
                continue
            if obj_ids is not None and k < len(obj_ids):
                grid = self.grasp_grid(int(obj_ids[k]))
                if grid is not None and tuple(shape) != tuple(grid):
                    self.add("error", path, f"{key} has shape {shape}, but the grasp labels of object "
                                            f"{int(obj_ids[k])} have {tuple(grid)}")
        if self.cfg.deep and self.guard(verify_npz, path) is not None:
            self.guard(read_collision_labels, self.root, scene_id)

    def _npy_shape(self, path: Path, expected: tuple[int | None, ...], what: str) -> tuple[int, ...] | None:
        header = self.guard(npy_header, path)
        if header is None:
            return None
        shape, dtype = header
        if not _shape_ok(shape, expected) or dtype.kind not in "fiu":
            self.add("error", path, f"expected {what} {_fmt_shape(expected, 'F')} float, found {dtype} {shape}")
            return None
        return shape

    def check_camera(self, scene_id: int, camera: str, obj_ids: np.ndarray | None, counts: dict[str, Any]) -> None:
        cdir = camera_dir(self.root, scene_id, camera)
        if not cdir.is_dir():
            self.add("error", cdir, "missing camera folder")
            return
        K_path = camera_file(self.root, scene_id, camera, "camK")
        poses_path = camera_file(self.root, scene_id, camera, "camera_poses")
        table_path = camera_file(self.root, scene_id, camera, "cam0_wrt_table")
        self._npy_shape(K_path, (3, 3), "camera matrix")
        pose_shape = self._npy_shape(poses_path, (None, 4, 4), "camera poses")
        self._npy_shape(table_path, (4, 4), "table pose")

        present = {kind: set(list_frame_files(self.root, scene_id, camera, kind)) for kind in FRAME_KINDS}
        frames = set().union(*(present[k] for k in REQUIRED_FRAME_KINDS))
        if pose_shape is not None:
            if frames and max(frames) >= pose_shape[0]:
                self.add("error", poses_path, f"has {pose_shape[0]} poses, but frame {max(frames)} exists")
            frames |= set(range(pose_shape[0]))
        frames_sorted = sorted(frames)
        counts["frames"][camera] += len(frames_sorted)
        counts["rect_labels"][camera] += len(present["rect"])

        camera_poses = None
        if self.cfg.poses and pose_shape is not None:
            camera_poses = self.guard(read_camera_poses, poses_path)
            if camera_poses is not None and len(camera_poses) and not np.allclose(
                    camera_poses[0], np.eye(4), atol=self.cfg.pose_tolerance):
                self.add("error", poses_path, "camera_poses[0] is not the identity (C_0 = I)")
        def one_frame(ann_id: int) -> tuple[list[Problem], list[tuple[Path, tuple[int, int]]], np.ndarray | None]:
            self._local.sink = []
            try:
                for kind in REQUIRED_FRAME_KINDS:
                    if ann_id not in present[kind]:
                        self.add("error", frame_path(self.root, scene_id, camera, kind, ann_id),
                                 f"missing file (frame {ann_id} of {camera})")
                sizes = self.check_images(scene_id, camera, ann_id, present, obj_ids)
                xml_ids, xml_poses = self.check_annotation(scene_id, camera, ann_id, present, obj_ids)
                self.check_meta(scene_id, camera, ann_id, present, xml_ids, xml_poses)
                if present["rect"] and ann_id not in present["rect"]:
                    self.add("warning", frame_path(self.root, scene_id, camera, "rect", ann_id),
                             "missing file (other frames of this camera have rect labels)")
                elif ann_id in present["rect"]:
                    self.check_rect(frame_path(self.root, scene_id, camera, "rect", ann_id))
                world = None
                if camera_poses is not None and xml_poses is not None and ann_id < len(camera_poses):
                    world = camera_poses[ann_id] @ xml_poses
                return self._local.sink, sizes, world
            finally:
                del self._local.sink

        results = self.map(one_frame, frames_sorted, desc=f"scene {scene_id:04d} {camera}")
        size = None
        first_world = None  # (ann_id, C_i·X_i) of the first frame with poses
        for ann_id, (problems, sizes, world) in zip(frames_sorted, results, strict=True):
            self.problems.extend(problems)
            for path, wh in sizes:
                if size is None:
                    size = wh
                elif wh != size:
                    self.add("error", path, f"image is {wh[0]}×{wh[1]}, other images of this camera are "
                                            f"{size[0]}×{size[1]}")
            if world is None:
                continue
            if first_world is None:
                first_world = (ann_id, world)
            elif world.shape == first_world[1].shape and not np.allclose(
                    world, first_world[1], atol=5 * self.cfg.pose_tolerance):
                err = float(np.abs(world - first_world[1]).max())
                self.add("error", frame_path(self.root, scene_id, camera, "annotations", ann_id),
                         f"C_i·X_i differs from frame {first_world[0]} by {err:.4f} (the scene should be static)")

    def check_images(self, scene_id: int, camera: str, ann_id: int, present: dict[str, set[int]],
                     obj_ids: np.ndarray | None) -> list[tuple[Path, tuple[int, int]]]:
        """Check a frame's PNGs; returns (path, (width, height)) of each well-formed one."""
        specs = {"rgb": ({8}, {2}, "8-bit RGB"), "depth": ({16}, {0}, "16-bit grayscale"),
                 "label": ({8, 16}, {0}, "8- or 16-bit grayscale")}
        readers = {"rgb": read_rgb, "depth": read_depth, "label": read_label}
        sizes = []
        for kind, (depths, types, what) in specs.items():
            if ann_id not in present[kind]:
                continue
            path = frame_path(self.root, scene_id, camera, kind, ann_id)
            header = self.guard(png_header, path)
            if header is None:
                continue
            w, h, bit_depth, color_type = header
            if bit_depth not in depths or color_type not in types:
                self.add("error", path, f"expected a {what} PNG, found {bit_depth}-bit "
                                        f"{_COLOR_TYPES.get(color_type, f'color type {color_type}')}")
                continue
            sizes.append((path, (w, h)))
            if self.cfg.deep:
                img = self.guard(readers[kind], path)
                if kind == "label" and img is not None and obj_ids is not None:
                    extra = np.setdiff1d(np.unique(img), np.concatenate([[0], obj_ids + 1]))
                    if extra.size:
                        self.add("error", path, f"label values {extra.tolist()[:5]} are not obj_id + 1 of any "
                                                "object in object_id_list.txt")
        return sizes

    def check_annotation(self, scene_id: int, camera: str, ann_id: int, present: dict[str, set[int]],
                         obj_ids: np.ndarray | None) -> tuple[np.ndarray | None, np.ndarray | None]:
        if ann_id not in present["annotations"]:
            return None, None
        path = frame_path(self.root, scene_id, camera, "annotations", ann_id)
        result = self.guard(read_annotation, path)
        if result is None:
            return None, None
        ids, poses = result
        if obj_ids is not None and not np.array_equal(ids, obj_ids):
            self.add("error", path, f"object ids {ids.tolist()} differ from object_id_list.txt "
                                    f"{obj_ids.tolist()} (graspnetAPI pairs them by position)")
        return ids, poses

    def check_meta(self, scene_id: int, camera: str, ann_id: int, present: dict[str, set[int]],
                   xml_ids: np.ndarray | None, xml_poses: np.ndarray | None) -> Meta | None:
        if ann_id not in present["meta"]:
            return None
        path = frame_path(self.root, scene_id, camera, "meta", ann_id)
        if not (self.cfg.deep or self.cfg.poses):
            self._meta_header(path, None if xml_ids is None else len(xml_ids))
            return None
        meta = self.guard(read_meta, path)
        if meta is None or xml_ids is None:
            return meta
        if not np.array_equal(meta.obj_ids, xml_ids):
            self.add("error", path, f"cls_indexes - 1 = {meta.obj_ids.tolist()}, the annotation XML has "
                                    f"{xml_ids.tolist()}")
        elif self.cfg.poses and xml_poses is not None:
            err = float(np.abs(meta.poses - xml_poses).max()) if len(xml_ids) else 0.0
            if err > self.cfg.pose_tolerance:
                self.add("error", path, f"poses differ from the annotation XML by {err:.4f} "
                                        f"(tolerance {self.cfg.pose_tolerance})")
        return meta

    def _meta_header(self, path: Path, num_objects: int | None) -> None:
        import scipy.io

        try:
            info = {name: (shape, cls) for name, shape, cls in scipy.io.whosmat(path)}
        except Exception as exc:  # scipy raises many types for broken files
            self.add("error", path, f"truncated or malformed .mat file ({type(exc).__name__}: {exc})")
            return
        missing = [k for k in ("poses", "cls_indexes", "intrinsic_matrix", "factor_depth") if k not in info]
        if missing:
            self.add("error", path, f"missing key(s) {', '.join(missing)}")
            return
        n = int(np.prod(info["cls_indexes"][0]))
        poses_shape = tuple(info["poses"][0])
        if poses_shape != (3, 4, n) and not (n == 1 and poses_shape == (3, 4)):
            self.add("error", path, f"poses has shape {poses_shape}, expected (3, 4, {n}) for {n} objects")
        if tuple(info["intrinsic_matrix"][0]) != (3, 3):
            self.add("error", path, f"intrinsic_matrix has shape {info['intrinsic_matrix'][0]}, expected (3, 3)")
        if num_objects is not None and n != num_objects:
            self.add("error", path, f"has {n} objects, the annotation XML has {num_objects}")

    def check_rect(self, path: Path) -> None:
        if self.cfg.deep:
            self.guard(read_rect_labels, path)
            return
        header = self.guard(npy_header, path)
        if header is None:
            return
        shape, dtype = header
        if len(shape) == 1 and shape[0] == 0:
            return
        if len(shape) != 2 or shape[1] not in (6, 7) or dtype.kind != "f":
            self.add("error", path, f"expected rectangle grasps (N, 7) float32, found {dtype} {shape}")
        elif shape[1] == 6:
            self.add("note", path, "legacy 6-column rect labels (converted on read)")


def _compatibility_notes(checker: _Checker, root: Path, scene_ids: list[int], present_scenes: list[int]) -> None:
    """Notes (not errors) where a root is valid but graspnetAPI's hard-coded assumptions do not hold."""
    short = sorted({(s, c) for s in scene_ids if s in present_scenes for c in CAMERAS
                    if camera_dir(root, s, c).is_dir()
                    and len(list_frames(root, s, c)) != _GRASPNET_API_FRAMES})
    if short:
        counts = sorted({len(list_frames(root, s, c)) for s, c in short})
        checker.add("note", scenes_dir(root), f"{len(short)} scene camera(s) have {', '.join(map(str, counts))} "
                                              f"frames; graspnetAPI hard-codes {_GRASPNET_API_FRAMES}")
    models = list_models(root)
    if models and models != list(range(_GRASPNET_API_OBJECTS)):
        checker.add("note", models_dir(root), f"{len(models)} models (ids {models[0]}..{models[-1]}); graspnetAPI's "
                                              f"completeness check expects ids 0..{_GRASPNET_API_OBJECTS - 1}")
    no_sdf = [i for i in models if not (model_dir(root, i) / "textured.sdf").is_file()]
    if no_sdf:
        checker.add("note", models_dir(root), f"{len(no_sdf)} model(s) have no textured.sdf (only graspnetAPI's "
                                              "dex-net evaluation needs it)")


def parse_scene_ids(spec: str) -> tuple[int, ...]:
    """Parse ``"0-3,7"`` (ranges inclusive) or a split name (``"test_seen"``) into scene ids."""
    if spec.strip() in SPLITS:
        return tuple(SPLITS[spec.strip()])
    ids: list[int] = []
    for part in spec.split(","):
        part = part.strip()
        if not part:
            continue
        m = re.fullmatch(r"(\d+)(?:-(\d+))?", part)
        if m is None:
            raise ConfigError(f"--scenes: cannot parse {part!r}; expected ids and ranges like 0-3,7 or a split "
                              f"name ({', '.join(SPLITS)})")
        lo, hi = int(m.group(1)), int(m.group(2) or m.group(1))
        if hi < lo:
            raise ConfigError(f"--scenes: empty range {part!r}")
        ids.extend(range(lo, hi + 1))
    return tuple(sorted(set(ids)))


def check_root(cfg: CheckConfig) -> CheckReport:
    """Report what is present, missing or malformed under a GraspNet-1Billion root.

    Fast by default: file existence plus headers (PNG IHDR/IEND, npy headers, npz member headers via
    :mod:`zipfile`, mat variable list, the small XML files). ``deep`` decodes everything; ``poses``
    checks the pose invariants. Problems are listed one per file, with paths relative to the root.
    """
    cfg.validate()
    root = Path(cfg.root)
    checker = _Checker(cfg)
    counts: dict[str, Any] = {
        "scenes": 0, "frames": dict.fromkeys(CAMERAS, 0), "models": 0, "grasp_labels": 0,
        "collision_labels": 0, "rect_labels": dict.fromkeys(CAMERAS, 0), "part_ground_truth": 0,
    }
    for folder in ("scenes", "models", "grasp_label", "collision_label"):
        if not (root / folder).is_dir():
            checker.add("error", root / folder, "missing folder")
    catalog = None
    if catalog_path(root).is_file():
        from rgtools.catalog import read_catalog

        catalog = checker.guard(read_catalog, catalog_path(root))

    present_scenes = list_scenes(root)
    scene_ids = list(cfg.scenes) if cfg.scenes is not None else present_scenes
    used: set[int] = set()
    workers = cfg.workers or (min(8, os.cpu_count() or 1) if cfg.deep else 1)
    with ThreadPoolExecutor(workers) if workers > 1 else contextlib.nullcontext() as pool:
        checker.pool = pool
        for scene_id in scene_ids:
            if scene_id in present_scenes:
                counts["scenes"] += 1
            used |= checker.check_scene(scene_id, counts)
    checker.pool = None

    models, labels, parts_gt = list_models(root), list_grasp_labels(root), list_part_ground_truth(root)
    if cfg.scenes is None:
        model_ids, label_ids, gt_ids = set(models) | used, set(labels) | used, set(parts_gt)
    else:
        model_ids = label_ids = used
        gt_ids = used & set(parts_gt)
    for obj_id in progress.track(sorted(model_ids), desc="models", unit="object"):
        if model_dir(root, obj_id).is_dir():
            checker.check_model(obj_id)
        else:
            checker.add("error", model_dir(root, obj_id), "missing model folder (object used by a scene)")
    for obj_id in progress.track(sorted(label_ids), desc="grasp labels", unit="object"):
        checker.grasp_grid(obj_id)
    for obj_id in sorted(gt_ids):
        checker.check_part_gt(obj_id)
    if cfg.scenes is None:
        for obj_id in sorted(set(labels) - set(models)):
            checker.add("warning", grasp_label_path(root, obj_id), f"grasp labels for object {obj_id}, which has no model")
    counts["models"] = len([i for i in model_ids if i in set(models)])
    counts["grasp_labels"] = len([i for i in label_ids if i in set(labels)])
    counts["part_ground_truth"] = len(gt_ids)
    if catalog is not None:
        unnamed = sorted(i for i in model_ids if i not in catalog)
        if unnamed:
            checker.add("warning", catalog_path(root), f"no entry for object(s) {unnamed[:10]} (models without a name)")
    _compatibility_notes(checker, root, scene_ids, present_scenes)
    log.debug("checked %s: %d problem(s)", root, len(checker.problems))
    return CheckReport(root=root, counts=counts, problems=checker.problems)
