"""The text-only warm-up loop both language models share (``--text-warmup-steps``).

Before the joint training, the part of a model that reads instructions is trained alone on the split's
distinct (instruction, target name) pairs: no images, so a step costs milliseconds on a CPU. Pairs are drawn
uniformly with replacement; the warm-up has its own Adam with a cosine-annealed learning rate, so the joint
training's optimiser starts fresh.
"""

from __future__ import annotations

import math
import random
from collections.abc import Callable, Iterable

import torch

from rgtools import progress


def warm_up(loss_of: Callable[[dict], torch.Tensor], params: Iterable[torch.nn.Parameter],
            pairs: list[tuple[str, str]], steps: int, *, lr: float, batch_size: int = 32, seed: int = 0,
            label: str = "text warm-up") -> list[float]:
    """Run ``steps`` steps of ``loss_of({"instruction": [...], "target_name": [...]})`` on batches of
    ``batch_size`` pairs, updating ``params``; returns the per-step losses (empty without pairs or steps)."""
    if not pairs or steps <= 0:
        return []
    rng = random.Random(seed)
    optimizer = torch.optim.Adam(list(params), lr=lr)
    losses: list[float] = []
    for step in progress.track(range(steps), label, unit="step"):
        for group in optimizer.param_groups:
            group["lr"] = lr * 0.5 * (1.0 + math.cos(math.pi * step / steps))
        chosen = [pairs[rng.randrange(len(pairs))] for _ in range(batch_size)]
        loss = loss_of({"instruction": [c[0] for c in chosen], "target_name": [c[1] for c in chosen]})
        optimizer.zero_grad(set_to_none=True)
        loss.backward()
        optimizer.step()
        losses.append(float(loss.detach()))
    return losses
