"""Work units of the export: frame ids, the scene split and the fixed frame → shard mapping.

A shard is the unit of work: the frames of one split are sorted by (scene, camera, ann_id) and cut into
consecutive groups of ``frames_per_shard``; group ``i`` of split ``s`` is written, by exactly one task,
to ``{s}-{i:06d}.tar``. The mapping depends only on the frame list and ``frames_per_shard``, never on
the executor, the worker count or the completion order, which makes the shards byte-reproducible.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field

from rgtools.errors import ConfigError

SPLITS: tuple[str, ...] = ("train", "test")
#: The paper trains and tests on the first 100 GraspNet-1Billion scenes, 90 % / 10 % by scene.
PAPER_NUM_SCENES = 100
PAPER_TEST_FRACTION = 0.1


@dataclass(frozen=True, order=True)
class FrameId:
    """One frame of a dataset root: scene, camera and annotation id (the frame index)."""

    scene_id: int
    camera: str
    ann_id: int

    @property
    def key(self) -> str:
        """The WebDataset sample key, ``s0003_kinect_0042`` (no dots, no slashes)."""
        return f"s{self.scene_id:04d}_{self.camera}_{self.ann_id:04d}"


@dataclass(frozen=True)
class ShardPlan:
    """The frames that one task writes to one named shard."""

    split: str
    index: int
    frames: tuple[FrameId, ...] = field(default=())

    @property
    def name(self) -> str:
        return f"{self.split}-{self.index:06d}.tar"


@dataclass(frozen=True)
class SceneSplit:
    """Which scenes are exported to which split."""

    train: tuple[int, ...]
    test: tuple[int, ...]

    def split_of(self, scene_id: int) -> str | None:
        if scene_id in self.test:
            return "test"
        if scene_id in self.train:
            return "train"
        return None

    def to_json(self) -> dict:
        return {"train": list(self.train), "test": list(self.test)}


def paper_split(available: Sequence[int], *, num_scenes: int = PAPER_NUM_SCENES,
                test_fraction: float = PAPER_TEST_FRACTION) -> SceneSplit:
    """The paper's split: the first ``num_scenes`` scenes, the last ``test_fraction`` of them for test.

    On GraspNet-1Billion this gives scenes 0–89 for training and 90–99 for testing. A smaller dataset
    applies the same rule to its own scenes: ``round(test_fraction · n)`` test scenes, at least one.
    """
    scenes = sorted(set(int(s) for s in available))[:num_scenes]
    if not scenes:
        raise ConfigError("the dataset has no scenes to split")
    num_test = max(1, int(round(test_fraction * len(scenes))))
    return SceneSplit(train=tuple(scenes[: len(scenes) - num_test]), test=tuple(scenes[len(scenes) - num_test:]))



def plan_shards(frames: Iterable[FrameId], split: str, frames_per_shard: int) -> list[ShardPlan]:
    """Cut the sorted frames of one split into consecutive shards of ``frames_per_shard`` frames."""
    if frames_per_shard < 1:
        raise ConfigError(f"--frames-per-shard: expected a positive integer, found {frames_per_shard}")
    ordered = sorted(set(frames))
    return [ShardPlan(split, i, tuple(ordered[start:start + frames_per_shard]))
            for i, start in enumerate(range(0, len(ordered), frames_per_shard))]
