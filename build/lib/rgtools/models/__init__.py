"""Bundled models: GR-ConvNet, its language-fused variants and the paper's baselines.

``build_model(ModelConfig(name=...))`` builds one of :data:`MODEL_LABELS`:

* ``grconvnet`` — GR-ConvNet without language (the ablation);
* ``text-grconvnet`` — a frozen sentence encoder (bundled all-MiniLM-L6-v2, or CLIP) fused into GR-ConvNet
  (the paper's "CLIP + GR-ConvNet" baseline);
* ``reasoning-grconvnet`` — the paper's model: a reasoning backend (offline MiniLM + GRU decoder, or
  LLaVA + LoRA) generates ``[SPT] name [SPT]``, its name-token states are averaged, projected and fused;
* ``vlm-bbox-grconvnet`` — the modular baseline: a reasoning module predicts the target box and a
  language-free GR-ConvNet predicts grasps inside it.

Importing this package needs torch (``pip install 'rgtools[train]'``).
"""

from rgtools._optional import require

require("torch")

from rgtools.models.config import MODEL_LABELS, ModelConfig  # noqa: E402
from rgtools.models.registry import GraspModel, Inference, build_model  # noqa: E402

__all__ = ["MODEL_LABELS", "GraspModel", "Inference", "ModelConfig", "build_model"]
