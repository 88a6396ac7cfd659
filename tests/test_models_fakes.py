"""In-memory fake reasoning-grasping samples for the model tests (no test functions here).

Scenes are S×S images with coloured boxes (one per object); grasps are rectangles across a box (object
targets) or across its left third (the "handle" part). Instructions come from a few explicit and
implicit templates, so a model must read the instruction to find the target.
"""

from __future__ import annotations

import numpy as np
import torch

from rgtools.maps import rects_to_maps

OBJECTS = [  # name, colour, implicit object instruction, part, implicit part instruction
    ("mug", (0.9, 0.1, 0.1), "I would like to drink some coffee", "handle", "hold the cup without burning"),
    ("banana", (0.9, 0.9, 0.1), "I am hungry and want some fruit", "stem", "peel the fruit from the top"),
    ("knife", (0.1, 0.2, 0.9), "I need to cut the bread", "handle", "take the blade safely"),
]
EXPLICIT = ["pick up the {name}", "grasp the {name}", "hand me the {name}"]


def make_sample(rng: np.random.Generator, size: int = 32, *, split: str = "train", index: int = 0) -> dict:
    """One sample in the ``rgtools.data`` contract."""
    rgb = np.full((3, size, size), 0.5, np.float32) + rng.normal(0, 0.02, (3, size, size)).astype(np.float32)
    depth = np.full((1, size, size), 0.8, np.float32)
    order = rng.permutation(len(OBJECTS))
    cell = size // len(OBJECTS)
    boxes = {}
    for slot, obj in enumerate(order):
        x0 = slot * cell + 1
        y0 = int(rng.integers(1, size // 2))
        w, h = cell - 2, size // 3
        rgb[:, y0:y0 + h, x0:x0 + w] = np.array(OBJECTS[obj][1], np.float32)[:, None, None]
        depth[:, y0:y0 + h, x0:x0 + w] = 0.75
        boxes[obj] = (x0, y0, x0 + w, y0 + h)
    target = int(rng.integers(len(OBJECTS)))
    part_level = bool(rng.integers(2))
    implicit = bool(rng.integers(2))
    name, _, imp_obj, part, imp_part = OBJECTS[target]
    x0, y0, x1, y1 = boxes[target]
    object_box = (x0, y0, x1, y1)
    if part_level:
        x1 = x0 + (x1 - x0) // 3
    cx, cy = (x0 + x1) / 2, (y0 + y1) / 2
    rects = []
    for dy in (-2.0, 0.0, 2.0):  # vertical opening across the box, a few copies
        rects.append([cx, cy + dy, cx, cy + dy - (y1 - y0) / 2, max(2.0, (x1 - x0) / 2), 1.0, float(target)])
    rects = np.array(rects, np.float32)
    target_name = f"{name} {part}" if part_level else name
    if implicit:
        instruction = imp_part if part_level else imp_obj
    else:
        instruction = EXPLICIT[index % len(EXPLICIT)].format(name=target_name)
    level = "part" if part_level else "object"
    style = "implicit" if implicit else "explicit"
    mask = torch.zeros(1, size, size)
    mask[:, y0:y1, x0:x1] = 1.0
    return {
        "rgb": torch.from_numpy(np.clip(rgb, 0, 1)),
        "depth": torch.from_numpy(depth),
        "maps": torch.from_numpy(rects_to_maps(rects, size)),
        "rects": torch.from_numpy(rects),
        "bbox": torch.tensor([x0, y0, x1, y1], dtype=torch.float32),
        "object_bbox": torch.tensor(object_box, dtype=torch.float32),
        "mask": mask,
        "instruction": instruction,
        "instruction_id": f"{split}-{index}",
        "kind": "part" if part_level else "object",
        "style": style,
        "level": level,
        "scenario": f"{level}/{style}",
        "obj_id": target,
        "part": part if part_level else "",
        "target_name": target_name,
        "key": f"{split}_{index:05d}",
        "frame_names": sorted([o[0] for o in OBJECTS] + [f"{o[0]} {o[3]}" for o in OBJECTS]),
        "crop": (0.0, 0.0, 1.0),
    }


class FakeDataset(torch.utils.data.IterableDataset):
    """A fixed list of fake samples (``n`` per epoch, seeded)."""

    def __init__(self, n: int = 16, size: int = 32, seed: int = 0, split: str = "train"):
        rng = np.random.default_rng(seed)
        self.samples = [make_sample(rng, size, split=split, index=i) for i in range(n)]

    def __iter__(self):
        return iter(self.samples)

    def __len__(self) -> int:
        return len(self.samples)


def fake_collate(batch: list[dict]) -> dict:
    """Stack tensors of equal shape; keep variable-size ``rects`` and scalars as lists."""
    out = {}
    for key in batch[0]:
        values = [b[key] for b in batch]
        if key != "rects" and isinstance(values[0], torch.Tensor):
            out[key] = torch.stack(values)
        else:
            out[key] = values
    return out
