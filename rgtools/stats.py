"""Dataset statistics: the paper's "Object and Part Statistics" table and its dataset-comparison row.

Reads the per-frame files of ``rgtools project`` (``<ws>/frames/``) and, optionally, an instruction JSONL
file, and writes Markdown, CSV and PNG plots to ``<ws>/stats/``. :func:`compute_stats` returns plain
dataclasses (``to_json()``) for the demo's HTML report.

Definitions (per object; a *sample* is one frame of one camera):

* **6D grasps per sample**: mean over the samples where the object is kept of its 6D grasps (friction
  and collision filtered, before the storage cap).
* **Rect grasps per sample**: the same for its rect grasps (centre in the image).
* **Num. scenes**: scenes where the object is kept in at least one sample.
* **Visible with a target** (parts): the share of the samples where the part is visible (mask ≥
  ``--min-part-area`` pixels) in which it also has at least one rect grasp, i.e. can be a training or
  test target. A part that is never a target is named in a warning.

Dataset row: objects and parts kept in at least one sample, instructions (approved records of the
instruction file, else n/a), grasps (6D grasps summed over all samples), grasps per object (grasps divided by the
number of (object, sample) pairs) and samples.
"""

from __future__ import annotations

import csv
import io
import json
import logging
from collections import defaultdict
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from rgtools import fileio
from rgtools.catalog import catalog_for_root
from rgtools.errors import ConfigError, DataError
from rgtools.formats import FRAME_FORMAT_VERSION, load_versioned
from rgtools.progress import track
from rgtools.validate import require_dataset_root
from rgtools.workspace import Workspace

log = logging.getLogger(__name__)

#: Keys of a frame file that the statistics need (the rest is not decompressed).
_COUNT_KEYS = ("scene_id", "obj_ids", "obj_has_parts", "obj_num_grasps", "obj_num_rects", "part_obj_ids",
               "part_indices", "part_names", "part_areas", "part_num_grasps", "part_num_rects")


@dataclass
class ObjectStats:
    """One row of the object table."""

    obj_id: int
    name: str
    parts: list[str]
    samples: int
    scenes: int
    grasps_6d_per_sample: float
    rects_per_sample: float
    instructions: int | None = None


@dataclass
class PartStats:
    """One row of the part table."""

    obj_id: int
    object_name: str
    part_index: int
    part: str
    samples_visible: int
    mean_area: float
    grasps_6d_per_sample: float
    rects_per_sample: float
    instructions: int | None = None
    samples_with_target: int = 0
    """Samples where the part is visible and has ≥ 1 rect grasp."""

    @property
    def target_share(self) -> float:
        """Share of the visible samples with a rect target (0 when never visible)."""
        return self.samples_with_target / self.samples_visible if self.samples_visible else 0.0


@dataclass
class DatasetStats:
    """Everything :func:`compute_stats` found."""

    objects: list[ObjectStats]
    parts: list[PartStats]
    num_objects: int
    num_parts: int
    num_instructions: int | None
    num_grasps: int
    grasps_per_object: float
    num_samples: int
    objects_without_parts: list[int] = field(default_factory=list)

    def to_json(self) -> dict[str, Any]:
        doc = asdict(self)
        for row, p in zip(doc["parts"], self.parts, strict=True):
            row["target_share"] = p.target_share
        return doc

    def parts_never_target(self) -> list[PartStats]:
        """Parts with no sample where they are visible and have a rect grasp."""
        return [p for p in self.parts if p.samples_with_target == 0]

    def dataset_row(self) -> dict[str, Any]:
        """The dataset-comparison row (the paper's "Comparison with different datasets" table)."""
        return {"objects": self.num_objects, "parts": self.num_parts,
                "instructions": "n/a" if self.num_instructions is None else self.num_instructions,
                "grasps": self.num_grasps, "grasps_per_object": round(self.grasps_per_object, 1),
                "samples": self.num_samples}


def read_instruction_counts(path: str | Path) -> tuple[int, dict[tuple[int, str | None], int]]:
    """Count the approved instruction records per (object_id, part) in a JSONL file.

    Records with a ``status`` other than ``approved`` (drafts, rejected) are not counted; records
    without a ``status`` field are.

    Returns
    -------
    total : int
    counts : dict (object_id, part or None) → int
    """
    path = Path(path)
    if not path.is_file():
        raise DataError(path, "instruction file not found")
    counts: dict[tuple[int, str | None], int] = defaultdict(int)
    total = 0
    from rgtools.validate import iter_text_lines

    for lineno, line in iter_text_lines(path, "an instruction JSONL file"):  # strict UTF-8, file:line errors
        if not line.strip():
            continue
        try:
            rec = json.loads(line)
            key = (int(rec["object_id"]), rec.get("part") or None)
        except (ValueError, KeyError, TypeError) as exc:
            raise DataError(path, f"line {lineno}: expected a JSON record with object_id and part ({exc})") from exc
        if rec.get("status", "approved") != "approved":
            continue  # drafts and rejected records are not part of the dataset
        counts[key] += 1
        total += 1
    return total, dict(counts)


def _frame_counts(path: Path) -> dict[str, np.ndarray]:
    return load_versioned(path, FRAME_FORMAT_VERSION, _COUNT_KEYS, "frame labels", "project")


def frame_files(ws: Workspace) -> list[Path]:
    """Every frame file of a workspace, sorted."""
    return sorted(ws.frames_dir.glob("scene_*/*/*.npz"))


def compute_stats(root: str | Path, workspace: str | Path | None = None,
                  instructions: str | Path | None = None) -> DatasetStats:
    """Statistics of the projected frames of a root (see the module docstring for definitions)."""
    ws = Workspace.for_root(root, workspace)
    files = frame_files(ws)
    if not files:
        raise DataError(ws.frames_dir, "no frame files; run `rgtools project` first")
    catalog = catalog_for_root(root)
    obj_samples: dict[int, int] = defaultdict(int)
    obj_scenes: dict[int, set[int]] = defaultdict(set)
    obj_grasps: dict[int, int] = defaultdict(int)
    obj_rects: dict[int, int] = defaultdict(int)
    obj_parts: dict[int, list[str]] = {}
    no_parts: set[int] = set()
    part_visible: dict[tuple[int, int], int] = defaultdict(int)
    part_area: dict[tuple[int, int], int] = defaultdict(int)
    part_grasps: dict[tuple[int, int], int] = defaultdict(int)
    part_rects: dict[tuple[int, int], int] = defaultdict(int)
    part_targets: dict[tuple[int, int], int] = defaultdict(int)
    part_name: dict[tuple[int, int], str] = {}
    for path in track(files, desc="stats", unit="frame"):
        c = _frame_counts(path)
        scene_id = int(c["scene_id"])
        for obj_id, has_parts, g, r in zip(c["obj_ids"], c["obj_has_parts"], c["obj_num_grasps"],
                                           c["obj_num_rects"], strict=True):
            obj_id = int(obj_id)
            obj_samples[obj_id] += 1
            obj_scenes[obj_id].add(scene_id)
            obj_grasps[obj_id] += int(g)
            obj_rects[obj_id] += int(r)
            if not has_parts:
                no_parts.add(obj_id)
        for obj_id, k, name, area, g, r in zip(c["part_obj_ids"], c["part_indices"], c["part_names"],
                                               c["part_areas"], c["part_num_grasps"], c["part_num_rects"],
                                               strict=True):
            key = (int(obj_id), int(k))
            part_name[key] = str(name)
            part_visible[key] += int(area > 0)
            part_targets[key] += int(area > 0 and r > 0)
            part_area[key] += int(area)
            part_grasps[key] += int(g)
            part_rects[key] += int(r)
    for (obj_id, _k), name in sorted(part_name.items()):
        obj_parts.setdefault(obj_id, []).append(name)

    total_instr, instr = (None, {})
    if instructions is not None:
        total_instr, instr = read_instruction_counts(instructions)

    def obj_name(obj_id: int) -> str:
        return catalog[obj_id].name if obj_id in catalog else f"object {obj_id}"

    objects = []
    for obj_id in sorted(obj_samples):
        n = obj_samples[obj_id]
        objects.append(ObjectStats(
            obj_id=obj_id, name=obj_name(obj_id), parts=obj_parts.get(obj_id, []), samples=n,
            scenes=len(obj_scenes[obj_id]), grasps_6d_per_sample=obj_grasps[obj_id] / n,
            rects_per_sample=obj_rects[obj_id] / n,
            instructions=None if total_instr is None else sum(v for (o, _), v in instr.items() if o == obj_id)))
    parts = []
    for key in sorted(part_name):
        obj_id, k = key
        n = obj_samples[obj_id]
        visible = part_visible[key]
        parts.append(PartStats(
            obj_id=obj_id, object_name=obj_name(obj_id), part_index=k, part=part_name[key],
            samples_visible=visible, mean_area=part_area[key] / visible if visible else 0.0,
            grasps_6d_per_sample=part_grasps[key] / n, rects_per_sample=part_rects[key] / n,
            instructions=None if total_instr is None else instr.get((obj_id, part_name[key]), 0),
            samples_with_target=part_targets[key]))
    appearances = sum(obj_samples.values())
    num_grasps = sum(obj_grasps.values())
    return DatasetStats(
        objects=objects, parts=parts, num_objects=len(objects), num_parts=len(parts),
        num_instructions=total_instr, num_grasps=num_grasps,
        grasps_per_object=num_grasps / appearances if appearances else 0.0, num_samples=len(files),
        objects_without_parts=sorted(no_parts))


# ----------------------------------------------------------------------------- tables and plots


def _fmt(value: Any) -> str:
    if isinstance(value, float):
        return f"{value:,.0f}" if value >= 100 else f"{value:,.1f}"
    if isinstance(value, int):
        return f"{value:,}"
    return str(value)


def _markdown(header: list[str], rows: list[list[Any]]) -> str:
    lines = ["| " + " | ".join(header) + " |", "| " + " | ".join("---" for _ in header) + " |"]
    lines += ["| " + " | ".join(_fmt(v) for v in row) + " |" for row in rows]
    return "\n".join(lines) + "\n"


def _csv(header: list[str], rows: list[list[Any]]) -> str:
    buf = io.StringIO()
    writer = csv.writer(buf, lineterminator="\n")
    writer.writerow(header)
    writer.writerows(rows)
    return buf.getvalue()


def stats_tables(stats: DatasetStats) -> dict[str, tuple[list[str], list[list[Any]]]]:
    """name → (header, rows) of the three tables (objects, parts, dataset)."""
    obj_header = ["Object id", "Object name", "Part names", "6D grasps per sample", "Rect grasps per sample",
                  "Num. scenes"]
    obj_rows = [[o.obj_id, o.name, ", ".join(o.parts) or "-", o.grasps_6d_per_sample, o.rects_per_sample, o.scenes]
                for o in stats.objects]
    part_header = ["Object id", "Object name", "Part", "Samples visible", "Mean area (px)", "6D grasps per sample",
                   "Rect grasps per sample", "Visible with a target (%)"]
    part_rows = [[p.obj_id, p.object_name, p.part, p.samples_visible, p.mean_area, p.grasps_6d_per_sample,
                  p.rects_per_sample, round(100 * p.target_share, 1)] for p in stats.parts]
    if stats.num_instructions is not None:
        obj_header.append("Instructions")
        for row, o in zip(obj_rows, stats.objects, strict=True):
            row.append(o.instructions)
        part_header.append("Instructions")
        for row, p in zip(part_rows, stats.parts, strict=True):
            row.append(p.instructions)
    d = stats.dataset_row()
    ds_header = ["Num. objects", "Num. parts", "Instructions", "Num. grasps", "Grasps per object", "Num. samples"]
    ds_rows = [[d["objects"], d["parts"], d["instructions"], d["grasps"], d["grasps_per_object"], d["samples"]]]
    return {"objects": (obj_header, obj_rows), "parts": (part_header, part_rows), "dataset": (ds_header, ds_rows)}


def write_plots(stats: DatasetStats, out_dir: Path) -> list[Path]:
    """PNG plots (matplotlib, Agg): grasps per object, parts per object, part areas."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    written = []
    labels = [f"{o.obj_id} {o.name}" for o in stats.objects]
    x = np.arange(len(labels))

    def save(fig, name: str) -> None:
        path = out_dir / name
        with fileio.atomic_path(path) as tmp:
            fig.savefig(tmp, dpi=100, bbox_inches="tight", format="png")
        plt.close(fig)
        written.append(path)

    fig, ax = plt.subplots(figsize=(max(6, 0.35 * len(labels)), 4))
    ax.bar(x - 0.2, [o.grasps_6d_per_sample for o in stats.objects], 0.4, label="6D grasps")
    ax.bar(x + 0.2, [o.rects_per_sample for o in stats.objects], 0.4, label="rect grasps")
    ax.set_xticks(x, labels, rotation=75, fontsize=7)
    ax.set_ylabel("per sample")
    ax.set_title("Grasps per sample and object")
    ax.legend()
    save(fig, "grasps_per_object.png")

    fig, ax = plt.subplots(figsize=(max(6, 0.35 * len(labels)), 3))
    ax.bar(x, [len(o.parts) for o in stats.objects], color="tab:green")
    ax.set_xticks(x, labels, rotation=75, fontsize=7)
    ax.set_ylabel("parts")
    ax.set_title("Labelled parts per object")
    save(fig, "parts_per_object.png")

    fig, ax = plt.subplots(figsize=(6, 3.5))
    areas = [p.mean_area for p in stats.parts if p.samples_visible]
    ax.hist(areas, bins=min(30, max(5, len(areas))), color="tab:purple")
    ax.set_xlabel("mean visible part area (px)")
    ax.set_ylabel("parts")
    ax.set_title("Visible part areas")
    save(fig, "part_areas.png")
    return written


@dataclass
class StatsConfig:
    """Settings of ``rgtools stats``."""

    root: Path
    """Dataset root (GraspNet-1Billion layout)."""
    workspace: Path | None = None
    """Workspace folder; default ``<root parent>/<root name>.rgtools``."""
    instructions: Path | None = None
    """Instruction JSONL file (records with id, object_id, part, ...); without it the count is n/a."""
    plots: bool = True
    """Write PNG plots."""

    def validate(self) -> None:
        require_dataset_root(self.root)
        if self.instructions is not None and not Path(self.instructions).is_file():
            raise ConfigError(f"--instructions {self.instructions}: expected a JSONL file, found none")


def run_stats(cfg: StatsConfig) -> DatasetStats:
    """Compute the statistics and write ``<ws>/stats/{objects,parts,dataset}.{md,csv}``, ``stats.json``, plots."""
    cfg.validate()
    ws = Workspace.for_root(cfg.root, cfg.workspace)
    stats = compute_stats(cfg.root, cfg.workspace, cfg.instructions)
    out = ws.stats_dir
    titles = {"objects": "Object and part statistics", "parts": "Part statistics",
              "dataset": "Dataset summary"}
    for name, (header, rows) in stats_tables(stats).items():
        fileio.write_text(out / f"{name}.md", f"## {titles[name]}\n\n" + _markdown(header, rows))
        fileio.write_text(out / f"{name}.csv", _csv(header, rows))
    fileio.write_json(out / "stats.json", stats.to_json())
    if cfg.plots:
        write_plots(stats, out)
    if stats.objects_without_parts:
        log.warning("objects without part labels (object level only): %s",
                    ", ".join(map(str, stats.objects_without_parts)))
    never = stats.parts_never_target()
    if never:
        log.warning("parts that are never a target (no sample where they are visible with a rect grasp): %s",
                    ", ".join(f"{p.obj_id} {p.object_name} / {p.part}" + ("" if p.samples_visible else " (never visible)")
                              for p in never))
    return stats
