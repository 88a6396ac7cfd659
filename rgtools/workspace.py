"""The workspace: every file rgtools derives from a dataset root, in one folder.

The data root (a GraspNet-1Billion download or a synthetic dataset) is read-only input. Derived data goes
to the workspace, by default ``<root>/../<root name>.rgtools``, one subfolder per stage::

    <workspace>/
        parts/%03d/          part annotations per object (rgtools.parts; written by the annotator)
        assign/%03d.npz      part index per grasp of each object (rgtools.assign)
        candidates/%03d.npz  the label entries of each object that pass --fric-thresh (rgtools.project's cache)
        frames/scene_%04d/<camera>/%04d.npz   per-frame part masks and grasps (rgtools.project)
        stats/               tables and plots (rgtools.stats)
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path


def default_workspace(root: str | Path) -> Path:
    root = Path(root).resolve()
    return root.parent / f"{root.name}.rgtools"


@dataclass(frozen=True)
class Workspace:
    """Paths of the derived data for one dataset root."""

    root: Path
    path: Path

    @classmethod
    def for_root(cls, root: str | Path, path: str | Path | None = None) -> Workspace:
        root = Path(root)
        return cls(root=root, path=Path(path) if path is not None else default_workspace(root))

    @property
    def parts_dir(self) -> Path:
        return self.path / "parts"

    def parts(self, obj_id: int) -> Path:
        return self.parts_dir / f"{obj_id:03d}"

    @property
    def assign_dir(self) -> Path:
        return self.path / "assign"

    def assign(self, obj_id: int) -> Path:
        return self.assign_dir / f"{obj_id:03d}.npz"

    @property
    def candidates_dir(self) -> Path:
        return self.path / "candidates"

    def candidates(self, obj_id: int) -> Path:
        return self.candidates_dir / f"{obj_id:03d}.npz"

    @property
    def frames_dir(self) -> Path:
        return self.path / "frames"

    def frame(self, scene_id: int, camera: str, ann_id: int) -> Path:
        return self.frames_dir / f"scene_{scene_id:04d}" / camera / f"{ann_id:04d}.npz"

    @property
    def stats_dir(self) -> Path:
        return self.path / "stats"
