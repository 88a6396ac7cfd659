"""Cornell-style grasp files, so existing GR-ConvNet / GG-CNN trainers can train on object or part grasps.

``rgtools export --format cornell`` writes one Cornell "image" per (frame, target) of the chosen level
(``--cornell-level object``: every object with rectangles; ``part``: every (object, part) with
rectangles)::

    <out>/<split>/scene_%04d/pcd<name>_r.png       RGB (8-bit PNG), the full camera image
    <out>/<split>/scene_%04d/pcd<name>_d.tiff      depth, float32 metres (0 = invalid)
    <out>/<split>/scene_%04d/pcd<name>_cpos.txt    the target's rectangles: 4 lines "x y" each
    <out>/<split>/scene_%04d/pcd<name>_mask.png    the target's mask (255 on the object or part)
    <out>/index.jsonl                             name, split, frame key, obj_id, part, target, rects
    <out>/manifest.json                           counts, settings, split

with ``<name> = <frame key>_<obj_id:03d>`` (plus ``_<part slug>`` at part level); the names still match
Cornell's ``pcd*r.png`` / ``pcd*d.tiff`` / ``pcd*cpos.txt`` patterns. GR-ConvNet's
``CornellDataset`` globs ``<dir>/*/pcd*cpos.txt`` and derives the other two names from it, so pass
``<out>/train`` as its dataset path.

Corner order (as GR-ConvNet's ``GraspRectangle`` reads it): with ``a = open − centre`` (half the
jaw opening) and ``n`` the unit normal of ``a`` times half the rectangle height, the corners are
``c − a − n, c + a − n, c + a + n, c − a + n``; the first edge (p0 → p1) spans the jaw opening, which
GR-ConvNet uses as the grasp width, and the second (p1 → p2) the jaw height.
"""

from __future__ import annotations

import logging
import re
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

import cv2
import numpy as np

from rgtools import fileio, progress
from rgtools.export.encode import encode_json, encode_png
from rgtools.export.sample import frame_targets
from rgtools.export.units import SPLITS, ShardPlan
from rgtools.jobs import run_jobs

if TYPE_CHECKING:
    from rgtools.export.pipeline import ExportConfig, FrameSource

log = logging.getLogger(__name__)


def rect_corners(rects: np.ndarray) -> np.ndarray:
    """Cornell corner points of rectangle grasps.

    Parameters
    ----------
    rects : (M, 7) float
        Rectangle grasps (centre x, centre y, open x, open y, height, score, obj_id), pixels.

    Returns
    -------
    corners : (M, 4, 2) float64
        x, y of ``c − a − n, c + a − n, c + a + n, c − a + n`` (see the module docstring).
    """
    rects = np.asarray(rects, dtype=np.float64).reshape(-1, 7)
    c = rects[:, 0:2]
    a = rects[:, 2:4] - c
    length = np.linalg.norm(a, axis=1, keepdims=True)
    unit = np.divide(a, length, out=np.zeros_like(a), where=length > 0)
    n = np.stack([-unit[:, 1], unit[:, 0]], axis=1) * (rects[:, 4:5] / 2.0)
    return np.stack([c - a - n, c + a - n, c + a + n, c - a + n], axis=1)


def cpos_text(rects: np.ndarray) -> str:
    """The ``pcd*cpos.txt`` text of rectangles: 4 lines ``"x y"`` per rectangle (2 decimals)."""
    corners = rect_corners(rects).reshape(-1, 2)
    return "".join(f"{x:.2f} {y:.2f}\n" for x, y in corners)


def _slug(text: str) -> str:
    return re.sub(r"[^a-z0-9]+", "-", text.lower()).strip("-") or "part"


@dataclass(frozen=True)
class CornellJob:
    plan: ShardPlan
    out_dir: Path
    source: Any
    level: str
    catalog: dict[int, tuple[str, list[str]]]


def run_cornell_job(job: CornellJob) -> list[dict[str, Any]]:
    """Write the Cornell files of one group of frames; return their index rows."""
    rows = []
    for frame_id in job.plan.frames:
        frame = job.source.load(frame_id)
        folder = Path(job.out_dir) / job.plan.split / f"scene_{frame_id.scene_id:04d}"
        rects_all = np.asarray(frame.rects, dtype=np.float32).reshape(-1, 7)
        rect_obj = np.rint(rects_all[:, 6]).astype(np.int64)
        rect_parts = np.asarray(frame.rect_parts).reshape(-1)
        rgb_png = None
        depth_tiff = None
        for target in frame_targets(frame, job.catalog, {}):
            if target["level"] != job.level:
                continue
            obj_id, part_index = target["obj_id"], target["part_index"]
            name = f"{frame_id.key}_{obj_id:03d}" + (f"_{_slug(target['part'])}" if part_index else "")
            select = rect_obj == obj_id
            mask = np.asarray(frame.inst) == obj_id + 1
            if part_index:
                select &= rect_parts == part_index
                mask &= np.asarray(frame.part) == part_index
            if rgb_png is None:
                rgb_png = encode_png(np.asarray(frame.rgb), rgb=True)
                depth_m = np.asarray(frame.depth, dtype=np.float32) / np.float32(1000.0)
                ok, buf = cv2.imencode(".tiff", depth_m)
                if not ok:
                    raise ValueError(f"{frame_id.key}: TIFF encoding failed")
                depth_tiff = buf.tobytes()
            fileio.write_bytes(folder / f"pcd{name}_r.png", rgb_png)
            fileio.write_bytes(folder / f"pcd{name}_d.tiff", depth_tiff)  # type: ignore[arg-type]
            fileio.write_bytes(folder / f"pcd{name}_mask.png", encode_png(mask.astype(np.uint8) * 255))
            fileio.write_text(folder / f"pcd{name}_cpos.txt", cpos_text(rects_all[select]))
            rows.append({"name": name, "split": job.plan.split, "key": frame_id.key, "obj_id": obj_id,
                         "part": target["part"] or None, "target_name": target["target_name"],
                         "num_rects": int(select.sum()),
                         "path": f"{job.plan.split}/scene_{frame_id.scene_id:04d}/pcd{name}_cpos.txt"})
    return rows


def export_cornell(config: ExportConfig, source: FrameSource | None = None) -> dict[str, Any]:
    """Write Cornell-style files for ``config`` (an :class:`~rgtools.export.pipeline.ExportConfig`)."""
    from rgtools.export.pipeline import plan_export

    source, split, rule, plans = plan_export(config, source)
    catalog = source.catalog()
    jobs = [CornellJob(plan, config.out, source, config.cornell_level, catalog) for plan in plans]
    rows: list[dict[str, Any]] = []
    with progress.bar(len(jobs), "frame groups", unit="group") as pbar:
        for _, part in run_jobs(run_cornell_job, jobs, config.executor, config.workers, config.address):
            rows.extend(part)
            pbar.update()
    rows.sort(key=lambda r: (SPLITS.index(r["split"]), r["name"]))
    fileio.write_text(Path(config.out) / "index.jsonl",
                      "".join(encode_json(r).decode("utf-8") + "\n" for r in rows))
    counts = {}
    for name in config.splits:
        mine = [r for r in rows if r["split"] == name]
        counts[name] = {"frames": sum(len(p.frames) for p in plans if p.split == name), "images": len(mine),
                        "rects": sum(r["num_rects"] for r in mine)}
    manifest = {"format": "cornell", "level": config.cornell_level, "dataset": source.dataset_name(),
                "split": {"rule": rule, **split.to_json()}, "counts": counts}
    fileio.write_json(Path(config.out) / "manifest.json", manifest)
    return manifest
