"""One frame = one WebDataset sample: what goes into it and how it is encoded and decoded.

Members of the sample with key ``s0003_kinect_0042`` (scene 3, camera ``kinect``, frame 42):

================  ==============================================================================
field             content
================  ==============================================================================
``rgb.jpg``       RGB image (or ``rgb.png``; ``--rgb-format``), 8-bit
``depth.png``     depth, uint16 millimetres (0 = invalid), exactly as in the dataset
``inst.png``      instance mask: 0 background, obj_id + 1 (uint8, or uint16 above 255)
``part.png``      part mask: 1-based part index of the object under each pixel (0 = unlabelled), uint8
``rect.npy``      (M, 7) float32 rectangle grasps (image pixels; column 6 = obj_id)
``rect_part.npy`` (M,) int16 part index of each rectangle (0 = no part)
``grasp.npy``     (G, 17) float32 6D grasps in the camera frame, G ≤ ``max_grasps``: those with a
                  positive score, best first (stable order)
``grasp_part.npy`` (G,) int16 part index of each 6D grasp (0 = no part)
``json``          frame metadata (below)
================  ==============================================================================

The JSON has the same keys in every sample (so ``datasets`` infers one schema): ``key``, ``dataset``,
``split``, ``scene_id``, ``camera``, ``ann_id``, ``width``, ``height``, ``depth_scale`` (png units per
metre), ``K`` (3×3), ``camera_pose`` (4×4, ``T_cam0←cam_i``), ``obj_ids``, ``object_poses`` (K×4×4,
``T_cam_i←obj``), ``rgb_format``, ``num_rects``, ``num_grasps``, ``num_grasps_total`` (before the bound),
``format_version`` and ``targets``: one entry per object and per (object, part) with at least one
rectangle, ``{obj_id, name, part, part_index, level, target_name, num_rects, instruction_ids}``, where
``part`` is ``""`` for an object-level target (a string in every sample, for a stable schema) and
``instruction_ids`` are the ids of the instructions of that target in the frame's split.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np

from rgtools import graspnet
from rgtools.constants import DEPTH_SCALE
from rgtools.errors import DataError
from rgtools.export.encode import (
    decode_image,
    decode_npy,
    encode_jpg,
    encode_json,
    encode_npy,
    encode_png,
)
from rgtools.export.units import FrameId
from rgtools.formats import FrameLabels

#: Bumped when the member layout or the JSON schema changes.
FORMAT_VERSION = 1
#: Score column of the 17-column 6D grasp layout (``docs/conventions.md``).
GRASP_SCORE_COL = 0
#: Object-id column of the 7-column rectangle layout.
RECT_OBJ_COL = 6


@dataclass(frozen=True)
class LabelledFrame:
    """What the export reads for one frame: the dataset's :class:`rgtools.graspnet.Frame` and its part
    labels (:class:`rgtools.formats.FrameLabels`, written by ``rgtools project``).

    The properties name the arrays a sample is made of: ``rgb`` (H, W, 3) uint8; ``depth`` (H, W) uint16 mm
    (0 = invalid); ``inst`` (H, W) obj_id + 1; ``part`` (H, W) uint8 1-based part index; ``K`` (3, 3);
    ``camera_pose`` (4, 4) ``T_cam0←cam_i``; ``obj_ids`` (K,); ``object_poses`` (K, 4, 4) ``T_cam_i←obj``;
    ``rects`` (M, 7) float32 px with ``rect_parts`` (M,) int16; ``grasps`` (G, 17) float32 camera frame with
    ``grasp_parts`` (G,) int16.
    """

    frame: graspnet.Frame
    labels: FrameLabels

    @property
    def id(self) -> FrameId:
        return FrameId(self.frame.scene_id, self.frame.camera, self.frame.ann_id)

    rgb = property(lambda self: self.frame.rgb)
    depth = property(lambda self: self.frame.depth)
    inst = property(lambda self: self.frame.label)
    K = property(lambda self: self.frame.K)
    camera_pose = property(lambda self: self.frame.camera_pose)
    obj_ids = property(lambda self: self.frame.obj_ids)
    object_poses = property(lambda self: self.frame.poses)
    part = property(lambda self: np.asarray(self.labels.part_mask))
    rects = property(lambda self: np.asarray(self.labels.rects, dtype=np.float32))
    rect_parts = property(lambda self: np.asarray(self.labels.rect_parts, dtype=np.int16))
    grasps = property(lambda self: np.asarray(self.labels.grasps, dtype=np.float32))
    grasp_parts = property(lambda self: np.asarray(self.labels.grasp_parts, dtype=np.int16))


@dataclass(frozen=True)
class SampleSettings:
    """The export settings that change a sample's bytes."""

    rgb_format: str = "jpg"
    jpeg_quality: int = 95
    max_grasps: int = 2000
    dataset: str = ""


def _floats(array: np.ndarray, key: str, name: str) -> list:
    """Nested lists of Python floats, rounded to 9 decimals (stable, NaN-free JSON)."""
    array = np.asarray(array, dtype=np.float64)
    if not np.all(np.isfinite(array)):
        raise DataError(key, f"{name} has non-finite values")
    return np.round(array, 9).tolist()


def bound_grasps(grasps: np.ndarray, parts: np.ndarray, max_grasps: int) -> tuple[np.ndarray, np.ndarray]:
    """Keep the 6D grasps with a positive score, best first, at most ``max_grasps`` (stable on ties).

    Returns
    -------
    grasps : (G', 17) float32
    parts : (G',) int16
    """
    grasps = np.asarray(grasps, dtype=np.float32).reshape(-1, 17)
    parts = np.asarray(parts, dtype=np.int16).reshape(-1)
    keep = np.flatnonzero(grasps[:, GRASP_SCORE_COL] > 0)
    order = keep[np.argsort(-grasps[keep, GRASP_SCORE_COL], kind="stable")][:max(0, max_grasps)]
    return grasps[order], parts[order]


def frame_targets(frame: LabelledFrame, catalog: Mapping[int, tuple[str, list[str]]],
                  instructions: Mapping[str, list[str]]) -> list[dict[str, Any]]:
    """The targets of a frame: each object, and each (object, part), with at least one rectangle.

    Parameters
    ----------
    catalog : {obj_id: (name, parts)}
    instructions : {target key: sorted instruction ids}, target key ``"<obj_id>/<part or ''>"``
    """
    rects = np.asarray(frame.rects, dtype=np.float32).reshape(-1, 7)
    obj = np.rint(rects[:, RECT_OBJ_COL]).astype(np.int64)
    part = np.asarray(frame.rect_parts, dtype=np.int64).reshape(-1)
    if part.shape[0] != obj.shape[0]:
        raise DataError(frame.id.key, f"rect_parts has {part.shape[0]} rows, rects has {obj.shape[0]}")
    targets: list[dict[str, Any]] = []
    objects, obj_counts = np.unique(obj, return_counts=True)
    pairs, pair_counts = np.unique(np.stack([obj, part], axis=1)[part > 0], axis=0, return_counts=True)
    for o, n in zip(objects.tolist(), obj_counts.tolist(), strict=True):
        if o not in catalog:
            raise DataError(frame.id.key, f"object id {o} of a rectangle is not in the catalog")
        name, part_names = catalog[o]
        entries = [("", 0, n)]
        for (po, pi), pn in zip(pairs.tolist(), pair_counts.tolist(), strict=True):
            if po != o:
                continue
            if not 1 <= pi <= len(part_names):
                raise DataError(frame.id.key, f"part index {pi} of object {o} is outside 1..{len(part_names)}")
            entries.append((part_names[pi - 1], pi, pn))
        for part_name, part_index, count in entries:
            targets.append({
                "obj_id": o,
                "name": name,
                "part": part_name,
                "part_index": part_index,
                "level": "part" if part_index else "object",
                "target_name": f"{name} {part_name}" if part_index else name,
                "num_rects": count,
                "instruction_ids": list(instructions.get(f"{o}/{part_name}", [])),
            })
    return targets


def encode_frame(frame: LabelledFrame, split: str, settings: SampleSettings,
                 catalog: Mapping[int, tuple[str, list[str]]],
                 instructions: Mapping[str, list[str]]) -> tuple[dict[str, bytes], dict[str, Any]]:
    """Encode one frame into its sample's members; also return the JSON metadata (for the index)."""
    rgb = np.asarray(frame.rgb)
    h, w = rgb.shape[:2]
    for name, image in (("depth", frame.depth), ("inst", frame.inst), ("part", frame.part)):
        if np.asarray(image).shape != (h, w):
            raise DataError(frame.id.key, f"{name} has shape {np.asarray(image).shape}, rgb is {(h, w)}")
    rects = np.asarray(frame.rects, dtype=np.float32).reshape(-1, 7)
    rect_parts = np.asarray(frame.rect_parts, dtype=np.int16).reshape(-1)
    all_grasps = np.asarray(frame.grasps, dtype=np.float32).reshape(-1, 17)
    grasps, grasp_parts = bound_grasps(all_grasps, frame.grasp_parts, settings.max_grasps)
    inst = np.asarray(frame.inst)
    inst = inst.astype(np.uint16 if inst.max(initial=0) > 255 else np.uint8)
    part = np.asarray(frame.part)
    if part.max(initial=0) > 255:
        raise DataError(frame.id.key, "part mask has indices above 255")
    meta = {
        "key": frame.id.key,
        "dataset": settings.dataset,
        "split": split,
        "scene_id": frame.id.scene_id,
        "camera": frame.id.camera,
        "ann_id": frame.id.ann_id,
        "width": int(w),
        "height": int(h),
        "depth_scale": DEPTH_SCALE,
        "K": _floats(frame.K, frame.id.key, "K"),
        "camera_pose": _floats(frame.camera_pose, frame.id.key, "camera pose"),
        "obj_ids": [int(o) for o in np.asarray(frame.obj_ids).reshape(-1)],
        "object_poses": _floats(np.asarray(frame.object_poses).reshape(-1, 4, 4), frame.id.key, "object poses"),
        "rgb_format": settings.rgb_format,
        "num_rects": int(rects.shape[0]),
        "num_grasps": int(grasps.shape[0]),
        "num_grasps_total": int(all_grasps.shape[0]),
        "format_version": FORMAT_VERSION,
        "targets": frame_targets(frame, catalog, instructions),
    }
    if settings.rgb_format == "jpg":
        rgb_field, rgb_bytes = "rgb.jpg", encode_jpg(rgb, settings.jpeg_quality)
    else:
        rgb_field, rgb_bytes = "rgb.png", encode_png(rgb, rgb=True)
    fields = {
        rgb_field: rgb_bytes,
        "depth.png": encode_png(np.asarray(frame.depth, dtype=np.uint16)),
        "inst.png": encode_png(inst),
        "part.png": encode_png(part.astype(np.uint8)),
        "rect.npy": encode_npy(rects),
        "rect_part.npy": encode_npy(rect_parts),
        "grasp.npy": encode_npy(grasps),
        "grasp_part.npy": encode_npy(grasp_parts.astype(np.int16)),
        "json": encode_json(meta),
    }
    return fields, meta


def decode_sample(fields: Mapping[str, bytes], *, images: bool = True) -> dict[str, Any]:
    """Decode a raw sample (field → bytes, as read from a tar) into arrays, keeping 16-bit depth.

    Returns a dict with ``meta`` (the JSON), ``rgb`` (H, W, 3) uint8, ``depth`` (H, W) uint16 mm,
    ``inst`` and ``part`` masks, ``rects`` (M, 7) float32, ``rect_parts`` (M,) int16, ``grasps``
    (G, 17) float32, ``grasp_parts`` (G,) int16. ``images=False`` skips the four images.
    """
    import json

    meta = json.loads(fields["json"])
    out: dict[str, Any] = {"meta": meta}
    if images:
        rgb = fields.get("rgb.jpg") or fields.get("rgb.png")
        if rgb is None:
            raise DataError(meta.get("key", "?"), "sample has no rgb.jpg or rgb.png member")
        out["rgb"] = decode_image(rgb)
        out["depth"] = decode_image(fields["depth.png"])
        out["inst"] = decode_image(fields["inst.png"])
        out["part"] = decode_image(fields["part.png"])
    out["rects"] = decode_npy(fields["rect.npy"])
    out["rect_parts"] = decode_npy(fields["rect_part.npy"])
    out["grasps"] = decode_npy(fields["grasp.npy"])
    out["grasp_parts"] = decode_npy(fields["grasp_part.npy"])
    return out
