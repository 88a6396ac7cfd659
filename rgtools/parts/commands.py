"""The batch commands ``rgtools parts import-gt | export-ply | set-status``: one config and one function each."""

import logging
from dataclasses import dataclass
from pathlib import Path
from typing import Literal

from rgtools.errors import ConfigError
from rgtools.parts.exchange import export_ply, import_ground_truth
from rgtools.parts.schema import DEFAULT_NUM_POINTS, MANIFEST, STATUSES, check_obj_id, set_status
from rgtools.parts.storage import is_usable, list_annotated, load_object_parts, save_object_parts
from rgtools.progress import track
from rgtools.workspace import Workspace

log = logging.getLogger(__name__)

Status = Literal["todo", "in_progress", "submitted", "approved", "rejected", "auto"]


@dataclass
class ImportConfig:
    """``rgtools parts import-gt``."""

    root: Path
    """Dataset root with ``parts_gt/%03d.npz`` (written by ``rgtools synth``)."""
    workspace: Path | None = None
    """Workspace folder (default ``<root parent>/<root name>.rgtools``)."""
    objects: list[int] | None = None
    """Object ids (default: every model under the root)."""
    num_points: int = DEFAULT_NUM_POINTS
    """Annotation points sampled per mesh."""
    seed: int = 0
    """Sampling seed."""
    overwrite: bool = False
    """Replace annotations that hold human work (status other than todo / auto)."""

    def validate(self) -> None:
        if not Path(self.root).is_dir():
            raise ConfigError(f"--root: expected a dataset folder, found nothing at {self.root}")
        if not 100 <= self.num_points <= 5_000_000:
            raise ConfigError(f"--num-points: expected 100..5000000, found {self.num_points}")


def run_import(cfg: ImportConfig) -> list[int]:
    """Validate ``cfg`` and import the ground truth; returns the imported object ids."""
    cfg.validate()
    ws = Workspace.for_root(cfg.root, cfg.workspace)
    return import_ground_truth(cfg.root, ws, cfg.objects, num_points=cfg.num_points, seed=cfg.seed,
                               overwrite=cfg.overwrite)


@dataclass
class ExportConfig:
    """``rgtools parts export-ply``."""

    root: Path
    """Dataset root."""
    out: Path
    """Output folder; one ``%03d.ply`` per object."""
    workspace: Path | None = None
    """Workspace folder (default ``<root parent>/<root name>.rgtools``)."""
    objects: list[int] | None = None
    """Object ids (default: every annotated object)."""
    usable_only: bool = False
    """Only objects the pipeline would use (status approved or auto)."""

    def validate(self) -> None:
        if not Path(self.root).is_dir():
            raise ConfigError(f"--root: expected a dataset folder, found nothing at {self.root}")
        if Path(self.out).exists() and not Path(self.out).is_dir():
            raise ConfigError(f"--out: expected a folder, found a file at {self.out}")


def run_export(cfg: ExportConfig) -> list[Path]:
    """Write ``<out>/%03d.ply`` (points + ``label``) for the selected annotated objects."""
    cfg.validate()
    ws = Workspace.for_root(cfg.root, cfg.workspace)
    ids = list_annotated(ws) if cfg.objects is None else [check_obj_id(i) for i in cfg.objects]
    written = []
    for obj_id in track(ids, "export ply"):
        obj = load_object_parts(ws, obj_id)
        if obj is None:
            log.warning("object %03d: not annotated, skipped", obj_id)
            continue
        if cfg.usable_only and not is_usable(obj):
            continue
        written.append(export_ply(obj, Path(cfg.out) / f"{obj_id:03d}.ply"))
    return written


@dataclass
class StatusConfig:
    """``rgtools parts set-status``."""

    root: Path
    """Dataset root."""
    status: Status
    """New status (approved / rejected record a review; rejecting needs --comment)."""
    objects: list[int]
    """Object ids to change."""
    workspace: Path | None = None
    """Workspace folder (default ``<root parent>/<root name>.rgtools``)."""
    user: str | None = None
    """Reviewer / annotator name for the manifest and event log."""
    comment: str | None = None
    """Review comment (required to reject)."""

    def validate(self) -> None:
        if self.status not in STATUSES:
            raise ConfigError(f"--status: expected one of {', '.join(STATUSES)}, found {self.status!r}")
        if not self.objects:
            raise ConfigError("--objects: name the objects to change, e.g. 0,3,5-7")


def run_set_status(cfg: StatusConfig) -> list[int]:
    """Apply one status change to several objects (all checked before any is written)."""
    cfg.validate()
    ws = Workspace.for_root(cfg.root, cfg.workspace)
    objs = []
    for obj_id in cfg.objects:
        obj = load_object_parts(ws, obj_id)
        if obj is None:
            raise ConfigError(f"object {obj_id}: not annotated yet (no {ws.parts(obj_id) / MANIFEST})")
        set_status(obj, cfg.status, user=cfg.user, comment=cfg.comment)
        objs.append(obj)
    for obj in objs:
        save_object_parts(ws, obj, event={"op": "set_status", "user": cfg.user, "status": cfg.status,
                                          "comment": cfg.comment})
    return [o.obj_id for o in objs]

