"""Row labels that say what ran: the encoder, backend and box source of a model config (torch-free)."""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

if TYPE_CHECKING:  # a type only: config.py imports this module for ModelConfig.label
    from rgtools.models.config import ModelConfig


def _clip_name(cfg: ModelConfig) -> str:
    """``CLIP ViT-B-32`` (open_clip file) or ``CLIP clip-vit-base-patch32`` (transformers folder name)."""
    path = Path(cfg.clip_weights) if cfg.clip_weights else None
    if path is not None and (path.is_dir() or not path.suffix):
        return f"CLIP {path.name}"
    return f"CLIP {cfg.clip_arch}"


def text_encoder_name(cfg: ModelConfig) -> str:
    """Display name of the frozen sentence encoder: ``MiniLM`` or ``CLIP <arch or folder>``."""
    return "MiniLM" if cfg.text_encoder == "minilm" else _clip_name(cfg)


def box_source_name(cfg: ModelConfig) -> str:
    """How ``vlm-bbox-grconvnet`` gets its box, and which box a part target uses."""
    parts = "parts: part box" if cfg.part_box == "part" else "parts: object box"
    if cfg.box_source == "trained":
        return f"trained CNN, {text_encoder_name(cfg)}; {parts}"
    if cfg.box_source == "vlm":
        return f"zero-shot {cfg.box_model or 'VLM'}; {parts}"
    return f"upper bound; {parts}"


def display_name(cfg: ModelConfig) -> str:
    """The table row label of a model config, naming what produced the row.

    Examples: ``GR-ConvNet (no language)``, ``Text (MiniLM) + GR-ConvNet``,
    ``Reasoning Grasping (offline GRU reasoner)`` (``…, image-aware)`` when it attends to the image),
    ``Reasoning Grasping (LLaVA llava-1.5-7b-hf + LoRA r64)``,
    ``VLM box (trained CNN, MiniLM; parts: part box) → GR-ConvNet``,
    ``VLM box (zero-shot llava-v1.6-34b; parts: object box) → GR-ConvNet``,
    ``GT box (upper bound; parts: part box) → GR-ConvNet``; `` (with depth)`` is appended for
    an RGB-D grasp module and `` (depth only)`` without RGB.
    """
    if cfg.name == "grconvnet":
        label = "GR-ConvNet (no language)"
    elif cfg.name == "text-grconvnet":
        label = f"Text ({text_encoder_name(cfg)}) + GR-ConvNet"
    elif cfg.name == "reasoning-grconvnet":
        if cfg.backend == "llava":
            folder = Path(cfg.llava_path).name if cfg.llava_path else ""
            label = f"Reasoning Grasping (LLaVA{' ' + folder if folder else ''} + LoRA r{cfg.lora_rank})"
        elif getattr(cfg, "reasoner_image", False):  # the image-aware offline reasoner (issue 15)
            label = "Reasoning Grasping (offline GRU reasoner, image-aware)"
        else:
            label = "Reasoning Grasping (offline GRU reasoner)"
    elif cfg.name == "vlm-bbox-grconvnet":
        label = f"{'GT' if cfg.box_source == 'gt' else 'VLM'} box ({box_source_name(cfg)}) → GR-ConvNet"
    else:
        label = cfg.name
    fusion = getattr(cfg, "fusion", "concat")
    if fusion != "concat" and cfg.name in ("text-grconvnet", "reasoning-grconvnet"):
        label += f" [{fusion} fusion]"
    if cfg.use_depth:
        label += " (with depth)" if cfg.use_rgb else " (depth only)"
    return label
