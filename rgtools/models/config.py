"""The configs of the model commands: the architecture saved with every checkpoint (``config.json`` → ``"model"``)
and the options of ``rgtools train``. Importable without torch, so the command line can declare their options."""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field, fields
from pathlib import Path

from rgtools.errors import ConfigError

#: Model names accepted by ``--model``, with the row label used in the paper-style tables.
MODEL_LABELS: dict[str, str] = {
    "grconvnet": "GR-ConvNet (no language)",
    "text-grconvnet": "Text + GR-ConvNet",
    "reasoning-grconvnet": "Reasoning Grasping",
    "vlm-bbox-grconvnet": "Reasoning → bbox → GR-ConvNet",
}

#: Reasoning backends of ``reasoning-grconvnet``.
BACKENDS = ("offline", "llava")


@dataclass
class ModelConfig:
    """Architecture of a bundled model; every field is stored in the checkpoint's ``config.json``."""

    name: str = "grconvnet"
    """One of :data:`MODEL_LABELS`."""
    image_size: int = 224
    """Side S of the square input crop in pixels (divisible by 4)."""
    channels: int = 32
    """GR-ConvNet channel width C (the paper and GR-ConvNet use 32; 16 trains 4× faster on CPU)."""
    use_rgb: bool = True
    """Feed the RGB image to the grasp module."""
    use_depth: bool = False
    """Feed the depth image to the grasp module (depth never enters the reasoning module)."""
    quality_weight: float = 1.0
    """Weight of grasp pixels in the quality loss (1 = GR-ConvNet's plain mean over pixels)."""
    dropout: float = 0.0
    """Dropout before the four heads."""
    feature_dim: int = 64
    """D, the size of the fused target feature f."""
    text_encoder: str = "minilm"
    """``minilm`` (bundled all-MiniLM-L6-v2) or ``clip`` (open_clip, needs ``clip_weights``)."""
    clip_weights: str | None = None
    """Local open_clip checkpoint for ``text_encoder = clip``."""
    clip_arch: str = "ViT-B-32"
    """open_clip architecture name of ``clip_weights``."""
    backend: str = "offline"
    """Reasoning backend of ``reasoning-grconvnet``: ``offline`` (MiniLM + GRU decoder, CPU) or ``llava``."""
    decoder_hidden: int = 256
    """Hidden size of the offline backend's GRU decoder."""
    decoder_layers: int = 1
    """GRU layers of the offline backend."""
    max_answer_tokens: int = 16
    """Longest generated answer (tokens) of a reasoning backend."""
    llava_path: str | None = None
    """Local folder of a ``LlavaForConditionalGeneration`` checkpoint (backend ``llava``)."""
    lora_rank: int = 64
    """LoRA rank on the LLM's linear layers and the projector (the paper: 64)."""
    lora_alpha: int = 128
    """LoRA scaling alpha."""
    lora_dropout: float = 0.05
    """LoRA dropout."""
    box_cells: int = 8
    """vlm-bbox baseline: the box head predicts on an (S / box_cells)² grid."""

    def validate(self) -> ModelConfig:
        if self.name not in MODEL_LABELS:
            raise ConfigError(f"--model: expected one of {', '.join(MODEL_LABELS)}, got {self.name!r}")
        if self.image_size < 16 or self.image_size % 4:
            raise ConfigError(f"--image-size: expected a multiple of 4 of at least 16, got {self.image_size}")
        if self.box_cells < 1 or self.image_size % self.box_cells:
            raise ConfigError(f"box_cells {self.box_cells} must divide image_size {self.image_size}")
        if self.channels < 1 or self.feature_dim < 1:
            raise ConfigError(f"--channels and feature_dim must be positive, got {self.channels}, {self.feature_dim}")
        if not (self.use_rgb or self.use_depth):
            raise ConfigError("the grasp module needs RGB, depth or both (use_rgb and use_depth are both off)")
        if self.backend not in BACKENDS:
            raise ConfigError(f"--backend: expected one of {', '.join(BACKENDS)}, got {self.backend!r}")
        if self.name == "reasoning-grconvnet" and self.backend == "llava" and not self.llava_path:
            raise ConfigError("--backend llava needs --llava-path DIR (a local LlavaForConditionalGeneration)")
        if self.text_encoder not in ("minilm", "clip"):
            raise ConfigError(f"--text-encoder: expected minilm or clip, got {self.text_encoder!r}")
        return self

    @property
    def in_channels(self) -> int:
        return 3 * self.use_rgb + 1 * self.use_depth

    @property
    def label(self) -> str:
        """Row label of the paper-style tables."""
        label = MODEL_LABELS[self.name]
        if self.name == "reasoning-grconvnet" and self.backend == "llava":
            label += " (LLaVA)"
        return label + (" (with depth)" if self.use_depth else "")

    def to_dict(self) -> dict:
        return asdict(self)

    @classmethod
    def from_dict(cls, data: dict) -> ModelConfig:
        known = {f.name for f in fields(cls)}
        return cls(**{k: v for k, v in data.items() if k in known})


@dataclass
class TrainConfig:
    """Options of ``rgtools train``; saved as ``config.json["train"]``."""

    data: str = ""
    """Exported shards: a folder written by ``rgtools export`` (or what ``rgtools.data`` accepts)."""
    model: ModelConfig = field(default_factory=ModelConfig)
    """The architecture (name, image size, channels, depth, backend, …)."""
    out: str = ""
    """Run folder (default ``runs/<model name>``)."""
    epochs: int = 5
    """Passes over the training split."""
    batch_size: int = 8
    """Samples per optimiser step and process (the paper: 8)."""
    lr: float = 5e-4
    """Peak learning rate of Adam (the paper: 5e-4), annealed with a cosine to 0."""
    weight_decay: float = 0.0
    """Adam weight decay."""
    grad_clip: float = 0.0
    """Clip the gradient norm to this value (0: off)."""
    seed: int = 0
    """Seed of every RNG (each DDP rank adds its rank)."""
    split: str = "train"
    """Split of the export to train on."""
    scenarios: list[str] | None = None
    """Only these scenarios ("object/explicit", …); None: all."""
    max_steps_per_epoch: int = 0
    """Stop each epoch after this many optimiser steps (0: the whole split)."""
    instructions_per_target: int = 0
    """Use at most this many of a target's instructions per frame and epoch, drawn anew each epoch
    (0: all). A frame has about 130 (target, instruction) samples on the default export, so a step budget
    spent on all of them sees few frames; 1 shows every frame once per epoch."""
    text_warmup_steps: int = 0
    """``reasoning-grconvnet`` with the offline backend: text-only steps on the split's (instruction, target
    name) pairs before the joint training (batches of 32; no images, a fraction of a second a step on a CPU)."""
    num_workers: int = 0
    """DataLoader worker processes."""
    device: str = "auto"
    """``auto`` (CUDA when present), ``cpu`` or ``cuda[:N]``."""
    resume: bool = False
    """Continue the run in ``out`` from its last completed epoch."""
    verify: bool = field(default=False, metadata={"help": "Check every shard's sha256 against the manifest first."})
    """Hash every shard before training (sizes are always checked against the manifest)."""
    overwrite: bool = field(default=False, metadata={"help": "Replace the run in --out (default: refuse)."})
    """Start afresh in an ``out`` that holds a previous run (without it, and without ``resume``, refused)."""
    instruct_json: str | None = None
    """LLaVA backend only: LLaVA-Instruct-style JSON conversations mixed in during the first two epochs."""
    instruct_every: int = 2
    """Mix one conversation batch every this many steps (with ``instruct_json``)."""
    log_every: int = 10
    """Log the running loss every this many steps."""

    def validate(self) -> TrainConfig:
        self.model.validate()
        if not self.data:
            raise ConfigError("--data: a shard folder is required")
        if self.instructions_per_target < 0 or self.text_warmup_steps < 0:
            raise ConfigError(f"--instructions-per-target and --text-warmup-steps must be ≥ 0, got "
                              f"{self.instructions_per_target}, {self.text_warmup_steps}")
        if self.epochs < 1 or self.batch_size < 1:
            raise ConfigError(f"--epochs and --batch-size must be ≥ 1, got {self.epochs}, {self.batch_size}")
        if not (math.isfinite(self.lr) and self.lr > 0):
            raise ConfigError(f"--lr must be a positive number, got {self.lr}")
        for name in ("grad_clip", "weight_decay"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value >= 0):
                raise ConfigError(f"--{name.replace('_', '-')} must be a number ≥ 0, got {value}")
        if self.resume and self.overwrite:
            raise ConfigError("--resume continues the run in --out, --overwrite replaces it: choose one")
        if self.instruct_json and self.model.backend != "llava":
            raise ConfigError("--instruct-json mixes LLaVA-Instruct conversations; it needs --backend llava")
        if self.instruct_json and not Path(self.instruct_json).is_file():
            raise ConfigError(f"--instruct-json {self.instruct_json}: file not found")
        if not self.out:
            self.out = str(Path("runs") / self.model.name)
        return self

    def to_dict(self) -> dict:
        d = asdict(self)
        d["model"] = self.model.to_dict()
        return d

    @classmethod
    def from_dict(cls, d: dict) -> TrainConfig:
        d = dict(d)
        model = ModelConfig.from_dict(d.pop("model", {}))
        known = {f for f in cls.__dataclass_fields__}
        return cls(model=model, **{k: v for k, v in d.items() if k in known})
