"""GR-ConvNet (``grconvnet3`` of skumra/robotic-grasping) with an optional fused target feature.

Layers (C = ``channels``, input S×S, S divisible by 4)::

    conv1  Conv 9×9 s1 (in → C) + BN + ReLU         C  × S   × S
    conv2  Conv 4×4 s2 (C → 2C) + BN + ReLU         2C × S/2 × S/2
    conv3  Conv 4×4 s2 (2C → 4C) + BN + ReLU        4C × S/4 × S/4
    res1..res5  ResidualBlock(4C)                   4C × S/4 × S/4
    [fusion: f (B, D) tiled to D × S/4 × S/4 and concatenated → (4C + D) channels;
     ``fusion="attention"``: also a relevance map a = σ(⟨K(x), f⟩ / √D) per cell, the features gated by it
     and a appended → (4C + D + 1) channels; ``fusion="gated"``: as attention, and the quality map
     multiplied by a bilinearly upsampled to S × S; ``key_coords``: K also reads each cell's x, y, x², y², xy;
     ``key_features``: K reads conv3's output (``local``, receptive field 18 px) or res2's (``middle``, 50 px)
     instead of res5's (``deep``, 98 px)]
    conv4  ConvT 4×4 s2 p1 op1 (4C + D → 2C) + BN + ReLU
    conv5  ConvT 4×4 s2 p2 op1 (2C → C) + BN + ReLU
    conv6  ConvT 9×9 s1 p4 (C → C)
    heads  4 × [Dropout →] Conv 2×2 (C → 1): quality, cos 2θ, sin 2θ, width  → 4 × S × S
           (one Dropout per head, so each head sees its own mask, as the reference's dropout_pos/cos/sin/wid)

The fusion follows the reasoning-grasping paper: the target feature is concatenated with the visual
features after the three convolutional and five residual layers, and the concatenation is upsampled by
the transposed convolutions. ``fusion="attention"`` (not the paper's) lets f pick *where*: a 1×1 convolution
K maps each cell of the visual features to a key, its scaled dot product with f through a sigmoid is a
per-cell relevance map a, and the decoder gets ``x · a``, the tiled f and a itself. A tiled vector can only
shift every cell's channels by the same amount, so the concatenation has to learn localisation through the
decoder's ReLUs, which the demo's 1,200 CPU steps do poorly (docs/models.md). With ``key_coords`` the key
also reads the cell's position through x, y and their second-order terms, so the logit can hold a quadratic
in position: a query that carries *where* the target is (the image-aware reasoner's h_avg attended to
positioned image cells) can make a bump there, which a key of translation-equivariant features alone
cannot. With ``key_features="local"`` the key reads conv3's output, whose cells see 18 × 18 px, instead of
res5's, whose cells see 98 px, most of a 128 px crop (``"middle"``: res2's, 50 px). A key that sees the
whole scene can find the target in a training scene by its context (what lies around it, where), and at
this budget often does, which does not carry over to a new scene; a key of local appearance has to say what
the cell itself looks like.
The image features are **not** detached, so the grasp loss trains the encoder too (LGD's
``.detach()`` is a bug we do not copy).
"""

from __future__ import annotations

import numpy as np
import torch
import torch.nn.functional as F
from torch import nn

from rgtools.models.config import FUSIONS


class ResidualBlock(nn.Module):
    """Conv3×3 → BN → ReLU → Conv3×3 → BN, plus the input (no ReLU after the add)."""

    def __init__(self, channels: int):
        super().__init__()
        self.conv1 = nn.Conv2d(channels, channels, 3, padding=1)
        self.bn1 = nn.BatchNorm2d(channels)
        self.conv2 = nn.Conv2d(channels, channels, 3, padding=1)
        self.bn2 = nn.BatchNorm2d(channels)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        y = F.relu(self.bn1(self.conv1(x)))
        return self.bn2(self.conv2(y)) + x


class GRConvNet(nn.Module):
    """GR-ConvNet with ``cond_dim`` extra channels fused after the residual layers.

    Parameters
    ----------
    in_channels : int
        1 (depth), 3 (RGB) or 4 (depth first, then R, G, B).
    channels : int
        C, the channel width (GR-ConvNet default 32).
    dropout : float
        Dropout probability before each head (0 disables).
    cond_dim : int
        D, the size of the fused target feature (0: no language).
    fusion : ``"concat"``, ``"attention"`` or ``"gated"``
        How f enters: tiled and concatenated (the paper), or also as a per-cell relevance map (above).
    key_coords : bool
        The relevance key also reads the cell's position (:func:`cell_coordinates`); attention and gated only.
    key_features : ``"deep"``, ``"middle"`` or ``"local"``
        What the relevance key reads: res5's output, res2's, or conv3's (local appearance); attention and gated
        only. With ``"middle"`` or ``"local"``, :meth:`encode` appends those 4C channels to res5's, and the decoder
        reads the first 4C.
    """

    def __init__(self, in_channels: int = 3, channels: int = 32, dropout: float = 0.0, cond_dim: int = 0,
                 fusion: str = "concat", key_coords: bool = False, key_features: str = "deep"):
        super().__init__()
        if fusion not in FUSIONS:
            raise ValueError(f"fusion must be one of {FUSIONS}, got {fusion!r}")
        c = channels
        self.cond_dim = cond_dim
        self.attend = bool(cond_dim) and fusion in ("attention", "gated")
        self.gate = bool(cond_dim) and fusion == "gated"
        self.key_coords = self.attend and key_coords
        if key_features not in KEY_BLOCKS:
            raise ValueError(f"key_features must be one of {tuple(KEY_BLOCKS)}, got {key_features!r}")
        self.key_local = self.attend and key_features != "deep"
        self.key_blocks = KEY_BLOCKS[key_features]
        self.visual_channels = 4 * c
        self.key = nn.Conv2d(4 * c + len(COORDINATE_TERMS) * self.key_coords, cond_dim, 1) if self.attend else None
        self.conv1 = nn.Sequential(nn.Conv2d(in_channels, c, 9, padding=4), nn.BatchNorm2d(c), nn.ReLU())
        self.conv2 = nn.Sequential(nn.Conv2d(c, 2 * c, 4, stride=2, padding=1), nn.BatchNorm2d(2 * c), nn.ReLU())
        self.conv3 = nn.Sequential(nn.Conv2d(2 * c, 4 * c, 4, stride=2, padding=1), nn.BatchNorm2d(4 * c),
                                   nn.ReLU())
        self.res = nn.Sequential(*[ResidualBlock(4 * c) for _ in range(5)])
        self.conv4 = nn.Sequential(
            nn.ConvTranspose2d(4 * c + cond_dim + self.attend, 2 * c, 4, stride=2, padding=1, output_padding=1),
            nn.BatchNorm2d(2 * c), nn.ReLU())
        self.conv5 = nn.Sequential(
            nn.ConvTranspose2d(2 * c, c, 4, stride=2, padding=2, output_padding=1), nn.BatchNorm2d(c), nn.ReLU())
        self.conv6 = nn.ConvTranspose2d(c, c, 9, stride=1, padding=4)
        # One module per head: independent masks, as the reference (no parameters, so checkpoints are unchanged).
        self.dropouts = nn.ModuleList([nn.Dropout(dropout) if dropout > 0 else nn.Identity() for _ in range(4)])
        self.heads = nn.ModuleList([nn.Conv2d(c, 1, 2) for _ in range(4)])
        for m in self.modules():
            if isinstance(m, nn.Conv2d | nn.ConvTranspose2d):
                nn.init.xavier_uniform_(m.weight, gain=1)

    def encode(self, x: torch.Tensor) -> torch.Tensor:
        """(B, in, S, S) → visual features after res5, (B, 4C, S/4, S/4); with ``key_features`` ``"local"`` or
        ``"middle"``, conv3's or res2's output follows as 4C more channels, (B, 8C, S/4, S/4), for the relevance
        key."""
        shallow = self.res[:self.key_blocks](self.conv3(self.conv2(self.conv1(x))))
        deep = self.res[self.key_blocks:](shallow)
        return torch.cat([deep, shallow], dim=1) if self.key_local else deep

    def decode(self, features: torch.Tensor, cond: torch.Tensor | None = None) -> torch.Tensor:
        """Fuse ``cond`` (B, D) by tiling + concatenation, upsample to the four maps (B, 4, S, S)."""
        return self.decode_with_relevance(features, cond)[0]

    def decode_with_relevance(self, features: torch.Tensor, cond: torch.Tensor | None = None
                              ) -> tuple[torch.Tensor, torch.Tensor | None]:
        """:meth:`decode`, also returning the relevance logits ⟨K(x), f⟩ / √D (B, 1, S/4, S/4) of the
        attention and gated fusions (None for the others), which :func:`relevance_loss` supervises."""
        logits = None
        if self.cond_dim:
            if cond is None or cond.shape != (features.shape[0], self.cond_dim):
                got = None if cond is None else tuple(cond.shape)
                raise ValueError(f"expected a target feature of shape ({features.shape[0]}, {self.cond_dim}), "
                                 f"got {got}")
            cond = cond.to(features.dtype)
            tiled = cond[:, :, None, None].expand(-1, -1, features.shape[2], features.shape[3])
            if self.attend:
                logits = self.relevance_logits(features, cond[:, None])
                relevance = torch.sigmoid(logits)
                deep = features[:, :self.visual_channels]
                features = torch.cat([deep * relevance, tiled, relevance], dim=1)
            else:
                features = torch.cat([features, tiled], dim=1)
        x = _stride1_transposed(self.conv6, self.conv5(self.conv4(features)))
        maps = torch.cat([head(drop(x)) for head, drop in zip(self.heads, self.dropouts, strict=True)], dim=1)
        if self.gate:
            # quality = graspable here × target here: the quality loss trains the relevance map directly
            where = F.interpolate(relevance, size=maps.shape[-2:], mode="bilinear", align_corners=False)
            maps = torch.cat([maps[:, :1] * where, maps[:, 1:]], dim=1)
        return maps, logits

    def forward(self, x: torch.Tensor, cond: torch.Tensor | None = None) -> torch.Tensor:
        return self.decode(self.encode(x), cond)

    def relevance_logits(self, features: torch.Tensor, conds: torch.Tensor) -> torch.Tensor:
        """Relevance logits ⟨K(x), f⟩ / √D of N target features at once (attention and gated fusions).

        Parameters
        ----------
        features : (B, 4C, h, w), or (B, 8C, h, w) with ``key_features`` ``"local"`` or ``"middle"``
            The visual features of :meth:`encode`.
        conds : (B, N, D)
            N target features per sample (N = 1 in :meth:`decode`; the candidate names' features when
            :class:`rgtools.models.registry.ReasoningGRConvNet` verifies names).

        Returns
        -------
        (B, N, h, w) float
        """
        if not self.attend:
            raise ValueError("only the attention and gated fusions have a relevance map")
        keyed = features[:, self.visual_channels:] if self.key_local else features
        if self.key_coords:
            coords = cell_coordinates(features.shape[2], features.shape[3], features.device, features.dtype)
            keyed = torch.cat([keyed, coords.expand(features.shape[0], -1, -1, -1)], dim=1)
        return torch.einsum("bdhw,bnd->bnhw", self.key(keyed), conds.to(features.dtype)) / self.cond_dim ** 0.5


#: ``key_features`` → how many residual blocks the relevance key's features have passed (res5: all five).
KEY_BLOCKS = {"local": 0, "middle": 2, "deep": 5}

#: The position terms :func:`cell_coordinates` gives the relevance key, in channel order.
COORDINATE_TERMS = ("x", "y", "x²", "y²", "xy")


def cell_coordinates(height: int, width: int, device=None, dtype=torch.float32) -> torch.Tensor:
    """(1, 5, h, w): each cell centre's x, y in [−1, 1] (x right, y down) and x², y², xy. With these a linear key
    dotted with f gives a logit quadratic in position, so f can place a bump (a negative-definite quadratic)
    anywhere on the grid."""
    ys = (torch.arange(height, device=device, dtype=dtype) + 0.5) / height * 2 - 1
    xs = (torch.arange(width, device=device, dtype=dtype) + 0.5) / width * 2 - 1
    y, x = torch.meshgrid(ys, xs, indexing="ij")
    return torch.stack([x, y, x * x, y * y, x * y])[None]


def _stride1_transposed(layer: nn.ConvTranspose2d, x: torch.Tensor) -> torch.Tensor:
    """``layer(x)`` for a stride-1 transposed convolution, computed as the equivalent plain convolution
    (kernel flipped, in/out swapped, padding k − 1 − p). Same parameters and result (to float rounding), but
    PyTorch's CPU transposed convolution is ~3× slower than its convolution: conv6 (9×9 at full resolution)
    was 45 % of an inference forward pass."""
    assert layer.stride == (1, 1) and layer.output_padding == (0, 0) and layer.groups == 1 and layer.dilation == (1, 1)
    k, p = layer.kernel_size[0], layer.padding[0]
    weight = layer.weight.flip(2, 3).transpose(0, 1)
    return F.conv2d(x, weight, layer.bias, padding=k - 1 - p)


def grasp_loss(pred: torch.Tensor, target: torch.Tensor, quality_weight: float = 1.0
               ) -> tuple[torch.Tensor, dict[str, float]]:
    """GR-ConvNet's loss: the sum of the smooth-L1 losses of the four maps (each a mean over pixels).

    Parameters
    ----------
    pred, target : (B, 4, S, S) float
        quality, cos 2θ, sin 2θ, width.
    quality_weight : float
        Weight of the grasp pixels (target quality > 0) against the background in each map's mean;
        1 is GR-ConvNet's plain mean. Grasp pixels are well under 1 % of a cluttered crop, so a plain mean
        is minimised early by predicting 0 everywhere; a weight > 1 shortens that phase.

    Returns
    -------
    loss : () tensor
    parts : dict
        ``quality``, ``cos``, ``sin``, ``width`` loss values (floats, for logging).
    """
    names = ("quality", "cos", "sin", "width")
    if quality_weight == 1.0:
        losses = [F.smooth_l1_loss(pred[:, i], target[:, i]) for i in range(4)]
    else:
        weights = 1.0 + (quality_weight - 1.0) * (target[:, 0] > 0).to(pred.dtype)
        losses = [(weights * F.smooth_l1_loss(pred[:, i], target[:, i], reduction="none")).sum() / weights.sum()
                  for i in range(4)]
    return sum(losses), {n: float(v.detach()) for n, v in zip(names, losses, strict=True)}


def relevance_loss(logits: torch.Tensor, mask: torch.Tensor, max_pos_weight: float = 100.0) -> torch.Tensor:
    """Class-balanced binary cross-entropy of the relevance map against where the target is.

    Parameters
    ----------
    logits : (B, 1, h, w) float
        Relevance logits at the fusion's resolution (S/4).
    mask : (B, 1, S, S) float in [0, 1]
        The target's pixel coverage (the ``mask`` field of :mod:`rgtools.data`). A cell is a positive when the
        target covers any of its pixels (max-pooled, not averaged: under the gated fusion the relevance map caps
        the quality map, and an average would cap it at the covered share, lowest at the thin parts and edges
        where grasps sit). Positives are weighted by the batch's negative / positive cell ratio (at most
        ``max_pos_weight``), so "nowhere" is not the cheap answer for a target covering 1 % of the cells.
    """
    target = (F.adaptive_max_pool2d(mask.to(logits.dtype), logits.shape[-2:]) > 0).to(logits.dtype)
    positives = target.sum()
    pos_weight = ((target.numel() - positives) / positives.clamp(min=1.0)).clamp(1.0, max_pos_weight)
    return F.binary_cross_entropy_with_logits(logits, target, pos_weight=pos_weight.detach())


def prepare_input(rgb: torch.Tensor | None, depth: torch.Tensor | None, depth_fill: str = "mean") -> torch.Tensor:
    """Normalise and stack the network input (depth first, then R, G, B, as GR-ConvNet).

    Parameters
    ----------
    rgb : (B, 3, S, S) float in [0, 1], or None
        Centred by subtracting the per-image mean over all channels.
    depth : (B, 1, S, S) float metres (0 = invalid), or None
        Invalid pixels are set to the image's mean valid depth (``depth_fill="mean"``) or inpainted first
        (``"inpaint"``: :func:`rgtools.grasps.camera.inpaint_depth`, GR-ConvNet's reference), then the mean is
        subtracted and the result clipped to [-1, 1].

    Returns
    -------
    x : (B, 1|3|4, S, S) float32
    """
    parts = []
    if depth is not None:
        depth = depth.float()
        if depth_fill == "inpaint" and bool((depth <= 0).any()):
            from rgtools.grasps.camera import inpaint_depth

            filled_np = [inpaint_depth(d[0]) for d in depth.detach().cpu().numpy()]
            depth = torch.from_numpy(np.stack(filled_np)[:, None]).to(depth.device)
        valid = depth > 0
        count = valid.sum(dim=(1, 2, 3), keepdim=True).clamp(min=1)
        mean = (depth * valid).sum(dim=(1, 2, 3), keepdim=True) / count
        filled = torch.where(valid, depth, mean)
        parts.append((filled - mean).clamp(-1.0, 1.0))
    if rgb is not None:
        rgb = rgb.float()
        parts.append(rgb - rgb.mean(dim=(1, 2, 3), keepdim=True))
    if not parts:
        raise ValueError("prepare_input needs rgb, depth or both")
    return torch.cat(parts, dim=1)
