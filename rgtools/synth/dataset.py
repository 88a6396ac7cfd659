"""``rgtools synth``: build a complete GraspNet-1Billion-layout dataset from procedural objects.

Stages (each parallel over a process pool with ``workers`` > 1):

1. **Objects** (one task per object): build the mesh (or load a user's mesh), label its 6D grasps
   (:mod:`rgtools.synth.antipodal`), write ``models/%03d/``, ``grasp_label/%03d_labels.npz`` and, for
   the built-in library, ``parts_gt/%03d.npz``.
2. **Scenes** (one task per scene): place 4–10 objects on the table (:mod:`rgtools.synth.scenes`),
   compute the scene collision labels (self, other objects, table), then for each camera render the
   frames (:mod:`rgtools.synth.render`) and write images, ``meta``, annotations, camera files and the
   rect labels of each frame (the frame's scene grasps at μ ≤ 1 projected with ``grasps_to_rects``).

Every random draw comes from a generator seeded by ``(seed, stage, id)``, so the files depend only on
the configuration, not on ``workers`` or scheduling. The dataset is assembled in a temporary folder
next to ``out`` and moved into place at the end: a failed run never leaves a half-written root.
"""

from __future__ import annotations

import functools
import glob
import logging
import os
import shutil
import subprocess
import time
from collections.abc import Collection
from dataclasses import asdict, dataclass, field, fields, replace
from pathlib import Path
from typing import Any, Literal

import numpy as np

from rgtools import __version__, fileio, graspnet, progress
from rgtools.catalog import Catalog, CatalogObject, bundled_catalog
from rgtools.errors import ConfigError
from rgtools.grasps import camera_matrix, grasps_to_rects, scene_grasps
from rgtools.grasps.camera import IMAGE_HEIGHT, IMAGE_WIDTH
from rgtools.grasps.columns import DEPTHS, NUM_ANGLES, NUM_VIEWS
from rgtools.grasps.rotations import template_rotations
from rgtools.jobs import map_jobs
from rgtools.synth import antipodal, remesh, scenes
from rgtools.synth.appearance import random_lighting, random_table
from rgtools.synth.objects import (
    LYING_CATEGORIES,
    SynthObject,
    build_object,
    load_user_object,
    surface_of,
    user_object_colors,
)
from rgtools.synth.render import SceneRenderer, degrade_depth

log = logging.getLogger(__name__)

#: Chance that an object of ``LYING_CATEGORIES`` lies on its side in a scene.
LYING_PROBABILITY = 0.35
#: Friction threshold of the rect labels (graspnetAPI's ``exam_generate_rectangle_grasp.py``).
RECT_FRIC_COEF_THRESH = 1.0
#: Seed streams: every generator is ``default_rng([seed, STREAM, id, ...])``.
_LABEL_STREAM, _SCENE_STREAM, _CAMERA_STREAM, _CLOUD_STREAM, _TABLE_STREAM, _DEPTH_STREAM = 2, 3, 4, 5, 6, 7
#: Object appearance uses stream 8 (rgtools.synth.objects.APPEARANCE_STREAM); scene lighting this one.
_LIGHT_STREAM, _CHOICE_STREAM = 9, 10

#: ``--preset graspnet-size``: GraspNet-1Billion's dimensions where they drive the cost of the later stages
#: (docs/synthetic.md, "Presets"). GraspNet's object 000 has 3,459 grasp points (GRASPNET_FORMAT.md §3.1),
#: its scanned models tens of thousands to ~100k vertices, its scenes ~9 objects and 256 frames per camera.
GRASPNET_SIZE: dict[str, Any] = {
    "grasp_points": 3500,  # × 300 views × 12 angles × 4 depths = 50.4M labels per object
    "model_max_edge": 0.002,  # 9k–128k vertices per library model (5 mm: 2k–24k)
    "max_model_faces": 2_000_000,
    "frames": 256,
    "cameras": ("kinect", "realsense"),
    "min_objects": 9,
    "max_objects": 9,
    "compress_labels": False,  # 850 MB per object in memory: stored, so every stage memory-maps them
}
#: Field values of each ``--preset`` (``default`` changes nothing).
PRESETS: dict[str, dict[str, Any]] = {"default": {}, "graspnet-size": GRASPNET_SIZE}


@dataclass(frozen=True)
class SynthConfig:
    """Options of :func:`synthesize` (``rgtools synth``)."""

    out: Path
    """Dataset root to create (must not exist or be empty, unless ``overwrite``)."""
    scenes: int = 15
    """Number of scenes (``scene_0000`` ...); the paper's split makes the last 10 % (2 of 15) the test scenes."""
    frames: int = 16
    """Frames per camera and scene (GraspNet-1Billion has 256)."""
    seed: int = 0
    """Seed of every random draw (object sizes and colours, grasp points, layouts, cameras)."""
    objects: str | None = None
    """Glob of the user's meshes (metres, watertight); None = the built-in 64-object library."""
    object_ids: tuple[int, ...] | None = None
    """Only these ids of the built-in library (ids and names are kept); None = all."""
    cameras: tuple[str, ...] = ("kinect", "realsense")
    """Cameras to render (GraspNet-1Billion intrinsics, 1280×720)."""
    grasp_points: int = 96
    """Grasp points per object, farthest-point samples of the whole surface (each has 300 views × 12 angles ×
    4 depths of labels); every part then gets at least ``min_part_points``."""
    min_part_points: int = antipodal.MIN_PART_POINTS
    """Floor of grasp points per labelled part, so a small or thin part (a stem, a cap, a shaft) gets
    force-closure labels too (see :func:`rgtools.synth.antipodal.label_object`); 0 = no floor and no top-up."""
    min_objects: int = 4
    """Fewest objects per scene (fewer if the library is smaller)."""
    max_objects: int = 10
    """Most objects per scene."""
    depth_noise: bool = False
    """Add sensor-like depth noise and holes (off: depth is exact to the millimetre)."""
    model_max_edge: float = remesh.MAX_EDGE
    """Longest edge (m) of the written models: every mesh is subdivided until no edge is longer, so that
    the PLY's vertices cover the surface like a scan (every point within model_max_edge/√3 of a vertex)."""
    max_model_faces: int = remesh.MAX_FACES
    """A model whose subdivision would need more faces stops the run (naming the mesh)."""
    sdf: bool = True
    """Write ``models/%03d/textured.sdf`` (dex-net's SDF, needed by graspnetAPI's evaluator; 0.4-12.5 MB each)."""
    textures: bool = True
    """Procedural appearance (per-instance colour schemes and patterns, a textured table, per-scene
    lighting; :mod:`rgtools.synth.appearance`). Off: one flat colour per part, a plain table, fixed light."""
    workers: int = 1
    """Processes (1 = run in this process); output is identical for any value."""
    overwrite: bool = False
    """Replace ``out`` if it is an existing dataset written by ``rgtools synth``."""
    compress_labels: bool = True
    """Deflate ``grasp_label/%03d_labels.npz`` (off: stored, 3× larger, memory-mapped by every reader)."""
    preset: Literal["default", "graspnet-size"] = "default"
    """Sizes to start from: graspnet-size = GraspNet-1Billion's (3,500 grasp points per object, 9k–128k-vertex
    models, 9 objects per scene, 256 frames per camera, both cameras, stored labels); options you give win.

    See ``GRASPNET_SIZE``; the preset sets fields the user did not give (:meth:`resolved`)."""
    _resolved: bool = field(default=False, init=False, repr=False, compare=False)

    def resolved(self, explicit: Collection[str] | None = None) -> SynthConfig:
        """This config with its preset applied: each field the preset sets takes the preset's value, except
        the fields in ``explicit`` (the options the user gave; None = the fields whose value differs from
        the dataclass default, which is all that a Python caller's config can tell). A resolved config is
        returned unchanged, so :func:`synthesize` may call this again."""
        if self._resolved:
            return self
        values = PRESETS[self.preset]
        if explicit is None:
            defaults = {f.name: f.default for f in fields(self)}
            explicit = {k for k in values if getattr(self, k) != defaults[k]}
        out = replace(self, **{k: v for k, v in values.items() if k not in explicit})
        object.__setattr__(out, "_resolved", True)
        return out

    def validate(self) -> None:
        if self.preset not in PRESETS:
            raise ConfigError(f"--preset {self.preset}: expected one of {', '.join(PRESETS)}")
        if self.scenes < 1:
            raise ConfigError(f"--scenes must be ≥ 1, got {self.scenes}")
        if self.frames < 1:
            raise ConfigError(f"--frames must be ≥ 1, got {self.frames}")
        if self.grasp_points < 1:
            raise ConfigError(f"--grasp-points must be ≥ 1, got {self.grasp_points}")
        if not 0 < self.model_max_edge <= 0.1:
            raise ConfigError(f"model_max_edge must be in (0, 0.1] m, got {self.model_max_edge}")
        if self.max_model_faces < 4:
            raise ConfigError(f"max_model_faces must be ≥ 4, got {self.max_model_faces}")
        if self.min_part_points < 0:
            raise ConfigError(f"--min-part-points must be ≥ 0, got {self.min_part_points}")
        if self.workers < 1:
            raise ConfigError(f"--workers must be ≥ 1, got {self.workers}")
        if not 1 <= self.min_objects <= self.max_objects:
            raise ConfigError(f"objects per scene: need 1 ≤ min ({self.min_objects}) ≤ max ({self.max_objects})")
        bad = [c for c in self.cameras if c not in graspnet.CAMERAS]
        if bad or not self.cameras or len(set(self.cameras)) != len(self.cameras):
            raise ConfigError(f"--cameras: expected distinct names from {list(graspnet.CAMERAS)}, "
                              f"got {list(self.cameras)}")
        if self.objects is not None and self.object_ids is not None:
            raise ConfigError("--objects (user meshes) and object_ids (library subset) exclude each other")
        if self.object_ids is not None:
            known = {o.id for o in bundled_catalog("synthetic")}
            unknown = sorted(set(self.object_ids) - known)
            if unknown or not self.object_ids:
                raise ConfigError(f"object_ids: unknown library ids {unknown}, expected a non-empty subset of "
                                  f"0..{max(known)}")
        if self.objects is not None and not self.mesh_paths():
            raise ConfigError(f"--objects {self.objects!r}: no file matches")
        out = Path(self.out)
        if out.exists() and not out.is_dir():
            raise ConfigError(f"--out {out}: is a file, expected a folder to create")
        filled = out.is_dir() and any(out.iterdir())
        if filled and not self.overwrite:
            raise ConfigError(f"--out {out}: already exists; choose a new folder or pass --overwrite")
        if filled and not (out / "config.json").is_file():
            raise ConfigError(f"--out {out}: exists and is not a dataset written by rgtools synth; "
                              "refusing to overwrite it")

    def mesh_paths(self) -> list[Path]:
        """The user's mesh files, sorted (object id k = k-th path)."""
        if self.objects is None:
            return []
        return sorted(Path(p) for p in glob.glob(os.path.expanduser(self.objects), recursive=True)
                      if Path(p).is_file())

    def catalog(self) -> Catalog:
        """The dataset's catalog: the library (or its subset), or one part-less entry per user mesh."""
        if self.objects is not None:
            return Catalog("synthetic", {k: CatalogObject(k, p.stem, p.stem, [])
                                         for k, p in enumerate(self.mesh_paths())})
        library = bundled_catalog("synthetic")
        ids = sorted(self.object_ids) if self.object_ids is not None else [o.id for o in library]
        return Catalog(library.dataset, {i: library[i] for i in ids})

    def to_json(self) -> dict:
        doc = asdict(self)
        doc.pop("out")  # the files do not depend on where the root lives or how it is named
        doc["cameras"] = list(self.cameras)
        doc["object_ids"] = None if self.object_ids is None else list(self.object_ids)
        doc.pop("workers")  # never changes the output
        doc.pop("overwrite")
        doc.pop("_resolved")
        for key, default in (("compress_labels", True), ("preset", "default")):
            if doc[key] == default:  # a default root's config.json stays as it was before these options
                doc.pop(key)
        return doc


@dataclass
class SynthResult:
    """What :func:`synthesize` made, with timings (seconds) for the benchmark."""

    root: Path
    num_objects: int
    num_scenes: int
    num_frames: int
    object_seconds: dict[int, float] = field(default_factory=dict)
    """Build + grasp labelling + writing, per object (wall time inside its worker)."""
    scene_seconds: dict[int, float] = field(default_factory=dict)
    render_seconds: list[float] = field(default_factory=list)
    """Rendering only (RGB, depth, labels; no file writing), per frame."""
    total_seconds: float = 0.0


# --------------------------------------------------------------------------------------------------
# objects


def _source_object(cfg: SynthConfig, catalog: Catalog, obj_id: int) -> SynthObject:
    """The object ``obj_id`` as built (manifold3d) or loaded from the user's file, before remeshing."""
    if cfg.objects is None:
        return build_object(catalog[obj_id], cfg.seed)
    return load_user_object(cfg.mesh_paths()[obj_id], obj_id, cfg.seed)


def _dense(cfg: SynthConfig, obj: SynthObject) -> SynthObject:
    """``obj`` subdivided to ``cfg.model_max_edge`` (user meshes are also checked to be manifold)."""
    user = cfg.objects is not None
    return remesh.remesh_object(obj, cfg.model_max_edge, max_faces=cfg.max_model_faces, check=user,
                                source=cfg.mesh_paths()[obj.obj_id] if user else f"library object {obj.name!r}")


def _load_object(cfg: SynthConfig, catalog: Catalog, obj_id: int, root: Path | None = None) -> SynthObject:
    """The dense object ``obj_id`` (what ``models/%03d/nontextured.ply`` holds): built from the library, or
    (for user meshes) loaded from its file, or, once written, read back from ``root`` (the written PLY is
    the reference geometry)."""
    if cfg.objects is None:
        return _dense(cfg, build_object(catalog[obj_id], cfg.seed))
    if root is not None and graspnet.model_mesh_path(root, obj_id).is_file():
        mesh = graspnet.read_model_mesh(root, obj_id)
        faces = np.asarray(mesh.faces, dtype=np.int32)
        entry = catalog[obj_id]
        return SynthObject(obj_id, entry.name, entry.category, (), np.asarray(mesh.vertices, np.float32), faces,
                           np.zeros(len(faces), np.uint8), user_object_colors(cfg.seed, obj_id, len(faces)))
    return _dense(cfg, load_user_object(cfg.mesh_paths()[obj_id], obj_id, cfg.seed))


def _nthreads(cfg: SynthConfig) -> int:
    return max(1, (os.cpu_count() or 1) // cfg.workers)


def _object_task(cfg: SynthConfig, root: Path, obj_id: int) -> tuple[int, float]:
    start = time.perf_counter()
    catalog = cfg.catalog()
    source = _source_object(cfg, catalog, obj_id)
    obj = _dense(cfg, source)
    # per-part floor of grasp points for the part-labelled library objects (a user's mesh has no parts)
    face_labels = obj.face_labels if cfg.objects is None and obj.parts else None
    labels = antipodal.label_object(obj.vertices, obj.faces, cfg.grasp_points,
                                    np.random.default_rng([cfg.seed, _LABEL_STREAM, obj_id]),
                                    nthreads=_nthreads(cfg), face_labels=face_labels,
                                    min_part_points=cfg.min_part_points,
                                    min_part_grasps=antipodal.MIN_PART_GRASPS if cfg.min_part_points else 0)
    # the SDF from the source mesh: the same surface as the dense one, far fewer triangles to query
    sdf = remesh.signed_distance_field(source.vertices, source.faces, nthreads=_nthreads(cfg)) if cfg.sdf else None
    graspnet.write_model(root, obj_id, obj.to_trimesh(), sdf=sdf)
    graspnet.write_grasp_label(root, obj_id, labels.points, labels.offsets, labels.scores, labels.collision,
                               compress=cfg.compress_labels)
    if cfg.objects is None:
        graspnet.write_part_ground_truth(root, obj_id, obj.face_labels, list(obj.parts))
    seconds = time.perf_counter() - start
    log.debug("object %03d %s: %d faces, %d grasp points, %.2f s", obj_id, obj.name, len(obj.faces),
              len(labels.points), seconds)
    return obj_id, seconds


# --------------------------------------------------------------------------------------------------
# scenes


def scene_collisions(objects: list[SynthObject], poses: np.ndarray, labels: list[graspnet.GraspLabel],
                     clouds: list[np.ndarray]) -> list[np.ndarray]:
    """Scene collision labels: a grasp collides if its gripper hits the object itself, another object
    or the table.

    Only force-closure candidates (μ > 0) that are free of self-collision are tested against the
    scene; the others keep their self-collision flag.

    Parameters
    ----------
    objects : N SynthObject
    poses : (N, 4, 4) float
        ``T_table←obj``.
    labels : N GraspLabel
        Each object's grasp labels (with self-collision).
    clouds : N (M_k, 3) float
        Each object's collision cloud, model frame.

    Returns
    -------
    collisions : N (Np_k, 300, 12, 4) bool
    """
    rotations = template_rotations(NUM_VIEWS, NUM_ANGLES).reshape(-1, 3, 3)
    depths = np.asarray(DEPTHS, dtype=np.float32)
    table_clouds = [c @ P[:3, :3].T + P[:3, 3] for c, P in zip(clouds, poses, strict=True)]
    out = []
    for k, (label, pose) in enumerate(zip(labels, poses, strict=True)):
        grid = label.scores.shape
        flat = (label.points.shape[0], NUM_VIEWS * NUM_ANGLES, len(depths))
        widths = label.offsets[..., 2].reshape(flat)
        self_hit = label.collision.reshape(flat)
        todo = (label.scores.reshape(flat) > 0) & ~self_hit
        others = [c for j, c in enumerate(table_clouds) if j != k]
        inverse = np.linalg.inv(pose)
        cloud = (np.concatenate(others) @ inverse[:3, :3].T + inverse[:3, 3]) if others else np.zeros((0, 3))
        hit = antipodal.gripper_collisions(label.points, rotations, depths, widths, cloud, candidates=todo)
        # table top z = 0 in the table frame: signed height of a model-frame point x is R[2]·x + t_z
        hit |= todo & antipodal.table_collisions(label.points, rotations, depths, widths, pose[2, :3], pose[2, 3])
        out.append((self_hit | hit).reshape(grid))
    return out


def _choose_objects(cfg: SynthConfig, ids: list[int], scene_id: int, rng: np.random.Generator) -> np.ndarray:
    """The scene's objects (every library object is used before any repeats), in a random placing order."""
    chosen = scenes.scene_objects(ids, scene_id, cfg.min_objects, cfg.max_objects, cfg.seed, _CHOICE_STREAM)
    return rng.permutation(chosen)


def _scene_task(cfg: SynthConfig, root: Path, scene_id: int) -> tuple[int, float, list[float]]:
    """Lay out one scene, write its collision labels, then render and write every camera's frames."""
    start = time.perf_counter()
    catalog = cfg.catalog()
    rng = np.random.default_rng([cfg.seed, _SCENE_STREAM, scene_id])
    chosen = _choose_objects(cfg, sorted(catalog.objects), scene_id, rng)
    candidates = {i: _load_object(cfg, catalog, i, root) for i in chosen.tolist()}
    rests = {}  # elongated objects lie on their side with probability LYING_PROBABILITY
    for i, o in candidates.items():
        if o.category in LYING_CATEGORIES and cfg.objects is None and rng.random() < LYING_PROBABILITY:
            rests[i] = scenes.lying_pose(o.vertices, 1 if rng.random() < 0.5 else -1)
    footprints = {i: scenes.footprint(o.vertices @ rests[i][:3, :3].T if i in rests else o.vertices)
                  for i, o in candidates.items()}
    layout = scenes.place_objects(chosen, footprints, rng, rests=rests)
    objects = [candidates[i] for i in layout.obj_ids.tolist()]
    table_color = np.round(255 * rng.uniform([0.45, 0.38, 0.3], [0.75, 0.68, 0.6])).astype(np.uint8)

    labels = [graspnet.read_grasp_label(root, o.obj_id, mmap=False) for o in objects]
    clouds = [antipodal.collision_cloud(o.vertices, o.faces, np.random.default_rng([cfg.seed, _CLOUD_STREAM, o.obj_id]))
              for o in objects]
    collisions = scene_collisions(objects, layout.poses, labels, clouds)
    graspnet.write_collision_labels(root, scene_id, collisions)
    graspnet.write_object_id_list(graspnet.object_id_list_path(root, scene_id), layout.obj_ids)

    meshes = [(o.vertices.astype(np.float64) @ P[:3, :3].T + P[:3, 3], o.faces)
              for o, P in zip(objects, layout.poses, strict=True)]
    looks = {}
    if cfg.textures:
        looks = {"surfaces": [surface_of(o, cfg.seed) for o in objects],
                 "table_texture": random_table(np.random.default_rng([cfg.seed, _TABLE_STREAM, scene_id])),
                 "lighting": random_lighting(np.random.default_rng([cfg.seed, _LIGHT_STREAM, scene_id]))}
    renderer = SceneRenderer(meshes, layout.obj_ids, [o.face_colors for o in objects], table_color,
                             nthreads=_nthreads(cfg), **looks)
    render_seconds: list[float] = []
    trajectories = {}
    for c, camera in enumerate(graspnet.CAMERAS):
        if camera in cfg.cameras:
            trajectories[camera] = scenes.camera_trajectory(
                cfg.frames, np.random.default_rng([cfg.seed, _CAMERA_STREAM, scene_id, c]),
                scenes.DISTANCE_SCALE[camera])
            render_seconds += _write_camera(cfg, root, scene_id, camera, c, trajectories[camera], renderer,
                                            layout, labels, collisions)
    if "kinect" in trajectories and "realsense" in trajectories:
        rs_wrt_kn = np.linalg.inv(trajectories["kinect"]) @ trajectories["realsense"]
        graspnet.write_rs_wrt_kn(graspnet.rs_wrt_kn_path(root, scene_id), rs_wrt_kn)
    return scene_id, time.perf_counter() - start, render_seconds


def _write_camera(cfg: SynthConfig, root: Path, scene_id: int, camera: str, camera_index: int,
                  trajectory: np.ndarray, renderer: SceneRenderer, layout: scenes.SceneLayout,
                  labels: list[graspnet.GraspLabel], collisions: list[np.ndarray]) -> list[float]:
    """Write one camera's files of one scene; returns the render time of each frame (seconds)."""
    K = camera_matrix(camera)
    cam0_wrt_table, camera_poses, object_poses = scenes.frame_poses(trajectory, layout.poses)
    graspnet.write_camK(graspnet.camera_file(root, scene_id, camera, "camK"), K)
    graspnet.write_camera_poses(graspnet.camera_file(root, scene_id, camera, "camera_poses"), camera_poses)
    graspnet.write_cam0_wrt_table(graspnet.camera_file(root, scene_id, camera, "cam0_wrt_table"), cam0_wrt_table)
    obj_ids = layout.obj_ids
    names = [f"{i:03d}.ply" for i in obj_ids]
    paths = [f"models/{i:03d}/nontextured.ply" for i in obj_ids]
    depth_rng = np.random.default_rng([cfg.seed, _DEPTH_STREAM, scene_id, camera_index])
    render_seconds = []
    for ann_id in range(cfg.frames):
        t0 = time.perf_counter()
        frame = renderer.render(K, np.linalg.inv(trajectory[ann_id]), IMAGE_WIDTH, IMAGE_HEIGHT)
        render_seconds.append(time.perf_counter() - t0)
        depth = degrade_depth(frame.depth_mm, depth_rng) if cfg.depth_noise else frame.depth_mm

        def path(kind: str, ann_id: int = ann_id) -> Path:
            return graspnet.frame_path(root, scene_id, camera, kind, ann_id)

        graspnet.write_rgb(path("rgb"), frame.rgb)
        graspnet.write_depth(path("depth"), depth)
        graspnet.write_label(path("label"), frame.label)
        graspnet.write_meta(path("meta"), object_poses[ann_id], obj_ids, K)
        graspnet.write_annotation(path("annotations"), obj_ids, object_poses[ann_id], names, paths)
        # rect labels from the poses as stored (rounded in the XML): exactly what a reader recomputes
        _, stored_poses = graspnet.read_annotation(path("annotations"))
        grasps = scene_grasps(((int(obj_ids[k]), labels[k], stored_poses[k], collisions[k]) for k in range(len(obj_ids))),
                              fric_coef_thresh=RECT_FRIC_COEF_THRESH)
        rects, _ = grasps_to_rects(grasps, K)
        graspnet.write_rect_labels(path("rect"), rects)
    return render_seconds


# --------------------------------------------------------------------------------------------------
# orchestration


def _git_sha() -> str | None:
    try:
        out = subprocess.run(["git", "rev-parse", "HEAD"], cwd=Path(__file__).resolve().parent,
                             capture_output=True, text=True, timeout=5, check=True)
        return out.stdout.strip() or None
    except (OSError, subprocess.SubprocessError):
        return None


def _run(tasks: list, fn, cfg: SynthConfig, root: Path, desc: str, unit: str) -> list:
    """Run ``fn(cfg, root, task)`` for every task, in this process or on the job runner; results in task order."""
    executor = "serial" if cfg.workers == 1 or len(tasks) == 1 else "process"
    with progress.bar(len(tasks), desc, unit=unit) as bar:
        return map_jobs(functools.partial(fn, cfg, root), tasks, executor, cfg.workers, on_result=bar.update)


def synthesize(cfg: SynthConfig) -> SynthResult:
    """Build the dataset described by ``cfg`` at ``cfg.out`` and return what was made.

    Raises
    ------
    ConfigError
        For an invalid configuration (before any work).
    DataError
        For an unusable user mesh (naming the file), before any scene is made.
    """
    cfg = cfg.resolved()
    cfg.validate()
    start = time.perf_counter()
    out = Path(cfg.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    work = out.parent / f".{out.name}.synth-{os.getpid()}"
    if work.exists():
        shutil.rmtree(work)
    work.mkdir()
    try:
        catalog = cfg.catalog()
        if cfg.objects is not None:  # check every user mesh first: one clear error, nothing half-made
            for obj_id in catalog.objects:
                _dense(cfg, load_user_object(cfg.mesh_paths()[obj_id], obj_id, cfg.seed))
        fileio.write_json(graspnet.catalog_path(work), catalog.to_json())
        result = SynthResult(work, len(catalog), cfg.scenes, cfg.scenes * cfg.frames * len(cfg.cameras))
        for obj_id, seconds in _run(sorted(catalog.objects), _object_task, cfg, work, "synth objects", "obj"):
            result.object_seconds[obj_id] = seconds
        for scene_id, seconds, render in _run(list(range(cfg.scenes)), _scene_task, cfg, work, "synth scenes",
                                              "scene"):
            result.scene_seconds[scene_id] = seconds
            result.render_seconds.extend(render)
        fileio.write_json(work / "config.json", {"command": "rgtools synth", "config": cfg.to_json(),
                                                 "rgtools_version": __version__, "git_sha": _git_sha()})
        if out.exists():  # cfg.validate() checked that it is an rgtools synth root and overwrite is set
            trash = out.parent / f".{out.name}.old-{os.getpid()}"
            os.replace(out, trash)
            os.replace(work, out)
            shutil.rmtree(trash)
        else:
            os.replace(work, out)
    except BaseException:
        shutil.rmtree(work, ignore_errors=True)
        raise
    result.root = out
    result.total_seconds = time.perf_counter() - start
    log.info("synth: %d objects, %d scenes, %d frames in %s (%.1f s)", result.num_objects, cfg.scenes,
             result.num_frames, out, result.total_seconds)
    return result
