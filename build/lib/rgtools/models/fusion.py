"""The projection network f = MLP(h) of the reasoning-grasping paper.

The projected feature is fused into GR-ConvNet by tiling and concatenation after the residual layers
(:meth:`rgtools.models.grconvnet.GRConvNet.decode`).
"""

from __future__ import annotations

import torch
from torch import nn


class TargetProjection(nn.Module):
    """Linear(in → hidden) → ReLU → Linear(hidden → out): h (B, in) → f (B, out)."""

    def __init__(self, in_dim: int, out_dim: int, hidden: int | None = None):
        super().__init__()
        hidden = hidden or in_dim
        self.net = nn.Sequential(nn.Linear(in_dim, hidden), nn.ReLU(), nn.Linear(hidden, out_dim))

    def forward(self, h: torch.Tensor) -> torch.Tensor:
        return self.net(h)
