"""The paper's modular baseline "LLaVA → GR-ConvNet": a box source gives the target's bounding box, and a
language-free GR-ConvNet predicts grasps inside it.

Box sources (``ModelConfig.box_source``):

* ``trained`` — :class:`TrainedBoxPredictor`, a small CNN trained in-domain on ground-truth boxes: the RGB
  crop, the frozen instruction embedding tiled and concatenated on its (S/cells)² grid, and per-cell heads for
  a centre logit and the box size. The centre is the cell with the highest logit (soft-argmax during
  training), the size the sigmoid of that cell's size output. Trained side by side with the grasp network
  (box loss + grasp loss) but with no shared gradient, so the baseline stays modular. Much stronger than the
  paper's zero-shot LLaVA, because it has seen the dataset's boxes.
* ``vlm`` — :class:`VLMBoxSource`, the paper's setup: any vision-language model behind an OpenAI-compatible
  chat endpoint (vLLM, llama.cpp, Ollama, a hosted API) is shown the crop and the instruction and asked,
  zero-shot, for the target's box in pixel coordinates (``prompts/box/box.v1.yaml``). Responses are cached
  like the instruction generator's (:class:`rgtools.instructions.client.ResponseCache`), so re-running an
  evaluation costs no request.
* ``gt`` — the ground-truth box: an upper bound on what any box source can give this grasp network.

Which box: an object target uses its object's box. A part target uses the whole object's box with
``part_box = "object"`` (the default; the paper prompts LLaVA for "a bounding box of the target object") or the
part's own box with ``part_box = "part"`` (the box the trained predictor learned before this option existed).
"""

from __future__ import annotations

import base64
import json
import logging
import os
import re
from pathlib import Path

import numpy as np
import torch
import torch.nn.functional as F
from torch import nn

from rgtools.errors import ConfigError
from rgtools.resources import prompts_dir

log = logging.getLogger(__name__)


class TrainedBoxPredictor(nn.Module):
    """The ``trained`` box source: instruction embedding + RGB → target box (B, 4) as (x0, y0, x1, y1) in crop
    pixels, a CNN trained on the dataset's ground-truth boxes.

    Parameters
    ----------
    text_dim : int
        Size of the instruction embedding.
    image_size : int
        S.
    cells : int
        Stride of the prediction grid (S / cells cells per side; 8 → 28 × 28 at 224 px).
    width : int
        Channel width of the CNN.
    """

    def __init__(self, text_dim: int, image_size: int, cells: int = 8, width: int = 32):
        super().__init__()
        self.image_size = image_size
        self.cells = cells
        layers, c_in, stride = [], 3, 1
        while stride < cells:
            layers += [nn.Conv2d(c_in, width, 3, stride=2, padding=1), nn.BatchNorm2d(width), nn.ReLU()]
            c_in, stride = width, stride * 2
        layers += [nn.Conv2d(c_in, width, 3, padding=1), nn.BatchNorm2d(width), nn.ReLU()]
        self.cnn = nn.Sequential(*layers)
        self.text = nn.Sequential(nn.Linear(text_dim, width), nn.ReLU())
        self.head = nn.Sequential(nn.Conv2d(2 * width, width, 3, padding=1), nn.ReLU(),
                                  nn.Conv2d(width, width, 3, padding=1), nn.ReLU(), nn.Conv2d(width, 3, 1))

    def forward(self, rgb: torch.Tensor, text: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """Per-cell centre logits (B, G, G) and box sizes (B, 2, G, G) as fractions of S."""
        feat = self.cnn(rgb - 0.5)
        t = self.text(text)[:, :, None, None].expand(-1, -1, feat.shape[2], feat.shape[3])
        out = self.head(torch.cat([feat, t], dim=1))
        return out[:, 0], torch.sigmoid(out[:, 1:])

    def _grid(self, g: int, device) -> torch.Tensor:
        centres = (torch.arange(g, device=device, dtype=torch.float32) + 0.5) / g
        return centres

    def loss(self, rgb: torch.Tensor, text: torch.Tensor, boxes: torch.Tensor) -> torch.Tensor:
        """Cross-entropy of the centre cell + L1 of the normalised (cx, cy, w, h) at the soft-argmax."""
        logits, sizes = self(rgb, text)
        b, g, _ = logits.shape
        s = float(self.image_size)
        boxes = boxes.float() / s
        cxy = (boxes[:, :2] + boxes[:, 2:]) / 2
        wh = (boxes[:, 2:] - boxes[:, :2]).clamp(min=0)
        cell = (cxy.clamp(0, 1 - 1e-6) * g).long()
        target = cell[:, 1] * g + cell[:, 0]
        ce = F.cross_entropy(logits.reshape(b, -1), target)
        prob = logits.reshape(b, -1).softmax(-1).view(b, g, g)
        grid = self._grid(g, logits.device)
        pred_cx = (prob.sum(1) * grid).sum(-1)
        pred_cy = (prob.sum(2) * grid).sum(-1)
        pred_wh = (sizes * prob[:, None]).sum((2, 3))
        l1 = (pred_cx - cxy[:, 0]).abs() + (pred_cy - cxy[:, 1]).abs() + (pred_wh - wh).abs().sum(1)
        return ce + l1.mean()

    @torch.no_grad()
    def predict(self, rgb: torch.Tensor, text: torch.Tensor) -> torch.Tensor:
        """(B, 4) boxes (x0, y0, x1, y1) in crop pixels."""
        logits, sizes = self(rgb, text)
        b, g, _ = logits.shape
        best = logits.reshape(b, -1).argmax(-1)
        row, col = best // g, best % g
        grid = self._grid(g, logits.device)
        cx, cy = grid[col], grid[row]
        wh = sizes[torch.arange(b), :, row, col]
        half = wh / 2
        box = torch.stack([cx - half[:, 0], cy - half[:, 1], cx + half[:, 0], cy + half[:, 1]], dim=1)
        return box.clamp(0, 1) * self.image_size


def box_mask(boxes: torch.Tensor, size: int, margin: float = 0.1) -> torch.Tensor:
    """(B, S, S) bool: pixels inside each box (x0, y0, x1, y1), grown by ``margin`` of its size per side."""
    boxes = boxes.float()
    wh = (boxes[:, 2:] - boxes[:, :2]).clamp(min=1.0)
    lo = boxes[:, :2] - margin * wh
    hi = boxes[:, 2:] + margin * wh
    coords = torch.arange(size, device=boxes.device, dtype=torch.float32)
    in_x = (coords[None] >= lo[:, 0:1]) & (coords[None] <= hi[:, 0:1])
    in_y = (coords[None] >= lo[:, 1:2]) & (coords[None] <= hi[:, 1:2])
    return in_y[:, :, None] & in_x[:, None, :]


#: The box predictor's name before it said what it is (kept for imports of earlier code).
BoxGrounder = TrainedBoxPredictor

DEFAULT_BOX_PROMPT = prompts_dir() / "box" / "box.v1.yaml"
_NUMBER = re.compile(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?")


def default_box_cache() -> Path:
    """``$XDG_CACHE_HOME/rgtools/vlm_boxes.jsonl`` (``~/.cache`` without it)."""
    root = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(root) / "rgtools" / "vlm_boxes.jsonl"


def parse_box(text: str, width: int, height: int) -> tuple[float, float, float, float]:
    """The box (x0, y0, x1, y1) in pixels of a VLM's answer; ``ValueError`` with a short reason otherwise.

    Accepted: JSON ``{"box": [x0, y0, x1, y1]}`` (also ``bbox`` / ``bounding_box``, or a bare list; a
    Markdown code fence is tolerated), else the first four numbers of the text (LLaVA often answers
    ``[0.12, 0.30, 0.55, 0.71]``). Four values all within [0, 1] are read as fractions of the image size
    (the normalised boxes LLaVA-1.5/1.6 were trained on); corners are sorted and clipped to the image.
    """
    body = text.strip()
    fence = re.match(r"^```(?:json)?\s*(.*?)\s*```$", body, flags=re.S)
    if fence:
        body = fence.group(1)
    values = None
    try:
        doc = json.loads(body)
    except ValueError:
        doc = None
    if isinstance(doc, dict):
        doc = next((doc[k] for k in ("box", "bbox", "bounding_box") if k in doc), None)
    if isinstance(doc, list) and len(doc) == 4 and all(isinstance(v, int | float) for v in doc):
        values = [float(v) for v in doc]
    if values is None:
        numbers = _NUMBER.findall(body)
        if len(numbers) < 4:
            raise ValueError(f"no box in the answer (expected {{\"box\": [x0, y0, x1, y1]}}, got {body[:80]!r})")
        values = [float(v) for v in numbers[:4]]
    if not all(np.isfinite(values)):
        raise ValueError(f"box {values} is not finite")
    if all(0.0 <= v <= 1.0 for v in values):
        values = [values[0] * width, values[1] * height, values[2] * width, values[3] * height]
    x0, x1 = sorted((min(max(values[0], 0.0), width), min(max(values[2], 0.0), width)))
    y0, y1 = sorted((min(max(values[1], 0.0), height), min(max(values[3], 0.0), height)))
    if x1 - x0 < 1.0 or y1 - y0 < 1.0:
        raise ValueError(f"box {values} is empty inside the {width} x {height} image")
    return x0, y0, x1, y1


def png_data_url(rgb: np.ndarray) -> str:
    """(H, W, 3) uint8 RGB → ``data:image/png;base64,…`` (the OpenAI image_url form every server accepts)."""
    import cv2

    ok, buf = cv2.imencode(".png", np.ascontiguousarray(rgb[..., ::-1]))
    if not ok:  # pragma: no cover - cv2 encodes any uint8 image
        raise ValueError("could not encode the crop as PNG")
    return "data:image/png;base64," + base64.b64encode(buf.tobytes()).decode("ascii")


class VLMBoxSource:
    """The ``vlm`` box source: zero-shot boxes from a vision-language model behind an OpenAI-compatible endpoint.

    Parameters
    ----------
    base_url, model : str
        Endpoint (``http://127.0.0.1:8000/v1``) and the model name it serves.
    cache : path, optional
        JSONL response cache (default :func:`default_box_cache`); every answer is kept, valid or not.
    prompt : path, optional
        Prompt file (default ``prompts/box/box.v1.yaml``).
    part_box : "object" | "part"
        Ask for the object (``"object"``) or for the object or part (``"part"``) the instruction means.
    chat : callable, optional
        ``chat(messages, model, params, response_format) -> text`` (default: ``openai_chat(base_url)``).
    max_attempts : int
        Requests per sample before falling back to the whole image (``ok = False``).
    """

    def __init__(self, base_url: str, model: str, *, cache: str | Path | None = None,
                 prompt: str | Path | None = None, part_box: str = "object", chat=None, max_attempts: int = 3,
                 timeout_s: float = 120.0, api_key: str | None = None):
        from rgtools.instructions.client import ResponseCache
        from rgtools.instructions.prompts import load_prompt

        if not base_url or not model:
            raise ConfigError("--box-source vlm needs --box-base-url and --box-model")
        self.base_url, self.model = base_url, model
        self.prompt = load_prompt(prompt or DEFAULT_BOX_PROMPT)
        self.cache = ResponseCache(cache or default_box_cache())
        self.target = "object" if part_box == "object" else "object or object part"
        self.max_attempts = max_attempts
        self._chat, self._timeout, self._api_key = chat, timeout_s, api_key
        self.requests = 0
        self.failures = 0

    def _chat_fn(self):
        if self._chat is None:
            from rgtools.instructions.client import openai_chat

            self._chat = openai_chat(self.base_url, self._api_key, self._timeout)
        return self._chat

    def messages(self, rgb: np.ndarray, instruction: str) -> list[dict]:
        """System + user message (text and the PNG crop) for one sample."""
        h, w = rgb.shape[:2]
        msgs = self.prompt.messages({"instruction": instruction, "width": w, "height": h, "target": self.target})
        msgs[1] = {"role": "user", "content": [{"type": "text", "text": msgs[1]["content"]},
                                               {"type": "image_url", "image_url": {"url": png_data_url(rgb)}}]}
        return msgs

    def box(self, rgb: np.ndarray, instruction: str) -> tuple[tuple[float, float, float, float] | None, str]:
        """``(box in pixels or None, last error)`` for one (H, W, 3) uint8 crop; cache first, then the endpoint."""
        from datetime import UTC, datetime

        from rgtools.instructions.client import cache_key

        h, w = rgb.shape[:2]
        messages = self.messages(rgb, instruction)
        params = dict(self.prompt.params)
        error = ""
        for attempt in range(self.max_attempts):
            key, prompt_sha = cache_key(messages, self.model, params, None)
            entry = self.cache.get(key)
            if entry is None:
                text = self._chat_fn()(messages, self.model, params, None)
                self.requests += 1
                entry = {"key": key, "prompt": self.prompt.ref, "prompt_file_sha256": self.prompt.sha256,
                         "prompt_sha256": prompt_sha, "model": self.model, "params": params, "attempt": attempt,
                         "instruction": instruction, "image_size": [w, h], "response": text,
                         "time": datetime.now(UTC).isoformat(timespec="seconds")}
                self.cache.add(entry)
            try:
                return parse_box(entry["response"], w, h), ""
            except ValueError as exc:
                error = str(exc)
                messages = [*messages, {"role": "assistant", "content": entry["response"]},
                            {"role": "user", "content": f"That answer is not valid ({error}). Reply again with JSON "
                                                        'only: {"box": [x0, y0, x1, y1]} in pixels.'}]
        return None, error

    def __call__(self, rgb: torch.Tensor, instructions: list[str]) -> tuple[torch.Tensor, list[bool]]:
        """(B, 3, S, S) crops in [0, 1] + B instructions → (B, 4) boxes in crop pixels and whether each is the
        model's (False: no valid answer after ``max_attempts``; the box is then the whole crop)."""
        images = (rgb.detach().float().clamp(0, 1) * 255 + 0.5).to(torch.uint8).permute(0, 2, 3, 1).cpu().numpy()
        boxes, ok = [], []
        for img, instruction in zip(images, instructions, strict=True):
            box, error = self.box(img, instruction)
            if box is None:
                self.failures += 1
                log.warning("%s gave no valid box for %r after %d attempts (%s); using the whole image",
                            self.model, instruction, self.max_attempts, error)
                box = (0.0, 0.0, float(img.shape[1]), float(img.shape[0]))
            boxes.append(box)
            ok.append(error == "")
        return torch.tensor(boxes, dtype=torch.float32, device=rgb.device), ok
