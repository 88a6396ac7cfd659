"""The export driver: plan the shards, run the jobs, write the side index and the manifest.

Python users call :func:`export` with an :class:`ExportConfig`, exactly as ``rgtools export`` does.
The output folder::

    <out>/
        train-000000.tar ...      WebDataset shards, one sample per frame (rgtools.export.sample)
        test-000000.tar ...
        manifest.json             counts, settings, split, sha256 of every shard (canonical JSON)
        index/samples.jsonl       one row per frame: key, shard, split, scene, camera, ann_id, counts
        index/targets.jsonl       one row per (frame, target): obj_id, part, level, instruction ids
        index/instructions.jsonl  the instructions the shards refer to (id, target, kind, style, text, split)
        config.json               the ExportConfig of the run, with the rgtools version
        _parts/<shard>.json       completion record of each shard (used to resume)

The manifest depends only on the inputs and the settings, not on the executor or the worker count.
``--format cornell`` plans the same work units and hands them to :func:`rgtools.export.cornell.export_cornell`
(which does not import this module).
"""

from __future__ import annotations

import logging
from collections import Counter
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any, Literal, Protocol

import cv2
import numpy as np

from rgtools import __version__, fileio, progress
from rgtools.constants import SCENARIOS
from rgtools.errors import ConfigError, RgtoolsError
from rgtools.export.cornell import CornellSettings, export_cornell, parse_size, verify_cornell
from rgtools.export.encode import encode_json
from rgtools.export.sample import FORMAT_VERSION, LabelledFrame, SampleSettings
from rgtools.export.source import DatasetSource
from rgtools.export.units import (
    PAPER_NUM_SCENES,
    SPLITS,
    FrameId,
    SceneSplit,
    ShardPlan,
    paper_split,
    plan_shards,
)
from rgtools.export.writer import ShardJob, no_space_error, run_shard_job
from rgtools.ids import parse_scene_ids
from rgtools.jobs import EXECUTORS, run_jobs

log = logging.getLogger(__name__)

MANIFEST = "manifest.json"
#: Modules the process executor's fork server imports once for the export's workers.
EXPORT_PRELOAD = ("rgtools.export.writer", "rgtools.export.source", "rgtools.export.cornell", "rgtools.project")
INDEX_DIR = "index"
FORMATS = ("webdataset", "cornell")


class FrameSource(Protocol):
    """What the export needs from a dataset (implemented by :class:`DatasetSource`)."""

    def scenes(self) -> list[int]: ...

    def frames(self, scene_ids: list[int], cameras: list[str] | None = None) -> list[FrameId]: ...

    def load(self, frame: FrameId) -> LabelledFrame: ...

    def catalog(self) -> dict[int, tuple[str, list[str]]]: ...

    def dataset_name(self) -> str: ...


@dataclass
class ExportConfig:
    """Settings of ``rgtools export``."""

    #: dataset root (GraspNet-1Billion layout)
    root: Path
    #: output folder for the shards, index and manifest
    out: Path
    #: workspace with the per-frame part labels (default: ``<root>.rgtools`` beside the root)
    workspace: Path | None = None
    #: reviewed instruction JSONL files (default: the files bundled for the root's dataset)
    instructions: list[Path] = field(default_factory=list)
    #: which splits to write
    splits: tuple[str, ...] = SPLITS
    #: scenes to use, e.g. ``"0-99"`` (default: the first 100 scenes present, as in the paper)
    scenes: str | None = None
    #: test scenes (default: the last 10 % of the used scenes, at least one)
    test_scenes: str | None = None
    #: cameras to export (default: every camera present)
    cameras: tuple[str, ...] | None = None
    #: ``serial``, ``process`` or ``ray``
    executor: Literal["serial", "process", "ray"] = "process"
    #: worker processes / local Ray CPUs (default: the CPU count)
    workers: int | None = None
    #: Ray cluster address (``auto``, ``ray://host:10001``); None starts a private local instance
    address: str | None = None
    #: RGB member encoding, ``jpg`` or ``png``
    rgb_format: Literal["jpg", "png"] = "jpg"
    #: JPEG quality of the RGB member
    jpeg_quality: int = 95
    #: at most this many 6D grasps per frame (best first)
    max_grasps: int = 2000
    #: frames per shard (the unit of work)
    frames_per_shard: int = 256
    #: ``webdataset`` shards, or ``cornell`` grasp-rectangle files
    format: Literal["webdataset", "cornell"] = "webdataset"
    #: Cornell export: one image per ``object`` target or per ``part`` target
    cornell_level: Literal["object", "part"] = "object"
    #: Cornell export: window W,H cut around each target (GR-ConvNet's loader assumes 640,480)
    cornell_size: tuple[int, int] = (640, 480)
    #: Cornell export: also write the depth before inpainting (pcd*_d_raw.tiff, 0 = hole)
    cornell_raw_depth: bool = False
    #: rewrite complete shards instead of skipping them
    overwrite: bool = False

    def validate(self) -> None:
        self.root, self.out = Path(self.root), Path(self.out)
        if not self.root.is_dir():
            raise ConfigError(f"--root {self.root}: not a folder")
        if self.out.exists() and not self.out.is_dir():
            raise ConfigError(f"--out {self.out}: exists and is not a folder")
        if self.out.resolve() == self.root.resolve():
            raise ConfigError(f"--out {self.out}: must not be the dataset root")
        guard_export_out(self)
        bad = [s for s in self.splits if s not in SPLITS]
        if bad or not self.splits:
            raise ConfigError(f"--split: expected train and/or test, found {', '.join(bad) or 'nothing'}")
        if self.executor not in EXECUTORS:
            raise ConfigError(f"--executor: expected one of {', '.join(EXECUTORS)}, found {self.executor!r}")
        if self.address is not None and self.executor != "ray":
            raise ConfigError(f"--address {self.address}: only used with --executor ray, found --executor {self.executor}")
        if self.workers is not None and self.workers < 1:
            raise ConfigError(f"--workers: expected a positive integer, found {self.workers}")
        if self.rgb_format not in ("jpg", "png"):
            raise ConfigError(f"--rgb-format: expected jpg or png, found {self.rgb_format!r}")
        if not 1 <= self.jpeg_quality <= 100:
            raise ConfigError(f"--jpeg-quality: expected 1..100, found {self.jpeg_quality}")
        if self.max_grasps < 0:
            raise ConfigError(f"--max-grasps: expected 0 or more, found {self.max_grasps}")
        if self.frames_per_shard < 1:
            raise ConfigError(f"--frames-per-shard: expected a positive integer, found {self.frames_per_shard}")
        if self.format not in FORMATS:
            raise ConfigError(f"--format: expected one of {', '.join(FORMATS)}, found {self.format!r}")
        if self.cornell_level not in ("object", "part"):
            raise ConfigError(f"--cornell-level: expected object or part, found {self.cornell_level!r}")
        self.cornell_size = parse_size(self.cornell_size)
        for path in self.instructions:
            if not Path(path).is_file():
                raise ConfigError(f"--instructions {path}: file not found")

    def to_json(self) -> dict[str, Any]:
        doc = asdict(self)
        for key in ("root", "out", "workspace"):
            doc[key] = None if doc[key] is None else str(doc[key])
        doc["instructions"] = [str(p) for p in self.instructions]
        doc["splits"] = list(self.splits)
        doc["cameras"] = None if self.cameras is None else list(self.cameras)
        doc["cornell_size"] = list(self.cornell_size)
        doc["rgtools_version"] = __version__
        return doc


#: What an export writes into ``--out`` (a folder holding only other things is not a previous export).
EXPORT_OWNS = ("manifest.json", "config.json", "_parts", "index", "index.jsonl", "train", "test")
#: Settings that define which dataset an export holds: a rerun with other values is another export.
_IDENTITY = ("root", "format", "cornell_level")


def guard_export_out(config: ExportConfig) -> None:
    """Refuse an ``--out`` that is an input, lies inside one, or holds something other than this export.

    A previous export of the same root and format is resumed; a different one (another root or format),
    another stage's folder (a training run, a dataset root) or unrelated files need ``--overwrite``.
    """
    from rgtools.validate import guard_output_dir, read_json
    from rgtools.workspace import Workspace

    inputs = [config.root, Workspace.for_root(config.root, config.workspace).path, *config.instructions]
    guard_output_dir(config.out, option="--out", stage="export", inputs=inputs,
                     owns=EXPORT_OWNS, overwrite=config.overwrite)
    previous = config.out / "config.json"
    if config.overwrite or not previous.is_file():
        return
    try:
        doc = read_json(previous, "an export config")
    except RgtoolsError as exc:
        raise ConfigError(f"--out {config.out}: its config.json is unreadable ({exc}); not a previous "
                          "export (--overwrite to write there anyway)") from None
    if not isinstance(doc, dict) or not {"root", "format"} <= doc.keys():
        raise ConfigError(f"--out {config.out}: holds another stage's output (config.json is not an export "
                          "config); choose an empty folder (--overwrite to write there anyway)")
    mine = config.to_json()
    diff = [k for k in _IDENTITY if k in doc and k in mine and doc[k] != mine[k]
            and not (k == "root" and Path(doc[k]).resolve() == Path(mine[k]).resolve())]
    if diff:
        k = diff[0]
        raise ConfigError(f"--out {config.out}: holds another export ({k} {doc[k]!r}, this run {mine[k]!r}); "
                          "choose another folder (--overwrite to replace it)")


def scene_split(config: ExportConfig, available: list[int]) -> tuple[SceneSplit, str]:
    """The scene split of a run and its rule (``paper`` or ``custom``)."""
    if config.scenes is not None:
        wanted = parse_scene_ids(config.scenes, "--scenes")
        missing = sorted(set(wanted) - set(available))
        if missing:
            raise ConfigError(f"--scenes: scenes {missing[:10]} are not under {config.root}/scenes")
        base = wanted
    else:
        base = sorted(available)[:PAPER_NUM_SCENES]
    if config.test_scenes is None:
        return paper_split(base), "paper"
    test = parse_scene_ids(config.test_scenes, "--test-scenes")
    missing = sorted(set(test) - set(available))
    if missing:
        raise ConfigError(f"--test-scenes: scenes {missing[:10]} are not under {config.root}/scenes")
    train = tuple(s for s in base if s not in set(test))
    return SceneSplit(train=train, test=tuple(test)), "custom"


def instruction_table(config: ExportConfig, dataset: str, catalog: dict[int, tuple[str, list[str]]]) -> list[dict]:
    """The approved instructions of ``dataset`` whose targets are in the catalog, as plain dicts sorted by id."""
    from rgtools.instructions.merge import load_approved

    records = load_approved([Path(p) for p in config.instructions] or None, dataset)
    rows = []
    unknown: dict[str, list[str]] = {}  # one warning per kind of problem, not one per instruction
    for r in records:
        if r.object_id not in catalog:
            unknown.setdefault("objects not in the catalog ({})", []).append(f"{r.id}: {r.object_id}")
            continue
        name, parts = catalog[r.object_id]
        if r.part is not None and r.part not in parts:
            unknown.setdefault("parts the catalog does not list ({})", []).append(f"{r.id}: {r.object_id}/{r.part}")
            continue
        rows.append({"id": r.id, "object_id": r.object_id, "part": r.part, "kind": r.kind, "style": r.style,
                     "text": r.text, "split": r.split,
                     "target_name": name if r.part is None else f"{name} {r.part}"})
    for what, ids in unknown.items():
        log.warning("%d instruction(s) refer to %s; ignored", len(ids), what.format(", ".join(ids[:3])
                                                                                     + (", …" if len(ids) > 3 else "")))
    return sorted(rows, key=lambda row: row["id"])


def instructions_by_target(table: list[dict], split: str) -> dict[str, list[str]]:
    """``{"<obj_id>/<part or ''>": sorted ids}`` of the instructions of one split."""
    out: dict[str, list[str]] = {}
    for row in table:
        if row["split"] == split:
            out.setdefault(f"{row['object_id']}/{row['part'] or ''}", []).append(row["id"])
    return {k: sorted(v) for k, v in sorted(out.items())}


def _jsonl(rows: list[dict]) -> str:
    return "".join(encode_json(row).decode("utf-8") + "\n" for row in rows)


def _counts(records: list[dict], table: list[dict], split: str) -> dict[str, Any]:
    style = {row["id"]: row["style"] for row in table}
    rows = [r for r in records if r["split"] == split]
    targets = [t for r in rows for t in r["targets"]]
    scenarios: Counter[str] = Counter()
    for t in targets:
        for i in t["instruction_ids"]:
            scenarios[f"{t['level']}/{style[i]}"] += 1
    return {
        "shards": len(rows),
        "frames": sum(r["num_frames"] for r in rows),
        "bytes": sum(r["bytes"] for r in rows),
        "targets": len(targets),
        "targets_with_instructions": sum(1 for t in targets if t["instruction_ids"]),
        "instructions": sum(1 for row in table if row["split"] == split),
        "samples": sum(scenarios.values()),
        "samples_by_scenario": {s: scenarios.get(s, 0) for s in SCENARIOS},
    }


def plan_export(config: ExportConfig, source: FrameSource | None = None
                ) -> tuple[FrameSource, SceneSplit, str, list[ShardPlan]]:
    """Resolve the source, the split and the shard plans of a run (no writing)."""
    if source is None:
        source = DatasetSource.for_root(config.root, config.workspace)
    split, rule = scene_split(config, source.scenes())
    cameras = list(config.cameras) if config.cameras else None
    plans: list[ShardPlan] = []
    for name in config.splits:
        scene_ids = list(getattr(split, name))
        frames = source.frames(scene_ids, cameras)
        if not frames:
            log.warning("split %s has no frames (scenes %s)", name, scene_ids)
        plans.extend(plan_shards(frames, name, config.frames_per_shard))
    return source, split, rule, plans


def export(config: ExportConfig, source: FrameSource | None = None) -> dict[str, Any]:
    """Export a dataset root to WebDataset shards (or Cornell files); return the manifest.

    Reruns resume: complete shards whose inputs did not change are verified by sha256 and kept.
    ``source`` replaces the default :class:`DatasetSource` of ``config.root`` (another dataset reader
    with the same methods); it must pickle for the process and Ray executors. A full disk stops the run
    with one line (:func:`rgtools.export.writer.no_space_error`); rerunning resumes.
    """
    config.validate()
    try:
        # One export per folder at a time; a second one refuses instead of tripping over the first's temp files.
        with fileio.exclusive_output(config.out, "export"):
            return _export(config, source)
    except OSError as exc:
        full = no_space_error(exc.filename or config.out, exc)
        if full is None:
            raise
        raise full from None


def _export(config: ExportConfig, source: FrameSource | None) -> dict[str, Any]:
    source, split, rule, plans = plan_export(config, source)
    catalog = source.catalog()
    dataset = source.dataset_name()
    config.out.mkdir(parents=True, exist_ok=True)
    # The manifest exists only while every file it lists is complete: drop it until this run ends.
    (config.out / MANIFEST).unlink(missing_ok=True)
    fileio.write_json(config.out / "config.json", config.to_json())

    def run(fn, jobs):  # results in completion order (the callers sort them)
        for _, result in run_jobs(fn, jobs, config.executor, config.workers, config.address, preload=EXPORT_PRELOAD):
            yield result

    if config.format == "cornell":
        settings = CornellSettings(config.cornell_level, tuple(config.cornell_size), config.cornell_raw_depth)
        return export_cornell(config.out, source, plans, settings, catalog, run, dataset=dataset,
                              split={"rule": rule, **split.to_json()}, splits=config.splits,
                              overwrite=config.overwrite)
    table = instruction_table(config, dataset, catalog)
    for name in config.splits:
        if not any(row["split"] == name for row in table):
            log.warning("no approved %s instructions for dataset %s: the reader yields no %s samples",
                        name, dataset, name)
    by_split = {name: instructions_by_target(table, name) for name in config.splits}
    settings = SampleSettings(config.rgb_format, config.jpeg_quality, config.max_grasps, dataset)
    jobs = [ShardJob(plan, config.out, source, settings, catalog, by_split[plan.split],
                     config.overwrite).with_fingerprint() for plan in plans]

    records: list[dict] = []
    skipped = 0
    with progress.bar(len(jobs), "shards", unit="shard") as pbar:
        for record in run(run_shard_job, jobs):
            skipped += bool(record.pop("skipped", False))
            records.append(record)
            pbar.update()
    records.sort(key=lambda r: (SPLITS.index(r["split"]), r["index"]))
    fileio.clean_orphan_temps(config.out, recursive=False)  # left by workers of a lost node still writing
    log.info("%d shards written, %d already complete", len(records) - skipped, skipped)
    names = {r["name"] for r in records}
    stale = sorted(p.name for name in config.splits for p in config.out.glob(f"{name}-*.tar") if p.name not in names)
    if stale:
        log.warning("%s: %d shard(s) from an earlier export are not in this manifest (e.g. %s); the reader "
                    "ignores them, delete them to save space", config.out, len(stale), stale[0])

    fileio.write_text(config.out / INDEX_DIR / "samples.jsonl", _jsonl([s for r in records for s in r["samples"]]))
    fileio.write_text(config.out / INDEX_DIR / "targets.jsonl", _jsonl([t for r in records for t in r["targets"]]))
    used = {i for r in records for t in r["targets"] for i in t["instruction_ids"]}
    fileio.write_text(config.out / INDEX_DIR / "instructions.jsonl",
                      _jsonl([row for row in table if row["split"] in config.splits]))
    manifest = {
        "format": "rgtools-webdataset",
        "format_version": FORMAT_VERSION,
        "rgtools_version": __version__,
        "dataset": dataset,
        "settings": {"rgb_format": config.rgb_format, "jpeg_quality": config.jpeg_quality,
                     "max_grasps": config.max_grasps, "frames_per_shard": config.frames_per_shard,
                     "cameras": None if config.cameras is None else list(config.cameras),
                     "splits": list(config.splits)},
        "split": {"rule": rule, **split.to_json()},
        "counts": {name: _counts(records, table, name) for name in config.splits},
        "instructions_referenced": len(used),
        "shards": [{k: r[k] for k in ("name", "split", "num_frames", "bytes", "sha256", "first_key", "last_key")}
                   for r in records],
        "index": {"samples": f"{INDEX_DIR}/samples.jsonl", "targets": f"{INDEX_DIR}/targets.jsonl",
                  "instructions": f"{INDEX_DIR}/instructions.jsonl"},
        "encoders": {"opencv": cv2.__version__, "numpy": np.__version__},
    }
    fileio.write_json(config.out / MANIFEST, manifest)
    return manifest


def read_manifest(out: str | Path) -> dict[str, Any]:
    """Read ``<out>/manifest.json``."""
    import json

    from rgtools.errors import DataError

    path = Path(out) / MANIFEST
    if not path.is_file():
        raise DataError(path, "no manifest (run `rgtools export` first)")
    try:
        return json.loads(path.read_text(encoding="utf-8"))
    except ValueError as exc:
        raise DataError(path, f"malformed manifest ({exc})") from exc


def verify_shards(out: str | Path) -> list[str]:
    """Names of the shards whose size or sha256 differs from the manifest (empty: all intact).

    For a Cornell export: the paths of its files that are missing or differ from their group records.
    """
    from rgtools.fileio import sha256_file

    out = Path(out)
    manifest = read_manifest(out)
    if manifest.get("format") == "cornell":
        return verify_cornell(out, manifest)
    bad = []
    for shard in manifest["shards"]:
        path = out / shard["name"]
        if not path.is_file() or path.stat().st_size != shard["bytes"] or sha256_file(path) != shard["sha256"]:
            bad.append(shard["name"])
    return bad
