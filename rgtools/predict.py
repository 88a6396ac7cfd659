"""Inference on one image: ``rgtools predict`` and :func:`predict`.

Usage::

    rgtools predict --ckpt runs/reasoning --rgb scene.png --instruction "I want to drink some coffee"
    rgtools predict --ckpt runs/reasoning-d --rgb rgb.png --depth depth.png --camera K.json \\
        --instruction "hand me the mug by its handle" --out pred/

The image is cropped to a square (``--crop X0,Y0,SIDE`` in image pixels; default: the largest centred
square, as the paper's robot experiments used a 480 × 480 crop of the camera image), resized to the
model's input size, and the model's top-k rectangles are mapped back to image pixels. With a depth image
and camera intrinsics, each rectangle becomes a top-down 6D grasp in the camera frame: the height comes
from the depth at the grasp centre (:func:`rgtools.grasps.rects_to_grasps`).

Inputs: ``--rgb`` any image OpenCV reads; ``--depth`` a 16-bit PNG in millimetres (0 = invalid) or a
``.npy`` array (uint16 millimetres, or float metres); ``--camera`` a JSON file with ``{"K": 3×3}``,
``{"fx", "fy", "cx", "cy"}``, or a camera name (``kinect``, ``realsense``).

Outputs (``--out``, default ``predictions/``): ``<stem>.json`` ::

    {"instruction": "...", "text": "mug handle" | null, "crop": [x0, y0, scale],
     "rects": [[cx, cy, ox, oy, h, score, obj_id], ...],      # image pixels, best first
     "grasps": [[17 columns], ...] | null,                     # camera frame, metres (docs/conventions.md)
     "grasp_rect_index": [...]}                                # which rect each grasp came from

and ``<stem>.png``, the overlay of the top-k rectangles on the image.
"""

from __future__ import annotations

import json
import logging
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

from rgtools.constants import DEPTH_SCALE
from rgtools.errors import ConfigError, DataError
from rgtools.fileio import write_json

log = logging.getLogger(__name__)


@dataclass
class PredictConfig:
    """Options of ``rgtools predict``."""

    ckpt: str = ""
    """Run folder (or its ``model.safetensors``) written by ``rgtools train``."""
    rgb: str = ""
    """Colour image."""
    instruction: str = ""
    """The (explicit or implicit) instruction."""
    depth: str | None = None
    """Depth image: 16-bit PNG in millimetres or .npy (needed by depth models and for 6D grasps)."""
    camera: str | None = None
    """Camera intrinsics JSON (``{"K": ...}`` or fx/fy/cx/cy) or a camera name; needed for 6D grasps."""
    crop: tuple[int, int, int] | None = None
    """Square crop (x0, y0, side) in image pixels; None: the largest centred square."""
    k: int = 3
    """Number of grasps."""
    out: str = "predictions"
    """Output folder."""
    device: str = "auto"
    """``auto``, ``cpu`` or ``cuda``."""
    height_ratio: float = 0.5
    """Jaw height of the rectangles as a fraction of their opening."""

    def validate(self) -> PredictConfig:
        if not self.ckpt:
            raise ConfigError("--ckpt: a run folder is required")
        if not self.rgb or not Path(self.rgb).is_file():
            raise ConfigError(f"--rgb {self.rgb!r}: image not found")
        if not self.instruction.strip():
            raise ConfigError("--instruction: an instruction is required")
        if self.depth and not Path(self.depth).is_file():
            raise ConfigError(f"--depth {self.depth}: file not found")
        if self.camera and self.camera not in ("kinect", "realsense") and not Path(self.camera).is_file():
            raise ConfigError(f"--camera {self.camera}: expected a JSON file or kinect/realsense")
        if self.k < 1:
            raise ConfigError(f"-k must be ≥ 1, got {self.k}")
        if self.crop is not None and (len(self.crop) != 3 or self.crop[2] < 1):
            raise ConfigError(f"--crop: expected X0,Y0,SIDE with SIDE ≥ 1, got {self.crop}")
        return self


@dataclass
class PredictResult:
    """What :func:`predict` returns."""

    rects: np.ndarray
    """(k, 7) float32 rectangles in image pixels, best first."""
    rects_crop: np.ndarray
    """(k, 7) float32 the same in crop pixels."""
    grasps: np.ndarray | None
    """(n, 17) float32 top-down 6D grasps in the camera frame (with depth and camera), else None."""
    text: str | None
    """The generated target name (reasoning models)."""
    json_path: Path
    overlay_path: Path


def read_rgb(path: str | Path) -> np.ndarray:
    """(H, W, 3) uint8 RGB."""
    import cv2

    img = cv2.imread(str(path), cv2.IMREAD_COLOR)
    if img is None:
        raise DataError(path, "not an image OpenCV can read")
    return cv2.cvtColor(img, cv2.COLOR_BGR2RGB)


def read_depth_mm(path: str | Path) -> np.ndarray:
    """(H, W) uint16 depth in millimetres from a 16-bit PNG or a .npy (uint16 mm or float metres)."""
    import cv2

    path = Path(path)
    if path.suffix == ".npy":
        arr = np.load(path)
        if np.issubdtype(arr.dtype, np.floating):
            arr = np.round(np.nan_to_num(arr) * DEPTH_SCALE)
    else:
        arr = cv2.imread(str(path), cv2.IMREAD_UNCHANGED)
        if arr is None:
            raise DataError(path, "not an image OpenCV can read")
    arr = np.squeeze(arr)
    if arr.ndim != 2:
        raise DataError(path, f"depth must be (H, W), found shape {arr.shape}")
    return np.clip(arr, 0, 65535).astype(np.uint16)


def read_camera(spec: str) -> np.ndarray | str:
    """A camera name, or the 3×3 K of a JSON file (``{"K": ...}`` or ``{"fx", "fy", "cx", "cy"}``)."""
    if spec in ("kinect", "realsense"):
        return spec
    try:
        doc = json.loads(Path(spec).read_text(encoding="utf-8"))
        if isinstance(doc, list):
            doc = {"K": doc}
        if "K" in doc:
            K = np.asarray(doc["K"], dtype=np.float64).reshape(3, 3)
        else:
            K = np.array([[doc["fx"], 0, doc["cx"]], [0, doc["fy"], doc["cy"]], [0, 0, 1]], dtype=np.float64)
    except (OSError, ValueError, KeyError, TypeError) as exc:
        raise DataError(spec, f"expected {{\"K\": 3x3}} or {{\"fx\", \"fy\", \"cx\", \"cy\"}} ({exc})") from exc
    if not np.all(np.isfinite(K)) or K[0, 0] <= 0 or K[1, 1] <= 0:
        raise DataError(spec, f"intrinsics must be finite with fx, fy > 0, got fx={K[0, 0]}, fy={K[1, 1]}")
    return K


def rects_from_crop(rects: np.ndarray, crop: tuple[float, float, float]) -> np.ndarray:
    """Inverse of ``rgtools.data.rects_to_crop``: crop-pixel rectangles → image pixels."""
    x0, y0, scale = crop
    out = np.array(rects, dtype=np.float32).reshape(-1, 7)
    out[:, [0, 2]] = out[:, [0, 2]] / scale + x0
    out[:, [1, 3]] = out[:, [1, 3]] / scale + y0
    out[:, 4] /= scale
    return out


def predict(cfg: PredictConfig | None = None, /, **kwargs) -> PredictResult:
    """Predict top-k grasps for one image and instruction; ``predict(ckpt=..., rgb=..., instruction=...)``
    is the same as passing a :class:`PredictConfig`."""
    import torch

    from rgtools.data import crop_square, crop_transform
    from rgtools.evaluate import draw_overlay
    from rgtools.grasps import rects_to_grasps
    from rgtools.maps import maps_to_rects
    from rgtools.train import load_model, pick_device

    cfg = (cfg or PredictConfig(**kwargs)).validate()
    device = pick_device(cfg.device)
    model, _ = load_model(cfg.ckpt, device)
    size = model.cfg.image_size
    rgb = read_rgb(cfg.rgb)
    h, w = rgb.shape[:2]
    depth_mm = read_depth_mm(cfg.depth) if cfg.depth else None
    if depth_mm is not None and depth_mm.shape != (h, w):
        raise DataError(cfg.depth, f"depth is {depth_mm.shape[1]}x{depth_mm.shape[0]}, the RGB image {w}x{h}")
    if model.cfg.use_depth and depth_mm is None:
        raise ConfigError(f"--depth: the model in {cfg.ckpt} was trained with depth; give a depth image")
    if cfg.crop is not None:
        x0, y0, side = (int(v) for v in cfg.crop)
        if x0 < 0 or y0 < 0 or x0 + side > w or y0 + side > h:
            raise ConfigError(f"--crop {x0},{y0},{side}: the square must lie inside the {w}x{h} image")
    else:
        side = min(h, w)
        x0, y0 = (w - side) // 2, (h - side) // 2
    crop = crop_transform(x0, y0, side, size)
    rgb_crop = crop_square(rgb, x0, y0, side, size, nearest=False)
    batch = {"rgb": torch.from_numpy(rgb_crop.transpose(2, 0, 1).copy()).float().div(255.0)[None].to(device),
             "instruction": [cfg.instruction], "target_name": [""]}
    if depth_mm is not None:
        d = crop_square(depth_mm, x0, y0, side, size, nearest=True).astype(np.float32) / DEPTH_SCALE
        batch["depth"] = torch.from_numpy(d)[None, None].to(device)
    else:
        batch["depth"] = torch.zeros(1, 1, size, size, device=device)
    inf = model.infer(batch)
    maps = inf.maps[0].numpy()
    rects_crop = maps_to_rects(*maps, k=cfg.k, min_distance=max(2, round(20 * size / 224)),
                               height_ratio=cfg.height_ratio)
    rects = rects_from_crop(rects_crop, crop)
    text = inf.texts[0] if inf.texts is not None else None
    grasps, kept = None, None
    if depth_mm is not None and cfg.camera:
        grasps, kept = rects_to_grasps(rects, depth_mm, read_camera(cfg.camera))
        if len(grasps) < len(rects):
            log.warning("%d of %d grasps have no valid depth at their centre and were dropped",
                        len(rects) - len(grasps), len(rects))
    elif cfg.camera and depth_mm is None:
        log.warning("--camera without --depth: no 6D grasps (the height comes from the depth image)")
    out = Path(cfg.out)
    out.mkdir(parents=True, exist_ok=True)
    stem = Path(cfg.rgb).stem
    doc = {"instruction": cfg.instruction, "text": text, "crop": [float(c) for c in crop],
           "image_size": size, "rects": np.round(rects, 3).tolist(),
           "grasps": None if grasps is None else np.round(grasps, 6).tolist(),
           "grasp_rect_index": None if kept is None else kept.tolist(),
           "checkpoint": str(cfg.ckpt), "settings": {k: v for k, v in asdict(cfg).items() if k != "crop"}}
    json_path = out / f"{stem}.json"
    write_json(json_path, doc)
    title = cfg.instruction + (f" -> [SPT] {text} [SPT]" if text is not None else "")
    overlay_path = draw_overlay(rgb, rects, None, out / f"{stem}.png", title=title)
    return PredictResult(rects=rects, rects_crop=rects_crop, grasps=grasps, text=text, json_path=json_path,
                         overlay_path=overlay_path)
