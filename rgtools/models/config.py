"""The model configuration saved with every checkpoint (``config.json`` → ``"model"``)."""

from __future__ import annotations

from dataclasses import asdict, dataclass, fields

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
