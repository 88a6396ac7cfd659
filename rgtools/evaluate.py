"""Evaluation: the rectangle metric, R@1 / R@3 in the paper's four scenarios, text accuracy, overlays.

Usage::

    rgtools eval --ckpt runs/grconvnet --ckpt runs/reasoning --data export/ --out runs/eval
    rgtools eval --predictions other_model.jsonl --data export/ --out runs/eval_other

    from rgtools.evaluate import EvalConfig, evaluate
    result = evaluate(EvalConfig(data="export/", ckpts=["runs/reasoning"]))
    result.metrics["rows"][0]["scenarios"]["part/implicit"]["r1"]

**Rectangle metric.** A predicted rectangle is correct when, for at least one ground-truth rectangle of
the instruction's target, (1) the π-periodic angle difference is below 30° and (2) the IoU exceeds
0.25. The IoU is the exact area of intersection over union of the two rotated rectangles as polygons
(:func:`rgtools.grasps.rect_iou`: corners from center, open point and height, convex polygon
clipping), not GR-ConvNet's rasterised approximation (which differs by 0.0001 on average). Predicted
rectangles come from :func:`rgtools.maps.maps_to_rects` (their jaw height is ``height_ratio`` × the
opening). **R@k** is the fraction of samples with at least one correct rectangle among the top k.

**Predictions file** (``--predictions``): JSON Lines, one object per sample::

    {"key": "s0003_kinect_0042", "instruction_id": "i000123", "rects": [[cx, cy, ox, oy, h, score, obj_id], ...],
     "image_size": 224, "text": "mug handle"}

``rects`` are best first, in crop pixels of an ``image_size``-pixel crop (the crop ``rgtools.data``
makes; they are rescaled when the evaluation's crop size differs, pixel centre to pixel centre:
``x' = (x + 0.5)·f − 0.5``, heights ``·f``, with ``f`` the ratio of the sizes), with the 7 rect columns of
``docs/conventions.md``; ``image_size`` (default: the evaluation's) and ``text`` (the generated target
name, for text accuracy) are optional. A sample with no line counts as a miss. A malformed line (not
JSON, a missing key, a row without exactly 7 finite numbers) is rejected with the file, line and field.
``rgtools eval --ckpt`` writes this file for every model it evaluates (``predictions/<label>.jsonl``).

**Detection protocols** (``--protocol``), on the same network output: ``topk`` (default) keeps the k
best local maxima of the smoothed quality map whatever their quality; ``grconvnet`` is GR-ConvNet's
``detect_grasps`` (``peak_local_max(min_distance=20, threshold_abs=0.2)``), so a sample may get fewer
than k rectangles. Both separate peaks by 20 px at 224 px, scaled with the crop size.

Outputs in ``--out``: ``metrics.json``, ``table3.md`` (R@1 / R@3 per scenario, one row per model in the
layout of the paper's Table III: the three models without depth, then with depth, then other rows;
the paper's numbers in a second table), ``table2.md`` (text-generation accuracy, Table II, with the
paper's) for reasoning models, ``overlays/<label>/*.png`` (top-3 predictions in red/orange, ground
truth in green). ``metrics.json`` rows also hold ``per_target``: R@1 / R@3 and text accuracy per target
name and scenario (where a model fails).
"""

from __future__ import annotations

import json
import logging
import re
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Literal

import numpy as np

from rgtools import progress
from rgtools._optional import require
from rgtools.catalog import catalog_names  # noqa: F401  (re-exported: rgtools.evaluate.catalog_names)
from rgtools.constants import SCENARIOS
from rgtools.errors import ConfigError, DataError
from rgtools.fileio import atomic_path, write_json, write_text
from rgtools.grasps import angle_difference, rect_angles, rect_corners, rect_iou
from rgtools.maps import maps_to_rects

log = logging.getLogger(__name__)

KS = (1, 3)

#: Peak selection of each ``--protocol``: (minimum quality of a peak or None, min distance at 224 px).
PROTOCOLS: dict[str, tuple[float | None, int]] = {"topk": (None, 20), "grconvnet": (0.2, 20)}

#: The paper's Table III (R@1, R@3 in % per scenario, in SCENARIOS order), keyed by (model, depth).
PAPER_TABLE3: dict[tuple[str, bool], tuple[str, tuple[float, ...]]] = {
    ("vlm-bbox-grconvnet", False): ("LLaVA → GR-ConvNet", (26.80, 44.66, 18.34, 31.29, 15.38, 37.93, 0.92, 8.53)),
    ("text-grconvnet", False): ("CLIP + GR-ConvNet", (50.40, 66.38, 44.35, 61.09, 43.78, 59.61, 28.88, 47.37)),
    ("reasoning-grconvnet", False): ("Reasoning Grasping",
                                     (64.49, 86.92, 63.55, 77.57, 59.81, 81.31, 61.68, 83.18)),
    ("vlm-bbox-grconvnet", True): ("LLaVA → GR-ConvNet (with depth)",
                                   (31.88, 45.95, 20.39, 34.84, 20.11, 36.63, 1.36, 11.95)),
    ("text-grconvnet", True): ("CLIP + GR-ConvNet (with depth)",
                               (54.11, 69.57, 45.89, 62.50, 45.53, 62.27, 33.06, 52.25)),
    ("reasoning-grconvnet", True): ("Reasoning Grasping (with depth)",
                                    (60.75, 76.63, 57.94, 77.46, 69.16, 77.55, 64.48, 80.37)),
}
#: The paper's Table II (text-generation accuracy in %, SCENARIOS order; LLaVA-7B + LoRA).
PAPER_TABLE2: tuple[float, ...] = (99.01, 92.52, 95.33, 88.79)
#: Row order of Table III: the paper's three models; others (the no-language ablation) after them.
TABLE3_ORDER = ("vlm-bbox-grconvnet", "text-grconvnet", "reasoning-grconvnet")


@dataclass
class EvalConfig:
    """Options of ``rgtools eval``; saved in ``metrics.json["settings"]``."""

    data: str = ""
    """Exported shards (the folder written by ``rgtools export``)."""
    ckpts: list[str] = field(default_factory=list)
    """Run folders (or their ``model.safetensors``) written by ``rgtools train``."""
    predictions: list[str] = field(default_factory=list)
    """JSONL files of another model's top-k rectangles (format in the module docstring)."""
    out: str = "runs/eval"
    """Output folder."""
    split: str = "test"
    """Split to evaluate (held-out instructions)."""
    scenarios: list[str] | None = None
    """Only these scenarios; None: all four."""
    iou_threshold: float = 0.25
    """A match needs IoU strictly above this."""
    angle_threshold_deg: float = 30.0
    """A match needs an angle difference strictly below this (degrees, π-periodic)."""
    image_size: int = 224
    """Crop size for ``--predictions`` (checkpoints use their own)."""
    batch_size: int = 16
    """Samples per forward pass."""
    max_samples: int = 0
    """Stop after this many samples per model (0: the whole split)."""
    num_overlays: int = 8
    """Overlay PNGs per model (spread over the scenarios)."""
    protocol: Literal["topk", "grconvnet"] = "topk"
    """Peak selection: ``topk`` (the k best peaks whatever their quality; R@k then measures the ranking
    alone) or ``grconvnet`` (GR-ConvNet's ``detect_grasps``: peaks above quality 0.2)."""
    min_distance: int = 0
    """Peak separation in pixels (0: 20 px scaled to the crop size, as GR-ConvNet at 224)."""
    peak_threshold: float | None = None
    """Minimum smoothed quality of a peak (None: the protocol's: none for ``topk``, 0.2 for ``grconvnet``)."""
    height_ratio: float = 0.5
    """Jaw height of predicted rectangles as a fraction of their opening."""
    constrain_names: bool = False
    """Offline reasoning backend: pick the most likely answer among the catalog's target names instead
    of free greedy decoding."""
    gt_names: bool = False
    """Reasoning models: fuse the ground-truth answer's name-token states (teacher forcing) instead of the
    generated answer's, an upper bound that tells naming errors from localisation errors (as
    ``--box-source gt`` for the box baseline); the row has no text accuracy."""
    device: str = "auto"
    """``auto`` (CUDA when present), ``cpu`` or ``cuda``."""
    num_workers: int = 0
    """DataLoader workers."""

    def validate(self) -> EvalConfig:
        if not self.data:
            raise ConfigError("--data: a shard folder is required")
        if not self.ckpts and not self.predictions:
            raise ConfigError("give at least one --ckpt RUN or --predictions FILE")
        for p in self.predictions:
            if not Path(p).is_file():
                raise ConfigError(f"--predictions {p}: file not found")
        if not 0 <= self.iou_threshold < 1:
            raise ConfigError(f"--iou-threshold must be in [0, 1), got {self.iou_threshold}")
        if not 0 < self.angle_threshold_deg <= 90:
            raise ConfigError(f"--angle-threshold must be in (0, 90], got {self.angle_threshold_deg}")
        if self.protocol not in PROTOCOLS:
            raise ConfigError(f"--protocol: expected one of {', '.join(PROTOCOLS)}, got {self.protocol!r}")
        bad = [s for s in (self.scenarios or []) if s not in SCENARIOS]
        if bad:
            raise ConfigError(f"--scenario: unknown {bad}; expected some of {list(SCENARIOS)}")
        return self

    def peak_settings(self, image_size: int) -> tuple[float | None, int]:
        """(peak threshold, min distance in px) at ``image_size`` for this protocol and the overrides."""
        threshold, distance = PROTOCOLS[self.protocol]
        if self.peak_threshold is not None:
            threshold = self.peak_threshold
        return threshold, self.min_distance or max(2, round(distance * image_size / 224))


@dataclass
class EvalResult:
    """What :func:`evaluate` returns."""

    metrics: dict
    """The content of ``metrics.json``."""
    out_dir: Path
    metrics_json: Path
    table_md: Path
    text_md: Path | None
    overlays: list[Path]


# ---------------------------------------------------------------------------------------------------
# the metric


def match_matrix(pred: np.ndarray, gt: np.ndarray, *, iou_threshold: float = 0.25,
                 angle_threshold_deg: float = 30.0) -> np.ndarray:
    """Which predicted rectangles match which ground-truth rectangles (the rectangle metric).

    Parameters
    ----------
    pred : (K, 7) float
        Predicted rectangles.
    gt : (M, 7) float
        Ground-truth rectangles of the target, same pixel frame.

    Returns
    -------
    match : (K, M) bool
        Angle difference < ``angle_threshold_deg`` (π-periodic) and IoU > ``iou_threshold``.
    """
    pred = np.asarray(pred, dtype=np.float64).reshape(-1, 7)
    gt = np.asarray(gt, dtype=np.float64).reshape(-1, 7)
    if len(pred) == 0 or len(gt) == 0:
        return np.zeros((len(pred), len(gt)), dtype=bool)
    angle_ok = angle_difference(rect_angles(pred)[:, None], rect_angles(gt)[None]) < np.deg2rad(angle_threshold_deg)
    match = np.zeros(angle_ok.shape, dtype=bool)
    rows, cols = np.nonzero(angle_ok)
    if len(rows):
        match[rows, cols] = rect_iou(pred[rows], gt[cols]) > iou_threshold
    return match


def recall_at_k(pred: np.ndarray, gt: np.ndarray, ks: tuple[int, ...] = KS, **kw) -> dict[int, bool]:
    """{k: whether any of the first k predicted rectangles matches a ground-truth rectangle}."""
    hit = match_matrix(pred, gt, **kw).any(axis=1)
    return {k: bool(hit[:k].any()) for k in ks}


class Tally:
    """Per-scenario counts of R@k hits and text-generation hits."""

    def __init__(self) -> None:
        self.n = dict.fromkeys(SCENARIOS, 0)
        self.hits = {k: dict.fromkeys(SCENARIOS, 0) for k in KS}
        self.text_n = dict.fromkeys(SCENARIOS, 0)
        self.text_hits = dict.fromkeys(SCENARIOS, 0)
        #: (target name, scenario) -> [samples, R@1 hits, R@3 hits, text samples, text hits]
        self.targets: dict[tuple[str, str], list[int]] = {}

    def add(self, scenario: str, hits: dict[int, bool], text_ok: bool | None = None, target: str | None = None
            ) -> None:
        self.n[scenario] += 1
        for k in KS:
            self.hits[k][scenario] += int(hits[k])
        if text_ok is not None:
            self.text_n[scenario] += 1
            self.text_hits[scenario] += int(text_ok)
        if target is not None:
            t = self.targets.setdefault((target, scenario), [0, 0, 0, 0, 0])
            t[0] += 1
            t[1] += int(hits[1])
            t[2] += int(hits[3])
            if text_ok is not None:
                t[3] += 1
                t[4] += int(text_ok)

    def per_target(self) -> list[dict]:
        """One row per (target name, scenario): n, r1, r3 and text accuracy (None without text)."""
        return [{"target": name, "scenario": scen, "n": t[0], "r1": t[1] / t[0], "r3": t[2] / t[0],
                 "text": t[4] / t[3] if t[3] else None} for (name, scen), t in sorted(self.targets.items())]

    def summary(self) -> tuple[dict, dict | None]:
        scen = {}
        for s in SCENARIOS:
            n = self.n[s]
            scen[s] = {"n": n, **{f"r{k}": (self.hits[k][s] / n if n else None) for k in KS}}
        total = sum(self.n.values())
        scen["all"] = {"n": total, **{f"r{k}": (sum(self.hits[k].values()) / total if total else None) for k in KS}}
        text = None
        if any(self.text_n.values()):
            text = {s: (self.text_hits[s] / self.text_n[s] if self.text_n[s] else None) for s in SCENARIOS}
            tn = sum(self.text_n.values())
            text["all"] = sum(self.text_hits.values()) / tn
        return scen, text


def canonical_name(text: str) -> str:
    """Lower case, single spaces, no spaces around hyphens/apostrophes (for text accuracy)."""
    text = " ".join(str(text).lower().split())
    return re.sub(r"\s*([-'/])\s*", r"\1", text)


# ---------------------------------------------------------------------------------------------------
# overlays


def draw_overlay(rgb: np.ndarray, pred: np.ndarray, gt: np.ndarray | None, path: Path, *,
                 title: str = "", scale: int = 0) -> Path:
    """PNG of an image with ground-truth (green) and top-k predicted rectangles (red = best, then orange).

    Parameters
    ----------
    rgb : (H, W, 3) uint8 or float in [0, 1]
    pred, gt : (K, 7), (M, 7) float
        Rectangles in the image's pixels.
    scale : int
        Upscale factor (0: so that the short side is at least 448 px).
    """
    import cv2

    img = np.asarray(rgb)
    if img.dtype != np.uint8:
        img = (np.clip(img, 0, 1) * 255).astype(np.uint8)
    scale = scale or max(1, int(np.ceil(448 / min(img.shape[:2]))))
    img = cv2.resize(img, (img.shape[1] * scale, img.shape[0] * scale), interpolation=cv2.INTER_NEAREST)
    canvas = cv2.cvtColor(img, cv2.COLOR_RGB2BGR)

    def poly(rects, color, thick):
        if rects is None or len(rects) == 0:
            return
        corners = np.round(rect_corners(np.asarray(rects, np.float64)) * scale + (scale - 1) / 2).astype(np.int32)
        for c in corners:
            cv2.polylines(canvas, [c], True, color, thick, cv2.LINE_AA)
            cv2.line(canvas, tuple(c[1]), tuple(c[2]), color, thick + 1, cv2.LINE_AA)  # jaw edges thicker
            cv2.line(canvas, tuple(c[3]), tuple(c[0]), color, thick + 1, cv2.LINE_AA)

    poly(gt[:30] if gt is not None else None, (60, 200, 60), 1)
    colors = [(40, 40, 230), (0, 140, 255), (0, 200, 255)]
    for i in reversed(range(min(len(pred), 3))):
        poly(pred[i:i + 1], colors[i], 2)
    if title:
        for i, line in enumerate(_wrap(title, max(20, canvas.shape[1] // 9))[:4]):
            y = 18 + 18 * i
            cv2.putText(canvas, line, (6, y), cv2.FONT_HERSHEY_SIMPLEX, 0.5, (0, 0, 0), 3, cv2.LINE_AA)
            cv2.putText(canvas, line, (6, y), cv2.FONT_HERSHEY_SIMPLEX, 0.5, (255, 255, 255), 1, cv2.LINE_AA)
    ok, buf = cv2.imencode(".png", canvas)
    if not ok:
        raise RuntimeError(f"could not encode {path}")
    path.parent.mkdir(parents=True, exist_ok=True)
    with atomic_path(path) as tmp:
        tmp.write_bytes(buf.tobytes())
    return path


def _wrap(text: str, width: int) -> list[str]:
    lines, line = [], ""
    for word in text.split():
        if line and len(line) + 1 + len(word) > width:
            lines.append(line)
            line = word
        else:
            line = f"{line} {word}".strip()
    return lines + ([line] if line else [])


def slug(text: str) -> str:
    return re.sub(r"[^a-z0-9]+", "-", text.lower()).strip("-") or "model"


# ---------------------------------------------------------------------------------------------------
# tables


def _pct(v: float | None) -> str:
    return "–" if v is None else f"{100 * v:.2f}%"


_TABLE3_HEAD = ("| | Explicit Instruction<br>Object Grasping | | Implicit Instruction<br>Object Grasping | | "
                "Explicit Instruction<br>Part Grasping | | Implicit Instruction<br>Part Grasping | |\n"
                "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n"
                "| **Models** | R@1 | R@3 | R@1 | R@3 | R@1 | R@3 | R@1 | R@3 |\n")


def table3_order(rows: list[dict]) -> list[dict]:
    """The paper's row order: its three models without depth, then with depth, then any other rows."""
    def key(r: dict) -> tuple[int, int]:
        model = r.get("model", "")
        rank = TABLE3_ORDER.index(model) if model in TABLE3_ORDER else len(TABLE3_ORDER)
        return (rank == len(TABLE3_ORDER), bool(r.get("depth")), rank)
    return sorted(rows, key=key)


def table3_markdown(rows: list[dict], *, paper: bool = True) -> str:
    """R@1 / R@3 per scenario in the layout of the paper's Table III, and (``paper``) the paper's numbers."""
    order = table3_order(rows)
    lines = []
    for r in order:
        cells = []
        for s in SCENARIOS:
            cells += [_pct(r["scenarios"][s]["r1"]), _pct(r["scenarios"][s]["r3"])]
        lines.append(f"| {r['label']} | " + " | ".join(cells) + " |")
    counts = ", ".join(f"{s}: {order[0]['scenarios'][s]['n']}" for s in SCENARIOS) if order else ""
    md = ("Grasp prediction accuracy (rectangle metric: IoU > 25 % and angle difference < 30°).\n\n" + _TABLE3_HEAD
          + "\n".join(lines) + f"\n\nTest samples per scenario: {counts}.\n")
    if paper:
        ref = [f"| {name} | " + " | ".join(f"{v:.2f}%" for v in values) + " |"
               for name, values in PAPER_TABLE3.values()]
        md += ("\nFor reference, the paper's Table III (GraspNet-1Billion scenes 0–99, LLaVA-7B + LoRA, "
               "GPU training; not comparable with a CPU demo):\n\n" + _TABLE3_HEAD + "\n".join(ref) + "\n")
    return md


def table2_markdown(rows: list[dict], *, paper: bool = True) -> str:
    """Text-generation accuracy per scenario, the layout of the paper's Table II (one block per model)."""
    parts = ["Text generation accuracy ([SPT]-wrapped target name equals the ground truth).\n"]
    head = "| | Explicit Instruction | Implicit Instruction |\n| --- | ---: | ---: |\n"
    for r in rows:
        t = r.get("text_accuracy")
        if not t:
            continue
        parts.append(f"**{r['label']}**\n\n{head}"
                     f"| Object Grasping | {_pct(t['object/explicit'])} | {_pct(t['object/implicit'])} |\n"
                     f"| Part Grasping | {_pct(t['part/explicit'])} | {_pct(t['part/implicit'])} |\n")
    if paper:
        oe, oi, pe, pi = PAPER_TABLE2
        parts.append(f"**The paper's Table II (LLaVA-7B + LoRA), for reference**\n\n{head}"
                     f"| Object Grasping | {oe:.2f}% | {oi:.2f}% |\n| Part Grasping | {pe:.2f}% | {pi:.2f}% |\n")
    return "\n".join(parts)


# ---------------------------------------------------------------------------------------------------
# evaluation


def rescale_rects(rects: np.ndarray, src_size: float, dst_size: float) -> np.ndarray:
    """Rectangles (K, 7) in crop pixels of a ``src_size`` crop → the same crop resized to ``dst_size``.

    Pixel centres are at integer coordinates (``docs/conventions.md``) and the resize maps pixel centre
    to pixel centre (as ``rgtools.data.crop_transform``), so points map as ``x' = (x + 0.5)·f − 0.5`` with
    ``f = dst_size / src_size``; the jaw height (column 4) scales by ``f``; score and object id are kept.
    """
    out = np.array(rects, dtype=np.float64).reshape(-1, 7)
    f = float(dst_size) / float(src_size)
    if f != 1.0:
        out[:, :4] = (out[:, :4] + 0.5) * f - 0.5
        out[:, 4] *= f
    return out.astype(np.float32)


def _to_numpy_image(rgb) -> np.ndarray:
    return rgb.detach().cpu().numpy().transpose(1, 2, 0)


def _overlay_quota(num: int) -> dict[str, int]:
    base, extra = divmod(num, len(SCENARIOS))
    return {s: base + (i < extra) for i, s in enumerate(SCENARIOS)}


def _iter_batches(cfg: EvalConfig, image_size: int, batch_size: int):
    from rgtools.train import collate_fn, open_dataset

    torch = require("torch")
    ds = open_dataset(cfg.data, split=cfg.split, image_size=image_size, scenarios=cfg.scenarios)
    loader = torch.utils.data.DataLoader(ds, batch_size=batch_size, collate_fn=collate_fn(),
                                         num_workers=cfg.num_workers)
    total = ds.count() if hasattr(ds, "count") else None
    return loader, total


def _head(batch: dict, n: int | None) -> dict:
    """The first ``n`` samples of a collated batch (all of it when ``n`` is None or not smaller): --max-samples
    counts samples, not batches."""
    if n is None or n >= len(batch["key"]):
        return batch
    return {k: v[:n] if hasattr(v, "__getitem__") and not isinstance(v, (str, dict)) else v
            for k, v in batch.items()}


def evaluate_checkpoint(ckpt: str, cfg: EvalConfig, out: Path, *, batches_for=None) -> dict:
    """R@k (and text accuracy) of one trained model; writes its predictions JSONL and overlays."""
    from rgtools.train import load_model, pick_device, to_device

    device = pick_device(cfg.device)
    model, doc = load_model(ckpt, device)
    mcfg = model.cfg
    size = mcfg.image_size
    threshold, min_distance = cfg.peak_settings(size)
    label = mcfg.label
    if cfg.constrain_names and hasattr(getattr(model, "reasoner", None), "_best_candidates"):
        model.candidates = catalog_names(cfg.data)
        label += " (names constrained)"
    if cfg.gt_names and hasattr(model, "reasoner"):
        model.gt_names = True
        label += " (GT names, upper bound)"
    if batches_for is None:
        batches, total = _iter_batches(cfg, size, cfg.batch_size)
    else:
        batches, total = batches_for(size), None
    tally = Tally()
    quota = _overlay_quota(cfg.num_overlays)
    overlays: list[Path] = []
    lines: list[str] = []
    seconds = 0.0
    done = 0
    with progress.bar(total or 0, f"eval {label}", unit="sample") as pbar:
        for batch in batches:
            batch = _head(batch, cfg.max_samples - done if cfg.max_samples else None)
            t0 = time.perf_counter()
            inf = model.infer(to_device(batch, device))
            maps = inf.maps.numpy()
            results = []
            for i in range(len(maps)):
                pred = maps_to_rects(*maps[i], k=max(KS), min_distance=min_distance, threshold=threshold,
                                     height_ratio=cfg.height_ratio)
                gt = np.asarray(batch["rects"][i], dtype=np.float32)
                hits = recall_at_k(pred, gt, iou_threshold=cfg.iou_threshold,
                                   angle_threshold_deg=cfg.angle_threshold_deg)
                text_ok = None
                if inf.texts is not None:
                    text_ok = bool(inf.text_ok[i]) and canonical_name(inf.texts[i]) == canonical_name(
                        batch["target_name"][i])
                tally.add(batch["scenario"][i], hits, text_ok, batch["target_name"][i])
                results.append((pred, gt, hits, text_ok))
            seconds += time.perf_counter() - t0
            for i, (pred, gt, hits, _) in enumerate(results):
                rec = {"key": batch["key"][i], "instruction_id": batch["instruction_id"][i],
                       "image_size": size, "rects": np.round(pred, 3).tolist()}
                if inf.texts is not None:
                    rec["text"] = inf.texts[i]
                if inf.boxes is not None:
                    rec["bbox"] = np.round(inf.boxes[i].numpy(), 2).tolist()
                lines.append(json.dumps(rec))
                scen = batch["scenario"][i]
                if quota.get(scen, 0) > 0:
                    quota[scen] -= 1
                    title = f"{scen}: {batch['instruction'][i]}"
                    if inf.texts is not None:
                        title += f" -> [SPT] {inf.texts[i]} [SPT]"
                    title += f"  (R@1 {'yes' if hits[1] else 'no'}, R@3 {'yes' if hits[3] else 'no'})"
                    name = f"{len(overlays):02d}_{slug(scen)}_{slug(str(batch['key'][i]))}.png"
                    overlays.append(draw_overlay(_to_numpy_image(batch["rgb"][i]), pred, gt,
                                                 out / "overlays" / slug(label) / name, title=title))
            done += len(maps)
            pbar.update(len(maps))
            if cfg.max_samples and done >= cfg.max_samples:
                break
    if done == 0:
        raise DataError(cfg.data, f"split {cfg.split!r} has no samples to evaluate")
    pred_path = out / "predictions" / f"{slug(label)}.jsonl"
    pred_path.parent.mkdir(parents=True, exist_ok=True)
    write_text(pred_path, "\n".join(lines) + "\n")
    scen, text = tally.summary()
    return {"label": label, "source": str(ckpt), "model": mcfg.name, "depth": mcfg.use_depth,
            "image_size": size, "scenarios": scen, "text_accuracy": text, "samples": done,
            "seconds": seconds, "seconds_per_1000": 1000 * seconds / done, "predictions": str(pred_path),
            "overlays": [str(p) for p in overlays], "protocol": cfg.protocol, "min_distance": min_distance,
            "peak_threshold": threshold, "per_target": tally.per_target()}


def _bad(path, n: int, field_name: str, problem: str) -> DataError:
    return DataError(path, f"line {n}, field {field_name}: {problem}")


def parse_prediction_line(line: str, path, n: int) -> dict:
    """One predictions JSONL line → {**record, "rects": (K, 7) float32}; anything malformed raises
    :class:`DataError` naming the file, the line and the field."""
    try:
        rec = json.loads(line)
    except ValueError as exc:
        raise DataError(path, f"line {n}: not JSON ({exc})") from exc
    if not isinstance(rec, dict):
        raise DataError(path, f"line {n}: expected a JSON object, got {type(rec).__name__}")
    for name in ("key", "instruction_id", "rects"):
        if name not in rec:
            raise _bad(path, n, name, "missing (expected {\"key\", \"instruction_id\", \"rects\": (K, 7)})")
    for name in ("key", "instruction_id"):
        if not isinstance(rec[name], str | int) or isinstance(rec[name], bool):
            raise _bad(path, n, name, f"expected a string, got {rec[name]!r}")
    rows = rec["rects"]
    if not isinstance(rows, list):
        raise _bad(path, n, "rects", f"expected a list of 7-number rows, got {type(rows).__name__}")
    for i, row in enumerate(rows):
        if not isinstance(row, list) or len(row) != 7:
            width = len(row) if isinstance(row, list) else type(row).__name__
            raise _bad(path, n, f"rects[{i}]", f"expected 7 numbers (cx, cy, ox, oy, h, score, obj_id), got {width}")
        for j, v in enumerate(row):
            # bool is an int subclass, and json.loads accepts NaN / Infinity: reject all three explicitly
            if isinstance(v, bool) or not isinstance(v, int | float):
                raise _bad(path, n, f"rects[{i}][{j}]", f"expected a number, got {v!r}")
            if not np.isfinite(v):
                raise _bad(path, n, f"rects[{i}][{j}]", f"expected a finite number, got {v!r}")
    size = rec.get("image_size")
    if size is not None and (isinstance(size, bool) or not isinstance(size, int | float) or not size > 0
                             or not np.isfinite(size)):
        raise _bad(path, n, "image_size", f"expected a positive number of pixels, got {size!r}")
    if "text" in rec and not isinstance(rec["text"], str):
        raise _bad(path, n, "text", f"expected a string, got {rec['text']!r}")
    rects = np.asarray(rows, dtype=np.float32).reshape(-1, 7)
    return {**rec, "rects": rects}


def read_predictions(path: str | Path) -> dict[tuple[str, str], dict]:
    """Read a predictions JSONL file into {(key, instruction_id): record}; a malformed line raises
    :class:`DataError` (``file: line N, field F: problem``), as does a duplicate (key, instruction)."""
    from rgtools.validate import iter_text_lines

    records = {}
    first_line: dict[tuple[str, str], int] = {}
    for n, line in iter_text_lines(path, "a predictions JSONL file"):
        if not line.strip():
            continue
        rec = parse_prediction_line(line, path, n)
        key = (str(rec["key"]), str(rec["instruction_id"]))
        if key in first_line:  # a later line silently replacing an earlier one would change the score
            raise DataError(f"{path}:{n}", f"duplicate prediction for key {key[0]!r}, instruction {key[1]!r} "
                                           f"(also on line {first_line[key]})")
        first_line[key] = n
        records[key] = rec
    return records


def evaluate_predictions(path: str, cfg: EvalConfig, out: Path, *, batches_for=None) -> dict:
    """R@k (and text accuracy when lines carry ``text``) of a predictions JSONL file."""
    records = read_predictions(path)
    size = cfg.image_size
    if batches_for is None:
        batches, total = _iter_batches(cfg, size, cfg.batch_size)
    else:
        batches, total = batches_for(size), None
    tally = Tally()
    missing = done = 0
    has_text = any("text" in r for r in records.values())
    quota = _overlay_quota(cfg.num_overlays)
    overlays: list[Path] = []
    label = Path(path).stem
    t_start = time.perf_counter()
    with progress.bar(total or 0, f"eval {label}", unit="sample") as pbar:
        for batch in batches:
            batch = _head(batch, cfg.max_samples - done if cfg.max_samples else None)
            for i in range(len(batch["key"])):
                rec = records.get((str(batch["key"][i]), str(batch["instruction_id"][i])))
                gt = np.asarray(batch["rects"][i], dtype=np.float32)
                if rec is None:
                    missing += 1
                    pred = np.zeros((0, 7), np.float32)
                else:
                    pred = rescale_rects(rec["rects"], float(rec.get("image_size") or size), size)
                hits = recall_at_k(pred, gt, iou_threshold=cfg.iou_threshold,
                                   angle_threshold_deg=cfg.angle_threshold_deg)
                text_ok = None
                if has_text:
                    text_ok = rec is not None and canonical_name(rec.get("text", "")) == canonical_name(
                        batch["target_name"][i])
                scen = batch["scenario"][i]
                tally.add(scen, hits, text_ok, batch["target_name"][i])
                if quota.get(scen, 0) > 0:
                    quota[scen] -= 1
                    name = f"{len(overlays):02d}_{slug(scen)}_{slug(str(batch['key'][i]))}.png"
                    overlays.append(draw_overlay(_to_numpy_image(batch["rgb"][i]), pred, gt,
                                                 out / "overlays" / slug(label) / name,
                                                 title=f"{scen}: {batch['instruction'][i]}"))
                done += 1
            pbar.update(len(batch["key"]))
            if cfg.max_samples and done >= cfg.max_samples:
                break
    if missing:
        log.warning("%s: %d of %d samples have no prediction (counted as misses)", path, missing, done)
    seconds = time.perf_counter() - t_start
    scen, text = tally.summary()
    return {"label": label, "source": str(path), "model": "predictions", "depth": False, "image_size": size,
            "scenarios": scen, "text_accuracy": text, "samples": done, "missing": missing, "seconds": seconds,
            "seconds_per_1000": 1000 * seconds / max(done, 1), "overlays": [str(p) for p in overlays],
            "per_target": tally.per_target()}


def evaluate(cfg: EvalConfig, *, batches_for=None) -> EvalResult:
    """Evaluate every checkpoint and predictions file of ``cfg``; write metrics, tables and overlays.

    ``batches_for(image_size)`` may supply an iterable of collated batches instead of the shard
    reader (tests).
    """
    cfg.validate()
    out = Path(cfg.out)
    out.mkdir(parents=True, exist_ok=True)
    rows = []
    for ckpt in cfg.ckpts:
        rows.append(evaluate_checkpoint(ckpt, cfg, out, batches_for=batches_for))
        log.info("%s: R@1 %.3f, R@3 %.3f", rows[-1]["label"], rows[-1]["scenarios"]["all"]["r1"] or 0,
                 rows[-1]["scenarios"]["all"]["r3"] or 0)
    for path in cfg.predictions:
        rows.append(evaluate_predictions(path, cfg, out, batches_for=batches_for))
    metrics = {"settings": asdict(cfg), "protocol": cfg.protocol, "metric": {
        "iou": "exact polygon IoU of the rotated rectangles (rgtools.grasps.rect_iou)",
        "iou_threshold": cfg.iou_threshold, "angle_threshold_deg": cfg.angle_threshold_deg,
        "angle": "pi-periodic difference of atan2(open - center)"}, "rows": rows}
    write_json(out / "metrics.json", metrics)
    table = out / "table3.md"
    write_text(table, table3_markdown(rows))
    text_md = None
    if any(r.get("text_accuracy") for r in rows):
        text_md = out / "table2.md"
        write_text(text_md, table2_markdown(rows))
    overlays = [Path(p) for r in rows for p in r.get("overlays", [])]
    return EvalResult(metrics=metrics, out_dir=out, metrics_json=out / "metrics.json", table_md=table,
                      text_md=text_md, overlays=overlays)
