"""``rgtools demo``: from nothing to a trained and evaluated model, with an HTML report.

The whole pipeline on the embedded synthetic dataset (or on any GraspNet-1Billion-layout root with
``--root``), one stage after another, each stage the same library call its own command makes::

    synth → parts import-gt ("auto") → assign → project → instructions merge + validate → stats
          → export → train (each model) → eval → report

Every stage is resumable, so a second ``rgtools demo`` reuses what is done. Output layout::

    <out>/dataset/            the synthetic root (GraspNet-1Billion layout)   [skipped with --root]
    <out>/dataset.rgtools/    workspace: parts, assign, frames, stats
    <out>/instructions/       merged.jsonl + its review report
    <out>/shards/             WebDataset shards, index, manifest
    <out>/runs/<model>/       checkpoints, loss curves
    <out>/eval/               metrics.json, table3.md, table2.md, overlays
    <out>/report/index.html   the report
"""

from __future__ import annotations

import logging
import os
import time
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import Literal

import numpy as np

from rgtools import catalog as catalog_mod
from rgtools import graspnet
from rgtools.constants import SCENARIOS
from rgtools.errors import ConfigError
from rgtools.workspace import Workspace

log = logging.getLogger(__name__)

#: Models the demo trains by default: the no-language ablation, the text baseline, the reasoning model
#: (what fits in about 20 minutes on 2 CPU cores).
DEFAULT_MODELS = ("grconvnet", "text-grconvnet", "reasoning-grconvnet")
#: ``--full``: the paper's Table III — its three models × (RGB, RGB-D) — and the no-language ablation.
FULL_RUNS: tuple[tuple[str, bool], ...] = (
    ("vlm-bbox-grconvnet", False), ("text-grconvnet", False), ("reasoning-grconvnet", False),
    ("vlm-bbox-grconvnet", True), ("text-grconvnet", True), ("reasoning-grconvnet", True),
    ("grconvnet", False),
)


def _demo_object_ids() -> tuple[int, ...]:
    from rgtools.synth.objects import DEMO_OBJECT_IDS

    return DEMO_OBJECT_IDS


@dataclass
class DemoConfig:
    """Settings of ``rgtools demo``; the defaults run on 2 CPU cores in about the time the README states."""

    out: Path = Path("data/demo")
    """Output folder (see the module docstring for its layout)."""
    root: Path | None = None
    """An existing GraspNet-1Billion-layout root to use instead of synthesising one (parts from the annotator)."""
    workspace: Path | None = None
    """Workspace of ``root`` (default ``<root parent>/<root name>.rgtools``)."""
    scenes: int | None = None
    """Synthetic scenes (None: ``rgtools synth``'s default)."""
    frames: int | None = None
    """Synthetic frames per camera and scene (None: ``rgtools synth``'s default)."""
    grasp_points: int | None = None
    """Synthetic grasp points per object (None: ``rgtools synth``'s default)."""
    seed: int = 0
    """Seed of the synthetic data and of training."""
    object_ids: tuple[int, ...] | None = field(default_factory=lambda: _demo_object_ids())
    """Library objects to synthesise (default: rgtools.synth.objects.DEMO_OBJECT_IDS, 24 of the 64 objects,
    which keeps the demo within its time; 0-63 = the whole library)."""
    instructions: list[Path] = field(default_factory=list)
    """Reviewed instruction files to merge (default: the files bundled for the root's dataset)."""
    models: tuple[str, ...] = DEFAULT_MODELS
    """Models to train and evaluate."""
    epochs: int = 4
    """Training epochs per model (the reasoning model freezes its backend from the third)."""
    image_size: int = 128
    """Input crop size in pixels (the paper: 224; 128 keeps the demo's training within minutes on a CPU)."""
    channels: int = 8
    """GR-ConvNet channel width (the paper: 32; 8 trains about 16× faster on a CPU)."""
    batch_size: int = 8
    """Training batch size (the paper: 8)."""
    fusion: Literal["concat", "attention", "gated"] = "concat"
    """How the language models fuse their target feature: ``concat`` (the paper's tiling), ``attention`` (also
    a per-cell relevance map) or ``gated`` (attention, and the quality map multiplied by the relevance map);
    measured on this budget in docs/models.md."""
    relevance_weight: float = 0.0
    """λr of the relevance-map loss (``--fusion attention`` or ``gated``; docs/models.md)."""
    key_coords: bool = False
    """The relevance key also reads each cell's position (``--fusion attention`` or ``gated``; docs/models.md)."""
    key_features: Literal["deep", "middle", "local"] = "deep"
    """What the relevance key reads: res5's features, res2's or conv3's local ones (``--fusion attention`` or
    ``gated``; docs/models.md)."""
    verify_names: int = 0
    """The reasoning model checks its K most likely names against the image (``--fusion attention`` or
    ``gated``; 0: off; docs/models.md)."""
    name_weight: float = 0.0
    """λn: the text model also learns to name its target from its fused feature (0: off; docs/models.md). With
    it, --text-warmup-steps warms up the text model's projection as well as the reasoner."""
    quality_weight: float = 20.0
    """Weight of grasp pixels in the map losses: learns in hundreds of steps instead of thousands."""
    lr: float = 1e-3
    """Peak learning rate (cosine-annealed)."""
    grad_clip: float = 1.0
    """Gradient-norm clip (2e-3 without a clip made the text baseline diverge to an empty quality map)."""
    instructions_per_target: int = 1
    """Instructions per target, frame and epoch (drawn anew each epoch): the step budget then covers
    every training frame instead of a fifth of them with every instruction."""
    text_warmup_steps: int = 0
    """Text-only warm-up steps of the offline reasoning backend (and, with --name-weight, of the text model's
    projection) before the joint training (400 raised the reasoner's text accuracy from 69 % to 72 % on the
    default export, with no clear change in R@k)."""
    max_steps_per_epoch: int = 300
    """Optimiser steps per epoch (0 = the whole training split: about 520 steps with one instruction per
    target on the default export)."""
    depth: bool = False
    """Feed depth to the grasp module as well as RGB."""
    full: bool = False
    """Train every row of the paper's Table III (three models × RGB / RGB-D, plus the no-language ablation)
    instead of --model; about 2.5 × the default's training time."""
    workers: int = 0
    """Processes for the parallel stages (0 = every CPU core)."""

    def validate(self) -> None:
        if self.root is not None and not Path(self.root).is_dir():
            raise ConfigError(f"--root {self.root}: expected a GraspNet-1Billion-layout folder, found none")
        if self.epochs < 1:
            raise ConfigError(f"--epochs must be ≥ 1, got {self.epochs}")
        if not self.models:
            raise ConfigError("--model: give at least one model")
        if self.workers < 0:
            raise ConfigError(f"--workers must be ≥ 0, got {self.workers}")
        from rgtools.models.config import ModelConfig  # the model options' own checks, before any stage runs

        ModelConfig(name="text-grconvnet", fusion=self.fusion, relevance_weight=self.relevance_weight,
                    key_coords=self.key_coords, key_features=self.key_features, name_weight=self.name_weight).validate()
        ModelConfig(name="reasoning-grconvnet", fusion=self.fusion, verify_names=self.verify_names).validate()

    @property
    def num_workers(self) -> int:
        return self.workers or os.cpu_count() or 1

    @property
    def runs(self) -> list[tuple[str, bool]]:
        """(model name, with depth) of every model to train, in Table III order for ``full``."""
        return list(FULL_RUNS) if self.full else [(m, self.depth) for m in self.models]


@dataclass
class DemoResult:
    """Where everything went, and how long each stage took (seconds)."""

    root: Path
    workspace: Path
    shards: Path
    report: Path
    stage_seconds: dict[str, float] = field(default_factory=dict)
    metrics: dict = field(default_factory=dict)


class _Timer:
    def __init__(self) -> None:
        self.seconds: dict[str, float] = {}

    @contextmanager
    def stage(self, name: str) -> Iterator[None]:
        log.info("── %s", name)
        start = time.perf_counter()
        yield
        self.seconds[name] = time.perf_counter() - start
        log.info("   %s done in %.1f s", name, self.seconds[name])


def run_demo(cfg: DemoConfig) -> DemoResult:
    """Run every stage of the pipeline and write the report; see the module docstring."""
    from rgtools import assign, parts, project, stats, train
    from rgtools import evaluate as evaluate_mod
    from rgtools.export import ExportConfig, export
    from rgtools.instructions import merge as merge_mod
    from rgtools.instructions import records as records_mod
    from rgtools.instructions import validate as validate_mod
    from rgtools.models.config import ModelConfig

    cfg.validate()
    out = Path(cfg.out)
    out.mkdir(parents=True, exist_ok=True)
    timer = _Timer()
    workers = cfg.num_workers

    # 1. the data root: synthesise one unless the user gave theirs
    if cfg.root is None:
        root = out / "dataset"
        with timer.stage("synth"):
            if not (root / "config.json").is_file():
                from rgtools.synth import SynthConfig, synthesize

                sizes = {k: v for k, v in (("scenes", cfg.scenes), ("frames", cfg.frames),
                                           ("grasp_points", cfg.grasp_points)) if v is not None}
                synthesize(SynthConfig(out=root, seed=cfg.seed, workers=workers, object_ids=cfg.object_ids, **sizes))
            else:
                log.info("   reusing %s", root)
    else:
        root = Path(cfg.root)
    ws = Workspace.for_root(root, cfg.workspace)
    catalog = catalog_mod.catalog_for_root(root)

    # 2. part labels: the synthetic ground truth as "auto" annotations (a real root brings approved ones)
    with timer.stage("parts"):
        gt_ids = [i for i in graspnet.list_models(root) if graspnet.read_part_ground_truth(root, i) is not None]
        if gt_ids:
            parts.run_import(parts.ImportConfig(root=root, workspace=ws.path, objects=gt_ids))
        usable = [i for i in parts.list_annotated(ws) if parts.is_usable(parts.load_object_parts(ws, i))]
        log.info("   %d objects with usable part labels", len(usable))

    with timer.stage("assign"):
        assign.run_assign(assign.AssignConfig(root=root, workspace=ws.path, workers=-1))
    with timer.stage("project"):
        project.run_project(project.ProjectConfig(root=root, workspace=ws.path, workers=workers))

    # 3. instructions: merge the reviewed files, validate the merge
    with timer.stage("instructions"):
        sources = [Path(p) for p in cfg.instructions] or records_mod.bundled_instruction_files(catalog.dataset)
        merged = out / "instructions" / "merged.jsonl"
        merge_mod.merge_files(merge_mod.MergeConfig(inputs=tuple(sources), out=merged))
        report = validate_mod.run_validation(validate_mod.ValidateConfig(files=(merged,)))
        if not report.ok:
            first = report.errors[0]
            raise ConfigError(f"{first.path}:{first.line}: {first.message} "
                              f"({len(report.errors)} validation errors in the merged instructions)")

    with timer.stage("stats"):
        dataset_stats = stats.run_stats(stats.StatsConfig(root=root, workspace=ws.path, instructions=merged))

    shards = out / "shards"
    with timer.stage("export"):
        export(ExportConfig(root=root, out=shards, workspace=ws.path, instructions=[merged],
                            executor="process" if workers > 1 else "serial", workers=workers))

    # 4. models
    runs = []
    for name, depth in cfg.runs:
        run_name = name + ("-depth" if depth and cfg.full else "")
        with timer.stage(f"train {run_name}"):
            model = ModelConfig(name=name, image_size=cfg.image_size, channels=cfg.channels,
                                use_depth=depth, quality_weight=cfg.quality_weight, fusion=cfg.fusion,
                                relevance_weight=cfg.relevance_weight,
                                key_coords=cfg.key_coords and name in ("text-grconvnet", "reasoning-grconvnet"),
                                key_features=cfg.key_features if name in ("text-grconvnet", "reasoning-grconvnet")
                                else "deep",
                                verify_names=cfg.verify_names if name == "reasoning-grconvnet" else 0,
                                name_weight=cfg.name_weight if name == "text-grconvnet" else 0.0)
            warm_up = name == "reasoning-grconvnet" or (name == "text-grconvnet" and cfg.name_weight > 0)
            result = train.train(train.TrainConfig(
                data=str(shards), model=model, out=str(out / "runs" / run_name), epochs=cfg.epochs,
                batch_size=cfg.batch_size, lr=cfg.lr, seed=cfg.seed, max_steps_per_epoch=cfg.max_steps_per_epoch,
                grad_clip=cfg.grad_clip, instructions_per_target=cfg.instructions_per_target,
                text_warmup_steps=cfg.text_warmup_steps if warm_up else 0,
                resume=(out / "runs" / run_name / "config.json").is_file()))
            runs.append(result)
    with timer.stage("eval"):
        evaluation = evaluate_mod.evaluate(evaluate_mod.EvalConfig(
            data=str(shards), ckpts=[str(r.run_dir) for r in runs], out=str(out / "eval"),
            image_size=cfg.image_size))

    with timer.stage("report"):
        report_path = write_demo_report(out / "report" / "index.html", root, ws, dataset_stats, merged,
                                        runs, evaluation, timer.seconds)
    return DemoResult(root=root, workspace=ws.path, shards=shards, report=report_path,
                      stage_seconds=dict(timer.seconds), metrics=evaluation.metrics)


# ------------------------------------------------------------------------------------------ report


def draw_frame(root: Path, ws: Workspace, scene_id: int, camera: str, ann_id: int, path: Path,
               max_rects: int = 60) -> Path | None:
    """A PNG of one frame with its part masks tinted and a sample of its part rect grasps drawn."""
    import cv2

    from rgtools import fileio
    from rgtools.grasps import rect_corners
    from rgtools.project import load_frame_labels

    frame_file = ws.frame(scene_id, camera, ann_id)
    if not frame_file.is_file():
        return None
    rgb = graspnet.read_rgb(graspnet.frame_path(root, scene_id, camera, "rgb", ann_id))
    label = graspnet.read_label(graspnet.frame_path(root, scene_id, camera, "label", ann_id)).astype(np.int64)
    labels = load_frame_labels(frame_file)
    # a distinct colour per (object, part): tint the pixels, outline the objects
    key = label * 16 + labels.part_mask.astype(np.int64)
    rng = np.random.default_rng(0)
    palette = rng.integers(40, 255, size=(int(key.max()) + 1, 3)).astype(np.uint8)
    tinted = np.where((labels.part_mask > 0)[..., None], (0.45 * rgb + 0.55 * palette[key]).astype(np.uint8), rgb)
    image = np.ascontiguousarray(tinted[..., ::-1])  # BGR for OpenCV drawing
    rects = labels.rects[labels.rect_parts > 0]
    if len(rects) > max_rects:
        rects = rects[np.random.default_rng(1).choice(len(rects), max_rects, replace=False)]
    for corners in rect_corners(rects):
        pts = np.round(corners).astype(np.int32)
        cv2.line(image, tuple(pts[0]), tuple(pts[1]), (0, 0, 255), 2)   # jaw
        cv2.line(image, tuple(pts[1]), tuple(pts[2]), (255, 160, 0), 1)
        cv2.line(image, tuple(pts[2]), tuple(pts[3]), (0, 0, 255), 2)   # jaw
        cv2.line(image, tuple(pts[3]), tuple(pts[0]), (255, 160, 0), 1)
    image = cv2.resize(image, (image.shape[1] // 2, image.shape[0] // 2), interpolation=cv2.INTER_AREA)
    ok, buf = cv2.imencode(".png", image)
    if not ok:
        return None
    fileio.write_bytes(path, buf.tobytes())
    return path


def table3_tables(metric_rows: list[dict]) -> list[tuple[str, list[dict]]]:
    """Our R@1 / R@3 rows in the paper's order, and the paper's Table III, as report tables."""
    from rgtools.evaluate import PAPER_TABLE3, table3_order

    def cells(values) -> dict:
        out = {}
        for i, s in enumerate(SCENARIOS):
            for j, k in enumerate(("R@1", "R@3")):
                v = values[2 * i + j]
                out[f"{s} {k}"] = "–" if v is None else f"{v:.1f}%"
        return out

    ours = []
    for r in table3_order(metric_rows):
        vals = [None if r["scenarios"][s][k] is None else 100 * r["scenarios"][s][k] for s in SCENARIOS
                for k in ("r1", "r3")]
        ours.append({"model": r["label"], **cells(vals)})
    paper = [{"model": name, **cells(values)} for name, values in PAPER_TABLE3.values()]
    return [("R@1 / R@3, this run", ours), ("R@1 / R@3, the paper's Table III (for reference)", paper)]


def write_demo_report(path: Path, root: Path, ws: Workspace, dataset_stats, merged: Path, runs: list,
                      evaluation, stage_seconds: dict[str, float]) -> Path:
    """The demo's HTML report: statistics, sample frames, instructions, R@k, text accuracy, overlays."""
    from rgtools.instructions.records import read_records
    from rgtools.report import Figure, Section, write_report
    from rgtools.stats import stats_tables, write_plots

    sections = []
    tables = stats_tables(dataset_stats)
    plots = write_plots(dataset_stats, ws.stats_dir)
    sections.append(Section(
        "Dataset statistics",
        text="The paper's dataset-comparison row and its object and part statistics table, computed over "
             "the projected frames.",
        tables=[(name, [dict(zip(header, row, strict=True)) for row in rows])
                for name, (header, rows) in ((k, tables[k]) for k in ("dataset", "objects", "parts"))],
        figures=[Figure(p, p.stem.replace("_", " ")) for p in plots]))

    frames_dir = path.parent / "frames"
    figures = []
    for scene_id in graspnet.list_scenes(root)[:3]:
        for camera in graspnet.CAMERAS:
            ann_ids = graspnet.list_frames(root, scene_id, camera) if (
                graspnet.scene_dir(root, scene_id) / camera).is_dir() else []
            if ann_ids:
                png = draw_frame(root, ws, scene_id, camera, ann_ids[0],
                                 frames_dir / f"scene_{scene_id:04d}_{camera}_{ann_ids[0]:04d}.png")
                if png:
                    figures.append(Figure(png, f"scene {scene_id}, {camera}, frame {ann_ids[0]}: part masks "
                                               "and part rect grasps (red = jaws)"))
                break
    sections.append(Section("Sample frames", figures=figures))

    records = read_records(merged)
    counts: dict[tuple[str, str, str], int] = {}
    for r in records:
        k = ("object" if r.part is None else "part", r.style, r.split)
        counts[k] = counts.get(k, 0) + 1
    rows = [{"target": t, "style": s, "train": counts.get((t, s, "train"), 0), "test": counts.get((t, s, "test"), 0)}
            for t in ("object", "part") for s in ("explicit", "implicit")]
    examples = [{"target": r.object_id if r.part is None else f"{r.object_id} / {r.part}", "kind": r.kind,
                 "style": r.style, "text": r.text} for r in records[:: max(1, len(records) // 12)][:12]]
    sections.append(Section("Instructions", text=f"{len(records)} approved records merged from the reviewed "
                            "files; test-split instructions are never seen in training.",
                            tables=[("records per scenario and split", rows), ("examples", examples)]))

    metric_rows = evaluation.metrics.get("rows", [])
    sections.append(Section("Grasp prediction accuracy (paper Table III layout)",
                            text="Rectangle metric: IoU &gt; 25 % and angle difference &lt; 30° with any "
                                 "ground-truth rectangle of the target; held-out instructions; "
                                 f"peak selection: {evaluation.metrics.get('protocol', 'topk')}. The paper's "
                                 "numbers (GraspNet-1Billion, LLaVA-7B, GPU training) are beside ours for "
                                 "reference, not for comparison with minutes of CPU training.",
                            tables=table3_tables(metric_rows)))
    t_rows = []
    for r in metric_rows:
        t = r.get("text_accuracy")
        if t:
            t_rows.append({"model": r["label"], **{k: "–" if v is None else f"{100 * v:.1f}%"
                                                   for k, v in t.items() if "/" in k}})
    if t_rows:
        from rgtools.evaluate import PAPER_TABLE2

        t_rows.append({"model": "the paper (LLaVA-7B + LoRA)", **{s: f"{v:.1f}%" for s, v in
                                                                   zip(SCENARIOS, PAPER_TABLE2, strict=True)}})
        sections.append(Section("Text generation accuracy (paper Table II)", tables=[("", t_rows)]))
    loss_figs = [Figure(r.loss_png, f"{Path(r.run_dir).name}: training loss") for r in runs if r.loss_png]
    sections.append(Section("Training", tables=[("", [
        {"model": Path(r.run_dir).name, "epochs": r.epochs, "steps": r.steps, "final loss": r.final_loss,
         "samples/s": r.samples_per_s} for r in runs])], figures=loss_figs))
    sections.append(Section("Prediction overlays", text="Top-3 predicted rectangles (coloured) against the "
                            "target's ground truth (grey).",
                            figures=[Figure(p, p.stem.replace("_", " ")) for p in evaluation.overlays[:12]]))
    sections.append(Section("Stage times", tables=[("seconds", [
        {"stage": k, "seconds": round(v, 1)} for k, v in stage_seconds.items()])]))
    return write_report(path, "rgtools demo report", sections, subtitle=f"dataset root: {root}")
