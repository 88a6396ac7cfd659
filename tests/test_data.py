"""Tests of rgtools.data: expansion, crops and maps, decoding, splits, scenarios, shuffling, DDP/workers."""

from __future__ import annotations

import json

import numpy as np
import pytest

torch = pytest.importorskip("torch")

from rgtools.data import (  # noqa: E402
    ReasoningGraspDataset,
    collate,
    crop_square,
    crop_transform,
    rects_to_crop,
    workspace_square,
)
from rgtools.errors import ConfigError  # noqa: E402
from rgtools.export import FrameId  # noqa: E402
from rgtools.maps import rects_to_maps  # noqa: E402


def _frame_of(tiny_shards, key: str):
    s, cam, a = key.split("_")
    return tiny_shards.source.load(FrameId(int(s[1:]), cam, int(a)))


def _index(tiny_shards, name: str) -> list[dict]:
    return [json.loads(line) for line in (tiny_shards.path / "index" / f"{name}.jsonl").read_text().splitlines()]


def _part_index(tiny_shards, obj_id: int, part: str) -> int:
    return tiny_shards.source.catalog()[obj_id][1].index(part) + 1


def test_expands_every_target_and_instruction_of_the_split(tiny_shards):
    for split in ("train", "test"):
        ds = ReasoningGraspDataset(tiny_shards.path, split=split, image_size=32)
        samples = list(ds)
        assert len(samples) == tiny_shards.manifest["counts"][split]["samples"] == ds.count()
        ids = {(s["key"], s["obj_id"], s["part"], s["instruction_id"]) for s in samples}
        assert len(ids) == len(samples)
        split_of = {row["id"]: row["split"] for row in _index(tiny_shards, "instructions")}
        assert {split_of[s["instruction_id"]] for s in samples} == {split}
        assert {s["scenario"] for s in samples} == {"object/explicit", "object/implicit", "part/explicit",
                                                    "part/implicit"}


def test_sample_fields_shapes_and_dtypes(tiny_shards):
    sample = next(iter(ReasoningGraspDataset(tiny_shards.path, image_size=40)))
    assert sample["rgb"].shape == (3, 40, 40) and sample["rgb"].dtype == torch.float32
    assert 0.0 <= float(sample["rgb"].min()) and float(sample["rgb"].max()) <= 1.0
    assert sample["depth"].shape == (1, 40, 40) and sample["maps"].shape == (4, 40, 40)
    assert sample["rects"].ndim == 2 and sample["rects"].shape[1] == 7
    assert sample["bbox"].shape == (4,) and sample["crop"].shape == (3,)
    for key in ("instruction", "instruction_id", "kind", "style", "level", "scenario", "target_name", "key"):
        assert isinstance(sample[key], str)
    assert isinstance(sample["obj_id"], int)


def test_frame_names_list_every_target_in_view(tiny_shards):
    # the name verifier draws its negatives from the names *not* in the frame: one sorted list per frame,
    # holding the target of every sample of that frame
    by_frame: dict = {}
    for sample in ReasoningGraspDataset(tiny_shards.path, image_size=32):
        names = sample["frame_names"]
        assert names == sorted(set(names)) and sample["target_name"] in names
        by_frame.setdefault(sample["key"], (names, set()))[1].add(sample["target_name"])
        assert by_frame[sample["key"]][0] == names
    assert any(len(targets) > 1 for _, targets in by_frame.values())
    assert all(targets <= set(names) for names, targets in by_frame.values())


def test_depth_is_metres_from_16_bit_png(tiny_shards):
    sample = next(iter(ReasoningGraspDataset(tiny_shards.path, image_size=32)))
    frame = _frame_of(tiny_shards, sample["key"])
    x0, y0, side = workspace_square(frame.inst, 0.1)
    expected = crop_square(frame.depth, x0, y0, side, 32, nearest=True).astype(np.float32) / 1000.0
    np.testing.assert_allclose(sample["depth"][0].numpy(), expected, rtol=1e-6)
    assert float(sample["depth"].max()) > 0.255  # would saturate at 255 mm with an 8-bit decode


def test_rects_bbox_and_maps_are_in_crop_pixels(tiny_shards):
    size = 48
    frames: dict = {}
    for sample in ReasoningGraspDataset(tiny_shards.path, image_size=size, instructions_per_target=1):
        frame = frames.get(sample["key"]) or frames.setdefault(sample["key"], _frame_of(tiny_shards, sample["key"]))
        x0, y0, scale = sample["crop"].tolist()
        rects = sample["rects"].numpy()
        select = frame.rects[:, 6] == sample["obj_id"]
        if sample["part"] is not None:
            select &= frame.rect_parts == _part_index(tiny_shards, sample["obj_id"], sample["part"])
        back = rects.copy()
        back[:, [0, 2]] = back[:, [0, 2]] / scale + x0
        back[:, [1, 3]] = back[:, [1, 3]] / scale + y0
        back[:, 4] /= scale
        np.testing.assert_allclose(back, frame.rects[select], atol=1e-3)
        np.testing.assert_array_equal(sample["maps"].numpy(), rects_to_maps(rects, size))
        bx0, by0, bx1, by1 = sample["bbox"].tolist()
        assert 0 <= bx0 < bx1 <= size and 0 <= by0 < by1 <= size
        if sample["part"] is not None:  # a part rect's centre pixel lies on the part's mask
            inside = (rects[:, 0] >= bx0 - 1) & (rects[:, 0] <= bx1 + 1) & (rects[:, 1] >= by0 - 1) & (rects[:, 1] <= by1 + 1)
            assert inside.all()


def test_crop_geometry_matches_opencv_resize():
    img = np.zeros((60, 80), np.uint8)
    img[30, 50] = 255
    x0, y0, side = 20, 10, 40
    crop = crop_transform(x0, y0, side, 20)
    out = crop_square(img, x0, y0, side, 20, nearest=True)
    r, c = np.argwhere(out == 255)[0]
    point = rects_to_crop(np.array([[50, 30, 51, 30, 2, 1, 0]], np.float32), crop)[0]
    assert abs(point[0] - c) <= 0.5 and abs(point[1] - r) <= 0.5


def test_workspace_square_pads_and_stays_inside():
    mask = np.zeros((100, 200), np.uint8)
    mask[40:60, 10:50] = 1
    x0, y0, side = workspace_square(mask, 0.1)
    assert side == 48 and x0 >= 0 and y0 >= 0 and x0 + side <= 200 and y0 + side <= 100
    assert x0 <= 10 and x0 + side >= 50 and y0 <= 40 and y0 + side >= 60
    tall = np.ones((10, 10), np.uint8)
    x0, y0, side = workspace_square(tall, 0.5)
    assert side == 20 and (x0, y0) == (-5, -5)  # larger than the image: centred, padded


def test_scenarios_filter(tiny_shards):
    ds = ReasoningGraspDataset(tiny_shards.path, scenarios=["part/implicit"], image_size=32)
    samples = list(ds)
    assert samples and {s["scenario"] for s in samples} == {"part/implicit"}
    assert all(s["part"] is not None and s["level"] == "part" and s["style"] == "implicit" for s in samples)
    assert len(samples) == ds.count() == tiny_shards.manifest["counts"]["train"]["samples_by_scenario"]["part/implicit"]
    with pytest.raises(ConfigError, match="scenarios"):
        ReasoningGraspDataset(tiny_shards.path, scenarios=["object/vague"])


def test_seeded_shuffle_is_reproducible_and_a_permutation(tiny_shards):
    def order(**kw):
        return [(s["key"], s["instruction_id"]) for s in ReasoningGraspDataset(tiny_shards.path, image_size=16, **kw)]

    plain = order()
    a, b, c = order(shuffle=True, seed=1), order(shuffle=True, seed=1), order(shuffle=True, seed=2)
    assert a == b and a != c and a != plain and sorted(a) == sorted(plain)
    ds = ReasoningGraspDataset(tiny_shards.path, image_size=16, shuffle=True, seed=1)
    ds.set_epoch(1)
    assert [(s["key"], s["instruction_id"]) for s in ds] != a


def test_ddp_ranks_and_workers_split_the_shards(tiny_shards, monkeypatch):
    everything = sorted((s["key"], s["instruction_id"]) for s in ReasoningGraspDataset(tiny_shards.path, image_size=16))
    parts = []
    for rank in range(2):
        monkeypatch.setenv("RANK", str(rank))
        monkeypatch.setenv("WORLD_SIZE", "2")
        parts.append([(s["key"], s["instruction_id"]) for s in ReasoningGraspDataset(tiny_shards.path, image_size=16)])
    monkeypatch.delenv("RANK")
    monkeypatch.delenv("WORLD_SIZE")
    assert parts[0] and parts[1] and set(parts[0]).isdisjoint(parts[1])
    assert sorted(parts[0] + parts[1]) == everything
    loader = torch.utils.data.DataLoader(ReasoningGraspDataset(tiny_shards.path, image_size=16), batch_size=5,
                                         num_workers=2, collate_fn=collate)
    seen = sorted(p for batch in loader for p in zip(batch["key"], batch["instruction_id"], strict=True))
    assert seen == everything


@pytest.mark.filterwarnings("ignore:This DataLoader will create")
def test_more_workers_than_shards_is_not_an_error(tiny_shards):
    num_shards = tiny_shards.manifest["counts"]["test"]["shards"]
    loader = torch.utils.data.DataLoader(ReasoningGraspDataset(tiny_shards.path, split="test", image_size=16),
                                         batch_size=4, num_workers=num_shards + 1, collate_fn=collate)
    assert sum(len(b["key"]) for b in loader) == tiny_shards.manifest["counts"]["test"]["samples"]


def test_collate_stacks_tensors_and_keeps_lists(tiny_shards):
    batch = collate(list(ReasoningGraspDataset(tiny_shards.path, image_size=16))[:3])
    assert batch["rgb"].shape == (3, 3, 16, 16) and batch["maps"].shape == (3, 4, 16, 16)
    assert batch["bbox"].shape == (3, 4) and batch["obj_id"].dtype == torch.long
    assert isinstance(batch["rects"], list) and len(batch["rects"]) == 3 and isinstance(batch["part"], list)


def test_instructions_given_as_records_are_attached_by_target(tiny_shards):
    from rgtools.instructions.records import InstructionRecord

    targets = [t for t in _index(tiny_shards, "targets") if t["split"] == "train" and t["part"]]
    obj_id, part = targets[0]["obj_id"], targets[0]["part"]
    dataset = tiny_shards.manifest["dataset"]
    extra = [InstructionRecord.create(dataset, obj_id, part, "question", "implicit", "what do I hold?",
                                      status="approved", split="train"),
             InstructionRecord.create(dataset, obj_id, part, "question", "implicit", "a draft", split="train"),
             InstructionRecord.create(dataset, obj_id, part, "question", "implicit", "held out", status="approved",
                                      split="test")]
    samples = list(ReasoningGraspDataset(tiny_shards.path, image_size=16, instructions=extra))
    assert samples and {s["instruction"] for s in samples} == {"what do I hold?"}
    assert {(s["obj_id"], s["part"]) for s in samples} == {(obj_id, part)}
    assert len(samples) == sum(1 for t in targets if (t["obj_id"], t["part"]) == (obj_id, part))
    from_file = list(ReasoningGraspDataset(tiny_shards.path, image_size=16, instructions=tiny_shards.instructions))
    assert len(from_file) == tiny_shards.manifest["counts"]["train"]["samples"]


def test_explicit_shard_list_without_manifest_needs_instructions(tiny_shards, tmp_path):
    import shutil

    shard = tmp_path / "train-000000.tar"
    shutil.copy(tiny_shards.path / "train-000000.tar", shard)
    with pytest.raises(ConfigError, match="instructions"):
        ReasoningGraspDataset([shard])
    samples = list(ReasoningGraspDataset([shard], instructions=tiny_shards.instructions,
                                         dataset=tiny_shards.manifest["dataset"], image_size=16))
    keys = {row["key"] for row in _index(tiny_shards, "samples") if row["shard"] == "train-000000.tar"}
    assert samples and {s["key"] for s in samples} == keys
    inside = ReasoningGraspDataset([tiny_shards.path / "train-000000.tar"], image_size=16)  # beside the index
    assert inside.count() == len(samples) == sum(1 for _ in inside)
    one = ReasoningGraspDataset(tiny_shards.path, image_size=16, instructions_per_target=1)
    assert one.count() == sum(1 for _ in one) == tiny_shards.manifest["counts"]["train"]["targets_with_instructions"]


def test_huggingface_datasets_reads_the_shards(tiny_shards):
    datasets = pytest.importorskip("datasets")
    files = [str(tiny_shards.path / s["name"]) for s in tiny_shards.manifest["shards"] if s["split"] == "train"]
    ds = datasets.load_dataset("webdataset", data_files={"train": files}, split="train", streaming=True)
    rows = list(ds)
    assert len(rows) == tiny_shards.manifest["counts"]["train"]["frames"]
    row = rows[0]
    depth = np.array(row["depth.png"])
    assert depth.dtype == np.uint16 and depth.max() > 255
    meta = row["json"]
    assert meta["key"] == row["__key__"] and meta["split"] == "train" and meta["targets"]
    assert np.asarray(row["rect.npy"]).shape[1] == 7
    assert json.dumps(meta)  # plain JSON types


def test_samples_per_epoch_gives_every_rank_the_same_count(tiny_shards, monkeypatch):
    num_shards = tiny_shards.manifest["counts"]["train"]["shards"]
    quota = 60  # more than a rank's share of the shards gives: ranks cycle through theirs
    for world in (2, num_shards + 1):  # more ranks than shards: every rank reads all shards in its own order
        counts = []
        for rank in range(world):
            monkeypatch.setenv("RANK", str(rank))
            monkeypatch.setenv("WORLD_SIZE", str(world))
            ds = ReasoningGraspDataset(tiny_shards.path, image_size=16, shuffle=True, samples_per_epoch=quota)
            counts.append(sum(1 for _ in ds))
        assert counts == [quota] * world
    monkeypatch.delenv("RANK")
    monkeypatch.delenv("WORLD_SIZE")
    loader = torch.utils.data.DataLoader(
        ReasoningGraspDataset(tiny_shards.path, image_size=16, samples_per_epoch=11), batch_size=4, num_workers=2,
        collate_fn=collate)
    assert sum(len(b["key"]) for b in loader) == 11


def test_object_bbox_is_the_whole_objects_box(tiny_shards):
    from rgtools.data import mask_bbox

    size = 48
    seen = set()
    for sample in ReasoningGraspDataset(tiny_shards.path, image_size=size, instructions_per_target=1):
        frame = _frame_of(tiny_shards, sample["key"])
        expected = mask_bbox(frame.inst == sample["obj_id"] + 1, tuple(sample["crop"].tolist()))
        np.testing.assert_allclose(sample["object_bbox"].numpy(), expected, atol=1e-4)
        if sample["part"] is None:
            assert np.array_equal(sample["object_bbox"].numpy(), sample["bbox"].numpy())
        else:  # the part's box lies inside its object's box
            ox0, oy0, ox1, oy1 = sample["object_bbox"].tolist()
            bx0, by0, bx1, by1 = sample["bbox"].tolist()
            assert ox0 <= bx0 + 1e-4 and oy0 <= by0 + 1e-4 and bx1 <= ox1 + 1e-4 and by1 <= oy1 + 1e-4
            seen.add(not np.array_equal(sample["object_bbox"].numpy(), sample["bbox"].numpy()))
    assert True in seen  # some part box is smaller than its object's


def test_target_mask_is_the_targets_pixel_share_in_the_crop(tiny_shards):
    from rgtools.data import crop_square, target_mask, workspace_square

    size = 48
    parts = 0
    assert "mask" not in next(iter(ReasoningGraspDataset(tiny_shards.path, image_size=size)))  # only on request
    for sample in ReasoningGraspDataset(tiny_shards.path, image_size=size, instructions_per_target=1, masks=True):
        frame = _frame_of(tiny_shards, sample["key"])
        mask = sample["mask"].numpy()
        assert mask.shape == (1, size, size) and mask.dtype == np.float32
        assert 0.0 <= mask.min() and mask.max() <= 1.0 and mask.sum() > 0
        obj = frame.inst == sample["obj_id"] + 1
        x0, y0, side = workspace_square(frame.inst)
        object_share = crop_square(obj.astype(np.float32), x0, y0, side, size, nearest=False)
        # a part covers no more of any crop pixel than its object does, and less of the crop in all
        assert (mask[0] <= object_share + 1e-6).all()
        if sample["part"] is not None:
            parts += 1
            assert mask.sum() < object_share.sum()
        else:
            np.testing.assert_allclose(mask[0], object_share, atol=1e-6)
        # the share lies inside the target's box (one pixel of resampling slack)
        ys, xs = np.nonzero(mask[0] > 0)
        bx0, by0, bx1, by1 = sample["bbox"].tolist()
        assert xs.min() >= bx0 - 1 and xs.max() <= bx1 + 1 and ys.min() >= by0 - 1 and ys.max() <= by1 + 1
    assert parts > 0
    # a target with no visible pixel falls back to its box
    empty = target_mask(np.zeros((40, 40), bool), 0, 0, 40, 20, np.array([2.0, 3.0, 5.0, 9.0]))
    assert empty.shape == (1, 20, 20) and empty.sum() == 4 * 7 and empty[0, 3:10, 2:6].all()


def test_inpaint_depth_fills_holes_like_the_reference():
    import cv2

    from rgtools.data import inpaint_depth

    yy, xx = np.mgrid[0:40, 0:50].astype(np.float32)
    depth = 0.6 + 0.004 * xx + 0.002 * yy  # a tilted plane, metres
    holed = depth.copy()
    holed[10:14, 20:26] = 0
    holed[0, :5] = 0  # at the border too
    holed[30, 30] = np.nan
    out = inpaint_depth(holed)
    assert out.dtype == np.float32 and out.shape == depth.shape and np.isfinite(out).all() and (out > 0).all()
    assert np.abs(out - depth).max() < 0.02
    valid = np.isfinite(holed) & (holed > 0)
    np.testing.assert_allclose(out[valid], depth[valid], atol=1e-6)
    # The reference recipe (skumra/robotic-grasping DepthImage.inpaint), written out for a hole-only image.
    ref = np.where(valid, holed, 0).astype(np.float32)
    ref = cv2.copyMakeBorder(ref, 1, 1, 1, 1, cv2.BORDER_DEFAULT)
    mask = (ref == 0).astype(np.uint8)
    scale = np.abs(ref).max()
    ref = cv2.inpaint(ref / scale, mask, 1, cv2.INPAINT_NS)[1:-1, 1:-1] * scale
    np.testing.assert_allclose(out, ref, atol=1e-6)
    assert np.array_equal(inpaint_depth(depth), depth)
    assert not inpaint_depth(np.zeros((4, 4))).any()


def test_reader_inpaints_depth_on_request(tiny_shards, monkeypatch):
    import rgtools.data as data_mod

    plain = list(ReasoningGraspDataset(tiny_shards.path, image_size=32, instructions_per_target=1))
    filled = list(ReasoningGraspDataset(tiny_shards.path, image_size=32, instructions_per_target=1,
                                        depth_fill="inpaint"))
    for a, b in zip(plain, filled, strict=True):
        holes = a["depth"] <= 0
        assert bool((b["depth"] > 0).all()) or bool((a["depth"] <= 0).all())
        assert torch.equal(b["depth"][~holes], a["depth"][~holes])
    # The reader calls inpaint_depth on every crop's depth in metres (whether or not this export has holes).
    seen = []
    monkeypatch.setattr(data_mod, "inpaint_depth", lambda d: seen.append(d.shape) or d + 1.0)
    marked = next(iter(ReasoningGraspDataset(tiny_shards.path, image_size=32, depth_fill="inpaint")))
    assert seen and seen[0] == (32, 32) and torch.allclose(marked["depth"], plain[0]["depth"] + 1.0)
    with pytest.raises(ConfigError):
        ReasoningGraspDataset(tiny_shards.path, depth_fill="mean")
