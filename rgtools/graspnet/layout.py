"""The GraspNet-1Billion layout: cameras, splits, file kinds, every path, and discovery of what is present."""


from __future__ import annotations

import logging
import os
import re
from pathlib import Path
from typing import Literal

from rgtools.constants import DEPTH_SCALE
from rgtools.errors import ConfigError

__all__ = [  # the public names, re-exported by rgtools.graspnet
    "CAMERA_FILES",
    "CAMERAS",
    "FACTOR_DEPTH",
    "FRAME_KINDS",
    "GRASP_LABEL_KEYS",
    "REQUIRED_FRAME_KINDS",
    "SPLITS",
    "Camera",
    "FrameKind",
    "PathLike",
    "camera_dir",
    "camera_file",
    "catalog_path",
    "collision_label_path",
    "frame_path",
    "grasp_label_path",
    "grasp_labels_dir",
    "list_frame_files",
    "list_frames",
    "list_grasp_labels",
    "list_models",
    "list_part_ground_truth",
    "list_scenes",
    "model_dir",
    "model_mesh_path",
    "model_obj_path",
    "model_sdf_path",
    "models_dir",
    "object_id_list_path",
    "part_ground_truth_path",
    "parts_gt_dir",
    "rs_wrt_kn_path",
    "scene_dir",
    "scenes_dir",
    "split_scene_ids",
]

log = logging.getLogger(__name__)

# ---------------------------------------------------------------------------------------------------
# Layout constants and splits
# ---------------------------------------------------------------------------------------------------

#: The two cameras of every scene.
CAMERAS: tuple[str, ...] = ("kinect", "realsense")

#: Scene ids of each official split (``graspnet.py`` in graspnetAPI 1.2.11).
SPLITS: dict[str, range] = {
    "train": range(100),
    "test": range(100, 190),
    "test_seen": range(100, 130),
    "test_similar": range(130, 160),
    "test_novel": range(160, 190),
    "all": range(190),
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
FACTOR_DEPTH = DEPTH_SCALE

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


def model_sdf_path(root: PathLike, obj_id: int) -> Path:
    """``models/%03d/textured.sdf``: dex-net's signed distance field (graspnetAPI's force-closure check)."""
    return model_dir(root, obj_id) / "textured.sdf"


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
            try:
                kind_ok = entry.is_dir() if want_dir else entry.is_file()
            except OSError:  # a symlink loop: list the file so that its reader reports it by name
                kind_ok = not want_dir and entry.is_symlink()
            if kind_ok:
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
