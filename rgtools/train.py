"""Training loop of the bundled models: ``rgtools train`` and :func:`train`.

Usage::

    rgtools train --data export/ --model reasoning-grconvnet --epochs 5 --out runs/reasoning
    torchrun --standalone --nproc_per_node 2 --no-python rgtools train --data export/ --model grconvnet  # DDP

    from rgtools.train import TrainConfig, train
    result = train(TrainConfig(data="export/", model=ModelConfig(name="text-grconvnet")))

The run folder holds::

    RUN/model.safetensors    weights (frozen encoders loaded from their own source are not stored)
    RUN/config.json          {"model": ModelConfig, "train": TrainConfig, "epoch", "step", "rgtools_version", "git_sha"}
    RUN/training_state.pt    optimizer state, epoch, step, seed and RNG states (``--resume``)
    RUN/history.json         per-step losses and per-epoch means
    RUN/loss.png             the loss curves

Order inside :func:`train` (nanoGPT style): device / DDP setup, data, model, optimizer, resume, the loop,
checkpoint. Schedule: Adam, learning rate 5e-4 with cosine annealing over all steps (the paper); for
``reasoning-grconvnet`` λt = λg = 1 for the first two epochs, then λt = 0 and the reasoning backend is
frozen. Device: CUDA when available, else CPU; under ``torchrun`` the shard reader gives each process
its own shards and the same number of samples per epoch, and DDP averages the gradients (gloo on CPU,
NCCL on CUDA).
"""

from __future__ import annotations

import contextlib
import logging
import math
import os
import random
import subprocess
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from rgtools._optional import require

torch = require("torch")

from rgtools import __version__, progress  # noqa: E402
from rgtools.errors import ConfigError, DataError  # noqa: E402
from rgtools.fileio import atomic_path, write_json  # noqa: E402
from rgtools.models.config import ModelConfig, TrainConfig  # noqa: E402,F401  (TrainConfig lives with ModelConfig: importable without torch)

log = logging.getLogger(__name__)

#: ``rgtools train --preset NAME``: values that replace the defaults (options given explicitly win).
#: ``paper``: the reasoning-grasping paper's appendix — LLaVA(-7B) + LoRA r 64, batch 8, lr 5e-4 with cosine
#: annealing, λt = 1 then 0 from the third epoch and λg = 1 (built into ``reasoning-grconvnet``), 224 px
#: crops, GR-ConvNet C = 32, and 50k LLaVA-Instruct conversations mixed with the grasping data (one
#: conversation batch every 2 grasp batches: 50k : 100k as in the paper). Needs ``--llava-path`` and
#: ``--instruct-json``; meant for a GPU (see docs/models.md for the estimated memory and time).
PRESETS: dict[str, dict[str, dict]] = {
    "paper": {
        "model": {"name": "reasoning-grconvnet", "backend": "llava", "lora_rank": 64, "lora_alpha": 128,
                  "lora_dropout": 0.05, "image_size": 224, "channels": 32, "quality_weight": 1.0},
        "train": {"batch_size": 8, "lr": 5e-4, "epochs": 5, "instruct_every": 2, "instruct_limit": 50_000,
                  "instructions_per_target": 0, "grad_clip": 0.0},
    },
}


def apply_preset(cfg: TrainConfig, name: str, explicit: set[str] | frozenset[str] = frozenset()) -> TrainConfig:
    """``cfg`` with preset ``name``'s values, except for the fields in ``explicit`` (``"lr"``,
    ``"model.lora_rank"``, …: options the user gave); the paper preset also checks its inputs."""
    if name not in PRESETS:
        raise ConfigError(f"--preset: expected one of {', '.join(PRESETS)}, got {name!r}")
    preset = PRESETS[name]
    model = ModelConfig.from_dict({**cfg.model.to_dict(), **{k: v for k, v in preset["model"].items()
                                                            if f"model.{k}" not in explicit}})
    values = {k: v for k, v in preset["train"].items() if k not in explicit}
    out = TrainConfig.from_dict({**cfg.to_dict(), **values, "model": model.to_dict()})
    if name == "paper":
        if model.backend == "llava" and not model.llava_path:
            raise ConfigError("--preset paper trains LLaVA + LoRA: give --llava-path DIR (a local LLaVA-7B folder)")
        if not out.instruct_json:
            raise ConfigError("--preset paper mixes 50k LLaVA-Instruct conversations: give --instruct-json FILE")
    return out

CHECKPOINT = "model.safetensors"
CONFIG = "config.json"
STATE = "training_state.pt"


@dataclass
class TrainResult:
    """What :func:`train` returns."""

    run_dir: Path
    checkpoint: Path
    config: Path
    loss_png: Path | None
    history: dict
    samples_per_s: float
    """Training throughput (samples per second, all processes, excluding start-up)."""
    epochs: int
    steps: int
    final_loss: float


# ---------------------------------------------------------------------------------------------------
# data


def collate_fn():
    """The reader's ``collate`` (``rgtools.data.collate``)."""
    from rgtools import data

    return data.collate


def open_dataset(path: str, *, split: str, image_size: int, scenarios: list[str] | None = None,
                 shuffle: bool = False, seed: int = 0, world: int = 1, instructions_per_target: int = 0,
                 verify: bool = False, depth_fill: str = "zero", masks: bool = False):
    """The export's ``split`` as a ``rgtools.data.ReasoningGraspDataset``; ``masks`` adds each sample's target
    mask (for ``--relevance-weight``).

    ``depth_fill="inpaint"`` inpaints the depth holes in the reader (in the DataLoader workers); the model
    fills whatever holes reach it with its own ``depth_fill``, so training and evaluation agree either way.

    Under DDP (``world`` > 1) every rank yields the same number of samples per epoch
    (``samples_per_epoch`` = the split's size / world, rounded up), so all ranks run the same steps.
    """
    from rgtools import data

    if not Path(path).exists():
        raise DataError(path, "shard folder not found (expected the output of `rgtools export`)")
    per_target = instructions_per_target or None
    ds = data.ReasoningGraspDataset(path, split=split, scenarios=scenarios, image_size=image_size,
                                    shuffle=shuffle, seed=seed, instructions_per_target=per_target, verify=verify,
                                    depth_fill=depth_fill, masks=masks)
    if world > 1:
        total = ds.count()
        if total:
            ds = data.ReasoningGraspDataset(path, split=split, scenarios=scenarios, image_size=image_size,
                                            shuffle=shuffle, seed=seed, instructions_per_target=per_target,
                                            samples_per_epoch=math.ceil(total / world), depth_fill=depth_fill,
                                            masks=masks)
    return ds


class RankSlice(torch.utils.data.IterableDataset):
    """Every ``world``-th sample of an iterable starting at ``rank`` (DDP without a sharding reader)."""

    def __init__(self, dataset, rank: int, world: int):
        self.dataset, self.rank, self.world = dataset, rank, world

    def __iter__(self):
        for i, sample in enumerate(self.dataset):
            if i % self.world == self.rank:
                yield sample


def to_device(batch: dict, device) -> dict:
    return {k: v.to(device, non_blocking=True) if isinstance(v, torch.Tensor) else v for k, v in batch.items()}


def make_loader(dataset, cfg: TrainConfig, collate, rank: int, world: int, *, shuffle: bool = True):
    """A DataLoader over ``dataset``: an IterableDataset (the shard reader) or a list of samples."""
    if world > 1 and not hasattr(dataset, "set_epoch"):  # the shard reader splits shards by rank itself
        dataset = RankSlice(dataset, rank, world)
    iterable = isinstance(dataset, torch.utils.data.IterableDataset)
    return torch.utils.data.DataLoader(dataset, batch_size=cfg.batch_size, collate_fn=collate,
                                       num_workers=cfg.num_workers, shuffle=shuffle and not iterable,
                                       persistent_workers=cfg.num_workers > 0)


# ---------------------------------------------------------------------------------------------------
# helpers


def git_sha() -> str | None:
    try:
        out = subprocess.run(["git", "rev-parse", "HEAD"], capture_output=True, text=True, timeout=5,
                             cwd=Path(__file__).resolve().parent)
        return out.stdout.strip() or None
    except (OSError, subprocess.SubprocessError):
        return None


def pick_device(name: str):
    if name == "auto":
        return torch.device("cuda" if torch.cuda.is_available() else "cpu")
    try:
        device = torch.device(name)
    except RuntimeError as exc:
        raise ConfigError(f"--device: {exc}") from exc
    if device.type == "cuda" and not torch.cuda.is_available():
        raise ConfigError(f"--device {name}: CUDA is not available on this machine")
    return device


def seed_everything(seed: int) -> None:
    random.seed(seed)
    torch.manual_seed(seed)


def cosine_lr(base: float, progress_fraction: float) -> float:
    """Cosine annealing from ``base`` (progress 0) to 0 (progress 1)."""
    return base * 0.5 * (1.0 + math.cos(math.pi * min(max(progress_fraction, 0.0), 1.0)))


def save_checkpoint(run: Path, model, cfg: TrainConfig, *, epoch: int, step: int, optimizer=None,
                    extra: dict | None = None) -> Path:
    """Write weights (safetensors), ``config.json`` and the resumable training state, atomically."""
    safetensors_torch = require("safetensors.torch")
    run.mkdir(parents=True, exist_ok=True)
    state = {k: v.detach().cpu().contiguous() for k, v in model.persistent_state().items()}
    with atomic_path(run / CHECKPOINT) as tmp:
        safetensors_torch.save_file(state, str(tmp), metadata={"rgtools": __version__, "model": cfg.model.name})
    doc = {"model": cfg.model.to_dict(), "train": cfg.to_dict(), "epoch": epoch, "step": step,
           "rgtools_version": __version__, "git_sha": git_sha()}
    if extra:
        doc.update(extra)
    write_json(run / CONFIG, doc)
    if optimizer is not None:
        payload = {"optimizer": optimizer.state_dict(), "epoch": epoch, "step": step, "seed": cfg.seed,
                   "torch_rng": torch.get_rng_state(),
                   "python_rng": random.getstate()}
        with atomic_path(run / STATE) as tmp:
            torch.save(payload, tmp)
    return run / CHECKPOINT


def load_model(ckpt: str | Path, device: str | Any = "cpu"):
    """Rebuild a trained model from a run folder or its ``model.safetensors``; returns (model, config doc)."""
    from rgtools.models import build_model

    safetensors_torch = require("safetensors.torch")
    path = Path(ckpt)
    run = path if path.is_dir() else path.parent
    weights = run / CHECKPOINT if path.is_dir() else path
    if not weights.is_file():
        raise DataError(weights, "checkpoint not found (expected a run folder written by `rgtools train`)")
    if not (run / CONFIG).is_file():
        raise DataError(run / CONFIG, "config.json missing next to the checkpoint")
    doc = read_run_config(run / CONFIG)
    model = build_model(doc.pop("_model"))
    try:
        state = safetensors_torch.load_file(str(weights))
    except Exception as exc:  # safetensors raises its own error types for truncated/garbage files
        raise DataError(weights, f"unreadable or truncated checkpoint ({type(exc).__name__}: {exc})") from exc
    try:
        model.load_persistent_state(state)
    except (KeyError, RuntimeError, ValueError) as exc:
        raise DataError(weights, f"weights do not match config.json ({exc})") from exc
    return model.to(device).eval(), doc


def read_run_config(path: Path) -> dict:
    """A run's ``config.json`` with its model config parsed into ``doc["_model"]``; DataError if malformed."""
    from rgtools.validate import read_json

    doc = read_json(path, "a run config written by `rgtools train`")
    if not isinstance(doc, dict) or not isinstance(doc.get("model"), dict):
        raise DataError(path, "not a run config (expected an object with a 'model' entry)")
    try:
        doc["_model"] = ModelConfig.from_dict(doc["model"])
    except (KeyError, TypeError, ValueError) as exc:
        raise DataError(path, f"malformed model config ({type(exc).__name__}: {exc})") from exc
    return doc


def plot_losses(history: dict, path: Path) -> Path:
    """Loss curves (per step, smoothed, and per-epoch means) as a PNG."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    steps = history["steps"]
    fig, ax = plt.subplots(figsize=(7, 4), dpi=110)
    if steps:
        names = [k for k in steps[0] if k not in ("step", "epoch", "lr")]
        xs = np.array([s["step"] for s in steps])
        for name in names:
            ys = np.array([s.get(name, np.nan) for s in steps], dtype=float)
            if np.all(np.isnan(ys)):
                continue
            win = max(1, len(ys) // 50)
            smooth = np.convolve(np.nan_to_num(ys), np.ones(win) / win, mode="same") if win > 1 else ys
            ax.plot(xs, smooth, label=name, lw=1.5 if name == "loss" else 1.0)
        ax.set_yscale("log")
    ax.set_xlabel("step")
    ax.set_ylabel("loss")
    ax.set_title(history.get("title", "training loss"))
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    with atomic_path(path) as tmp:
        fig.savefig(tmp, format="png")
    plt.close(fig)
    return path


# ---------------------------------------------------------------------------------------------------
# the loop


#: What a run folder holds (a folder with only other entries is not a run).
RUN_OWNS = (CHECKPOINT, CONFIG, STATE, "history.json", "loss.png")


def guard_run_dir(cfg: TrainConfig) -> None:
    """Refuse an ``--out`` that would destroy something: inside the shards, a dataset root, unrelated files,
    or a previous run without ``--resume`` / ``--overwrite``."""
    from rgtools.validate import guard_output_dir

    run = Path(cfg.out)
    inputs = [cfg.data] if cfg.data and Path(cfg.data).exists() else []
    guard_output_dir(run, option="--out", stage="training", inputs=inputs, owns=RUN_OWNS, overwrite=cfg.overwrite)
    if not cfg.resume and not cfg.overwrite and run.is_dir() and any((run / n).exists() for n in RUN_OWNS):
        raise ConfigError(f"--out {run}: holds a previous run; --resume to continue it or --overwrite to "
                          "replace it (or choose another folder)")


def train(cfg: TrainConfig, *, dataset=None, collate=None) -> TrainResult:
    """Train ``cfg.model`` on ``cfg.data``; ``dataset``/``collate`` override the shard reader (tests)."""
    import contextlib

    from rgtools.fileio import output_lock

    cfg.validate()
    if int(os.environ.get("RANK", "0")) != 0:  # DDP: rank 0 checks and locks the run folder for all
        return _train(cfg, dataset=dataset, collate=collate)
    guard_run_dir(cfg)
    with output_lock(cfg.out, "train") if cfg.out else contextlib.nullcontext():
        return _train(cfg, dataset=dataset, collate=collate)


def _train(cfg: TrainConfig, *, dataset=None, collate=None) -> TrainResult:
    from rgtools.models import build_model

    # -- device and DDP ---------------------------------------------------------------------------
    world = int(os.environ.get("WORLD_SIZE", "1"))
    rank = int(os.environ.get("RANK", "0"))
    device = pick_device(cfg.device)
    distributed = world > 1
    if distributed:
        import torch.distributed as dist

        if device.type == "cuda":
            device = torch.device("cuda", int(os.environ.get("LOCAL_RANK", "0")))
            torch.cuda.set_device(device)
        if not dist.is_initialized():
            dist.init_process_group(backend="nccl" if device.type == "cuda" else "gloo")
    master = rank == 0
    seed_everything(cfg.seed + rank)
    run = Path(cfg.out)

    # -- data ---------------------------------------------------------------------------------------
    if dataset is None:
        dataset = open_dataset(cfg.data, split=cfg.split, image_size=cfg.model.image_size,
                               scenarios=cfg.scenarios, shuffle=True, seed=cfg.seed, world=world,
                               instructions_per_target=cfg.instructions_per_target, verify=cfg.verify,
                               depth_fill="inpaint" if cfg.model.use_depth and cfg.model.depth_fill == "inpaint"
                               else "zero", masks=cfg.model.relevance_loss)
        collate = collate or collate_fn()
    if collate is None:
        collate = collate_fn()
    loader = make_loader(dataset, cfg, collate, rank, world)

    # -- model and optimizer ------------------------------------------------------------------------
    if (cfg.model.verify_names or cfg.model.name_weight) and not cfg.model.target_names:
        if not cfg.data:
            raise ConfigError("--verify-names and --name-weight need the catalog's names: give "
                              "ModelConfig.target_names or --data")
        from rgtools.catalog import catalog_names

        cfg.model.target_names = catalog_names(cfg.data)  # saved in config.json: eval and predict use them
    model = build_model(cfg.model).to(device)
    params = [p for p in model.parameters() if p.requires_grad]
    optimizer = torch.optim.Adam(params, lr=cfg.lr, weight_decay=cfg.weight_decay)
    start_epoch, step = 0, 0
    history: dict = {"steps": [], "epochs": [], "title": f"{cfg.model.label} ({cfg.model.image_size} px)"}
    if cfg.resume:
        start_epoch, step, history = _resume(run, model, optimizer, cfg, device)
    if cfg.text_warmup_steps and start_epoch == 0 and step == 0 and hasattr(model, "warm_up_text"):
        pairs = dataset.instruction_pairs() if hasattr(dataset, "instruction_pairs") else []
        if not pairs:
            raise DataError(cfg.data, "--text-warmup-steps needs the export's instruction index (index/targets.jsonl)")
        losses = model.warm_up_text(pairs, cfg.text_warmup_steps, lr=cfg.lr, seed=cfg.seed)
        history["warmup"] = {"pairs": len(pairs), "steps": len(losses), "first_loss": losses[0] if losses else None,
                             "final_loss": float(np.mean(losses[-20:])) if losses else None}
        log.info("text warm-up: %d steps on %d pairs, loss %.3f → %.3f", len(losses), len(pairs),
                 losses[0] if losses else float("nan"), history["warmup"]["final_loss"] or float("nan"))
    instruct = None
    if cfg.instruct_json:
        from rgtools.models.llava import InstructMixer

        instruct = InstructMixer(cfg.instruct_json, seed=cfg.seed + rank, turns=cfg.instruct_turns)
        if cfg.instruct_limit and len(instruct.items) > cfg.instruct_limit:  # the same subset on every rank
            instruct.items = random.Random(cfg.seed).sample(instruct.items, cfg.instruct_limit)
    ddp_model = model
    if distributed:
        from torch.nn.parallel import DistributedDataParallel

        ddp_model = DistributedDataParallel(model, device_ids=[device.index] if device.type == "cuda" else None,
                                            find_unused_parameters=True)

    # -- loop ---------------------------------------------------------------------------------------
    steps_per_epoch = cfg.max_steps_per_epoch or _known_len(dataset, cfg.batch_size, world)
    samples, busy = 0, 0.0
    for epoch in range(start_epoch, cfg.epochs):
        model.train()
        model.on_epoch_start(epoch)
        if hasattr(dataset, "set_epoch"):
            dataset.set_epoch(epoch)
        sums: dict[str, float] = {}
        count = 0
        t0 = time.perf_counter()
        join = ddp_model.join() if distributed else contextlib.nullcontext()
        with join, progress.bar(steps_per_epoch or 0, f"epoch {epoch + 1}/{cfg.epochs}", unit="batch") as pbar:
            for i, batch in enumerate(loader):
                if cfg.max_steps_per_epoch and i >= cfg.max_steps_per_epoch:
                    break
                frac = (epoch + (i / steps_per_epoch if steps_per_epoch else 0.0)) / cfg.epochs
                for group in optimizer.param_groups:
                    group["lr"] = cosine_lr(cfg.lr, frac)
                batch = to_device(batch, device)
                loss, parts = ddp_model(batch, epoch)
                if instruct is not None and epoch < 2 and step % cfg.instruct_every == 0:
                    extra = model.reasoner.instruct_loss(instruct.sample(cfg.batch_size), cfg.instruct_max_tokens)
                    loss = loss + extra
                    parts["instruct"] = float(extra.detach())
                optimizer.zero_grad(set_to_none=True)
                loss.backward()
                if cfg.grad_clip > 0:
                    for group in model.clip_groups():
                        torch.nn.utils.clip_grad_norm_(group, cfg.grad_clip)
                optimizer.step()
                n = len(batch["instruction"])
                samples += n
                count += 1
                step += 1
                parts["loss"] = float(loss.detach())
                for k, v in parts.items():
                    sums[k] = sums.get(k, 0.0) + v
                if master:
                    history["steps"].append({"step": step, "epoch": epoch, "lr": optimizer.param_groups[0]["lr"],
                                             **parts})
                    if step % cfg.log_every == 0:
                        log.info("epoch %d step %d loss %.4f", epoch + 1, step, parts["loss"])
                pbar.update()
                pbar.set_postfix(loss=f"{parts['loss']:.3f}")
        busy += time.perf_counter() - t0
        if count == 0 and not distributed:
            raise DataError(cfg.data, f"split {cfg.split!r} yielded no samples")
        if not steps_per_epoch:
            steps_per_epoch = count
        means = {k: v / max(count, 1) for k, v in sums.items()}
        if master:
            history["epochs"].append({"epoch": epoch, "steps": count, **means})
            log.info("epoch %d/%d: %s", epoch + 1, cfg.epochs, ", ".join(f"{k} {v:.4f}" for k, v in means.items()))
            save_checkpoint(run, model, cfg, epoch=epoch, step=step, optimizer=optimizer)
            write_json(run / "history.json", history)

    throughput = samples * world / busy if busy > 0 else 0.0
    loss_png = None
    if master:
        if not (run / CHECKPOINT).is_file():  # resumed an already finished run
            save_checkpoint(run, model, cfg, epoch=cfg.epochs - 1, step=step, optimizer=optimizer)
        history["samples_per_s"] = throughput
        write_json(run / "history.json", history)
        loss_png = plot_losses(history, run / "loss.png")
    if distributed:
        import torch.distributed as dist

        dist.barrier()
    final = history["epochs"][-1]["loss"] if history["epochs"] else float("nan")
    return TrainResult(run_dir=run, checkpoint=run / CHECKPOINT, config=run / CONFIG, loss_png=loss_png,
                       history=history, samples_per_s=throughput, epochs=cfg.epochs, steps=step, final_loss=final)


def _known_len(dataset, batch_size: int, world: int) -> int:
    """Optimiser steps per epoch and process, when the dataset knows its size (else 0)."""
    n = getattr(dataset, "samples_per_epoch", None)
    if n is not None:
        return math.ceil(n / batch_size)
    n = dataset.count() if hasattr(dataset, "count") else None
    if n is None:
        try:
            n = len(dataset)
        except TypeError:
            return 0
    return math.ceil(math.ceil(n / world) / batch_size)


def _resume(run: Path, model, optimizer, cfg: TrainConfig, device):
    safetensors_torch = require("safetensors.torch")
    if not (run / STATE).is_file() or not (run / CHECKPOINT).is_file():
        raise ConfigError(f"--resume: {run} has no {CHECKPOINT} and {STATE} to resume from")
    doc = read_run_config(run / CONFIG)
    saved = doc["_model"]
    if saved != cfg.model:
        raise ConfigError(f"--resume: the model options differ from the run's config.json ({run / CONFIG})")
    try:
        model.load_persistent_state(safetensors_torch.load_file(str(run / CHECKPOINT), device=str(device)))
    except Exception as exc:  # safetensors raises its own error types for truncated/garbage files
        raise DataError(run / CHECKPOINT, f"unreadable or truncated checkpoint ({type(exc).__name__}: {exc})") from exc
    try:
        state = torch.load(run / STATE, map_location=device, weights_only=False)
        optimizer.load_state_dict(state["optimizer"])
        torch.set_rng_state(state["torch_rng"])
        random.setstate(state["python_rng"])
        int(state["epoch"]), int(state["step"])
    except Exception as exc:  # a truncated zip, a pickle error, a missing key: the state is unusable
        raise DataError(run / STATE, f"unreadable or truncated training state ({type(exc).__name__}: {exc}); "
                                     "--overwrite to start the run afresh") from exc
    if (run / "history.json").is_file():
        from rgtools.validate import read_json

        history = read_json(run / "history.json", "the run's loss history")
        if not isinstance(history, dict) or not isinstance(history.get("steps"), list) \
                or not isinstance(history.get("epochs"), list):
            raise DataError(run / "history.json", "expected an object with 'steps' and 'epochs' lists")
    else:
        history = {"steps": [], "epochs": []}
    log.info("resuming %s after epoch %d (step %d)", run, state["epoch"] + 1, state["step"])
    return state["epoch"] + 1, state["step"], history
