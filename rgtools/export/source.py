"""Where the export reads frames from: a dataset root (``rgtools.graspnet``) plus its workspace ([parts]).

:class:`DatasetSource` is a small picklable value (two paths), so the same object travels to worker
processes and Ray tasks; each worker reads the files it needs itself.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import numpy as np

from rgtools import graspnet
from rgtools.catalog import catalog_for_root
from rgtools.errors import ConfigError, DataError
from rgtools.export.sample import Frame
from rgtools.export.units import FrameId
from rgtools.workspace import Workspace


@lru_cache(maxsize=64)
def _camera_files(root: str, scene_id: int, camera: str) -> tuple[np.ndarray, np.ndarray]:
    K = graspnet.read_camK(graspnet.camera_file(root, scene_id, camera, "camK"))
    poses = graspnet.read_camera_poses(graspnet.camera_file(root, scene_id, camera, "camera_poses"))
    return K, poses


@dataclass(frozen=True)
class DatasetSource:
    """Frames of a GraspNet-layout root with the per-frame part labels of its workspace."""

    root: Path
    workspace: Path

    @classmethod
    def for_root(cls, root: str | Path, workspace: str | Path | None = None) -> DatasetSource:
        ws = Workspace.for_root(root, workspace)
        if not graspnet.scenes_dir(root).is_dir():
            raise ConfigError(f"--root {root}: no scenes/ folder (not a GraspNet-layout dataset root)")
        return cls(Path(root), ws.path)

    @property
    def ws(self) -> Workspace:
        return Workspace.for_root(self.root, self.workspace)

    def catalog(self) -> dict[int, tuple[str, list[str]]]:
        """``{obj_id: (name, parts)}`` of the root's catalog."""
        return {o.id: (o.name, list(o.parts)) for o in catalog_for_root(self.root)}

    def dataset_name(self) -> str:
        return catalog_for_root(self.root).dataset

    def scenes(self) -> list[int]:
        return graspnet.list_scenes(self.root)

    def cameras(self, scene_id: int) -> list[str]:
        return [c for c in graspnet.CAMERAS if graspnet.camera_dir(self.root, scene_id, c).is_dir()]

    def frames(self, scene_ids: list[int], cameras: list[str] | None = None) -> list[FrameId]:
        """Frames of the given scenes (and cameras; default all present) that have part labels.

        Raises :class:`ConfigError` naming the first frame whose labels are missing, since exporting a
        frame without its part labels would silently drop its grasps.
        """
        frames: list[FrameId] = []
        missing: list[Path] = []
        for scene_id in scene_ids:
            for camera in cameras or self.cameras(scene_id):
                for ann_id in graspnet.list_frames(self.root, scene_id, camera):
                    path = self.ws.frame(scene_id, camera, ann_id)
                    if path.is_file():
                        frames.append(FrameId(scene_id, camera, ann_id))
                    else:
                        missing.append(path)
        if missing:
            raise ConfigError(f"{len(missing)} frame(s) have no part labels (first: {missing[0]}); "
                              "run `rgtools project` first, or pass --scenes/--cameras to leave them out")
        return sorted(frames)

    def load(self, frame: FrameId) -> Frame:
        """Read one frame's images, camera, poses and part labels."""
        from rgtools.project import load_frame_labels

        root, s, c, a = self.root, frame.scene_id, frame.camera, frame.ann_id
        K, poses = _camera_files(str(root), s, c)
        if not 0 <= a < poses.shape[0]:
            raise DataError(graspnet.camera_file(root, s, c, "camera_poses"),
                            f"has {poses.shape[0]} poses, frame {a} needs index {a}")
        meta = graspnet.read_meta(graspnet.frame_path(root, s, c, "meta", a))
        labels = load_frame_labels(self.ws.frame(s, c, a))
        return Frame(
            id=frame,
            rgb=graspnet.read_rgb(graspnet.frame_path(root, s, c, "rgb", a)),
            depth=graspnet.read_depth(graspnet.frame_path(root, s, c, "depth", a)),
            inst=graspnet.read_label(graspnet.frame_path(root, s, c, "label", a)),
            part=np.asarray(labels.part_mask),
            K=K,
            camera_pose=poses[a],
            obj_ids=meta.obj_ids,
            object_poses=meta.poses,
            rects=np.asarray(labels.rects, dtype=np.float32),
            rect_parts=np.asarray(labels.rect_parts, dtype=np.int16),
            grasps=np.asarray(labels.grasps, dtype=np.float32),
            grasp_parts=np.asarray(labels.grasp_parts, dtype=np.int16),
        )
