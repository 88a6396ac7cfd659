"""Pose projection: per frame, part masks, part rect grasps and part 6D grasps.

For every scene / camera / frame of a root this stage writes ``<ws>/frames/scene_%04d/<cam>/%04d.npz``
(:class:`FrameLabels`, read with :func:`load_frame_labels`; the format is documented in
``docs/parts-pipeline.md``):

1. **Object masks** come from the frame's label png (value = obj_id + 1), which stays the instance mask.
2. **Part masks**: for each visible object with part labels, the rays of its label-png pixels are cast
   against its part-labelled model in the frame's pose (Open3D ``RaycastingScene``, one per object, built
   once and reused: the rays are moved into the model frame instead of moving the mesh). The part of a
   pixel is the part of the face hit. Occlusion is resolved by the instance mask: only pixels where the
   object is visible are cast, so an occluded part gets no pixels. Pixels whose ray misses the mesh
   (silhouette rounding) fall back to the nearest labelled annotation point of the depth back-projection.
3. **6D grasps**: the scene grasps of the frame (``rgtools.grasps``; friction threshold and the scene's
   collision labels applied), each with the part that ``rgtools assign`` gave its label entry. They come
   from each object's grasp candidates (:mod:`rgtools.candidates`, ``<ws>/candidates/%03d.npz``: the label
   entries that pass the friction threshold, built once per object before the frames run), so a frame reads
   the collision labels only at those entries and never scans a whole label grid.
4. **Rect grasps**: the 6D grasps projected with the frame's real camera matrix under a rect rule
   (:mod:`rgtools.grasps.part_rects`: ``cone``, the default, or graspnetAPI's ``graspnet`` approach filter
   and key points); a rect belongs to the part whose mask holds its centre pixel, on the same object,
   else to no part (0). A visible part left without a rect gets ``topdown`` fallback rects: its
   force-closure grasps re-executed straight down and checked against the depth image
   (``--rect-fallback``; :func:`rgtools.grasps.part_rects.topdown_rects`).
5. **Filters**: a drop list of objects, a minimum object mask area and a minimum part mask area; the 6D
   grasps kept per (object, part) are capped (a seeded random subset; the counts before the cap are stored).

Frames already written with the same settings are skipped (resumable, atomic writes); a changed
setting or changed part labels re-run them. Frames run in a process pool or as Ray tasks
(:mod:`rgtools.jobs`); the files never depend on which.
"""

from __future__ import annotations

import hashlib
import logging
from collections import OrderedDict
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal

import numpy as np

from rgtools import fileio, graspnet, parts
from rgtools.assign import labels_hash, load_assignment
from rgtools.candidates import build_stale_candidates, candidate_files
from rgtools.constants import DEPTH_SCALE, part_key
from rgtools.errors import ConfigError, DataError
from rgtools.formats import (  # noqa: F401  (the format lives in rgtools.formats; these names stay importable here)
    FRAME_FORMAT_VERSION,
    FrameLabels,
    GraspCandidates,
    frame_settings_hash,
    load_candidates,
    load_frame_labels,
    save_frame_labels,
)
from rgtools.graspnet import CAMERAS
from rgtools.grasps import OBJECT_ID, candidate_grasps, object_grasps
from rgtools.grasps.part_rects import RectRule, frame_rects, topdown_rects
from rgtools.jobs import run_jobs
from rgtools.part_masks import (  # noqa: F401  (re-exported: the stage's geometry)
    PartModel,
    cap_per_group,
    object_pixel_parts,
    pixel_rays,
    rect_parts_from_grasps,
    rect_parts_from_mask,
    rects_inside,
    render_part_mask,
)
from rgtools.progress import bar
from rgtools.validate import require_dataset_root
from rgtools.workspace import Workspace

log = logging.getLogger(__name__)



# ----------------------------------------------------------------------------- one frame, pure arrays


@dataclass
class ProjectFilters:
    """Quality filters of the projection stage."""

    drop_objects: tuple[int, ...] = ()
    """Object ids removed from every frame (e.g. objects without semantic information)."""
    min_mask_area: int = 100
    """Pixels: an object with a smaller visible mask is removed from the frame."""
    min_part_area: int = 20
    """Pixels: a part with a smaller visible mask gets no pixels and no rects in the frame."""
    max_grasps_per_part: int = 256
    """6D grasps kept per (object, part) and frame (seeded random subset; ≤ 0 keeps all)."""
    rect_rule: RectRule = field(default_factory=RectRule)
    """6D → rect rule (:mod:`rgtools.grasps.part_rects`): ``cone`` (default) or graspnetAPI's ``graspnet``."""


def project_frame(label: np.ndarray, K: np.ndarray, obj_ids: Sequence[int], poses: np.ndarray,
                  models: Mapping[int, PartModel], grasps: np.ndarray, grasp_parts: np.ndarray,
                  filters: ProjectFilters, depth_mm: np.ndarray | None = None, *, scene_id: int = 0,
                  camera: str = "", ann_id: int = 0, seed: int = 0, table_from_cam: np.ndarray | None = None,
                  fallback_grasps: Callable[[int], tuple[np.ndarray, np.ndarray]] | None = None) -> FrameLabels:
    """Project part labels into one frame.

    Parameters
    ----------
    label : (H, W) int
        Label png (obj_id + 1).
    K : (3, 3) float
        The frame's camera matrix.
    obj_ids : (K,) int, poses : (K, 4, 4) float
        Objects of the frame's annotation and their ``T_cam←obj``.
    models : mapping obj_id → PartModel
        Objects with usable part labels.
    grasps : (G, 17) float
        Scene grasps of the frame, camera frame (any objects; those not kept are removed).
    grasp_parts : (G,) int
        Part index of each grasp (from the assignment).
    filters : ProjectFilters
    depth_mm : (H, W) uint16 or None
    table_from_cam : (4, 4) float or None
        ``T_table←cam`` of the frame; with ``depth_mm`` and ``fallback_grasps`` it enables the rect rule's
        ``topdown`` fallback.
    fallback_grasps : callable obj_id → (grasps (N, 17), parts (N,)) or None
        An object's force-closure 6D grasps in the camera frame without the scene collision filter, with
        their parts (only called for objects with a visible part that the rect rule left without a rect).

    Returns
    -------
    FrameLabels
    """
    label = np.asarray(label)
    obj_ids = np.asarray(obj_ids, np.int64).reshape(-1)
    poses = np.asarray(poses, np.float64).reshape(-1, 4, 4)
    areas = np.bincount(label.ravel().astype(np.int64), minlength=int(obj_ids.max(initial=0)) + 2)
    obj_areas = areas[obj_ids + 1]
    kept = ~np.isin(obj_ids, np.asarray(filters.drop_objects, np.int64)) & (obj_areas >= filters.min_mask_area)
    kept_ids, kept_poses = obj_ids[kept], poses[kept]

    # Part masks of the kept objects; parts below the minimum area are cleared.
    part_mask = render_part_mask(label, K, kept_ids, kept_poses, models, depth_mm)
    part_rows = [(int(o), k, name) for o in kept_ids if int(o) in models
                 for k, name in enumerate(models[int(o)].parts, start=1)]
    part_obj = np.array([r[0] for r in part_rows], np.int64)
    part_idx = np.array([r[1] for r in part_rows], np.int64)
    flat_key = part_key(label.astype(np.int64) - 1, part_mask)  # (object, part) per pixel
    key_areas = np.bincount(flat_key.ravel(), minlength=int(flat_key.max(initial=0)) + 1)
    row_key = part_key(part_obj, part_idx)
    part_areas = np.where(row_key < len(key_areas), key_areas[np.minimum(row_key, len(key_areas) - 1)], 0)
    small = part_areas < filters.min_part_area
    if small.any():
        part_mask[np.isin(flat_key, row_key[small])] = 0
        part_areas = np.where(small, 0, part_areas)

    # 6D grasps of the kept objects with their parts; rects from all of them.
    grasps = np.asarray(grasps, np.float32).reshape(-1, 17)
    grasp_parts = np.asarray(grasp_parts, np.int16).reshape(-1)
    grasp_obj = np.rint(grasps[:, OBJECT_ID]).astype(np.int64)
    on_kept = np.isin(grasp_obj, kept_ids)
    if not on_kept.all():
        grasps, grasp_parts, grasp_obj = grasps[on_kept], grasp_parts[on_kept], grasp_obj[on_kept]
    rects, rect_grasp = frame_rects(grasps, K, filters.rect_rule)
    rects = np.asarray(rects, np.float32).reshape(-1, 7)
    inside = rects_inside(rects, label.shape)
    rects, rect_grasp = rects[inside], rect_grasp[inside]
    if filters.rect_rule.part_rule == "grasp":
        rect_parts = rect_parts_from_grasps(rects, grasp_parts[rect_grasp], label, row_key[part_areas > 0])
    else:
        rect_parts = rect_parts_from_mask(rects, label, part_mask)
    rect_fallback = np.zeros(len(rects), bool)
    rule = filters.rect_rule
    if rule.fallback == "topdown" and fallback_grasps is not None and table_from_cam is not None \
            and depth_mm is not None:
        extra, extra_parts = _fallback_rects(rects, rect_parts, part_obj, part_idx, part_areas, label, K,
                                             table_from_cam, depth_mm, fallback_grasps, rule, seed)
        if len(extra):
            rects = np.concatenate([rects, extra])
            rect_parts = np.concatenate([rect_parts, extra_parts])
            rect_fallback = np.concatenate([rect_fallback, np.ones(len(extra), bool)])
    rect_obj = np.rint(rects[:, 6]).astype(np.int64)

    def counts(objs: np.ndarray, parts: np.ndarray | None = None) -> np.ndarray:
        if parts is None:
            return np.bincount(objs, minlength=int(kept_ids.max(initial=0)) + 1)[kept_ids].astype(np.int32)
        keys = part_key(objs, parts)  # the same key as row_key
        per_key = np.bincount(keys, minlength=int(row_key.max(initial=0)) + 1)
        return per_key[row_key].astype(np.int32)

    obj_num_grasps, obj_num_rects = counts(grasp_obj), counts(rect_obj)
    part_num_grasps = counts(grasp_obj, grasp_parts.astype(np.int64))
    part_num_rects = counts(rect_obj, rect_parts.astype(np.int64))
    keep = cap_per_group(part_key(grasp_obj, grasp_parts), filters.max_grasps_per_part, seed)
    return FrameLabels(
        scene_id=scene_id, camera=camera, ann_id=ann_id,
        obj_ids=kept_ids.astype(np.int32),
        obj_has_parts=np.array([int(o) in models for o in kept_ids], bool),
        obj_mask_areas=obj_areas[kept].astype(np.int32),
        obj_num_grasps=obj_num_grasps, obj_num_rects=obj_num_rects,
        dropped_obj_ids=obj_ids[~kept].astype(np.int32),
        part_mask=part_mask, rects=rects, rect_parts=rect_parts,
        grasps=grasps[keep], grasp_parts=grasp_parts[keep],
        part_obj_ids=part_obj.astype(np.int32), part_indices=part_idx.astype(np.int16),
        part_names=np.array([r[2] for r in part_rows], dtype=np.str_),
        part_areas=part_areas.astype(np.int32), part_num_grasps=part_num_grasps, part_num_rects=part_num_rects,
        rect_fallback=rect_fallback,
    )


def _fallback_rects(rects: np.ndarray, rect_parts: np.ndarray, part_obj: np.ndarray, part_idx: np.ndarray,
                    part_areas: np.ndarray, label: np.ndarray, K: np.ndarray, table_from_cam: np.ndarray,
                    depth_mm: np.ndarray, fallback_grasps: Callable[[int], tuple[np.ndarray, np.ndarray]],
                    rule: RectRule, seed: int) -> tuple[np.ndarray, np.ndarray]:
    """``topdown`` rects (M, 7) and their parts (M,) for the visible parts the rule left without a rect."""
    have = set(part_key(np.rint(rects[:, 6]).astype(np.int64), rect_parts.astype(np.int64))[rect_parts > 0].tolist())
    keys = part_key(part_obj, part_idx)
    missing = [(int(o), int(k)) for o, k, key, area in zip(part_obj, part_idx, keys, part_areas, strict=True)
               if area > 0 and int(key) not in have]
    if not missing:
        return np.zeros((0, 7), np.float32), np.zeros(0, np.int16)
    depth_m = np.asarray(depth_mm, np.float64) / DEPTH_SCALE
    visible = keys[part_areas > 0]
    out_rects, out_parts = [], []
    by_obj: dict[int, tuple[np.ndarray, np.ndarray]] = {}
    for obj_id, part in missing:
        if obj_id not in by_obj:
            by_obj[obj_id] = fallback_grasps(obj_id)
        g, g_parts = by_obj[obj_id]
        mine = np.asarray(g_parts) == part
        if not mine.any():
            continue
        r, _ = topdown_rects(np.asarray(g)[mine], K, table_from_cam, depth_m, rule.closing_tilt_deg,
                             rule.topdown_clearance, rule.topdown_max, (seed, obj_id, part),
                             centre_mask=label == obj_id + 1)
        r = r[rects_inside(r, label.shape)]
        p = rect_parts_from_grasps(r, np.full(len(r), part, np.int16), label, visible)
        out_rects.append(r[p > 0])
        out_parts.append(p[p > 0])
    if not out_rects:
        return np.zeros((0, 7), np.float32), np.zeros(0, np.int16)
    return np.concatenate(out_rects).astype(np.float32), np.concatenate(out_parts).astype(np.int16)


# ----------------------------------------------------------------------------- the stage


@dataclass
class ProjectConfig:
    """Settings of ``rgtools project``."""

    root: Path
    """Dataset root (GraspNet-1Billion layout)."""
    workspace: Path | None = None
    """Workspace folder; default ``<root parent>/<root name>.rgtools``."""
    fric_thresh: float = 0.4
    """Keep 6D grasps with raw friction coefficient 0 < μ ≤ this (graspnetAPI's ``fric_coef_thresh``)."""
    min_mask_area: int = 100
    """Pixels: objects with a smaller visible mask are dropped from the frame."""
    min_part_area: int = 20
    """Pixels: parts with a smaller visible mask get no pixels and no rects."""
    drop_objects: list[int] = field(default_factory=list)
    """Object ids to drop everywhere (objects without semantic information)."""
    max_grasps_per_part: int = 256
    """6D grasps stored per (object, part) and frame; ≤ 0 stores all (the counts are always complete)."""
    rect_rule: Literal["cone", "graspnet"] = "cone"
    """6D → rect rule: cone (approach within --rect-cone-deg of the camera axis) or graspnet (graspnetAPI's
    R[2,0] > 0.99, as in rect/%04d.npy); see docs/parts-pipeline.md."""
    rect_cone_deg: float = 45.0
    """Cone rule: largest angle between a grasp's approach and the camera axis, degrees."""
    rect_closing_tilt_deg: float = 45.0
    """Cone rule: largest tilt of the closing axis out of the image plane, degrees."""
    rect_fallback: Literal["topdown", "none"] = "topdown"
    """For a visible part the rect rule leaves without a rect in a frame: topdown (its force-closure grasps
    re-executed straight down along the table normal and checked against the depth image; at most
    --topdown-max per part) or none; see docs/parts-pipeline.md."""
    topdown_clearance: float = 0.001
    """Topdown fallback: metres above the fingertips an observed point may lie in a finger's column."""
    topdown_max: int = 32
    """Topdown fallback: rects kept per part and frame (best μ first)."""
    rect_part_rule: Literal["mask", "grasp"] = "grasp"
    """A rect's part: grasp (its 6D grasp's assigned part, when that part is visible and the centre pixel
    shows the same object) or mask (the part under its centre pixel)."""
    scenes: list[int] | None = None
    """Scene ids to project; default all scenes of the root."""
    cameras: list[str] | None = None
    """Cameras to project; default both."""
    workers: int = 1
    """Processes (frames run in parallel); with --executor ray and no --address, the local Ray's CPUs."""
    force: bool = False
    """Re-run frames that are up to date."""
    executor: Literal["process", "ray"] = "process"
    """process: this machine's process pool (in this process with --workers 1); ray: one Ray task per frame
    (pip install 'rgtools[ray]'), on a cluster with --address."""
    address: str | None = None
    """Ray cluster address (HOST:6379, auto, ray://host:10001); default: a private local Ray."""

    def validate(self) -> None:
        require_dataset_root(self.root)
        if not (0 < self.fric_thresh <= 10):
            raise ConfigError(f"--fric-thresh {self.fric_thresh}: expected a friction coefficient in (0, 10]")
        if self.min_mask_area < 0 or self.min_part_area < 0:
            raise ConfigError("--min-mask-area / --min-part-area: expected pixel counts ≥ 0")
        if self.workers < 1:
            raise ConfigError(f"--workers {self.workers}: expected ≥ 1")
        if self.executor not in ("process", "ray"):
            raise ConfigError(f"--executor: expected process or ray, found {self.executor!r}")
        if self.address is not None and self.executor != "ray":
            raise ConfigError(f"--address {self.address}: only used with --executor ray, found --executor {self.executor}")
        for cam in self.cameras or []:
            if cam not in CAMERAS:
                raise ConfigError(f"--cameras {cam}: expected one of {', '.join(CAMERAS)}")
        self.rect().validate()

    def rect(self) -> RectRule:
        return RectRule(name=self.rect_rule, cone_deg=float(self.rect_cone_deg),
                        closing_tilt_deg=float(self.rect_closing_tilt_deg), part_rule=self.rect_part_rule,
                        fallback=self.rect_fallback, topdown_clearance=float(self.topdown_clearance),
                        topdown_max=int(self.topdown_max))

    def filters(self) -> ProjectFilters:
        return ProjectFilters(drop_objects=tuple(sorted(int(i) for i in self.drop_objects)),
                              min_mask_area=int(self.min_mask_area), min_part_area=int(self.min_part_area),
                              max_grasps_per_part=int(self.max_grasps_per_part), rect_rule=self.rect())

    def settings(self) -> dict[str, Any]:
        """The settings that change the frame files."""
        f = self.filters()
        return {"format_version": FRAME_FORMAT_VERSION, "fric_thresh": self.fric_thresh,
                "drop_objects": list(f.drop_objects), "min_mask_area": f.min_mask_area,
                "min_part_area": f.min_part_area, "max_grasps_per_part": f.max_grasps_per_part,
                **f.rect_rule.settings()}


@dataclass
class ProjectReport:
    """What :func:`run_project` did."""

    frames_written: int
    frames_skipped: int
    objects_with_parts: list[int]
    objects_without_parts: list[int]
    settings_hash: str


@dataclass
class _Inputs:
    """Everything a worker needs that does not change between frames (pickled once per worker)."""

    root: Path
    settings_hash: str
    filters: ProjectFilters
    fric_thresh: float
    models: dict[int, PartModel]
    assign_paths: dict[int, Path]
    candidates: dict[int, tuple[Path, str]] = field(default_factory=dict)
    """obj_id → (``<ws>/candidates/%03d.npz``, its expected source hash), current when the frames start."""


_worker: dict[str, Any] = {}


def _init_worker(inputs: _Inputs) -> None:
    _worker.clear()
    _worker.update(inputs=inputs, candidates=OrderedDict(), assignments=OrderedDict(), collisions=(None, None),
                   built=OrderedDict())


#: Part models whose ray-casting scene and KD-tree a worker keeps built (LRU): two scenes' objects, so a
#: worker that sees all 88 objects does not end up holding 88 BVHs of dense models.
MAX_BUILT_MODELS = 24


def _keep_built(obj_ids) -> None:
    """Mark the models of a frame as recently used; drop the caches of the least recently used ones."""
    built: OrderedDict = _worker["built"]
    models = _worker["inputs"].models
    for o in obj_ids:
        if int(o) in models:
            built[int(o)] = True
            built.move_to_end(int(o))
    while len(built) > MAX_BUILT_MODELS:
        models[built.popitem(last=False)[0]].drop_caches()


#: Bytes of grasp candidates a worker keeps in memory (LRU; at least the one in use).
CANDIDATES_CACHE_BYTES = 1 << 30


def _candidates(obj_id: int) -> GraspCandidates:
    """The grasp candidates of an object, from a per-worker LRU cache bounded by :data:`CANDIDATES_CACHE_BYTES`."""
    cache: OrderedDict = _worker["candidates"]
    if obj_id not in cache:
        inputs: _Inputs = _worker["inputs"]
        if obj_id not in inputs.candidates:
            raise DataError(graspnet.grasp_label_path(inputs.root, obj_id),
                            f"not found: object {obj_id} is in a frame but has no grasp label")
        path, source_hash = inputs.candidates[obj_id]
        table = load_candidates(path)
        if table.source_hash != source_hash:
            raise DataError(path, "stale: its grasp label or --fric-thresh changed during this run; run "
                                  "`rgtools project` again")
        cache[obj_id] = table
        while len(cache) > 1 and sum(t.nbytes for t in cache.values()) > CANDIDATES_CACHE_BYTES:
            cache.popitem(last=False)
    cache.move_to_end(obj_id)
    return cache[obj_id]


#: Bytes of part assignments a worker keeps (a GraspNet object of 3,500 points: 12.6 MB; all 88: 1.1 GB).
ASSIGN_CACHE_BYTES = 256 << 20


def _assignment(obj_id: int):
    """The part assignment of an object, from a per-worker LRU cache bounded by :data:`ASSIGN_CACHE_BYTES`."""
    inputs: _Inputs = _worker["inputs"]
    if obj_id not in inputs.assign_paths:
        return None
    cache: OrderedDict = _worker["assignments"]
    if obj_id not in cache:
        a = load_assignment(inputs.assign_paths[obj_id])
        cache[obj_id] = (a, sum(x.nbytes for x in (a.point_parts, a.grasp_parts, a.point_ambiguous,
                                                    a.grasp_ambiguous)))
        while len(cache) > 1 and sum(size for _, size in cache.values()) > ASSIGN_CACHE_BYTES:
            cache.popitem(last=False)
    cache.move_to_end(obj_id)
    return cache[obj_id][0]


def _scene_collisions(scene_id: int) -> tuple[list[int], list[np.ndarray] | None]:
    cached_scene, value = _worker["collisions"]
    if cached_scene != scene_id:
        root = _worker["inputs"].root
        ids = [int(i) for i in graspnet.read_object_id_list(graspnet.object_id_list_path(root, scene_id))]
        path = graspnet.collision_label_path(root, scene_id)
        if not path.is_file():
            log.warning("%s: missing; the grasps of scene %d are not filtered by scene collisions", path, scene_id)
        value = (ids, graspnet.read_collision_labels(root, scene_id) if path.is_file() else None)
        _worker["collisions"] = (scene_id, value)
    return value


def _table_from_camera0(scene_id: int, camera: str) -> np.ndarray:
    """``cam0_wrt_table`` (``T_table←cam0``) of a scene's camera, cached per worker."""
    cache: dict = _worker.setdefault("tables", {})
    if (scene_id, camera) not in cache:
        path = graspnet.camera_file(_worker["inputs"].root, scene_id, camera, "cam0_wrt_table")
        cache[(scene_id, camera)] = graspnet.read_cam0_wrt_table(path)
    return cache[(scene_id, camera)]


def scene_part_grasps(obj_ids: Sequence[int], poses: np.ndarray, labels: Mapping[int, Any],
                      assignments: Mapping[int, Any], collisions: Mapping[int, np.ndarray] | None = None,
                      fric_thresh: float = 0.4) -> tuple[np.ndarray, np.ndarray]:
    """Scene grasps of a frame with the part of each grasp.

    Parameters
    ----------
    obj_ids : (K,) int, poses : (K, 4, 4) float
        Objects (only those in ``labels`` are used) and their ``T_cam←obj``.
    labels : mapping obj_id → grasp candidates or grasp label
        ``rgtools.formats.GraspCandidates`` (``label_shape``, ``points``, ``flat``, ``mu``, ``offsets``: the
        stage's way, the friction filter already applied) or a grasp label (``points``, ``offsets``,
        ``scores``; ``rgtools.graspnet.GraspLabel``, filtered here). Both give the same rows, bit for bit.
    assignments : mapping obj_id → rgtools.assign.PartAssignment
        Objects missing here get part 0.
    collisions : mapping obj_id → (Np, V, A, D) bool, optional
        The scene's collision labels.
    fric_thresh : float
        Keep 0 < μ ≤ this (grasp labels only; candidates carry their own threshold).

    Returns
    -------
    grasps : (G, 17) float32
        Camera frame, objects in ``obj_ids`` order.
    grasp_parts : (G,) int16
    """
    out_grasps, out_parts = [], []
    for obj_id, pose in zip(obj_ids, poses, strict=True):
        obj_id = int(obj_id)
        if obj_id not in labels:
            continue
        collision = None if collisions is None else collisions.get(obj_id)
        source = labels[obj_id]
        if hasattr(source, "flat"):  # candidates
            if getattr(source, "fric_thresh", fric_thresh) != fric_thresh:
                raise ValueError(f"object {obj_id}: candidates of --fric-thresh {source.fric_thresh}, "
                                 f"asked for {fric_thresh}")
            g, index = candidate_grasps(source, pose, collision, obj_id=obj_id)
        else:
            g, index = object_grasps(source, pose, collision, fric_coef_thresh=fric_thresh, obj_id=obj_id,
                                     return_label_index=True)
        assignment = assignments.get(obj_id)
        parts = assignment.parts_of(index) if assignment is not None else np.zeros(len(g), np.int16)
        out_grasps.append(g)
        out_parts.append(parts.astype(np.int16, copy=False))
    if not out_grasps:
        return np.zeros((0, 17), np.float32), np.zeros(0, np.int16)
    if len(out_grasps) == 1:
        return out_grasps[0], out_parts[0]
    return np.concatenate(out_grasps), np.concatenate(out_parts)


def _frame_seed(scene_id: int, camera: str, ann_id: int) -> int:
    return int.from_bytes(hashlib.sha256(f"{scene_id}/{camera}/{ann_id}".encode()).digest()[:8], "little")


def _grid_shape(source: Any) -> tuple[int, ...]:
    """(Np, V, A, D) of grasp candidates or of a grasp label."""
    return tuple(source.label_shape) if hasattr(source, "label_shape") else tuple(source.scores.shape)


def _run_frame(task: tuple[int, str, int, str]) -> None:
    """Project one frame in a worker and write its file."""
    scene_id, camera, ann_id, out = task
    inputs: _Inputs = _worker["inputs"]
    root = inputs.root
    frame = graspnet.load_frame(root, scene_id, camera, ann_id, images=("depth", "label"))  # poses: meta.mat
    label, depth, obj_ids, poses, K = frame.label, frame.depth, frame.obj_ids, frame.poses, frame.K
    f = inputs.filters
    areas = np.bincount(label.ravel().astype(np.int64), minlength=int(np.max(obj_ids, initial=0)) + 2)
    keep = [int(o) for o in obj_ids if int(o) not in f.drop_objects and areas[int(o) + 1] >= f.min_mask_area]
    scene_ids, collisions = _scene_collisions(scene_id)
    by_obj = None if collisions is None else {o: collisions[i] for i, o in enumerate(scene_ids) if o in keep}
    labels = {o: _candidates(o) for o in keep}
    for i, o in enumerate(scene_ids):
        if by_obj is not None and o in by_obj and by_obj[o].shape != _grid_shape(labels[o]):
            raise DataError(graspnet.collision_label_path(root, scene_id),
                            f"arr_{i} has shape {by_obj[o].shape}, expected {_grid_shape(labels[o])} like the "
                            f"grasp label of object {o}")
    assignments = {o: a for o in keep if (a := _assignment(o)) is not None}
    grasps, grasp_parts = scene_part_grasps(obj_ids, poses, labels, assignments, by_obj, inputs.fric_thresh)
    del labels
    pose_of = {int(o): p for o, p in zip(obj_ids, poses, strict=True)}

    def fallback_grasps(obj_id: int) -> tuple[np.ndarray, np.ndarray]:
        # The topdown fallback re-executes grasps, so the scene collision filter does not apply to them.
        return scene_part_grasps([obj_id], pose_of[obj_id][None], {obj_id: _candidates(obj_id)},
                                 assignments, None, inputs.fric_thresh)

    result = project_frame(label, K, obj_ids, poses, inputs.models, grasps, grasp_parts, f, depth,
                           scene_id=scene_id, camera=camera, ann_id=ann_id,
                           seed=_frame_seed(scene_id, camera, ann_id),
                           table_from_cam=_table_from_camera0(scene_id, camera) @ frame.camera_pose,
                           fallback_grasps=fallback_grasps)
    _keep_built(obj_ids)
    save_frame_labels(out, FrameLabels(**{**result.__dict__, "settings_hash": inputs.settings_hash}))


def load_part_models(root: str | Path, ws: Workspace, obj_ids: Sequence[int]) -> dict[int, PartModel]:
    """Part models of the objects with usable part labels (approved or auto)."""
    models: dict[int, PartModel] = {}
    for obj_id in obj_ids:
        obj = parts.load_object_parts(ws, obj_id)
        if obj is None or not parts.is_usable(obj) or not np.any(obj.point_labels > 0):
            continue
        mesh = graspnet.read_model_mesh(root, obj_id)
        faces = np.asarray(getattr(mesh, "faces", np.zeros((0, 3))), np.int32)  # sent to every worker
        face_labels = obj.face_labels
        if face_labels is not None and len(face_labels) != len(faces):
            log.warning("object %d: %d face labels for %d faces; using the annotation points instead",
                        obj_id, len(face_labels), len(faces))
            face_labels = None
        models[obj_id] = PartModel(obj_id=obj_id, parts=list(obj.parts),
                                   vertices=np.asarray(mesh.vertices, np.float32) if len(faces) else None,
                                   faces=faces if len(faces) else None,
                                   face_labels=None if face_labels is None else np.asarray(face_labels, np.int16),
                                   points=np.asarray(obj.points, np.float32),
                                   point_labels=np.asarray(obj.point_labels, np.int16))
    return models


def _inputs_hash(settings: dict[str, Any], models: Mapping[int, PartModel], assign_paths: Mapping[int, Path],
                 candidate_hashes: Mapping[int, str]) -> str:
    h = hashlib.sha256(fileio.canonical_json(settings).encode())
    for obj_id in sorted(candidate_hashes):  # the grasp labels' stamps (and the friction threshold)
        h.update(f"candidates {obj_id} {candidate_hashes[obj_id]}".encode())
    for obj_id in sorted(models):
        m = models[obj_id]
        h.update(f"model {obj_id} {m.parts}".encode())
        h.update(np.ascontiguousarray(m.point_labels).tobytes())
        if m.face_labels is not None:
            h.update(np.ascontiguousarray(m.face_labels).tobytes())
    for obj_id in sorted(assign_paths):
        h.update(f"assign {obj_id}".encode())
        h.update(hashlib.sha256(Path(assign_paths[obj_id]).read_bytes()).digest())
    return h.hexdigest()


def list_frame_tasks(root: str | Path, scenes: Sequence[int] | None = None,
                     cameras: Sequence[str] | None = None) -> list[tuple[int, str, int]]:
    """(scene_id, camera, ann_id) of every frame of a root (optionally a subset of scenes / cameras)."""
    present = graspnet.list_scenes(root)
    scene_ids = present if scenes is None else sorted(scenes)
    missing = sorted(set(scene_ids) - set(present))
    if missing:
        log.warning("scenes not in %s (skipped): %s", root, ", ".join(map(str, missing)))
    tasks = []
    for scene_id in scene_ids:
        for camera in cameras or graspnet.CAMERAS:
            if graspnet.camera_dir(root, scene_id, camera).is_dir():
                tasks.extend((scene_id, camera, ann) for ann in graspnet.list_frames(root, scene_id, camera))
    return tasks


def run_project(cfg: ProjectConfig) -> ProjectReport:
    """Project part labels into every frame of a root; write ``<ws>/frames/``.

    Resumable: a frame file written with the same settings hash is skipped (``cfg.force`` re-runs it).
    """
    cfg.validate()
    ws = Workspace.for_root(cfg.root, cfg.workspace)
    with fileio.exclusive_output(ws.frames_dir, "project"):  # one run per workspace; a killed run's temps go
        return _run_project(cfg, ws)


def _run_project(cfg: ProjectConfig, ws: Workspace) -> ProjectReport:
    root = Path(cfg.root)
    labels_dir = graspnet.grasp_labels_dir(root)
    if not labels_dir.is_dir():  # every frame needs its objects' grasp labels (through their candidates)
        raise DataError(labels_dir, "missing folder (expected the grasp labels, <id>_labels.npz)")
    label_ids = graspnet.list_grasp_labels(root)
    models = load_part_models(root, ws, sorted(set(graspnet.list_models(root)) | set(label_ids)))
    assign_paths = {}
    for obj_id in models:
        path = ws.assign(obj_id)
        if not path.is_file():
            raise DataError(path, f"object {obj_id} has part labels but no assignment; run "
                                  f"`rgtools assign --root {root}` first")
        stored = load_assignment(path)
        if stored.parts_hash != labels_hash(models[obj_id].points, models[obj_id].point_labels):
            raise DataError(path, f"stale: the part labels of object {obj_id} changed since it was written; run "
                                  f"`rgtools assign --root {root}` again")
        assign_paths[obj_id] = path
    without = sorted(set(label_ids) - set(models))
    if without:
        log.warning("objects without usable part labels (object-level only): %s", ", ".join(map(str, without)))
    settings = cfg.settings()
    candidates = candidate_files(root, ws, label_ids, cfg.fric_thresh)
    settings_hash = _inputs_hash(settings, models, assign_paths, {o: h for o, (_, h) in candidates.items()})
    tasks, skipped = [], 0
    for scene_id, camera, ann_id in list_frame_tasks(root, cfg.scenes, cfg.cameras):
        out = ws.frame(scene_id, camera, ann_id)
        if not cfg.force and out.is_file() and frame_settings_hash(out) == settings_hash:
            skipped += 1
            continue
        tasks.append((scene_id, camera, ann_id, str(out)))
    if tasks:  # once per object, not per frame: the label entries that pass --fric-thresh
        build_stale_candidates(root, candidates, cfg.fric_thresh, cfg.workers)
    fileio.write_json(ws.frames_dir / "settings.json", {"settings": settings, "settings_hash": settings_hash,
                                                        "objects_with_parts": sorted(models),
                                                        "objects_without_parts": without})
    inputs = _Inputs(root=root, settings_hash=settings_hash, filters=cfg.filters(), fric_thresh=cfg.fric_thresh,
                     models=models, assign_paths=assign_paths, candidates=candidates)
    log.info("project: %d frames to write, %d up to date", len(tasks), skipped)
    with bar(len(tasks), "project", unit="frame") as progress:
        executor = cfg.executor if cfg.executor == "ray" and tasks else (
            "serial" if cfg.workers == 1 or len(tasks) <= 1 else "process")
        for _ in run_jobs(_run_frame, tasks, executor, cfg.workers, cfg.address, initializer=_init_worker,
                          initargs=(inputs,)):
            progress.update()
    if executor == "ray":  # a worker of a lost node may have died mid-write (its retry wrote the frame)
        fileio.clean_orphan_temps(ws.frames_dir)
    return ProjectReport(len(tasks), skipped, sorted(models), without, settings_hash)
