"""Cornell-style grasp files that GR-ConvNet / GG-CNN trainers read unmodified, for object or part grasps.

``rgtools export --format cornell`` writes one Cornell "image" per (frame, target) of the chosen level
(``--cornell-level object``: every object with rectangles; ``part``: every (object, part) with
rectangles). Each image is a ``--cornell-size`` window (default 640×480, Cornell's image size, which
GR-ConvNet's loader hard-codes) cut from the camera frame around the target::

    <out>/<split>/scene_%04d/pcd<stem>_r.png       RGB window (8-bit PNG)
    <out>/<split>/scene_%04d/pcd<stem>_d.tiff      depth window, float32 metres, holes inpainted
    <out>/<split>/scene_%04d/pcd<stem>_d_raw.tiff  the same before inpainting, 0 = hole (--cornell-raw-depth)
    <out>/<split>/scene_%04d/pcd<stem>_cpos.txt    the target's rectangles in window pixels: 4 lines "x y" each
    <out>/<split>/scene_%04d/pcd<stem>_cneg.txt    negative rectangles: always empty (rgtools has none)
    <out>/<split>/scene_%04d/pcd<stem>_mask.png    the target's mask in the window (255 on the object or part)
    <out>/index.jsonl                              one row per image (below)
    <out>/manifest.json                            counts, settings, split, sha256 of every group of files
    <out>/_parts/<split>-%06d.json                 completion record of each group of frames (resume)

``<stem> = <frame key>_<obj_id:03d>`` plus ``_<part slug>`` at part level (:func:`part_slugs`; two parts
of one object whose slugs collide are refused). GR-ConvNet's ``CornellDataset`` globs
``<dir>/*/pcd*cpos.txt`` and derives ``…d.tiff`` and ``…r.png`` from each name, so pass ``<out>/train``
as its ``--dataset-path``.

**Window.** GR-ConvNet crops S×S (224 or 300) around the integer mean of all corners of a file,
clamped to a 640×480 image. The window is centred on that same point (:func:`window_origin`), clamped
inside the frame, so the crop lands on the target. A frame smaller than the window is padded (RGB and
depth edge pixels repeated, mask 0). Rectangles whose centre falls outside the window are left out of
``cpos`` and counted (``rects_outside``); a target left with none is skipped and counted.

**Depth** is converted to float32 metres and its holes (0) are inpainted as Cornell's
``generate_cornell_depth.py`` does before training: a 1-pixel reflected border, scaled into [0, 1],
``cv2.inpaint(..., radius 1, INPAINT_NS)``, border removed, scaled back (:func:`inpaint_depth`). It is
done once per frame over the bounding box of that frame's windows. Cornell's own values are Euclidean
distances from the sensor; these are the dataset's z-depths.

**Corners** (as GR-ConvNet's ``GraspRectangle`` reads them): with ``a = open − centre`` (half the jaw
opening) and ``n`` the unit normal of ``a`` times half the rectangle height, ``c − a − n, c + a − n,
c + a + n, c − a + n``. The first edge spans the jaw opening (GR-ConvNet's grasp *length*), the second
the jaw height. GR-ConvNet's angle of that edge is anticlockwise-positive on screen, i.e. minus the
clockwise-positive ``rgtools.grasps.rect_angles`` of the same rectangle (modulo π).

**Work units, resume, reproducibility** mirror the WebDataset export: the frames of each split are cut
into the same fixed groups (``--frames-per-shard``); one job writes every file of a group atomically and
then its completion record (sha256 of every file, and the fingerprint of its inputs and settings). A
rerun keeps a group whose record matches and whose files are intact, and rewrites the rest. The bytes
depend only on the inputs, the settings and the encoder versions, never on the executor.
"""

from __future__ import annotations

import hashlib
import json
import logging
import re
from collections.abc import Callable, Iterator, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Protocol

import cv2
import numpy as np

from rgtools import fileio, progress
from rgtools.errors import ConfigError, DataError
from rgtools.export.encode import encode_json, encode_png
from rgtools.export.sample import LabelledFrame, frame_targets
from rgtools.export.units import SPLITS, FrameId, ShardPlan
from rgtools.export.writer import fingerprint_or_kept, input_stamps, no_space_error, record_path
from rgtools.grasps.camera import inpaint_depth

log = logging.getLogger(__name__)

#: Bumped when the files, names or index schema change (part of every group's fingerprint).
CORNELL_FORMAT_VERSION = 2
#: Cornell's image size, which GR-ConvNet's loader assumes (``_get_crop_attrs``, ``get_depth``, ``get_rgb``).
CORNELL_SIZE: tuple[int, int] = (640, 480)
MANIFEST = "manifest.json"
INDEX = "index.jsonl"
LEVELS = ("object", "part")

RunJobs = Callable[[Callable[[Any], Any], Sequence[Any]], Iterator[Any]]


class CornellSource(Protocol):
    """What a Cornell job needs from a dataset: frames by id (must pickle for the process/Ray executors)."""

    def load(self, frame: FrameId) -> LabelledFrame: ...


@dataclass(frozen=True)
class CornellSettings:
    """Settings that change the bytes of a Cornell export."""

    #: ``object`` (one image per object target) or ``part`` (per (object, part) target)
    level: str = "object"
    #: window (width, height) in pixels
    size: tuple[int, int] = CORNELL_SIZE
    #: also write the depth before inpainting (``pcd<stem>_d_raw.tiff``)
    raw_depth: bool = False

    def to_json(self) -> dict[str, Any]:
        return {"level": self.level, "size": list(self.size), "raw_depth": self.raw_depth}


def parse_size(value: str | Sequence[int], option: str = "--cornell-size") -> tuple[int, int]:
    """``"640,480"`` or ``(640, 480)`` → ``(640, 480)``; anything else raises :class:`ConfigError`."""
    if isinstance(value, str):
        parts = [p.strip() for p in value.replace("x", ",").split(",")]
    else:
        parts = list(value)
    try:
        w, h = (int(p) for p in parts)
    except (TypeError, ValueError):
        raise ConfigError(f"{option}: expected W,H in pixels like 640,480, found {value!r}") from None
    if w < 1 or h < 1:
        raise ConfigError(f"{option}: width and height must be positive, found {w},{h}")
    return w, h


# ----------------------------------------------------------------------------------------------- geometry


def rect_corners(rects: np.ndarray) -> np.ndarray:
    """Cornell corner points of rectangle grasps.

    Parameters
    ----------
    rects : (M, 7) float
        Rectangle grasps (centre x, centre y, open x, open y, height, score, obj_id), pixels.

    Returns
    -------
    corners : (M, 4, 2) float64
        x, y of ``c − a − n, c + a − n, c + a + n, c − a + n`` (see the module docstring).
    """
    rects = np.asarray(rects, dtype=np.float64).reshape(-1, 7)
    c = rects[:, 0:2]
    a = rects[:, 2:4] - c
    length = np.linalg.norm(a, axis=1, keepdims=True)
    unit = np.divide(a, length, out=np.zeros_like(a), where=length > 0)
    n = np.stack([-unit[:, 1], unit[:, 0]], axis=1) * (rects[:, 4:5] / 2.0)
    return np.stack([c - a - n, c + a - n, c + a + n, c - a + n], axis=1)


def cpos_text(rects: np.ndarray, origin: tuple[int, int] = (0, 0)) -> str:
    """The ``pcd*cpos.txt`` text of rectangles: 4 lines ``"x y"`` per rectangle (2 decimals).

    ``origin`` (x0, y0) is subtracted first: image pixels → window pixels.
    """
    corners = rect_corners(rects).reshape(-1, 2) - np.asarray(origin, dtype=np.float64)
    return "".join(f"{x:.2f} {y:.2f}\n" for x, y in corners)


def window_origin(corners: np.ndarray, image_wh: tuple[int, int], size_wh: tuple[int, int]) -> tuple[int, int]:
    """Top-left (x0, y0) of the window centred where GR-ConvNet centres its crop, clamped inside the image.

    Parameters
    ----------
    corners : (M, 4, 2) float
        Corners (x, y) of the target's rectangles in image pixels, M ≥ 1.
    image_wh, size_wh : (width, height) of the image and of the window.

    GR-ConvNet's centre is the integer mean of the rounded corners; the window puts it at
    ``(W // 2, H // 2)``. An image smaller than the window gives origin 0 on that axis (padded).
    """
    centre = np.floor(np.rint(np.asarray(corners, dtype=np.float64)).reshape(-1, 2).mean(axis=0)).astype(np.int64)
    out = []
    for c, img, win in zip(centre.tolist(), image_wh, size_wh, strict=True):
        out.append(int(min(max(c - win // 2, 0), max(img - win, 0))))
    return out[0], out[1]


def crop_window(image: np.ndarray, origin: tuple[int, int], size_wh: tuple[int, int],
                pad: str = "edge") -> np.ndarray:
    """The ``size_wh`` window of ``image`` at ``origin``; parts outside the image are padded.

    ``pad="edge"`` repeats the edge pixels, ``"zero"`` fills 0. Returns a new (H, W[, C]) array.
    """
    x0, y0 = origin
    w, h = size_wh
    ih, iw = image.shape[:2]
    part = image[y0:min(y0 + h, ih), x0:min(x0 + w, iw)]
    bottom, right = h - part.shape[0], w - part.shape[1]
    if bottom == 0 and right == 0:
        return np.ascontiguousarray(part)
    border = cv2.BORDER_REPLICATE if pad == "edge" else cv2.BORDER_CONSTANT
    return cv2.copyMakeBorder(np.ascontiguousarray(part), 0, bottom, 0, right, border, value=0)


def encode_tiff(depth_m: np.ndarray) -> bytes:
    """Uncompressed float32 TIFF (as Cornell's depth files), deterministic bytes."""
    ok, buf = cv2.imencode(".tiff", np.ascontiguousarray(depth_m, dtype=np.float32),
                           [cv2.IMWRITE_TIFF_COMPRESSION, 1])
    if not ok:
        raise ValueError("TIFF encoding failed")
    return buf.tobytes()


# ----------------------------------------------------------------------------------------------- names


def slug(text: str) -> str:
    """A file-name-safe form of a part name: lower case, runs of other characters → ``-``."""
    return re.sub(r"[^a-z0-9]+", "-", text.lower()).strip("-") or "part"


def part_slugs(catalog: Mapping[int, tuple[str, list[str]]]) -> dict[tuple[int, str], str]:
    """``{(obj_id, part name): slug}``; two parts of one object with the same slug raise :class:`ConfigError`."""
    out: dict[tuple[int, str], str] = {}
    for obj_id, (name, parts) in sorted(catalog.items()):
        seen: dict[str, str] = {}
        for part in parts:
            s = slug(part)
            if s in seen and seen[s] != part:
                raise ConfigError(f"Cornell export: parts {seen[s]!r} and {part!r} of object {obj_id} ({name}) "
                                  f"both give the file name part {s!r}; rename one of them in the catalog")
            seen[s] = part
            out[(obj_id, part)] = s
    return out


def image_stem(frame: FrameId, obj_id: int, part_slug: str | None = None) -> str:
    """``<key>_<obj_id:03d>[_<part slug>]``: the ``pcd<stem>_*`` name of one target's files."""
    return f"{frame.key}_{obj_id:03d}" + (f"_{part_slug}" if part_slug else "")


def group_name(plan: ShardPlan) -> str:
    return f"{plan.split}-{plan.index:06d}"


def image_folder(split: str, frame: FrameId) -> str:
    return f"{split}/scene_{frame.scene_id:04d}"


# ----------------------------------------------------------------------------------------------- jobs


@dataclass(frozen=True)
class CornellJob:
    """Everything one task needs to write the Cornell files of one group of frames."""

    plan: ShardPlan
    out_dir: Path
    source: CornellSource
    settings: CornellSettings
    #: ``{obj_id: (name, parts)}``
    catalog: dict[int, tuple[str, list[str]]]
    overwrite: bool = False
    fingerprint: str = field(default="")

    def with_fingerprint(self) -> CornellJob:
        """A copy whose ``fingerprint`` hashes every input that changes the group's files."""
        doc = {"format_version": CORNELL_FORMAT_VERSION, "name": group_name(self.plan),
               "frames": [f.key for f in self.plan.frames], "settings": self.settings.to_json(),
               "catalog": {str(k): [v[0], list(v[1])] for k, v in sorted(self.catalog.items())}}
        if (stamps := input_stamps(self.source, self.plan.frames)) is not None:
            doc["inputs"] = stamps
        return CornellJob(self.plan, self.out_dir, self.source, self.settings, self.catalog, self.overwrite,
                          hashlib.sha256(encode_json(doc)).hexdigest())


def _files_digest(files: list[dict[str, Any]]) -> str:
    return hashlib.sha256("".join(f"{f['path']} {f['sha256']}\n" for f in files).encode()).hexdigest()


def damaged_files(out_dir: Path, files: list[dict[str, Any]]) -> list[str]:
    """Paths (relative to ``out_dir``) of listed files that are missing or differ in size or sha256."""
    bad = []
    for f in files:
        path = Path(out_dir) / f["path"]
        if not path.is_file() or path.stat().st_size != f["bytes"] or fileio.sha256_file(path) != f["sha256"]:
            bad.append(f["path"])
    return bad


def completed_record(job: CornellJob) -> dict[str, Any] | None:
    """The record of an already complete, matching, intact group of ``job``, or None."""
    path = record_path(job.out_dir, group_name(job.plan))
    try:
        record = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return None
    if record.get("fingerprint") != job.fingerprint or not isinstance(record.get("files"), list):
        return None
    bad = damaged_files(job.out_dir, record["files"])
    if bad:
        log.warning("%s: %d file(s) missing or damaged (e.g. %s); rewriting the group", path, len(bad), bad[0])
        return None
    return record


def _frame_images(frame: LabelledFrame, split: str, settings: CornellSettings, catalog: Mapping[int, tuple[str, list[str]]],
                  slugs: Mapping[tuple[int, str], str]) -> tuple[list[tuple[str, bytes]], list[dict[str, Any]], int]:
    """Encode the Cornell files of one frame: ``(files [(relative path, bytes)], index rows, targets skipped)``."""
    fid = frame.id
    rgb = np.asarray(frame.rgb)
    ih, iw = rgb.shape[:2]
    rects_all = np.asarray(frame.rects, dtype=np.float32).reshape(-1, 7)
    rect_obj = np.rint(rects_all[:, 6]).astype(np.int64)
    rect_parts = np.asarray(frame.rect_parts).reshape(-1)
    corners_all = rect_corners(rects_all)
    W, H = settings.size
    folder = image_folder(split, fid)
    wanted = []
    skipped = 0
    for target in frame_targets(frame, catalog, {}):
        if target["level"] != settings.level:
            continue
        obj_id, part_index = target["obj_id"], target["part_index"]
        select = rect_obj == obj_id
        if part_index:
            select &= rect_parts == part_index
        x0, y0 = window_origin(corners_all[select], (iw, ih), settings.size)
        cx, cy = rects_all[:, 0] - x0, rects_all[:, 1] - y0
        inside = select & (cx >= 0) & (cx <= W - 1) & (cy >= 0) & (cy <= H - 1)
        if not inside.any():
            skipped += 1
            continue
        wanted.append((target, select, inside, (x0, y0)))
    if not wanted:
        return [], [], skipped

    # Inpaint once per frame, over the bounding box of its windows (inside the image).
    depth_m = np.asarray(frame.depth, dtype=np.float32) / np.float32(1000.0)
    bx0 = min(o[0] for *_, o in wanted)
    by0 = min(o[1] for *_, o in wanted)
    bx1 = min(max(o[0] for *_, o in wanted) + W, iw)
    by1 = min(max(o[1] for *_, o in wanted) + H, ih)
    filled = depth_m.copy()
    filled[by0:by1, bx0:bx1] = inpaint_depth(depth_m[by0:by1, bx0:bx1])

    inst = np.asarray(frame.inst)
    part_mask = np.asarray(frame.part)
    cache: dict[tuple[int, int], tuple[bytes, bytes, bytes | None, int]] = {}
    files: list[tuple[str, bytes]] = []
    rows: list[dict[str, Any]] = []
    names: dict[str, str] = {}
    for target, select, inside, origin in wanted:
        obj_id, part_index = target["obj_id"], target["part_index"]
        part_slug = slugs[(obj_id, target["part"])] if part_index else None
        stem = image_stem(fid, obj_id, part_slug)
        if stem in names:  # part_slugs() refuses colliding slugs; this guards the name rule itself
            raise DataError(fid.key, f"targets {names[stem]!r} and {target['target_name']!r} both map to pcd{stem}")
        names[stem] = target["target_name"]
        if origin not in cache:  # targets with the same window share the encoded images
            raw = crop_window(depth_m, origin, settings.size)
            cache[origin] = (encode_png(crop_window(rgb, origin, settings.size), rgb=True),
                             encode_tiff(crop_window(filled, origin, settings.size)),
                             encode_tiff(raw) if settings.raw_depth else None, int((raw == 0).sum()))
        rgb_png, depth_tiff, raw_tiff, holes = cache[origin]
        mask = inst == obj_id + 1
        if part_index:
            mask &= part_mask == part_index
        base = f"{folder}/pcd{stem}_"
        files.append((base + "r.png", rgb_png))
        files.append((base + "d.tiff", depth_tiff))
        if raw_tiff is not None:
            files.append((base + "d_raw.tiff", raw_tiff))
        files.append((base + "mask.png", encode_png(crop_window(mask.astype(np.uint8) * 255, origin, settings.size,
                                                                pad="zero"))))
        files.append((base + "cpos.txt", cpos_text(rects_all[inside], origin).encode("ascii")))
        files.append((base + "cneg.txt", b""))
        rows.append({"name": stem, "split": split, "key": fid.key, "obj_id": obj_id,
                     "part": target["part"] or None, "target_name": target["target_name"],
                     "num_rects": int(inside.sum()), "rects_outside": int((select & ~inside).sum()),
                     "window": [origin[0], origin[1], W, H], "image_size": [iw, ih], "depth_holes": holes,
                     "path": base + "cpos.txt"})
    return files, rows, skipped


def run_cornell_job(job: CornellJob) -> dict[str, Any]:
    """Write (or verify and skip) the Cornell files of one group of frames; return its completion record.

    The record: ``name``, ``split``, ``index``, ``num_frames``, ``fingerprint``, ``files`` (``path``,
    ``bytes``, ``sha256`` of each file, relative to the output folder), ``bytes``, ``sha256`` (over the
    file list), ``rows`` (index rows), ``targets_skipped`` and ``skipped`` (True when kept from a run before).
    """
    job, done = fingerprint_or_kept(job, completed_record)
    if done is not None:
        return done
    slugs = part_slugs(job.catalog)
    out_dir = Path(job.out_dir)
    files: list[dict[str, Any]] = []
    rows: list[dict[str, Any]] = []
    skipped = 0
    for frame_id in job.plan.frames:
        encoded, frame_rows, frame_skipped = _frame_images(job.source.load(frame_id), job.plan.split, job.settings,
                                                           job.catalog, slugs)
        for rel, data in encoded:
            try:
                fileio.write_bytes(out_dir / rel, data)
            except OSError as exc:
                full = no_space_error(out_dir / rel, exc)
                if full is None:
                    raise
                raise full from None
            files.append({"path": rel, "bytes": len(data), "sha256": hashlib.sha256(data).hexdigest()})
        rows.extend(frame_rows)
        skipped += frame_skipped
    files.sort(key=lambda f: f["path"])
    record = {"name": group_name(job.plan), "split": job.plan.split, "index": job.plan.index,
              "num_frames": len(job.plan.frames), "fingerprint": job.fingerprint, "files": files,
              "bytes": sum(f["bytes"] for f in files), "sha256": _files_digest(files), "rows": rows,
              "targets_skipped": skipped}
    fileio.write_json(record_path(out_dir, record["name"]), record)
    record["skipped"] = False
    return record


# ----------------------------------------------------------------------------------------------- driver


def export_cornell(out: Path, source: CornellSource, plans: Sequence[ShardPlan], settings: CornellSettings,
                   catalog: dict[int, tuple[str, list[str]]], run: RunJobs, *, dataset: str,
                   split: dict[str, Any], splits: Sequence[str], overwrite: bool = False) -> dict[str, Any]:
    """Write the Cornell files of ``plans``, then ``index.jsonl`` and ``manifest.json``; return the manifest.

    ``run(fn, jobs)`` runs the jobs (an executor from :mod:`rgtools.export.executors`); ``split`` is the
    manifest's split entry (rule and scene ids). Reruns resume (complete, intact groups are kept).
    """
    if settings.level not in LEVELS:
        raise ConfigError(f"--cornell-level: expected object or part, found {settings.level!r}")
    part_slugs(catalog)  # refuse colliding names before any job starts
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    (out / MANIFEST).unlink(missing_ok=True)  # present only while every file it lists is complete
    jobs = [CornellJob(p, out, source, settings, catalog, overwrite).with_fingerprint() for p in plans]
    records: list[dict[str, Any]] = []
    with progress.bar(len(jobs), "frame groups", unit="group") as pbar:
        for record in run(run_cornell_job, jobs):
            records.append(record)
            pbar.update()
    records.sort(key=lambda r: (SPLITS.index(r["split"]), r["index"]))
    kept = sum(bool(r.pop("skipped", False)) for r in records)
    log.info("%d groups written, %d already complete", len(records) - kept, kept)
    rows = sorted((row for r in records for row in r["rows"]), key=lambda r: (SPLITS.index(r["split"]), r["path"]))
    listed = {row["path"] for row in rows}
    stale = sorted(str(p.relative_to(out)) for name in splits for p in (out / name).glob("*/pcd*_cpos.txt")
                   if str(p.relative_to(out)) not in listed)
    if stale:
        log.warning("%s: %d Cornell image(s) from an earlier export are not in this index (e.g. %s); GR-ConvNet "
                    "would read them: delete them", out, len(stale), stale[0])
    fileio.write_text(out / INDEX, "".join(encode_json(r).decode("utf-8") + "\n" for r in rows))
    counts = {}
    for name in splits:
        mine = [r for r in rows if r["split"] == name]
        groups = [r for r in records if r["split"] == name]
        counts[name] = {"groups": len(groups), "frames": sum(r["num_frames"] for r in groups), "images": len(mine),
                        "rects": sum(r["num_rects"] for r in mine),
                        "rects_outside": sum(r["rects_outside"] for r in mine),
                        "targets_skipped": sum(r["targets_skipped"] for r in groups),
                        "bytes": sum(r["bytes"] for r in groups)}
    manifest = {
        "format": "cornell", "format_version": CORNELL_FORMAT_VERSION, "dataset": dataset,
        "level": settings.level, "settings": settings.to_json(), "split": split, "counts": counts,
        "groups": [{k: r[k] for k in ("name", "split", "num_frames", "bytes", "sha256")} | {"files": len(r["files"])}
                   for r in records],
        "index": INDEX, "encoders": {"opencv": cv2.__version__, "numpy": np.__version__},
    }
    fileio.write_json(out / MANIFEST, manifest)
    return manifest


def verify_cornell(out: str | Path, manifest: dict[str, Any]) -> list[str]:
    """Paths of the files of a Cornell export that are missing or differ from their group records."""
    out = Path(out)
    bad: list[str] = []
    for group in manifest["groups"]:
        path = record_path(out, group["name"])
        try:
            record = json.loads(path.read_text(encoding="utf-8"))
        except (OSError, ValueError):
            bad.append(str(path.relative_to(out)))
            continue
        if record.get("sha256") != group["sha256"] or _files_digest(record.get("files", [])) != group["sha256"]:
            bad.append(str(path.relative_to(out)))
            continue
        bad.extend(damaged_files(out, record["files"]))
    return bad
