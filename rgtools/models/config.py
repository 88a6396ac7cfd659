"""The configs of the model commands: the architecture saved with every checkpoint (``config.json`` → ``"model"``)
and the options of ``rgtools train``. Importable without torch, so the command line can declare their options."""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field, fields
from pathlib import Path
from typing import Literal

from rgtools.errors import ConfigError

#: Model names accepted by ``--model``, with the generic family name of each; the row label of a trained
#: model says what ran (encoder, backend, box source): :func:`rgtools.models.names.display_name`.
MODEL_LABELS: dict[str, str] = {
    "grconvnet": "GR-ConvNet (no language)",
    "text-grconvnet": "Text + GR-ConvNet",
    "reasoning-grconvnet": "Reasoning Grasping",
    "vlm-bbox-grconvnet": "VLM box → GR-ConvNet",
}

#: Reasoning backends of ``reasoning-grconvnet``.
BACKENDS = ("offline", "llava")
#: Box sources of ``vlm-bbox-grconvnet``: a CNN trained on ground-truth boxes, a zero-shot VLM behind an
#: OpenAI-compatible endpoint (the paper's LLaVA-1.6-34B setup), or the ground-truth box (an upper bound).
BOX_SOURCES = ("trained", "vlm", "gt")
#: Which box a part target uses (trained on, prompted for, or taken from the ground truth).
PART_BOXES = ("part", "object")
#: How the target feature enters GR-ConvNet (rgtools.models.grconvnet).
FUSIONS = ("concat", "attention", "gated")
#: How invalid (zero) depth pixels are filled before normalisation.
DEPTH_FILLS = ("mean", "inpaint")
#: LLaVA conversation templates: ``v1`` (LLaVA-1.5 ``USER: … ASSISTANT:``) or ``v0`` (the original LLaVA's
#: ``###Human: … ###Assistant:`` with its system line).
LLAVA_TEMPLATES = ("v1", "v0")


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
    """Dropout before each of the four heads, one mask per head (GR-ConvNet's reference trains with 0.1; 0 here,
    the setting of every measured demo figure)."""
    depth_fill: Literal["mean", "inpaint"] = "mean"
    """Invalid depth pixels: ``mean`` (the image's mean valid depth) or ``inpaint`` (OpenCV Navier-Stokes, as
    GR-ConvNet's reference ``DepthImage.inpaint``)."""
    feature_dim: int = 64
    """D, the size of the fused target feature f."""
    fusion: Literal["concat", "attention", "gated"] = "concat"
    """How f enters GR-ConvNet after its residual layers: ``concat`` (tiled and concatenated, the paper) or
    ``attention`` (also a per-cell relevance map ⟨K(x), f⟩ that gates the features; not the paper's) or
    ``gated`` (attention, and the predicted quality map multiplied by the upsampled relevance map, so that the
    quality loss trains "is this the target" directly; not the paper's). No effect on ``grconvnet`` and
    ``vlm-bbox-grconvnet``, which fuse nothing."""
    key_coords: bool = False
    """``attention`` and ``gated`` fusions: the relevance key also reads each cell's position (x, y and their
    second-order terms, :func:`rgtools.models.grconvnet.cell_coordinates`), so a target feature that carries
    where the target is can place the map there (not the paper's)."""
    key_features: Literal["deep", "middle", "local"] = "deep"
    """``attention`` and ``gated`` fusions: what the relevance key reads, GR-ConvNet's features after res5
    (``deep``, cells that see 98 px, most of a 128 px crop), after res2 (``middle``, 50 px) or after conv3
    (``local``, 18 px), so that the key must recognise the target by its own appearance rather than by the
    scene around it (not the paper's; docs/models.md)."""
    relevance_weight: float = 0.0
    """λr, the weight of an auxiliary loss on the relevance map of the ``attention`` and ``gated`` fusions:
    class-balanced binary cross-entropy against the cells the target's mask touches
    (:func:`rgtools.models.grconvnet.relevance_loss`; not the paper's). 0 disables it."""
    verify_names: int = 0
    """Offline reasoning backend with the ``attention`` or ``gated`` fusion: K ≥ 2 candidate names (a beam
    search over ``target_names``) are each checked against the image, and the answer is the name that maximises
    log p(name | instruction, image) + log p(name in view), the second read off the grasp module's relevance map
    (its largest logit) and trained with each frame's absent look-alike names as negatives (not the paper's).
    0 disables it."""
    verify_weight: float = 0.2
    """λv, the weight of the name verifier's loss (binary cross-entropy: the target's name in view, K − 1
    look-alike names that are not in the frame out of view); used with ``verify_names``."""
    name_weight: float = 0.0
    """λn, ``text-grconvnet``: the weight of a cross-entropy that names the target from the fused feature f (a
    linear classifier over ``target_names``), so that f, like the reasoner's h_avg, is one query per target rather
    than one per wording (not the paper's). 0 disables it."""
    target_names: list[str] = field(default_factory=list)
    """The names the verifier chooses among (``verify_names``) and the text model's name loss classifies into
    (``name_weight``); ``rgtools train`` fills in the export's catalog (every object and "object part" name) when
    it is empty."""
    text_encoder: str = "minilm"
    """``minilm`` (bundled all-MiniLM-L6-v2) or ``clip`` (local weights in ``clip_weights``)."""
    clip_weights: str | None = None
    """Local CLIP weights for ``text_encoder = clip``: a transformers CLIP folder (``config.json``; e.g. a saved
    ``openai/clip-vit-base-patch32``) or an open_clip checkpoint file (with ``clip_arch``)."""
    clip_arch: str = "ViT-B-32"
    """open_clip architecture name of a ``clip_weights`` file."""
    backend: str = "offline"
    """Reasoning backend of ``reasoning-grconvnet``: ``offline`` (MiniLM + GRU decoder, CPU) or ``llava``."""
    decoder_hidden: int = 256
    """Hidden size of the offline backend's GRU decoder."""
    decoder_layers: int = 1
    """GRU layers of the offline backend."""
    max_answer_tokens: int = 16
    """Longest generated answer (tokens) of a reasoning backend."""
    reasoner_image: bool = True
    """Offline backend: attend to the RGB crop as well as the instruction (False: the instruction only,
    as checkpoints made before this option)."""
    reasoner_token_readout: bool = True
    """Offline backend: ``h_avg`` averages each name token's output state *plus its input embedding* (as a
    transformer's residual stream keeps it); False: the output states alone, as checkpoints made before this
    option."""
    llava_path: str | None = None
    """Local folder of a ``LlavaForConditionalGeneration`` checkpoint (backend ``llava``)."""
    lora_rank: int = 64
    """LoRA rank on the LLM's linear layers and the projector (the paper: 64)."""
    lora_alpha: int = 128
    """LoRA scaling alpha."""
    lora_dropout: float = 0.05
    """LoRA dropout."""
    llava_template: Literal["v1", "v0"] = "v1"
    """LLaVA prompt template: ``v1`` (LLaVA-1.5 ``USER:``/``ASSISTANT:``) or ``v0`` (the paper's LLaVA-v0:
    system line, ``###Human:``/``###Assistant:``)."""
    box_cells: int = 8
    """vlm-bbox baseline, trained box source: the box head predicts on an (S / box_cells)² grid."""
    box_source: Literal["trained", "vlm", "gt"] = "trained"
    """vlm-bbox-grconvnet's box: ``trained`` (a CNN trained on ground-truth boxes), ``vlm`` (a zero-shot
    OpenAI-compatible vision endpoint, the paper's setup) or ``gt`` (the ground-truth box, an upper bound)."""
    part_box: Literal["object", "part"] = "object"
    """Box of a part target: ``object`` (the whole object's box, as the paper prompts LLaVA for) or ``part``
    (the part's own box)."""
    box_base_url: str | None = None
    """Box source vlm: the OpenAI-compatible endpoint, e.g. ``http://127.0.0.1:8000/v1``."""
    box_model: str | None = None
    """Box source vlm: the model name the endpoint serves (e.g. ``llava-hf/llava-v1.6-34b-hf``)."""
    box_cache: str | None = None
    """Box source vlm: JSONL response cache (default ``~/.cache/rgtools/vlm_boxes.jsonl``)."""
    box_prompt: str | None = None
    """Box source vlm: prompt file (default the bundled ``prompts/box/box.v1.yaml``)."""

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
        if not (math.isfinite(self.relevance_weight) and self.relevance_weight >= 0):
            raise ConfigError(f"--relevance-weight: expected a finite weight ≥ 0, got {self.relevance_weight}")
        if self.relevance_weight > 0 and self.fusion == "concat":
            raise ConfigError("--relevance-weight supervises the relevance map, which --fusion concat does not "
                              "have: use --fusion attention or gated")
        if self.key_coords and self.fusion == "concat":
            raise ConfigError("--key-coords gives the relevance key the cells' positions, and --fusion concat has "
                              "no relevance map: use --fusion attention or gated")
        if self.key_features not in ("deep", "middle", "local"):
            raise ConfigError(f"--key-features: expected deep, middle or local, got {self.key_features!r}")
        if self.key_features != "deep" and self.fusion == "concat":
            raise ConfigError(f"--key-features {self.key_features} chooses what the relevance key reads, and --fusion concat has "
                              "no relevance map: use --fusion attention or gated")
        if not isinstance(self.verify_names, int) or self.verify_names < 0 or self.verify_names == 1:
            raise ConfigError(f"--verify-names: expected 0 (off) or a candidate count ≥ 2, got {self.verify_names!r}")
        if self.verify_names and (self.name != "reasoning-grconvnet" or self.backend != "offline"
                                  or self.fusion == "concat"):
            raise ConfigError("--verify-names checks candidate names against the relevance map: it needs "
                              "--model reasoning-grconvnet with the offline backend and --fusion attention or gated")
        if not (math.isfinite(self.verify_weight) and self.verify_weight >= 0):
            raise ConfigError(f"--verify-weight: expected a finite weight ≥ 0, got {self.verify_weight}")
        if not (math.isfinite(self.name_weight) and self.name_weight >= 0):
            raise ConfigError(f"--name-weight: expected a finite weight ≥ 0, got {self.name_weight}")
        if self.name_weight > 0 and self.name != "text-grconvnet":
            raise ConfigError("--name-weight trains the text model's feature to name its target: it needs "
                              "--model text-grconvnet (the reasoning model names its target with its text loss)")
        if not 0.0 <= self.dropout < 1.0:
            raise ConfigError(f"--dropout: expected a probability in [0, 1), got {self.dropout}")
        for flag, value, allowed in (("--depth-fill", self.depth_fill, DEPTH_FILLS),
                                     ("--llava-template", self.llava_template, LLAVA_TEMPLATES),
                                     ("--box-source", self.box_source, BOX_SOURCES),
                                     ("--part-box", self.part_box, PART_BOXES),
                                     ("--fusion", self.fusion, FUSIONS)):
            if value not in allowed:
                raise ConfigError(f"{flag}: expected one of {', '.join(allowed)}, got {value!r}")
        if self.name == "vlm-bbox-grconvnet" and self.box_source == "vlm" and not (self.box_base_url
                                                                                   and self.box_model):
            raise ConfigError("--box-source vlm needs --box-base-url URL and --box-model NAME (an OpenAI-compatible "
                              "vision endpoint, e.g. `vllm serve llava-hf/llava-v1.6-34b-hf`)")
        return self

    @property
    def relevance_loss(self) -> bool:
        """Whether training adds the relevance-map loss (a language model with a relevance map and λr > 0),
        and so needs the reader's target masks."""
        return self.relevance_weight > 0 and self.fusion != "concat" and self.name in ("text-grconvnet",
                                                                                       "reasoning-grconvnet")

    @property
    def in_channels(self) -> int:
        return 3 * self.use_rgb + 1 * self.use_depth

    @property
    def label(self) -> str:
        """Row label of the paper-style tables, naming what ran (:func:`rgtools.models.names.display_name`)."""
        from rgtools.models import names  # names.py reads this config: imported on use

        return names.display_name(self)

    def to_dict(self) -> dict:
        return asdict(self)

    @classmethod
    def from_dict(cls, data: dict) -> ModelConfig:
        if data.get("name") == "vlm-bbox-grconvnet" and "part_box" not in data:
            data = {**data, "part_box": "part"}  # saved before the option: the box predictor learned part boxes
        known = {f.name for f in fields(cls)}
        data = dict(data)
        data.setdefault("reasoner_image", False)  # saved before the option existed: the text-only decoder
        data.setdefault("reasoner_token_readout", False)  # saved before the option: h_avg of the states alone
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
    """Clip the gradient norm to this value (0: off); each of the model's ``clip_groups`` separately (a
    reasoning model: its backend, and its projection + GR-ConvNet)."""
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
    """Text-only steps on the split's (instruction, target name) pairs before the joint training (batches of 32;
    no images, a fraction of a second a step on a CPU): ``reasoning-grconvnet`` with the offline backend trains
    its decoder to name the target, ``text-grconvnet`` with ``--name-weight`` its projection and name classifier."""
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
    instruct_turns: Literal["first", "all"] = "first"
    """Turns of each LLaVA-Instruct conversation: ``first`` (one human/gpt pair) or ``all``."""
    instruct_max_tokens: int = 256
    """Cut each LLaVA-Instruct answer at this many tokens (0: no cut)."""
    instruct_limit: int = 0
    """Use a random subset of at most this many conversations of ``instruct_json`` (0: all; the paper: 50k)."""
    log_every: int = 10
    """Log the running loss every this many steps."""

    def validate(self) -> TrainConfig:
        self.model.validate()
        if not self.data:
            raise ConfigError("--data: a shard folder is required")
        if self.instructions_per_target < 0 or self.text_warmup_steps < 0:
            raise ConfigError(f"--instructions-per-target and --text-warmup-steps must be ≥ 0, got "
                              f"{self.instructions_per_target}, {self.text_warmup_steps}")
        if self.text_warmup_steps and self.model.name == "text-grconvnet" and not self.model.name_weight:
            raise ConfigError("--text-warmup-steps trains text-grconvnet's name classifier: give --name-weight too")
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
        if self.instruct_turns not in ("first", "all") or self.instruct_max_tokens < 0:
            raise ConfigError(f"--instruct-turns first|all and --instruct-max-tokens ≥ 0, got {self.instruct_turns!r}, "
                              f"{self.instruct_max_tokens}")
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
