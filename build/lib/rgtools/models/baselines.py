"""The paper's modular baseline "LLaVA → GR-ConvNet": a reasoning module outputs the target's bounding
box, and a language-free GR-ConvNet predicts grasps inside it.

No VLM can be downloaded here, so the reasoning module is an offline box grounder trained on CPU: a
small CNN over the RGB crop, the frozen MiniLM embedding of the instruction tiled and concatenated on
its (S/cells)² grid, and per-cell heads for a centre logit and the box size. The box centre is the cell
with the highest logit (soft-argmax during training), its size the sigmoid of that cell's size output.
The two modules are trained side by side (box loss + grasp loss) but never share gradients, which keeps
the baseline modular as in the paper.
"""

from __future__ import annotations

import torch
import torch.nn.functional as F
from torch import nn


class BoxGrounder(nn.Module):
    """Instruction + RGB → target box (B, 4) as (x0, y0, x1, y1) in crop pixels.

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
