"""The paper's reasoning backend: LLaVA (``LlavaForConditionalGeneration`` from a local folder) + LoRA.

* LoRA (peft) of rank ``lora_rank`` (the paper: 64) on every linear layer of the language model
  (``q/k/v/o_proj``, ``gate/up/down_proj``) and on the multimodal projector (``linear_1``, ``linear_2``);
  the vision tower stays frozen. ``[SPT]`` is added as a special token (asserted to be one id) and its
  input-embedding and output (``lm_head``) rows are trainable, so the model can generate it.
* Prompt (``llava_template``): ``v1``, LLaVA-1.5's ``USER: … ASSISTANT:`` conversation (what the llava-hf
  checkpoints were tuned on; the default), or ``v0``, the original LLaVA's ``conv_llava_v0`` (the paper's
  LLaVA-v0-7B; a system line and ``###`` separators)::

      v1: USER: <image>\\n{instruction} ASSISTANT: [SPT] {target name} [SPT]</s>
      v0: {V0_SYSTEM}###Human: <image>\\n{instruction}###Assistant: [SPT] {target name} [SPT]</s>

  ``<image>`` is expanded to the number of patch features (image_size / patch_size)² (+1 with the
  ``full`` feature strategy) before the forward pass, as the HF processor does; the prompt has label −100.
* ``h_avg``: the mean of ``hidden_states[-1]`` over the target-name tokens between the two ``[SPT]``
  (same-position rule, :mod:`rgtools.models.reasoning`).
* The RGB crop is resized to the vision tower's input size and normalised with the processor's mean/std
  (``preprocessor_config.json``; CLIP's otherwise). Depth never enters the VLM.

The checkpoint stores only the LoRA matrices, the ``[SPT]`` rows and the rest of the grasp model; the
base weights are reloaded from ``llava_path``. :class:`InstructMixer` reads LLaVA-Instruct-style
conversations (``[{"image": "rel/path.jpg", "conversations": [{"from": "human", "value": "<image>\\n…"},
{"from": "gpt", "value": "…"}, …]}, …]``) for the optional mixing during the first two epochs.
"""

from __future__ import annotations

import json
import logging
import random
from pathlib import Path

import torch
import torch.nn.functional as F
from torch import nn

from rgtools._optional import require
from rgtools.errors import ConfigError, DataError
from rgtools.models.reasoning import SPT, answer_text, masked_mean, name_mask

log = logging.getLogger(__name__)

CLIP_MEAN = (0.48145466, 0.4578275, 0.40821073)
CLIP_STD = (0.26862954, 0.26130258, 0.27577711)
IMAGE_TOKEN = "<image>"
#: System line of LLaVA's ``conv_llava_v0`` template.
V0_SYSTEM = ("A chat between a curious human and an artificial intelligence assistant. The assistant gives helpful, "
             "detailed, and polite answers to the human's questions.")
#: ``{template: (prompt with image, prompt without image)}``; ``{q}`` is the instruction or question.
TEMPLATES = {
    "v1": ("USER: " + IMAGE_TOKEN + "\n{q} ASSISTANT:", "USER: {q} ASSISTANT:"),
    "v0": (V0_SYSTEM + "###Human: " + IMAGE_TOKEN + "\n{q}###Assistant:", V0_SYSTEM + "###Human: {q}###Assistant:"),
}
#: The prompt of a later turn of a multi-turn conversation (after the first answer and its end token).
NEXT_TURN = {"v1": "USER: {q} ASSISTANT:", "v0": "###Human: {q}###Assistant:"}
#: PEFT full-matches this against module names: all linear layers of the LLM and the projector.
LORA_TARGETS = (r"(.*language_model.*\.(q_proj|k_proj|v_proj|o_proj|gate_proj|up_proj|down_proj))"
                r"|(.*multi_modal_projector\.linear_\d+)")


class LlavaReasoner(nn.Module):
    """LLaVA + LoRA that answers ``[SPT] name [SPT]``; same interface as the offline reasoner."""

    frozen_prefixes = ("model.",)

    def __init__(self, model: nn.Module, tokenizer, *, lora_rank: int = 64, lora_alpha: int = 128,
                 lora_dropout: float = 0.05, max_answer_tokens: int = 16, image_mean=CLIP_MEAN, image_std=CLIP_STD,
                 template: str = "v1"):
        super().__init__()
        peft = require("peft")
        if template not in TEMPLATES:
            raise ConfigError(f"--llava-template: expected one of {', '.join(TEMPLATES)}, got {template!r}")
        self.template = template
        if tokenizer.pad_token_id is None:
            tokenizer.pad_token = tokenizer.unk_token or tokenizer.eos_token
        added = [t for t in (IMAGE_TOKEN, SPT) if t not in tokenizer.get_vocab()]
        if added:
            tokenizer.add_special_tokens({"additional_special_tokens": added})
        ids = tokenizer(SPT, add_special_tokens=False)["input_ids"]
        if len(ids) != 1:
            raise ConfigError(f"the LLaVA tokenizer encodes {SPT} as {ids}; expected exactly one id")
        self.spt_id = ids[0]
        self.image_id = tokenizer.convert_tokens_to_ids(IMAGE_TOKEN)
        if model.get_input_embeddings().weight.shape[0] < len(tokenizer):
            model.resize_token_embeddings(len(tokenizer))
        model.config.image_token_index = self.image_id
        if hasattr(model.config, "image_token_id"):
            model.config.image_token_id = self.image_id
        vision = model.config.vision_config
        self.vision_size = int(vision.image_size)
        self.num_image_tokens = (vision.image_size // vision.patch_size) ** 2 + (
            model.config.vision_feature_select_strategy == "full")
        lora = peft.LoraConfig(r=lora_rank, lora_alpha=lora_alpha, lora_dropout=lora_dropout, bias="none",
                               target_modules=LORA_TARGETS,
                               trainable_token_indices={"embed_tokens": [self.spt_id], "lm_head": [self.spt_id]})
        self.model = peft.get_peft_model(model, lora)
        self.tokenizer = tokenizer
        self.hidden_dim = int(model.config.text_config.hidden_size)
        self.max_answer_tokens = max_answer_tokens
        self.register_buffer("image_mean", torch.tensor(image_mean).view(1, 3, 1, 1), persistent=False)
        self.register_buffer("image_std", torch.tensor(image_std).view(1, 3, 1, 1), persistent=False)
        self.eos_id = tokenizer.eos_token_id
        self.pad_id = tokenizer.pad_token_id

    @classmethod
    def from_pretrained(cls, path: str | Path, cfg) -> LlavaReasoner:
        """Load a local LLaVA checkpoint folder (never downloads)."""
        transformers = require("transformers")
        path = Path(path)
        if not (path / "config.json").is_file():
            raise ConfigError(f"--llava-path {path}: no config.json (expected a local LlavaForConditionalGeneration)")
        tokenizer = transformers.AutoTokenizer.from_pretrained(str(path), local_files_only=True)
        model = transformers.LlavaForConditionalGeneration.from_pretrained(str(path), local_files_only=True)
        mean, std = CLIP_MEAN, CLIP_STD
        pre = path / "preprocessor_config.json"
        if pre.is_file():
            doc = json.loads(pre.read_text(encoding="utf-8"))
            mean, std = tuple(doc.get("image_mean", mean)), tuple(doc.get("image_std", std))
        return cls(model, tokenizer, lora_rank=cfg.lora_rank, lora_alpha=cfg.lora_alpha,
                   lora_dropout=cfg.lora_dropout, max_answer_tokens=cfg.max_answer_tokens, image_mean=mean,
                   image_std=std, template=getattr(cfg, "llava_template", "v1"))

    # -- inputs -------------------------------------------------------------------------------------
    def pixel_values(self, rgb: torch.Tensor) -> torch.Tensor:
        """(B, 3, S, S) in [0, 1] → normalised (B, 3, V, V) for the vision tower."""
        x = F.interpolate(rgb.float(), size=(self.vision_size, self.vision_size), mode="bilinear",
                          align_corners=False, antialias=True)
        dtype = next(self.model.parameters()).dtype
        return ((x - self.image_mean) / self.image_std).to(dtype)

    def prompt_ids(self, instruction: str, with_image: bool = True) -> list[int]:
        with_img, without = TEMPLATES[self.template]
        text = (with_img if with_image else without).format(q=instruction)
        ids = self.tokenizer(text, add_special_tokens=True)["input_ids"]
        out = []
        for i in ids:
            out.extend([self.image_id] * self.num_image_tokens if i == self.image_id else [i])
        return out

    def _pad(self, rows: list[list[int]], left: bool = False) -> tuple[torch.Tensor, torch.Tensor]:
        width = max(len(r) for r in rows)
        ids = torch.full((len(rows), width), self.pad_id, dtype=torch.long)
        att = torch.zeros((len(rows), width), dtype=torch.long)
        for i, r in enumerate(rows):
            sl = slice(width - len(r), width) if left else slice(0, len(r))
            ids[i, sl] = torch.tensor(r)
            att[i, sl] = 1
        device = self.image_mean.device
        return ids.to(device), att.to(device)

    # -- API shared with the offline reasoner -----------------------------------------------------------
    def _sequences(self, instructions, answers):
        rows, labels = [], []
        for instr, ans in zip(instructions, answers, strict=True):
            p = self.prompt_ids(instr)
            a = self.tokenizer(ans, add_special_tokens=False)["input_ids"] + [self.eos_id]
            rows.append(p + a)
            labels.append([-100] * len(p) + a)
        ids, att = self._pad(rows)
        lab = torch.full_like(ids, -100)
        for i, r in enumerate(labels):
            lab[i, : len(r)] = torch.tensor(r)
        return ids, att, lab

    def teacher_forced(self, batch: dict) -> tuple[torch.Tensor, torch.Tensor]:
        answers = [answer_text(n) for n in batch["target_name"]]
        ids, att, labels = self._sequences(list(batch["instruction"]), answers)
        out = self.model(input_ids=ids, attention_mask=att, pixel_values=self.pixel_values(batch["rgb"]),
                         labels=labels, output_hidden_states=True)
        states = out.hidden_states[-1]
        mask, _ = name_mask(ids, self.spt_id)
        return out.loss, masked_mean(states.float(), mask, labels != -100)

    @torch.no_grad()
    def generate(self, batch: dict) -> tuple[list[str], torch.Tensor, list[bool]]:
        prompts = [self.prompt_ids(t) for t in batch["instruction"]]
        ids, att = self._pad(prompts, left=True)
        pixels = self.pixel_values(batch["rgb"])
        seq = self.model.generate(input_ids=ids, attention_mask=att, pixel_values=pixels,
                                  max_new_tokens=self.max_answer_tokens, do_sample=False,
                                  pad_token_id=self.pad_id, eos_token_id=self.eos_id)
        gen = seq[:, ids.shape[1]:]
        gen_att = torch.ones_like(gen)
        if self.eos_id is not None:  # nothing after the first end-of-sequence token
            ended = torch.cumsum((gen == self.eos_id).long(), dim=1) - (gen == self.eos_id).long()
            gen_att = (ended == 0).long()
        full = torch.cat([ids, gen], dim=1)
        full_att = torch.cat([att, gen_att], dim=1)
        out = self.model(input_ids=full, attention_mask=full_att, pixel_values=pixels, output_hidden_states=True)
        states = out.hidden_states[-1][:, ids.shape[1]:].float()
        mask, ok = name_mask(torch.where(gen_att.bool(), gen, self.pad_id), self.spt_id)
        names = [self.tokenizer.decode(gen[i][mask[i]].tolist(), skip_special_tokens=True).strip()
                 for i in range(len(gen))]
        return names, masked_mean(states, mask, gen_att.bool()), ok.tolist()

    def set_frozen(self, frozen: bool) -> None:
        """Freeze (from the third epoch) or unfreeze the LoRA matrices and the [SPT] rows."""
        for name, p in self.model.named_parameters():
            if self._trainable(name):
                p.requires_grad_(not frozen)

    @staticmethod
    def _trainable(name: str) -> bool:
        return "lora_" in name or "trainable_tokens" in name

    def persistent_key(self, key: str) -> bool:
        """Whether a state-dict key (relative to this module) goes into the checkpoint."""
        return not key.startswith("model.") or self._trainable(key)

    def instruct_sequence(self, turns: list[tuple[str, str]], *, with_image: bool, max_answer_tokens: int = 256
                          ) -> tuple[list[int], list[int]]:
        """Token ids and labels (−100 on prompts) of a conversation's (question, answer) turns.

        The first turn uses the full template (with the image when there is one), later turns
        :data:`NEXT_TURN`; every answer ends with the end-of-sequence token. ``max_answer_tokens`` cuts each
        answer (0: no cut).
        """
        ids: list[int] = []
        labels: list[int] = []
        for j, (question, answer) in enumerate(turns):
            question = question.replace(IMAGE_TOKEN, "").strip()
            if j == 0:
                p = self.prompt_ids(question, with_image=with_image)
            else:
                p = self.tokenizer(NEXT_TURN[self.template].format(q=question), add_special_tokens=False)["input_ids"]
            a = self.tokenizer(answer, add_special_tokens=False)["input_ids"]
            a = (a[:max_answer_tokens] if max_answer_tokens > 0 else a) + [self.eos_id]
            ids += p + a
            labels += [-100] * len(p) + a
        return ids, labels

    def instruct_loss(self, items: list[dict], max_answer_tokens: int = 256) -> torch.Tensor:
        """Text loss on LLaVA-Instruct-style conversations (one forward per item): every turn the mixer kept
        (``turns``; the first one by default), each answer cut at ``max_answer_tokens`` (0: no cut)."""
        import cv2

        losses = []
        for item in items:
            pixels = None
            if item.get("image"):
                img = cv2.imread(str(item["image"]), cv2.IMREAD_COLOR)
                if img is None:
                    raise DataError(item["image"], "instruct image is not readable")
                rgb = torch.from_numpy(cv2.cvtColor(img, cv2.COLOR_BGR2RGB).transpose(2, 0, 1).copy())
                pixels = self.pixel_values(rgb[None].float().div(255.0).to(self.image_mean.device))
            turns = item.get("turns") or [(item["question"], item["answer"])]
            seq, lab = self.instruct_sequence(turns, with_image=pixels is not None,
                                              max_answer_tokens=max_answer_tokens)
            ids, att = self._pad([seq])
            labels = torch.tensor([lab], device=ids.device)
            out = self.model(input_ids=ids, attention_mask=att, pixel_values=pixels, labels=labels)
            losses.append(out.loss)
        return torch.stack(losses).mean()


class InstructMixer:
    """Random LLaVA-Instruct-style (image, question, answer) items from a JSON file.

    ``turns="first"`` keeps each conversation's first human/gpt pair (short sequences, bounded memory);
    ``"all"`` keeps every consecutive human → gpt pair, as LLaVA's own training on multi-round conversations.
    """

    def __init__(self, path: str | Path, seed: int = 0, turns: str = "first"):
        if turns not in ("first", "all"):
            raise ConfigError(f"--instruct-turns: expected first or all, got {turns!r}")
        path = Path(path)
        try:
            doc = json.loads(path.read_text(encoding="utf-8"))
        except (OSError, ValueError) as exc:
            raise DataError(path, f"expected a JSON list of conversations ({exc})") from exc
        self.items = []
        for n, entry in enumerate(doc if isinstance(doc, list) else []):
            conv = entry.get("conversations", []) if isinstance(entry, dict) else []
            pairs = [(conv[i]["value"], conv[i + 1]["value"]) for i in range(len(conv) - 1)
                     if conv[i].get("from") == "human" and conv[i + 1].get("from") == "gpt"]
            if not pairs:
                raise DataError(path, f"entry {n}: needs a human turn followed by a gpt turn in 'conversations'")
            pairs = pairs if turns == "all" else pairs[:1]
            image = entry.get("image")
            self.items.append({"image": str(path.parent / image) if image else None, "question": pairs[0][0],
                               "answer": pairs[0][1], "turns": pairs})
        if not self.items:
            raise DataError(path, "no conversations found (expected a non-empty JSON list)")
        self.rng = random.Random(seed)

    def sample(self, n: int) -> list[dict]:
        return [self.rng.choice(self.items) for _ in range(max(1, n))]
