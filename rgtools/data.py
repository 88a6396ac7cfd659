"""The PyTorch reader of rgtools shards: (frame, target, instruction) samples for training and evaluation.

:class:`ReasoningGraspDataset` streams the WebDataset shards written by ``rgtools export`` and expands
each frame into one sample per (target, instruction): the targets of a frame are its objects and
(object, part) pairs with at least one rectangle grasp, and the instructions of a target are those of
that target in the dataset split. Images are stored once per frame; the expansion happens here.

Each sample is a dict:

=================  ======================================================================================
key                value
=================  ======================================================================================
``rgb``            (3, S, S) float32 tensor in [0, 1]
``depth``          (1, S, S) float32 tensor, metres (0 = invalid; with ``depth_fill="inpaint"`` the holes
                   are inpainted, :func:`inpaint_depth`)
``maps``           (4, S, S) float32 GR-ConvNet targets of the target's rectangles
                   (quality, cos 2θ, sin 2θ, width; :func:`rgtools.maps.rects_to_maps`)
``rects``          (M, 7) float32 tensor, the target's ground-truth rectangles in crop pixels
``bbox``           (4,) float32 tensor, x0, y0, x1, y1 of the target's mask in crop pixels (a part
                   target: the part's mask)
``object_bbox``    (4,) float32 tensor, the same for the whole object's mask (equal to ``bbox`` for an
                   object target); the modular baseline's ``part_box = "object"`` uses it
``mask``           (1, S, S) float32 tensor in [0, 1], only with ``masks=True``: the share of each crop pixel
                   covered by the target's visible pixels (a part target: the part's); a target with no
                   visible pixel: 1 inside ``bbox``
``crop``           (3,) float32 tensor ``(x0, y0, scale)``: image px = crop px / scale + (x0, y0)
``instruction``    str; also ``instruction_id``, ``kind`` (question | instruction), ``style``
                   (implicit | explicit)
``level``          "object" | "part"; ``scenario`` is ``f"{level}/{style}"``
``obj_id``         int; ``part`` str | None; ``target_name`` str (e.g. "mug handle")
``key``            the frame key, e.g. ``s0003_kinect_0042``
``frame_names``    sorted list of the target names of every target of the frame (what is in view)
=================  ======================================================================================

**Crop.** A square around the workspace: the bounding box of the labelled pixels of the instance mask,
grown by ``crop_pad`` of its longer side on every side, moved inside the image when it fits (zero
padding otherwise), and resized to S × S (RGB with area averaging, depth and masks with nearest
neighbour). Pixel centres are at integer coordinates in both images (OpenCV's convention), so
``crop = (x0, y0, scale)`` maps exactly: ``x_image = x_crop / scale + x0``, ``y_image = y_crop / scale + y0``
(``x0``, ``y0`` include the half-pixel offset of the resize). Rectangle centres and jaw points are
mapped with it and heights scaled by ``scale``.

**Decoding.** PNG members are decoded with ``cv2.IMREAD_UNCHANGED``, so 16-bit depth stays 16-bit
(WebDataset's default image decoder converts it to 8 bits).

**Distribution.** Shards are split across DDP ranks (``wds.split_by_node``: ``RANK``/``WORLD_SIZE`` or
an initialised process group) and DataLoader workers (``wds.split_by_worker``), with
``empty_check=False`` so a rank or worker without shards yields nothing instead of failing. Keep at
least ranks × workers shards, or some of them idle.

**Shuffling.** ``shuffle=True`` shuffles the shard order and the samples (a buffer of
``shuffle_buffer``), seeded by ``(seed, epoch, rank, worker)``: the same seed and epoch give the same
order. Call :meth:`ReasoningGraspDataset.set_epoch` before each epoch.
"""

from __future__ import annotations

import json
import logging
import random
from collections.abc import Iterable, Iterator, Sequence
from pathlib import Path
from typing import Any

import cv2
import numpy as np

from rgtools._optional import require
from rgtools.constants import DEPTH_SCALE, SCENARIOS
from rgtools.errors import ConfigError, DataError
from rgtools.export.sample import decode_sample
from rgtools.grasps.camera import inpaint_depth  # noqa: F401  (re-exported: the reader fills holes with it)

log = logging.getLogger(__name__)

#: Tensor fields stacked by :func:`collate`; every other field stays a list.
STACKED: tuple[str, ...] = ("rgb", "depth", "maps", "bbox", "object_bbox", "mask", "crop")


# --------------------------------------------------------------------------------------------------
# Crop geometry (pure NumPy)
# --------------------------------------------------------------------------------------------------


def workspace_square(mask: np.ndarray, pad: float = 0.1) -> tuple[int, int, int]:
    """The square crop around the labelled pixels of ``mask``.

    Parameters
    ----------
    mask : (H, W) int
        Instance mask (0 = background).
    pad : float
        Margin on every side, as a fraction of the bounding box's longer side.

    Returns
    -------
    x0, y0, side : int
        Top-left corner and side of the square in image pixels; moved inside the image when the side
        fits, else centred on the workspace (the reader pads with zeros).
    """
    h, w = mask.shape
    rows = np.flatnonzero(mask.any(axis=1))
    cols = np.flatnonzero(mask.any(axis=0))
    if rows.size == 0:
        bx0, by0, bx1, by1 = 0, 0, w, h
    else:
        bx0, bx1, by0, by1 = int(cols[0]), int(cols[-1]) + 1, int(rows[0]), int(rows[-1]) + 1
    longest = max(bx1 - bx0, by1 - by0)
    side = max(1, int(np.ceil(longest * (1.0 + 2.0 * pad))))
    x0 = int(np.floor((bx0 + bx1 - side) / 2.0))
    y0 = int(np.floor((by0 + by1 - side) / 2.0))
    if side <= w:
        x0 = min(max(x0, 0), w - side)
    if side <= h:
        y0 = min(max(y0, 0), h - side)
    return x0, y0, side


def crop_square(image: np.ndarray, x0: int, y0: int, side: int, size: int, *, nearest: bool) -> np.ndarray:
    """Cut the square ``[x0, x0+side) × [y0, y0+side)`` (zero outside the image) and resize it to ``size``.

    ``nearest`` selects nearest-neighbour resampling (depth, masks); otherwise area averaging when
    shrinking and bilinear when enlarging (RGB).
    """
    h, w = image.shape[:2]
    out = np.zeros((side, side) + image.shape[2:], dtype=image.dtype)
    sx0, sy0 = max(x0, 0), max(y0, 0)
    sx1, sy1 = min(x0 + side, w), min(y0 + side, h)
    if sx1 > sx0 and sy1 > sy0:
        out[sy0 - y0:sy1 - y0, sx0 - x0:sx1 - x0] = image[sy0:sy1, sx0:sx1]
    if side == size:
        return out
    interp = cv2.INTER_NEAREST if nearest else (cv2.INTER_AREA if side > size else cv2.INTER_LINEAR)
    return cv2.resize(out, (size, size), interpolation=interp)


def crop_transform(x0: int, y0: int, side: int, size: int) -> tuple[float, float, float]:
    """``(x0', y0', scale)`` with ``image = crop / scale + (x0', y0')`` for the resize of :func:`crop_square`.

    OpenCV maps a destination pixel centre ``d`` to the source ``(d + 0.5) / scale - 0.5``, so
    ``x0' = x0 + 0.5 / scale - 0.5``.
    """
    scale = size / side
    offset = 0.5 / scale - 0.5
    return x0 + offset, y0 + offset, scale


def rects_to_crop(rects: np.ndarray, crop: tuple[float, float, float]) -> np.ndarray:
    """Map (M, 7) image-pixel rectangles into crop pixels (centre, jaw point, height; score and id kept)."""
    x0, y0, scale = crop
    out = np.array(rects, dtype=np.float32).reshape(-1, 7)
    out[:, [0, 2]] = (out[:, [0, 2]] - x0) * scale
    out[:, [1, 3]] = (out[:, [1, 3]] - y0) * scale
    out[:, 4] *= scale
    return out


def mask_bbox(mask: np.ndarray, crop: tuple[float, float, float]) -> np.ndarray | None:
    """(4,) float32 x0, y0, x1, y1 in crop pixels of the pixel extent of a boolean image mask, or None."""
    rows = np.flatnonzero(mask.any(axis=1))
    if rows.size == 0:
        return None
    cols = np.flatnonzero(mask.any(axis=0))
    x0, y0, scale = crop
    box = np.array([cols[0] - 0.5, rows[0] - 0.5, cols[-1] + 0.5, rows[-1] + 0.5], dtype=np.float64)
    box[[0, 2]] = (box[[0, 2]] - x0) * scale
    box[[1, 3]] = (box[[1, 3]] - y0) * scale
    return box.astype(np.float32)


def target_mask(mask: np.ndarray, x0: int, y0: int, side: int, size: int, bbox: np.ndarray) -> np.ndarray:
    """(1, size, size) float32 in [0, 1]: the share of each crop pixel covered by the boolean image ``mask``
    (H, W), area-averaged so that a part thinner than a crop pixel keeps its share; when the mask is empty
    (a fully occluded target), 1 inside ``bbox`` (x0, y0, x1, y1 crop pixels), so the target keeps a region."""
    # cut the square from the boolean mask first: converting the whole image to float cost ~1 ms a target
    square = crop_square(mask.view(np.uint8), x0, y0, side, side, nearest=True).astype(np.float32)
    out = np.clip(crop_square(square, 0, 0, side, size, nearest=False), 0.0, 1.0)
    if not out.any():
        bx0, by0, bx1, by1 = np.clip(np.rint(bbox).astype(np.int64), 0, size - 1)
        out[by0:by1 + 1, bx0:bx1 + 1] = 1.0
    return out[None]


def rects_bbox(rects_crop: np.ndarray) -> np.ndarray:
    """(4,) float32 bounding box of the centres and jaw points of crop-pixel rectangles."""
    pts = np.concatenate([rects_crop[:, 0:2], rects_crop[:, 2:4], 2 * rects_crop[:, 0:2] - rects_crop[:, 2:4]])
    return np.array([*pts.min(axis=0), *pts.max(axis=0)], dtype=np.float32)


# --------------------------------------------------------------------------------------------------
# Shards, manifest and instructions
# --------------------------------------------------------------------------------------------------


def read_shard_manifest(folder: Path) -> dict[str, Any]:
    """``<folder>/manifest.json`` checked for what the reader relies on; DataError naming it otherwise."""
    from rgtools.validate import read_json

    path = folder / "manifest.json"
    if not path.is_file():
        raise DataError(path, "no manifest in the shards folder (run `rgtools export`)")
    manifest = read_json(path, "an export manifest")
    shards = manifest.get("shards") if isinstance(manifest, dict) else None
    if not isinstance(shards, list):
        raise DataError(path, "not an export manifest (no 'shards' list)")
    for i, shard in enumerate(shards):
        ok = isinstance(shard, dict) and isinstance(shard.get("name"), str) and "/" not in shard["name"] \
            and shard.get("split") in ("train", "test") and isinstance(shard.get("bytes"), int) \
            and isinstance(shard.get("sha256"), str) and len(shard["sha256"]) == 64
        if not ok:
            raise DataError(path, f"shards[{i}] is malformed (expected name, split, bytes and sha256)")
    return manifest


def check_shards(folder: Path, manifest: dict[str, Any], split: str | None = None, *, verify: bool = False) -> None:
    """Every shard of ``split`` (all when None) exists with the manifest's size; with ``verify`` also its sha256.

    The size check costs one ``stat`` per shard and catches a missing or truncated shard before training
    starts; the hash (a streaming read of every byte) also catches a flipped bit.
    """
    from rgtools.fileio import sha256_file

    for shard in manifest["shards"]:
        if split is not None and shard["split"] != split:
            continue
        path = folder / shard["name"]
        if not path.is_file():
            raise DataError(path, f"missing shard (listed in {folder / 'manifest.json'}); run `rgtools export` again")
        size = path.stat().st_size
        if size != shard["bytes"]:
            raise DataError(path, f"{size} bytes, the manifest says {shard['bytes']} (truncated or replaced); "
                                  "run `rgtools export` again")
        if verify and sha256_file(path) != shard["sha256"]:
            raise DataError(path, "sha256 differs from the manifest (corrupt shard); run `rgtools export` again")


#: Keys the reader uses from a row of ``index/targets.jsonl``.
TARGET_KEYS = ("split", "key", "part", "obj_id", "target_name", "instruction_ids")


def index_rows(path: Path, required: Sequence[str], what: str = "an export index (JSONL)",
               row_name: str = "index row") -> list[dict[str, Any]]:
    """The JSON objects of an export index file; DataError ``file:line`` for a line that is not one with
    the ``required`` keys (strict UTF-8)."""
    from rgtools.validate import iter_text_lines

    rows = []
    for n, line in iter_text_lines(path, what):
        if not line.strip():
            continue
        try:
            row = json.loads(line)
        except ValueError:
            row = None
        if not isinstance(row, dict) or not set(required) <= row.keys():
            raise DataError(f"{path}:{n}", f"malformed {row_name} (expected JSON with {', '.join(required)}); "
                                           "run `rgtools export` again")
        rows.append(row)
    return rows


def _resolve_shards(shards: str | Path | Sequence[str | Path], split: str,
                    verify: bool = False) -> tuple[list[str], Path | None]:
    """Shard URLs of ``split`` and the export folder (for the manifest and the index), if known."""
    if isinstance(shards, (str, Path)) and Path(shards).is_dir():
        folder = Path(shards)
        manifest = read_shard_manifest(folder)
        check_shards(folder, manifest, split, verify=verify)
        urls = [str(folder / s["name"]) for s in manifest["shards"] if s["split"] == split]
        return urls, folder
    if isinstance(shards, (str, Path)):
        urls = [str(shards)]
    else:
        urls = [str(s) for s in shards]
    if not urls:
        raise ConfigError("shards: expected a shards folder, a tar path, a brace pattern or a list of tars")
    folder = Path(urls[0]).parent
    return urls, folder if (folder / "manifest.json").is_file() else None


def _instruction_rows(instructions: Any, folder: Path | None, dataset: str | None) -> tuple[list[dict], bool]:
    """Instruction rows, and whether they are matched by target (True) or by the ids stored in the shards."""
    if instructions is None:
        if folder is None:
            raise ConfigError("instructions: the shards folder has no manifest/index; pass instructions=")
        path = folder / "index" / "instructions.jsonl"
        if not path.is_file():
            raise DataError(path, "no instruction index beside the shards")
        return index_rows(path, ("id", "object_id", "part", "text", "split"), "the export's instruction index",
                          "instruction row"), False
    if isinstance(instructions, (str, Path)) or (
            isinstance(instructions, Sequence) and instructions and isinstance(instructions[0], (str, Path))):
        from rgtools.instructions.merge import load_approved

        if dataset is None:
            raise ConfigError("instructions: files given but the dataset is unknown; pass dataset=")
        paths = [instructions] if isinstance(instructions, (str, Path)) else list(instructions)
        instructions = load_approved([Path(p) for p in paths], dataset)
    rows = []
    for r in instructions:
        rec = r if isinstance(r, dict) else r.to_json()
        if rec.get("status", "approved") != "approved":
            continue  # drafts and rejected records never reach training
        if dataset is not None and rec.get("dataset", dataset) != dataset:
            continue
        rows.append({k: rec.get(k) for k in ("id", "object_id", "part", "kind", "style", "text", "split")})
    return rows, True


def collate(batch: Sequence[dict[str, Any]]) -> dict[str, Any]:
    """Stack the image-sized tensors (``rgb``, ``depth``, ``maps``, ``bbox``, ``mask``, ``crop``) and ``obj_id``;
    keep every variable-length or text field (``rects``, ``instruction``, ``part``, …) as a list."""
    torch = require("torch")
    if not batch:
        return {}
    out: dict[str, Any] = {}
    for key in batch[0]:
        values = [sample[key] for sample in batch]
        if key in STACKED:
            out[key] = torch.stack(values)
        elif key == "obj_id":
            out[key] = torch.tensor(values, dtype=torch.long)
        else:
            out[key] = values
    return out


# --------------------------------------------------------------------------------------------------
# The dataset
# --------------------------------------------------------------------------------------------------


def _buffer_shuffle(items: Iterable[Any], bufsize: int, rng: random.Random) -> Iterator[Any]:
    buf: list[Any] = []
    for item in items:
        if len(buf) < bufsize:
            buf.append(item)
            continue
        i = rng.randrange(len(buf))
        yield buf[i]
        buf[i] = item
    rng.shuffle(buf)
    yield from buf


def _torch_dataset_base():
    torch = require("torch")
    return torch.utils.data.IterableDataset


class ReasoningGraspDataset(_torch_dataset_base()):  # type: ignore[misc]
    """(frame, target, instruction) samples from rgtools shards; see the module docstring.

    Parameters
    ----------
    shards : path, pattern or list
        The export folder (its ``manifest.json`` lists the shards of each split), one tar, a brace
        pattern (``"out/train-{000000..000009}.tar"``) or a list of tars.
    split : "train" | "test"
        Frames of other splits are skipped; instructions are those of this split.
    scenarios : iterable of str, optional
        Subset of ``"object/explicit"``, ``"object/implicit"``, ``"part/explicit"``, ``"part/implicit"``.
    image_size : int
        S, the side of the square crop (e.g. 224 or 480).
    shuffle : bool
        Shuffle shards and samples (seeded by ``seed``, the epoch, the rank and the worker).
    seed : int
    instructions : None, path(s) or records, optional
        None: the instructions recorded by the export (``index/instructions.jsonl``, attached by id).
        Files or :class:`~rgtools.instructions.records.InstructionRecord` / dict records: attached by
        target (object id, part) and split, e.g. to train with a newer instruction set. Only approved
        records (files: merged with ``load_approved``) of the dataset are used.
    dataset : str, optional
        Dataset name for instruction files (default: the manifest's).
    crop_pad : float
        Margin around the workspace, as a fraction of its longer side.
    shuffle_buffer : int
        Samples held by the shuffle buffer.
    instructions_per_target : int, optional
        Use at most this many instructions per (frame, target), drawn with the sample RNG (all by default).
    depth_fill : "zero" | "inpaint"
        ``zero``: invalid depth stays 0 (the model fills it; ``ModelConfig.depth_fill``); ``inpaint``: the
        crop's holes are inpainted here (:func:`inpaint_depth`), off the training process with DataLoader
        workers.
    samples_per_epoch : int, optional
        For DDP training: every rank yields exactly this many samples per epoch (split over its
        DataLoader workers), cycling through its shards as often as needed, so that all ranks run the
        same number of steps (WebDataset's ``with_epoch`` pattern). When there are fewer shards than
        ranks × workers, every rank and worker reads all shards in its own seeded order.
    """

    def __init__(self, shards: str | Path | Sequence[str | Path], *, split: str = "train",
                 scenarios: Iterable[str] | None = None, image_size: int = 224, shuffle: bool = False,
                 seed: int = 0, instructions: Any = None, dataset: str | None = None, crop_pad: float = 0.1,
                 shuffle_buffer: int = 256, instructions_per_target: int | None = None,
                 samples_per_epoch: int | None = None, verify: bool = False, depth_fill: str = "zero",
                 masks: bool = False):
        super().__init__()
        self.masks = bool(masks)  # the ``mask`` field costs ~0.6 ms a target: only when a loss needs it
        if depth_fill not in ("zero", "inpaint"):
            raise ConfigError(f"depth_fill: expected zero or inpaint, found {depth_fill!r}")
        self.depth_fill = depth_fill
        if split not in ("train", "test"):
            raise ConfigError(f"split: expected train or test, found {split!r}")
        self.scenarios = tuple(SCENARIOS if scenarios is None else scenarios)
        bad = [s for s in self.scenarios if s not in SCENARIOS]
        if bad:
            raise ConfigError(f"scenarios: unknown {bad}; expected a subset of {list(SCENARIOS)}")
        if image_size < 8:
            raise ConfigError(f"image_size: expected at least 8 pixels, found {image_size}")
        self.split = split
        self.image_size = int(image_size)
        self.shuffle = bool(shuffle)
        self.seed = int(seed)
        self.crop_pad = float(crop_pad)
        self.shuffle_buffer = int(shuffle_buffer)
        self.instructions_per_target = instructions_per_target
        if samples_per_epoch is not None and samples_per_epoch < 1:
            raise ConfigError(f"samples_per_epoch: expected a positive count, found {samples_per_epoch}")
        self.samples_per_epoch = samples_per_epoch
        self.epoch = 0
        self.urls, self.folder = _resolve_shards(shards, split, verify)
        manifest = None
        if self.folder is not None:
            manifest = read_shard_manifest(self.folder)
        self.dataset = dataset or (manifest or {}).get("dataset")
        rows, self.by_target = _instruction_rows(instructions, self.folder, self.dataset)
        self.instructions = {row["id"]: row for row in rows}
        self.target_instructions: dict[tuple[int, str | None], list[str]] = {}
        for row in sorted(rows, key=lambda r: r["id"]):
            if row["split"] == split:
                self.target_instructions.setdefault((int(row["object_id"]), row["part"]), []).append(row["id"])

    def set_epoch(self, epoch: int) -> None:
        """Set the epoch that seeds the shuffles of the next iteration."""
        self.epoch = int(epoch)

    # ---------------------------------------------------------------------------------------------

    def _target_ids(self, target: dict[str, Any]) -> list[str]:
        part = target["part"] or None
        if self.by_target:
            ids = self.target_instructions.get((int(target["obj_id"]), part), [])
        else:
            ids = [i for i in target["instruction_ids"] if i in self.instructions]
        level = "part" if part else "object"
        return [i for i in ids if self.instructions[i]["split"] == self.split
                and f"{level}/{self.instructions[i]['style']}" in self.scenarios]

    def expand(self, fields: dict[str, bytes], rng: random.Random | None = None) -> list[dict[str, Any]]:
        """The samples of one raw frame sample (field → bytes); [] when none applies."""
        torch = require("torch")
        from rgtools.maps import rects_to_maps

        meta = json.loads(fields["json"])
        if meta["split"] != self.split:
            return []
        plan = []
        for target in meta["targets"]:
            ids = self._target_ids(target)
            if self.instructions_per_target is not None and len(ids) > self.instructions_per_target:
                ids = sorted((rng or random.Random(self.seed)).sample(ids, self.instructions_per_target))
            if ids:
                plan.append((target, ids))
        if not plan:
            return []
        frame = decode_sample(fields)
        size = self.image_size
        x0, y0, side = workspace_square(frame["inst"], self.crop_pad)
        crop = crop_transform(x0, y0, side, size)
        rgb = torch.from_numpy(np.ascontiguousarray(
            crop_square(frame["rgb"], x0, y0, side, size, nearest=False).transpose(2, 0, 1))).float().div_(255.0)
        depth_m = crop_square(frame["depth"], x0, y0, side, size, nearest=True).astype(np.float32)
        depth_m /= np.float32(meta.get("depth_scale", DEPTH_SCALE))
        if self.depth_fill == "inpaint":
            depth_m = inpaint_depth(depth_m)
        depth = torch.from_numpy(depth_m[None])
        crop_t = torch.tensor(crop, dtype=torch.float32)
        rects_all, rect_parts = frame["rects"], frame["rect_parts"]
        rect_obj = np.rint(rects_all[:, 6]).astype(np.int64)
        # every target name of the frame (what is in view): the reasoner's name verifier learns from it
        frame_names = sorted({t["target_name"] for t in meta["targets"]})
        samples = []
        for target, ids in plan:
            obj_id, part_index = int(target["obj_id"]), int(target["part_index"])
            select = rect_obj == obj_id
            obj_mask = frame["inst"] == obj_id + 1
            mask = obj_mask
            if part_index:
                select &= rect_parts == part_index
                mask = obj_mask & (frame["part"] == part_index)
            rects = rects_to_crop(rects_all[select], crop)
            bbox = mask_bbox(mask, crop)
            if bbox is None:
                bbox = rects_bbox(rects)
            obj_bbox = mask_bbox(obj_mask, crop) if part_index else bbox
            if obj_bbox is None:
                obj_bbox = bbox
            maps = torch.from_numpy(rects_to_maps(rects, size))
            extra = {"mask": torch.from_numpy(target_mask(mask, x0, y0, side, size, bbox))} if self.masks else {}
            rects_t = torch.from_numpy(rects)
            bbox_t = torch.from_numpy(bbox)
            obj_bbox_t = bbox_t if obj_bbox is bbox else torch.from_numpy(obj_bbox)
            for i in ids:
                row = self.instructions[i]
                level = "part" if part_index else "object"
                samples.append({
                    "rgb": rgb, "depth": depth, "maps": maps, "rects": rects_t, "bbox": bbox_t,
                    "object_bbox": obj_bbox_t, **extra, "crop": crop_t,
                    "instruction": row["text"], "instruction_id": i, "kind": row["kind"], "style": row["style"],
                    "level": level, "scenario": f"{level}/{row['style']}", "obj_id": obj_id,
                    "part": target["part"] or None, "target_name": target["target_name"], "key": meta["key"],
                    "frame_names": frame_names,
                })
        return samples

    def _stream(self, pipeline, rng: random.Random) -> Iterator[dict[str, Any]]:
        def samples() -> Iterator[dict[str, Any]]:
            url = None
            try:
                for raw in pipeline:
                    url = raw.get("__url__", url)
                    fields = {k: v for k, v in raw.items() if not k.startswith("__")}
                    yield from self.expand(fields, rng)
            except DataError:
                raise
            except Exception as exc:  # tarfile / decoder errors deep inside webdataset: name the shard
                raise self._corrupt(url, exc) from exc

        if self.shuffle:
            return _buffer_shuffle(samples(), self.shuffle_buffer, rng)
        return samples()

    def _corrupt(self, url: str | None, exc: Exception) -> DataError:
        """The error for a shard that fails while streaming: the first shard whose hash is wrong, if any."""
        if self.folder is not None:
            try:
                check_shards(self.folder, read_shard_manifest(self.folder), self.split, verify=True)
            except DataError as bad:
                return bad
        return DataError(url or (self.urls[0] if self.urls else "shards"),
                         f"corrupt shard ({type(exc).__name__}: {exc}); run `rgtools export` again")

    def __iter__(self) -> Iterator[dict[str, Any]]:
        wds = require("webdataset")
        rank, world, worker, num_workers = wds.utils.pytorch_worker_info()
        rng = random.Random(f"{self.seed}/{self.epoch}/{rank}/{worker}")
        if self.samples_per_epoch is None:
            pipeline = wds.WebDataset(
                self.urls, shardshuffle=len(self.urls) if self.shuffle else False, detshuffle=True,
                seed=(self.seed * 1_000_003 + self.epoch) % (2**31), nodesplitter=wds.split_by_node,
                workersplitter=wds.split_by_worker, empty_check=False)
            yield from self._stream(pipeline, rng)
            return
        # Fixed number of samples per rank: this worker's quota, cycling through its shards.
        quota = self.samples_per_epoch // num_workers + (worker < self.samples_per_epoch % num_workers)
        slot, slots = rank * num_workers + worker, world * num_workers
        mine = self.urls[slot::slots] if len(self.urls) >= slots else list(self.urls)
        produced, cycle = 0, 0
        while produced < quota:
            order = list(mine)
            if self.shuffle:
                random.Random(f"{self.seed}/{self.epoch}/{rank}/{worker}/{cycle}").shuffle(order)
            pipeline = wds.WebDataset(order, shardshuffle=False, nodesplitter=None, workersplitter=None,
                                      empty_check=False)
            before = produced
            for sample in self._stream(pipeline, rng):
                yield sample
                produced += 1
                if produced >= quota:
                    return
            if produced == before:
                log.warning("shards %s yield no %s samples; stopping after %d of %d", mine[:3], self.split,
                            produced, quota)
                return
            cycle += 1

    def instruction_pairs(self) -> list[tuple[str, str]]:
        """The distinct (instruction text, target name) pairs of this split and its scenarios, sorted.

        Read from the export's target index (no images are decoded); used to warm up a reasoning
        backend on text alone. Empty without an index.
        """
        if self.folder is None or not (self.folder / "index" / "targets.jsonl").is_file():
            return []
        pairs: set[tuple[str, str]] = set()
        for row in index_rows(self.folder / "index" / "targets.jsonl", TARGET_KEYS):
            if row["split"] == self.split:
                pairs.update((self.instructions[i]["text"], row["target_name"]) for i in self._target_ids(row))
        return sorted(pairs)

    def count(self) -> int | None:
        """Samples of one full pass over all ranks and workers, from the export's index (None without one).

        Counts only the shards this dataset reads and applies ``instructions_per_target``; with
        ``samples_per_epoch`` it is ``samples_per_epoch × world size``.
        """
        if self.samples_per_epoch is not None:
            wds = require("webdataset")
            return self.samples_per_epoch * wds.utils.pytorch_worker_info()[1]
        if self.folder is None or not (self.folder / "index" / "targets.jsonl").is_file():
            return None
        from braceexpand import braceexpand

        names = {Path(u).name for url in self.urls for u in braceexpand(url)}
        keys = {row["key"] for row in index_rows(self.folder / "index" / "samples.jsonl", ("key", "shard"))
                if row["shard"] in names}
        total = 0
        for row in index_rows(self.folder / "index" / "targets.jsonl", TARGET_KEYS):
            if row["split"] == self.split and row["key"] in keys:
                n = len(self._target_ids(row))
                total += n if self.instructions_per_target is None else min(n, self.instructions_per_target)
        return total
