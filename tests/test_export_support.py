"""Shared helpers of the export and reader tests: an in-memory frame source and instruction files.

:class:`FakeSource` implements the export's ``FrameSource`` protocol with frames drawn from a seeded RNG
(two objects with known masks, parts, rects and 6D grasps), so the writer, executors and reader are
tested without a dataset on disk. Integration with a real root is in ``tests/test_export.py``.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from rgtools import graspnet as g
from rgtools.export import ExportConfig
from rgtools.export.sample import LabelledFrame
from rgtools.export.units import FrameId
from rgtools.formats import FrameLabels
from rgtools.instructions.records import InstructionRecord, write_records

CATALOG = {0: ("mug", ["handle", "body"]), 3: ("box", [])}


@dataclass(frozen=True)
class FakeSource:
    """Deterministic frames: object 0 (mug: handle = left half, body = right half) and object 3 (box)."""

    num_scenes: int = 4
    num_frames: int = 3
    height: int = 48
    width: int = 64
    cameras: tuple[str, ...] = ("kinect",)
    delay_s: float = 0.0
    #: ``load`` of this frame key raises a DataError (to test error reporting from workers)
    fail_key: str = ""

    def scenes(self) -> list[int]:
        return list(range(self.num_scenes))

    def frames(self, scene_ids, cameras=None) -> list[FrameId]:
        return [FrameId(s, c, a) for s in scene_ids for c in (cameras or self.cameras)
                for a in range(self.num_frames)]

    def catalog(self):
        return dict(CATALOG)

    def dataset_name(self) -> str:
        return "synthetic"

    def load(self, frame: FrameId) -> LabelledFrame:
        if frame.key == self.fail_key:
            from rgtools.errors import DataError

            raise DataError(f"scenes/{frame.key}.png", "truncated PNG")
        if self.delay_s:
            import time

            time.sleep(self.delay_s)
        h, w = self.height, self.width
        rng = np.random.default_rng([frame.scene_id, self.cameras.index(frame.camera), frame.ann_id])
        inst = np.zeros((h, w), np.uint16)
        part = np.zeros((h, w), np.uint8)
        mx, my = int(rng.integers(4, 12)), int(rng.integers(4, 10))
        inst[my:my + 16, mx:mx + 20] = 1            # mug, 20 x 16 px
        part[my:my + 16, mx:mx + 10] = 1            # handle
        part[my:my + 16, mx + 10:mx + 20] = 2       # body
        inst[28:40, 40:56] = 4                      # box
        rects = []
        for cx, cy, obj, p in [(mx + 4, my + 8, 0, 1), (mx + 5, my + 6, 0, 1), (mx + 15, my + 8, 0, 2),
                               (48, 34, 3, 0), (46, 33, 3, 0)]:
            rects.append([cx, cy, cx + 4, cy + 1, 6, rng.uniform(0.1, 1.0), obj] + [p])
        rects = np.array(rects, np.float32)
        grasps = rng.normal(size=(30, 17)).astype(np.float32)
        grasps[:, 16] = rng.choice([0, 3], 30)
        K = np.array([[100.0, 0, w / 2], [0, 100.0, h / 2], [0, 0, 1]])
        obj_ids, poses = np.array([0, 3]), np.tile(np.eye(4), (2, 1, 1))
        image = g.Frame(scene_id=frame.scene_id, camera=frame.camera, ann_id=frame.ann_id,
                        rgb=rng.integers(0, 256, (h, w, 3), dtype=np.uint8),
                        depth=rng.integers(300, 60000, (h, w)).astype(np.uint16), label=inst,
                        meta=g.Meta(poses=poses, obj_ids=obj_ids, intrinsics=K, factor_depth=1000.0),
                        K=K, obj_ids=obj_ids, poses=poses, camera_pose=np.eye(4))
        none_i, none_s = np.zeros(0, np.int32), np.zeros(0, np.int16)
        labels = FrameLabels(
            scene_id=frame.scene_id, camera=frame.camera, ann_id=frame.ann_id, obj_ids=obj_ids.astype(np.int32),
            obj_has_parts=np.array([True, False]), obj_mask_areas=np.zeros(2, np.int32),
            obj_num_grasps=np.zeros(2, np.int32), obj_num_rects=np.zeros(2, np.int32), dropped_obj_ids=none_i,
            part_mask=part, rects=rects[:, :7], rect_parts=rects[:, 7].astype(np.int16),
            grasps=grasps, grasp_parts=rng.integers(0, 3, 30).astype(np.int16), part_obj_ids=none_i,
            part_indices=none_s, part_names=np.zeros(0, np.str_), part_areas=none_i, part_num_grasps=none_i,
            part_num_rects=none_i)
        return LabelledFrame(image, labels)


def instruction_records() -> list[InstructionRecord]:
    """Approved instructions: every target × style, one train and one test text each."""
    records = []
    for obj_id, part in [(0, None), (0, "handle"), (0, "body"), (3, None)]:
        for style in ("explicit", "implicit"):
            for split in ("train", "test"):
                text = f"{split} {style} text for {obj_id} {part}"
                records.append(InstructionRecord.create("synthetic", obj_id, part, "instruction", style, text,
                                                        status="approved", reviewer="t", split=split))
    return records


def write_instruction_file(folder: Path) -> Path:
    path = Path(folder) / "instructions.jsonl"
    write_records(path, instruction_records())
    return path


def export_config(tmp_path: Path, out: str, **kw) -> ExportConfig:
    """An export of ``tmp_path/out`` for :class:`FakeSource`: an empty root, :func:`write_instruction_file`'s
    records, 2 frames per shard, serial (``kw`` overrides)."""
    root = tmp_path / "root"
    root.mkdir(exist_ok=True)
    if not (tmp_path / "instructions.jsonl").exists():
        write_instruction_file(tmp_path)
    kw.setdefault("frames_per_shard", 2)
    kw.setdefault("executor", "serial")
    return ExportConfig(root=root, out=tmp_path / out, instructions=[tmp_path / "instructions.jsonl"], **kw)


def export_tree(out: Path) -> dict[str, bytes]:
    """Every file of an export but config.json (which records the executor)."""
    return {str(p.relative_to(out)): p.read_bytes() for p in sorted(out.rglob("*"))
            if p.is_file() and p.name != "config.json"}
