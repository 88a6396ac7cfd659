"""Where the export reads frames from: a dataset root (``rgtools.graspnet``) plus its workspace ([parts]).

:class:`DatasetSource` is a small picklable value (a :class:`Workspace`: two paths), so the same object travels to worker
processes and Ray tasks; each worker reads the files it needs itself.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from rgtools import graspnet
from rgtools.catalog import catalog_for_root
from rgtools.errors import ConfigError
from rgtools.export.sample import LabelledFrame
from rgtools.export.units import FrameId
from rgtools.formats import frame_settings_hash, load_frame_labels
from rgtools.workspace import Workspace

#: Root files whose size and modification time enter a frame's :meth:`DatasetSource.stamp`.
_STAMPED_KINDS = ("rgb", "depth", "label", "meta")


@dataclass(frozen=True)
class DatasetSource:
    """Frames of a GraspNet-layout root with the per-frame part labels of its workspace."""

    ws: Workspace

    @classmethod
    def for_root(cls, root: str | Path, workspace: str | Path | None = None) -> DatasetSource:
        if not graspnet.scenes_dir(root).is_dir():
            raise ConfigError(f"--root {root}: no scenes/ folder (not a GraspNet-layout dataset root)")
        return cls(Workspace.for_root(root, workspace))

    @property
    def root(self) -> Path:
        return self.ws.root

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

    def stamp(self, frame: FrameId) -> list:
        """What identifies the current inputs of one frame, for the shards' fingerprints.

        The frame-label file's settings hash, size and modification time, and the size and modification
        time of the root's rgb, depth, label and meta files: re-running ``rgtools project`` with other
        settings (or re-synthesising the root) changes it, so the export rewrites the shards that hold
        the frame instead of keeping stale ones.
        """
        s, c, a = frame.scene_id, frame.camera, frame.ann_id
        labels = self.ws.frame(s, c, a)
        files = [labels, *(graspnet.frame_path(self.root, s, c, kind, a) for kind in _STAMPED_KINDS)]
        stats = [(f.stat().st_size, f.stat().st_mtime_ns) if f.is_file() else None for f in files]
        return [frame_settings_hash(labels), *stats]

    def load(self, frame: FrameId) -> LabelledFrame:
        """Read one frame's images, camera, poses and part labels."""
        s, c, a = frame.scene_id, frame.camera, frame.ann_id
        return LabelledFrame(graspnet.load_frame(self.root, s, c, a), load_frame_labels(self.ws.frame(s, c, a)))
