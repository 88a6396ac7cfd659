"""The four bundled models behind one interface, and :func:`build_model`.

Every model takes a collated batch (``rgtools.data.collate``: ``rgb`` (B, 3, S, S), ``depth``
(B, 1, S, S), ``maps`` (B, 4, S, S), ``instruction``, ``target_name``, ``bbox`` (B, 4), …) and offers

* ``training_loss(batch, epoch)`` → (loss, {name: float}): λt·Ltext + λg·Lgrasp (+ the box loss of the
  modular baseline);
* ``infer(batch)`` → :class:`Inference`: the four predicted maps and, for reasoning models, the
  generated target names;
* ``persistent_state()`` / ``load_persistent_state()``: the weights a checkpoint stores (frozen
  encoders loaded from their own source are left out).
"""

from __future__ import annotations

from dataclasses import dataclass

import torch
import torch.nn.functional as F
from torch import nn

from rgtools.errors import ConfigError
from rgtools.models.baselines import TrainedBoxPredictor, VLMBoxSource, box_mask
from rgtools.models.config import ModelConfig
from rgtools.models.fusion import TargetProjection
from rgtools.models.grconvnet import GRConvNet, grasp_loss, prepare_input, relevance_loss
from rgtools.models.names import box_source_name, display_name, text_encoder_name  # noqa: F401  (re-exported)
from rgtools.models.text import build_text_encoder


@dataclass
class Inference:
    """What a model predicts for a batch (tensors on the CPU)."""

    maps: torch.Tensor
    """(B, 4, S, S) float32 quality, cos 2θ, sin 2θ, width (masked to the box for the bbox baseline)."""
    texts: list[str] | None = None
    """Generated target names (reasoning models), else None."""
    text_ok: list[bool] | None = None
    """Whether each generated answer had an ``[SPT] … [SPT]`` pair."""
    boxes: torch.Tensor | None = None
    """(B, 4) predicted target boxes (x0, y0, x1, y1) in crop pixels (bbox baseline), else None."""
    box_ok: list[bool] | None = None
    """Box source ``vlm``: whether the endpoint gave a valid box (False: the whole crop was used)."""


class GraspModel(nn.Module):
    """Base class: the GR-ConvNet grasp module and the input preparation."""

    uses_text = False
    frozen_prefixes: tuple[str, ...] = ()

    def __init__(self, cfg: ModelConfig, cond_dim: int = 0):
        super().__init__()
        self.cfg = cfg
        self.grasp = GRConvNet(cfg.in_channels, cfg.channels, cfg.dropout, cond_dim, cfg.fusion,
                               cfg.key_coords, cfg.key_features)

    def grasp_input(self, batch: dict) -> torch.Tensor:
        return prepare_input(batch["rgb"] if self.cfg.use_rgb else None,
                             batch["depth"] if self.cfg.use_depth else None, self.cfg.depth_fill)

    def target_feature(self, batch: dict, *, train: bool, epoch: int = 0):
        """(f (B, D) or None, text loss or None, texts, text_ok)."""
        return None, None, None, None

    def training_loss(self, batch: dict, epoch: int = 0) -> tuple[torch.Tensor, dict[str, float]]:
        f, text_loss, _, _ = self.target_feature(batch, train=True, epoch=epoch)
        features = self.grasp.encode(self.grasp_input(batch))
        pred, logits = self.grasp.decode_with_relevance(features, f)
        loss, parts = grasp_loss(pred, batch["maps"].float(), self.cfg.quality_weight)
        parts["grasp"] = float(loss.detach())
        if logits is not None and self.cfg.relevance_weight > 0:
            if "mask" not in batch:
                raise ConfigError("--relevance-weight needs each sample's target mask: read the shards with "
                                  "ReasoningGraspDataset(..., masks=True), as `rgtools train` does")
            where = relevance_loss(logits, batch["mask"].to(logits.device))
            parts["relevance"] = float(where.detach())
            loss = loss + self.cfg.relevance_weight * where
        extra = self.auxiliary_losses(batch, features, f, epoch)
        for name, (weight, value) in extra.items():
            parts[name] = float(value.detach())
            loss = loss + weight * value
        if text_loss is not None:
            parts["text"] = float(text_loss.detach())
            if self.lambda_text(epoch) > 0:
                loss = loss + self.lambda_text(epoch) * text_loss
        return loss, parts

    def lambda_text(self, epoch: int) -> float:
        return 0.0

    def auxiliary_losses(self, batch: dict, features: torch.Tensor, f: torch.Tensor | None, epoch: int
                         ) -> dict[str, tuple[float, torch.Tensor]]:
        """Extra training losses on the visual features (:meth:`GRConvNet.encode`) and the fused feature:
        {name: (weight, loss)}. None here; the reasoning model's name verifier adds one."""
        return {}

    def forward(self, batch: dict, epoch: int = 0) -> tuple[torch.Tensor, dict[str, float]]:
        """The training loss (so that DDP wraps it)."""
        return self.training_loss(batch, epoch)

    @torch.no_grad()
    def infer(self, batch: dict) -> Inference:
        f, _, texts, ok = self.target_feature(batch, train=False)
        maps = self.grasp(self.grasp_input(batch), f)
        return Inference(maps=maps.float().cpu(), texts=texts, text_ok=ok)

    def on_epoch_start(self, epoch: int) -> None:
        """Hook for epoch-dependent schedules (the reasoning model freezes its backend)."""

    def clip_groups(self) -> list[list[nn.Parameter]]:
        """The trainable parameters in the groups whose gradient norms are clipped separately
        (``--grad-clip``): one group here."""
        return [[p for p in self.parameters() if p.requires_grad]]

    def persistent_state(self) -> dict[str, torch.Tensor]:
        return {k: v for k, v in self.state_dict().items() if not k.startswith(self.frozen_prefixes)}

    def load_persistent_state(self, state: dict[str, torch.Tensor]) -> None:
        missing, unexpected = self.load_state_dict(state, strict=False)
        missing = [k for k in missing if not k.startswith(self.frozen_prefixes)]
        if missing or unexpected:
            raise KeyError(f"checkpoint does not match the model: missing {missing[:5]}, unexpected "
                           f"{list(unexpected)[:5]}")


class PlainGRConvNet(GraspModel):
    """``grconvnet``: no language (the ablation)."""


class TextGRConvNet(GraspModel):
    """``text-grconvnet``: frozen sentence encoder (MiniLM or CLIP) → projection → fused f."""

    uses_text = True
    frozen_prefixes = ("text_encoder.",)

    def __init__(self, cfg: ModelConfig):
        super().__init__(cfg, cond_dim=cfg.feature_dim)
        self.text_encoder = build_text_encoder(cfg.text_encoder, clip_weights=cfg.clip_weights,
                                               clip_arch=cfg.clip_arch)
        self.project = TargetProjection(self.text_encoder.dim, cfg.feature_dim, hidden=256)
        if cfg.name_weight > 0:
            if not cfg.target_names:
                raise ConfigError("--name-weight needs the names to classify into (ModelConfig.target_names, which "
                                  "`rgtools train` fills in from the export's catalog)")
            self.name_head = nn.Linear(cfg.feature_dim, len(cfg.target_names))
            self._name_index = {name: i for i, name in enumerate(cfg.target_names)}

    def target_feature(self, batch: dict, *, train: bool, epoch: int = 0):
        emb = self.text_encoder(list(batch["instruction"])).to(self.project.net[0].weight.device)
        return self.project(emb), None, None, None

    def warm_up_text(self, pairs: list[tuple[str, str]], steps: int, *, lr: float, seed: int = 0,
                     batch_size: int = 32) -> list[float]:
        """Text-only warm-up of the projection and the name classifier on (instruction, target name) pairs, the
        counterpart of the reasoner's: the name loss alone, batches of ``batch_size`` drawn uniformly, its own Adam
        with a cosine-annealed learning rate. Returns the per-step losses."""
        if not self.cfg.name_weight:
            raise ConfigError("--text-warmup-steps trains text-grconvnet's name classifier: give --name-weight too")
        from rgtools.models.warmup import warm_up

        def name_loss(batch: dict) -> torch.Tensor:
            return self.auxiliary_losses(batch, None, self.target_feature(batch, train=True)[0], 0)["name"][1]

        known = [p for p in pairs if p[1] in self._name_index]
        if pairs and not known:
            raise ConfigError(f"--text-warmup-steps: none of the {len(pairs)} (instruction, target name) pairs names a "
                              f"target of --target-names (e.g. {pairs[0][1]!r}); the export and the names disagree")
        return warm_up(name_loss, [*self.project.parameters(), *self.name_head.parameters()], known, steps, lr=lr,
                       batch_size=batch_size, seed=seed)

    def auxiliary_losses(self, batch: dict, features: torch.Tensor, f: torch.Tensor | None, epoch: int
                         ) -> dict[str, tuple[float, torch.Tensor]]:
        """The name loss (``cfg.name_weight``): cross-entropy of a linear classifier on f against the target's
        name. Every wording of a target then pulls f towards one place, as the reasoner's text loss does for its
        h_avg. Names outside ``cfg.target_names`` are ignored."""
        if not self.cfg.name_weight or f is None:
            return {}
        index = torch.tensor([self._name_index.get(n, -100) for n in batch["target_name"]], device=f.device)
        if not bool((index >= 0).any()):
            return {}
        return {"name": (self.cfg.name_weight, F.cross_entropy(self.name_head(f), index, ignore_index=-100))}


class ReasoningGRConvNet(GraspModel):
    """``reasoning-grconvnet``: a reasoning backend generates ``[SPT] name [SPT]``; the averaged states of
    the name tokens → projection → fused f. λt = 1 for the first two epochs, then λt = 0 and the backend
    (LoRA or the offline decoder) is frozen."""

    uses_text = True
    freeze_epoch = 2  # 0-based: "from the third epoch"

    def __init__(self, cfg: ModelConfig, backend: nn.Module | None = None):
        super().__init__(cfg, cond_dim=cfg.feature_dim)
        if backend is None:
            if cfg.backend == "llava":
                from rgtools.models.llava import LlavaReasoner

                backend = LlavaReasoner.from_pretrained(cfg.llava_path, cfg)
            else:
                from rgtools.models.reasoning import OfflineReasoner

                backend = OfflineReasoner(cfg.decoder_hidden, cfg.decoder_layers, cfg.max_answer_tokens,
                                          image=cfg.reasoner_image, token_readout=cfg.reasoner_token_readout)
        self.reasoner = backend
        self.frozen_prefixes = tuple("reasoner." + p for p in backend.frozen_prefixes)
        self.project = TargetProjection(backend.hidden_dim, cfg.feature_dim)
        #: Target names generation is constrained to (offline backend; None: free greedy decoding).
        self.candidates: list[str] | None = None
        #: Inference fuses the ground-truth answer's states (``rgtools eval --gt-names``, an upper bound).
        self.gt_names = False

    def warm_up_text(self, pairs: list[tuple[str, str]], steps: int, *, lr: float, seed: int = 0) -> list[float]:
        """Text-only warm-up of a backend that needs one (the offline decoder); a no-op for LLaVA."""
        warm_up = getattr(self.reasoner, "warm_up", None)
        return warm_up(pairs, steps, lr=lr, seed=seed) if warm_up is not None else []

    def lambda_text(self, epoch: int) -> float:
        return 1.0 if epoch < self.freeze_epoch else 0.0

    def on_epoch_start(self, epoch: int) -> None:
        self.reasoner.set_frozen(epoch >= self.freeze_epoch)

    def clip_groups(self) -> list[list[nn.Parameter]]:
        """The reasoning backend apart from the grasp path (projection + GR-ConvNet). The text loss's gradient
        lives on the backend, and early in training its norm was up to 7× the grasp path's: one clip over both
        would shrink the grasp module's steps by that factor for as long as λt = 1 (docs/models.md)."""
        backend = [p for p in self.reasoner.parameters() if p.requires_grad]
        grasp_path = [p for n, p in self.named_parameters() if p.requires_grad and not n.startswith("reasoner.")]
        return [g for g in (backend, grasp_path) if g]

    def target_feature(self, batch: dict, *, train: bool, epoch: int = 0):
        if train:
            if epoch >= self.freeze_epoch:
                with torch.no_grad():
                    text_loss, h = self.reasoner.teacher_forced(batch)
            else:
                text_loss, h = self.reasoner.teacher_forced(batch)
            return self.project(h.float()), text_loss, None, None
        if self.gt_names:
            _, h = self.reasoner.teacher_forced(batch)
            return self.project(h.float()), None, None, None
        names, h, ok = self.reasoner.generate(batch, self.candidates) if self.candidates else \
            self.reasoner.generate(batch)
        return self.project(h.float()), None, names, ok

    # -- name verification (cfg.verify_names) ------------------------------------------------------
    def presence_logits(self, features: torch.Tensor, h: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """For N candidate answers' states ``h`` (B, N, H): their fused features f (B, N, D) and the logit that
        each name is in view (B, N), the largest cell of its relevance map over the visual features. (A presence
        key of its own, apart from the fusion's, was measured and scored lower: docs/models.md.)"""
        f = self.project(h.float())
        return f, self.presence(features, f)

    def presence(self, features: torch.Tensor, f: torch.Tensor) -> torch.Tensor:
        """Presence logits (B, N) of N fused features f (B, N, D): the largest cell of each one's relevance map."""
        return self.grasp.relevance_logits(features, f).flatten(2).amax(2)

    def look_alikes(self, batch: dict, count: int) -> list[list[str]] | None:
        """``count`` negatives per sample for the verifier: names of ``cfg.target_names`` that are not in the frame
        (``batch["frame_names"]``), drawn from the eight most similar to the target's name (cosine of their
        frozen MiniLM embeddings), so the verifier learns the look-alikes the reasoner confuses. None when no
        sample has one."""
        if "frame_names" not in batch:
            raise ConfigError("--verify-names needs each sample's frame_names (the reader of rgtools.data gives them)")
        names = list(self.cfg.target_names)
        encoder = self.reasoner.encoder
        with torch.no_grad():
            if getattr(self, "_name_bank", (None,))[0] != names:
                self._name_bank = (names, F.normalize(encoder(names).float(), dim=-1))
            bank = self._name_bank[1]
            similarity = F.normalize(encoder(list(batch["target_name"])).float(), dim=-1) @ bank.T
        out = []
        for i, present in enumerate(batch["frame_names"]):
            absent = torch.tensor([n not in present for n in names], device=similarity.device)
            pool = similarity[i].masked_fill(~absent, float("-inf")).topk(min(8, len(names))).indices
            pool = pool[absent[pool]]
            if len(pool) == 0:
                return None
            pick = pool[torch.randint(len(pool), (count,), device=pool.device)]
            out.append([names[j] for j in pick.tolist()])
        return out

    def auxiliary_losses(self, batch: dict, features: torch.Tensor, f: torch.Tensor | None, epoch: int
                         ) -> dict[str, tuple[float, torch.Tensor]]:
        """The name verifier's loss: binary cross-entropy of the presence logit, the target's name in view and
        K − 1 absent look-alikes out of view (:meth:`look_alikes`)."""
        if not self.cfg.verify_names or f is None:
            return {}
        negatives = self.look_alikes(batch, self.cfg.verify_names - 1)
        if negatives is None:
            return {}
        with torch.set_grad_enabled(torch.is_grad_enabled() and epoch < self.freeze_epoch):
            h = self.reasoner.answer_states(batch, negatives)
        _, absent = self.presence_logits(features, h)
        present = self.presence(features, f[:, None])
        logits = torch.cat([present, absent], dim=1)
        labels = torch.zeros_like(logits)
        labels[:, 0] = 1.0
        # the one positive weighs as much as the K − 1 negatives together
        weights = torch.ones_like(logits)
        weights[:, 0] = logits.shape[1] - 1
        return {"verify": (self.cfg.verify_weight, F.binary_cross_entropy_with_logits(logits, labels, weights))}

    @torch.no_grad()
    def infer(self, batch: dict) -> Inference:
        """As :meth:`GraspModel.infer`; with ``cfg.verify_names`` = K the answer is the one of the K most likely
        candidate names that maximises log p(name | instruction, image) + log σ(presence logit)."""
        if not self.cfg.verify_names or self.gt_names:
            return super().infer(batch)
        candidates = self.candidates or list(self.cfg.target_names)
        if not candidates:
            raise ConfigError("--verify-names needs the candidate names (ModelConfig.target_names, which "
                              "`rgtools train` fills in from the export's catalog)")
        features = self.grasp.encode(self.grasp_input(batch))
        names, logp, h = self.reasoner.rank_answers(batch, candidates, self.cfg.verify_names)
        f, presence = self.presence_logits(features, h)
        best = (logp + F.logsigmoid(presence)).argmax(1)
        rows = torch.arange(len(best), device=best.device)
        maps = self.grasp.decode(features, f[rows, best])
        texts = [names[i][j] for i, j in enumerate(best.tolist())]
        return Inference(maps=maps.float().cpu(), texts=texts, text_ok=[True] * len(texts))

    def persistent_state(self) -> dict[str, torch.Tensor]:
        keep = getattr(self.reasoner, "persistent_key", None)
        state = self.state_dict()
        if keep is None:
            return super().persistent_state()
        return {k: v for k, v in state.items()
                if not k.startswith("reasoner.") or keep(k[len("reasoner."):])}

    def load_persistent_state(self, state: dict[str, torch.Tensor]) -> None:
        keep = getattr(self.reasoner, "persistent_key", None)
        if keep is None:
            return super().load_persistent_state(state)
        missing, unexpected = self.load_state_dict(state, strict=False)
        missing = [k for k in missing if not k.startswith("reasoner.") or keep(k[len("reasoner."):])]
        if missing or unexpected:
            raise KeyError(f"checkpoint does not match the model: missing {missing[:5]}, unexpected "
                           f"{list(unexpected)[:5]}")


class BoxGRConvNet(GraspModel):
    """``vlm-bbox-grconvnet``: a box source (:mod:`rgtools.models.baselines`) → language-free GR-ConvNet predicts
    inside the box. ``cfg.box_source``: ``trained`` (CNN trained on ground-truth boxes, with the frozen text
    encoder), ``vlm`` (zero-shot OpenAI-compatible vision endpoint) or ``gt`` (the ground-truth box)."""

    uses_text = True
    frozen_prefixes = ("text_encoder.",)

    def __init__(self, cfg: ModelConfig, box_source: VLMBoxSource | None = None):
        super().__init__(cfg)
        self.vlm: VLMBoxSource | None = None
        if cfg.box_source == "trained":
            self.text_encoder = build_text_encoder(cfg.text_encoder, clip_weights=cfg.clip_weights,
                                                   clip_arch=cfg.clip_arch)
            self.box_predictor = TrainedBoxPredictor(self.text_encoder.dim, cfg.image_size, cfg.box_cells)
        elif cfg.box_source == "vlm":
            self.vlm = box_source or VLMBoxSource(cfg.box_base_url, cfg.box_model, cache=cfg.box_cache,
                                                  prompt=cfg.box_prompt, part_box=cfg.part_box)

    def _text(self, batch: dict) -> torch.Tensor:
        return self.text_encoder(list(batch["instruction"])).to(self.box_predictor.text[0].weight.device)

    def true_boxes(self, batch: dict) -> torch.Tensor:
        """(B, 4) ground-truth boxes of the configured kind: the object's box for every target with
        ``part_box = "object"`` (the reader's ``object_bbox``), the target's own box (``bbox``) otherwise."""
        if self.cfg.part_box == "object" and "object_bbox" in batch:
            return batch["object_bbox"].float()
        if "bbox" not in batch:
            raise ConfigError("box source gt (and training the trained box predictor) needs the dataset's "
                              "ground-truth boxes; a single image has none (use --box-source trained or vlm)")
        return batch["bbox"].float()

    def training_loss(self, batch: dict, epoch: int = 0) -> tuple[torch.Tensor, dict[str, float]]:
        loss, parts = super().training_loss(batch, epoch)
        if self.cfg.box_source != "trained":
            return loss, parts
        box = self.box_predictor.loss(batch["rgb"].float(), self._text(batch), self.true_boxes(batch))
        parts["box"] = float(box.detach())
        return loss + box, parts

    @torch.no_grad()
    def boxes(self, batch: dict) -> tuple[torch.Tensor, list[bool] | None]:
        """(B, 4) target boxes in crop pixels from the configured source, and (vlm) whether each was answered."""
        if self.cfg.box_source == "trained":
            return self.box_predictor.predict(batch["rgb"].float(), self._text(batch)), None
        if self.cfg.box_source == "vlm":
            return self.vlm(batch["rgb"], list(batch["instruction"]))
        return self.true_boxes(batch).to(batch["rgb"].device), None

    @torch.no_grad()
    def infer(self, batch: dict) -> Inference:
        boxes, ok = self.boxes(batch)
        maps = self.grasp(self.grasp_input(batch))
        inside = box_mask(boxes.to(maps.device), maps.shape[-1])
        q = maps[:, 0]
        floor = q.amin(dim=(1, 2), keepdim=True) - 1.0
        maps = maps.clone()
        maps[:, 0] = torch.where(inside, q, floor)
        return Inference(maps=maps.float().cpu(), boxes=boxes.cpu(), box_ok=ok)

    def load_persistent_state(self, state: dict[str, torch.Tensor]) -> None:
        # Checkpoints written before the rename call the box predictor "grounder".
        state = {("box_predictor." + k[len("grounder."):] if k.startswith("grounder.") else k): v
                 for k, v in state.items()}
        super().load_persistent_state(state)


def build_model(cfg: ModelConfig) -> GraspModel:
    """The model named by ``cfg.name`` (validated first)."""
    cfg.validate()
    if cfg.name == "grconvnet":
        return PlainGRConvNet(cfg)
    if cfg.name == "text-grconvnet":
        return TextGRConvNet(cfg)
    if cfg.name == "reasoning-grconvnet":
        return ReasoningGRConvNet(cfg)
    return BoxGRConvNet(cfg)
