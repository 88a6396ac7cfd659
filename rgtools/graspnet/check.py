"""``rgtools check``: what is present, missing or malformed under a GraspNet-1Billion root."""


from __future__ import annotations

import contextlib
import logging
import os
import threading
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Literal

import numpy as np

from rgtools import progress
from rgtools.errors import ConfigError, DataError
from rgtools.graspnet.files import (
    _COLOR_TYPES,
    _fmt_shape,
    _shape_ok,
    npy_header,
    npz_headers,
    png_header,
    verify_npz,
)
from rgtools.graspnet.frames import (
    Meta,
    _read_matrix_npy,
    read_annotation,
    read_camera_poses,
    read_depth,
    read_label,
    read_meta,
    read_object_id_list,
    read_rect_labels,
    read_rgb,
)
from rgtools.graspnet.layout import (
    CAMERAS,
    FRAME_KINDS,
    GRASP_LABEL_KEYS,
    REQUIRED_FRAME_KINDS,
    camera_dir,
    camera_file,
    catalog_path,
    collision_label_path,
    frame_path,
    grasp_label_path,
    list_frame_files,
    list_frames,
    list_grasp_labels,
    list_models,
    list_part_ground_truth,
    list_scenes,
    model_dir,
    model_mesh_path,
    model_obj_path,
    models_dir,
    object_id_list_path,
    part_ground_truth_path,
    rs_wrt_kn_path,
    scene_dir,
    scenes_dir,
)
from rgtools.graspnet.objects import (
    GraspLabel,
    _check_grasp_label_shapes,
    _collision_keys,
    read_collision_labels,
    read_grasp_label,
    read_model_mesh,
    read_part_ground_truth,
)

__all__ = [  # the public names, re-exported by rgtools.graspnet
    "CheckConfig",
    "CheckReport",
    "Problem",
    "Severity",
    "check_root",
]

log = logging.getLogger(__name__)

# rgtools check: what is present, missing or malformed under a root
# ---------------------------------------------------------------------------------------------------

Severity = Literal["error", "warning", "note"]


@dataclass(frozen=True)
class CheckConfig:
    """Options of :func:`check_root` (``rgtools check``)."""

    root: Path
    """Dataset root (the folder holding ``scenes/``, ``models/``, ``grasp_label/``, ...)."""
    scenes: tuple[int, ...] | None = None
    """Scene ids to check (and the objects they use); None = every scene present and every object."""
    deep: bool = False
    """Decode every file completely (images, mat, XML, npz arrays, meshes) instead of reading headers."""
    poses: bool = False
    """Also check pose invariants: C_0 = I, meta poses = XML poses, cls_indexes = ids + 1, C_i·X_i constant."""
    pose_tolerance: float = 2e-3
    """Absolute tolerance of the pose invariants (matrix entries; metres for translations)."""
    workers: int = 0
    """Threads that check frames in parallel; 0 = auto: one per CPU (up to 8) with ``deep`` (image decoding
    releases the GIL), else 1 (header reads are GIL-bound: threads only help on slow network disks)."""

    def validate(self) -> None:
        if not Path(self.root).is_dir():
            raise ConfigError(f"--root {self.root}: not a folder (expected a GraspNet-1Billion dataset root)")
        if self.scenes is not None and any(int(s) < 0 for s in self.scenes):
            raise ConfigError(f"--scenes: scene ids must be ≥ 0, got {list(self.scenes)}")
        if self.workers < 0:
            raise ConfigError(f"--workers must be ≥ 0, got {self.workers}")
        if not self.pose_tolerance > 0:
            raise ConfigError(f"pose_tolerance must be > 0, got {self.pose_tolerance}")


@dataclass(frozen=True)
class Problem:
    """One finding of :func:`check_root`: ``path`` is relative to the root."""

    severity: Severity
    path: str
    message: str

    def __str__(self) -> str:
        return f"{self.severity:<8} {self.path}: {self.message}"


@dataclass
class CheckReport:
    """Result of :func:`check_root`: counts of what is present and every problem found."""

    root: Path
    counts: dict[str, Any]
    problems: list[Problem]

    @property
    def errors(self) -> list[Problem]:
        return [p for p in self.problems if p.severity == "error"]

    @property
    def warnings(self) -> list[Problem]:
        return [p for p in self.problems if p.severity == "warning"]

    @property
    def ok(self) -> bool:
        """True when no error was found (warnings and notes do not count)."""
        return not self.errors

    def summary(self) -> str:
        c = self.counts
        frames = ", ".join(f"{cam} {n}" for cam, n in c["frames"].items())
        rects = ", ".join(f"{cam} {n}" for cam, n in c["rect_labels"].items())
        return (f"scenes {c['scenes']} · frames {frames} · models {c['models']} · grasp labels "
                f"{c['grasp_labels']} · collision labels {c['collision_labels']} · rect labels {rects} · "
                f"part ground truth {c['part_ground_truth']}")

    def to_json(self) -> dict[str, Any]:
        return {
            "root": str(self.root),
            "ok": self.ok,
            "counts": self.counts,
            "num_errors": len(self.errors),
            "num_warnings": len(self.warnings),
            "problems": [{"severity": p.severity, "path": p.path, "message": p.message} for p in self.problems],
        }


def _read_head(path: Path, num_bytes: int) -> bytes:
    with open(path, "rb") as f:
        return f.read(num_bytes)


#: What graspnetAPI hard-codes (its loaders and ``checkDataCompleteness`` assume these).
_GRASPNET_API_FRAMES = 256
_GRASPNET_API_OBJECTS = 88


class _Checker:
    """Collects problems while walking a root; one method per file kind."""

    def __init__(self, cfg: CheckConfig):
        self.cfg = cfg
        self.root = Path(cfg.root)
        self.problems: list[Problem] = []
        self.grids: dict[int, tuple[int, ...] | None] = {}  # obj_id -> grasp-label (Np, V, A, D)
        self.model_faces: dict[int, int] = {}
        self._local = threading.local()
        self.pool: ThreadPoolExecutor | None = None

    # -- recording -----------------------------------------------------------------------------------
    def rel(self, path: Path) -> str:
        try:
            return Path(path).relative_to(self.root).as_posix()
        except ValueError:
            return str(path)

    def add(self, severity: Severity, path: Path, message: str) -> None:
        sink = getattr(self._local, "sink", None)  # per-frame list inside a worker thread
        (self.problems if sink is None else sink).append(Problem(severity, self.rel(path), message))

    def map(self, fn, items: list, desc: str) -> list:
        """``[fn(x) for x in items]`` in order, on the thread pool when there is one."""
        if self.pool is None:
            return [fn(x) for x in progress.track(items, desc=desc, unit="frame")]
        return list(progress.track(self.pool.map(fn, items), desc=desc, total=len(items), unit="frame"))

    def guard(self, fn, *args, severity: Severity = "error"):
        """Run ``fn(*args)``; a DataError (or an unreadable file) becomes a problem and the result is None."""
        try:
            return fn(*args)
        except DataError as exc:
            self.add(severity, exc.path, exc.problem)
        except OSError as exc:
            self.add(severity, Path(exc.filename or self.root), f"cannot read ({exc.strerror or exc})")
        return None

    # -- objects ---------------------------------------------------------------------------------------
    def check_model(self, obj_id: int) -> None:
        ply = model_mesh_path(self.root, obj_id)
        if not ply.is_file():
            self.add("error", ply, "missing file (expected the object's PLY mesh)")
        elif self.cfg.deep:
            mesh = self.guard(read_model_mesh, self.root, obj_id)
            if mesh is not None:
                self.model_faces[obj_id] = len(mesh.faces)
        else:
            head = self.guard(_read_head, ply, 4)
            if head is not None and head[:3] != b"ply":
                self.add("error", ply, "not a PLY file (no 'ply' magic line)")
        obj = model_obj_path(self.root, obj_id)
        if not obj.is_file():
            self.add("error", obj, "missing file (graspnetAPI requires textured.obj)")
        elif obj.stat().st_size == 0:
            self.add("error", obj, "empty file")

    def grasp_grid(self, obj_id: int) -> tuple[int, ...] | None:
        """(Np, V, A, D) of an object's grasp labels (checked once), or None if missing/malformed."""
        if obj_id in self.grids:
            return self.grids[obj_id]
        path = grasp_label_path(self.root, obj_id)
        grid = None
        if not path.is_file():
            self.add("error", path, "missing file (expected the object's grasp labels)")
            self.grids[obj_id] = None
            return None
        headers = self.guard(npz_headers, path)
        if headers is not None:
            num_before = len(self.problems)
            self.guard(_check_grasp_label_shapes, path, {k: v[0] for k, v in headers.items()}, GRASP_LABEL_KEYS)
            if len(self.problems) == num_before:
                grid = headers["scores"][0]
            for key in ("points", "offsets", "scores"):
                if key in headers and headers[key][1].kind != "f":
                    self.add("error", path, f"{key} has dtype {headers[key][1]}, expected float")
            if "collision" in headers and headers["collision"][1].kind not in "bu":
                self.add("error", path, f"collision has dtype {headers['collision'][1]}, expected bool")
            if self.cfg.deep and grid is not None and self.guard(verify_npz, path) is not None:
                label = self.guard(read_grasp_label, self.root, obj_id)
                if label is not None:
                    self._check_label_values(path, label)
        self.grids[obj_id] = grid
        return grid

    def _check_label_values(self, path: Path, label: GraspLabel) -> None:
        # read_grasp_label has already refused NaN / inf points, offsets and scores
        scores = np.asarray(label.scores)
        bad = ~((scores == -1) | (scores > 0))
        if bad.any():
            self.add("warning", path, f"{int(bad.sum())} scores are neither -1 nor a positive friction coefficient")
        widths = np.asarray(label.offsets[..., 2])
        if widths.size and (widths.min() < 0 or widths.max() > 1.0):
            self.add("error", path, f"gripper widths span [{widths.min():.4g}, {widths.max():.4g}] m, expected "
                                    "[0, 1] m (offsets[..., 2])")

    def check_part_gt(self, obj_id: int) -> None:
        path = part_ground_truth_path(self.root, obj_id)
        if self.cfg.deep:
            gt = self.guard(read_part_ground_truth, self.root, obj_id) if self.guard(verify_npz, path) else None
            faces = self.model_faces.get(obj_id)
            if gt is not None and faces is not None and len(gt[0]) != faces:
                self.add("error", path, f"face_labels has {len(gt[0])} entries, nontextured.ply has {faces} faces")
            return
        headers = self.guard(npz_headers, path)
        if headers is None:
            return
        for key in ("face_labels", "parts"):
            if key not in headers:
                self.add("error", path, f"missing array {key!r}")
        if "face_labels" in headers and (len(headers["face_labels"][0]) != 1 or headers["face_labels"][1].kind not in "iu"):
            self.add("error", path, f"face_labels is {headers['face_labels'][1]} {headers['face_labels'][0]}, expected (F,) int16")

    # -- scenes ----------------------------------------------------------------------------------------
    def check_scene(self, scene_id: int, counts: dict[str, Any]) -> set[int]:
        """Check one scene; returns the object ids it uses."""
        sdir = scene_dir(self.root, scene_id)
        if not sdir.is_dir():
            self.add("error", sdir, "missing scene folder")
            return set()
        id_path = object_id_list_path(self.root, scene_id)
        obj_ids = self.guard(read_object_id_list, id_path)
        if obj_ids is not None and len(obj_ids) == 0:
            self.add("error", id_path, "no object ids")
        if obj_ids is not None and len(set(obj_ids.tolist())) != len(obj_ids):
            self.add("error", id_path, "duplicate object ids")
        rs = rs_wrt_kn_path(self.root, scene_id)
        if not rs.is_file():
            self.add("warning", rs, "missing file (graspnetAPI's completeness check requires rs_wrt_kn.npy)")
        else:
            self._npy_shape(rs, (None, 4, 4), "realsense-to-kinect poses")
        self.check_collision(scene_id, obj_ids, counts)
        for camera in CAMERAS:
            self.check_camera(scene_id, camera, obj_ids, counts)
        return set() if obj_ids is None else {int(i) for i in obj_ids}

    def check_collision(self, scene_id: int, obj_ids: np.ndarray | None, counts: dict[str, Any]) -> None:
        path = collision_label_path(self.root, scene_id)
        if not path.is_file():
            self.add("error", path, "missing file (expected the scene's collision labels)")
            return
        headers = self.guard(npz_headers, path)
        if headers is None:
            return
        keys = self.guard(_collision_keys, path, headers)
        if keys is None:
            return
        counts["collision_labels"] += 1
        if obj_ids is not None and len(keys) != len(obj_ids):
            self.add("error", path, f"has {len(keys)} arrays, object_id_list.txt lists {len(obj_ids)} objects")
        for k, key in enumerate(keys):
            shape, dtype = headers[key]
            if dtype.kind not in "bu":
                self.add("error", path, f"{key} has dtype {dtype}, expected bool")
            if len(shape) != 4:
                self.add("error", path, f"{key} has shape {shape}, expected (Np, V, A, D)")
                continue
            if obj_ids is not None and k < len(obj_ids):
                grid = self.grasp_grid(int(obj_ids[k]))
                if grid is not None and tuple(shape) != tuple(grid):
                    self.add("error", path, f"{key} has shape {shape}, but the grasp labels of object "
                                            f"{int(obj_ids[k])} have {tuple(grid)}")
        if self.cfg.deep and self.guard(verify_npz, path) is not None:
            self.guard(read_collision_labels, self.root, scene_id)

    def _npy_shape(self, path: Path, expected: tuple[int | None, ...], what: str) -> tuple[int, ...] | None:
        header = self.guard(npy_header, path)
        if header is None:
            return None
        shape, dtype = header
        if not _shape_ok(shape, expected) or dtype.kind not in "fiu":
            self.add("error", path, f"expected {what} {_fmt_shape(expected, 'F')} float, found {dtype} {shape}")
            return None
        # the per-camera matrices are a few KB: read them to check finiteness and rigid rotations
        if self.guard(_read_matrix_npy, path, expected, what) is None:
            return None
        return shape

    def check_camera(self, scene_id: int, camera: str, obj_ids: np.ndarray | None, counts: dict[str, Any]) -> None:
        cdir = camera_dir(self.root, scene_id, camera)
        if not cdir.is_dir():
            self.add("error", cdir, "missing camera folder")
            return
        K_path = camera_file(self.root, scene_id, camera, "camK")
        poses_path = camera_file(self.root, scene_id, camera, "camera_poses")
        table_path = camera_file(self.root, scene_id, camera, "cam0_wrt_table")
        self._npy_shape(K_path, (3, 3), "camera matrix")
        pose_shape = self._npy_shape(poses_path, (None, 4, 4), "camera poses")
        self._npy_shape(table_path, (4, 4), "table pose")

        present = {kind: set(list_frame_files(self.root, scene_id, camera, kind)) for kind in FRAME_KINDS}
        frames = set().union(*(present[k] for k in REQUIRED_FRAME_KINDS))
        if pose_shape is not None:
            if frames and max(frames) >= pose_shape[0]:
                self.add("error", poses_path, f"has {pose_shape[0]} poses, but frame {max(frames)} exists")
            frames |= set(range(pose_shape[0]))
        frames_sorted = sorted(frames)
        counts["frames"][camera] += len(frames_sorted)
        counts["rect_labels"][camera] += len(present["rect"])

        camera_poses = None
        if self.cfg.poses and pose_shape is not None:
            camera_poses = self.guard(read_camera_poses, poses_path)
            if camera_poses is not None and len(camera_poses) and not np.allclose(
                    camera_poses[0], np.eye(4), atol=self.cfg.pose_tolerance):
                self.add("error", poses_path, "camera_poses[0] is not the identity (C_0 = I)")
        def one_frame(ann_id: int) -> tuple[list[Problem], list[tuple[Path, tuple[int, int]]], np.ndarray | None]:
            self._local.sink = []
            try:
                for kind in REQUIRED_FRAME_KINDS:
                    if ann_id not in present[kind]:
                        self.add("error", frame_path(self.root, scene_id, camera, kind, ann_id),
                                 f"missing file (frame {ann_id} of {camera})")
                sizes = self.check_images(scene_id, camera, ann_id, present, obj_ids)
                xml_ids, xml_poses = self.check_annotation(scene_id, camera, ann_id, present, obj_ids)
                self.check_meta(scene_id, camera, ann_id, present, xml_ids, xml_poses)
                if present["rect"] and ann_id not in present["rect"]:
                    self.add("warning", frame_path(self.root, scene_id, camera, "rect", ann_id),
                             "missing file (other frames of this camera have rect labels)")
                elif ann_id in present["rect"]:
                    self.check_rect(frame_path(self.root, scene_id, camera, "rect", ann_id))
                world = None
                if camera_poses is not None and xml_poses is not None and ann_id < len(camera_poses):
                    world = camera_poses[ann_id] @ xml_poses
                return self._local.sink, sizes, world
            finally:
                del self._local.sink

        results = self.map(one_frame, frames_sorted, desc=f"scene {scene_id:04d} {camera}")
        size = None
        first_world = None  # (ann_id, C_i·X_i) of the first frame with poses
        for ann_id, (problems, sizes, world) in zip(frames_sorted, results, strict=True):
            self.problems.extend(problems)
            for path, wh in sizes:
                if size is None:
                    size = wh
                elif wh != size:
                    self.add("error", path, f"image is {wh[0]}×{wh[1]}, other images of this camera are "
                                            f"{size[0]}×{size[1]}")
            if world is None:
                continue
            if first_world is None:
                first_world = (ann_id, world)
            elif world.shape == first_world[1].shape and not np.allclose(
                    world, first_world[1], atol=5 * self.cfg.pose_tolerance):
                err = float(np.abs(world - first_world[1]).max())
                self.add("error", frame_path(self.root, scene_id, camera, "annotations", ann_id),
                         f"C_i·X_i differs from frame {first_world[0]} by {err:.4f} (the scene should be static)")

    def check_images(self, scene_id: int, camera: str, ann_id: int, present: dict[str, set[int]],
                     obj_ids: np.ndarray | None) -> list[tuple[Path, tuple[int, int]]]:
        """Check a frame's PNGs; returns (path, (width, height)) of each well-formed one."""
        specs = {"rgb": ({8}, {2}, "8-bit RGB"), "depth": ({16}, {0}, "16-bit grayscale"),
                 "label": ({8, 16}, {0}, "8- or 16-bit grayscale")}
        readers = {"rgb": read_rgb, "depth": read_depth, "label": read_label}
        sizes = []
        for kind, (depths, types, what) in specs.items():
            if ann_id not in present[kind]:
                continue
            path = frame_path(self.root, scene_id, camera, kind, ann_id)
            header = self.guard(png_header, path)
            if header is None:
                continue
            w, h, bit_depth, color_type = header
            if bit_depth not in depths or color_type not in types:
                self.add("error", path, f"expected a {what} PNG, found {bit_depth}-bit "
                                        f"{_COLOR_TYPES.get(color_type, f'color type {color_type}')}")
                continue
            sizes.append((path, (w, h)))
            if self.cfg.deep:
                img = self.guard(readers[kind], path)
                if kind == "label" and img is not None and obj_ids is not None:
                    extra = np.setdiff1d(np.unique(img), np.concatenate([[0], obj_ids + 1]))
                    if extra.size:
                        self.add("error", path, f"label values {extra.tolist()[:5]} are not obj_id + 1 of any "
                                                "object in object_id_list.txt")
        return sizes

    def check_annotation(self, scene_id: int, camera: str, ann_id: int, present: dict[str, set[int]],
                         obj_ids: np.ndarray | None) -> tuple[np.ndarray | None, np.ndarray | None]:
        if ann_id not in present["annotations"]:
            return None, None
        path = frame_path(self.root, scene_id, camera, "annotations", ann_id)
        result = self.guard(read_annotation, path)
        if result is None:
            return None, None
        ids, poses = result
        if obj_ids is not None and not np.array_equal(ids, obj_ids):
            self.add("error", path, f"object ids {ids.tolist()} differ from object_id_list.txt "
                                    f"{obj_ids.tolist()} (graspnetAPI pairs them by position)")
        return ids, poses

    def check_meta(self, scene_id: int, camera: str, ann_id: int, present: dict[str, set[int]],
                   xml_ids: np.ndarray | None, xml_poses: np.ndarray | None) -> Meta | None:
        if ann_id not in present["meta"]:
            return None
        path = frame_path(self.root, scene_id, camera, "meta", ann_id)
        # meta.mat is small: even the fast check decodes it, so NaN poses, scaled rotations and a zero focal
        # length are found without --deep (read_meta validates them)
        meta = self.guard(read_meta, path)
        if meta is not None and xml_ids is not None and len(meta.obj_ids) != len(xml_ids):
            self.add("error", path, f"has {len(meta.obj_ids)} objects, the annotation XML has {len(xml_ids)}")
            return meta
        if meta is None or xml_ids is None:
            return meta
        if not np.array_equal(meta.obj_ids, xml_ids):
            self.add("error", path, f"cls_indexes - 1 = {meta.obj_ids.tolist()}, the annotation XML has "
                                    f"{xml_ids.tolist()}")
        elif self.cfg.poses and xml_poses is not None:
            err = float(np.abs(meta.poses - xml_poses).max()) if len(xml_ids) else 0.0
            if err > self.cfg.pose_tolerance:
                self.add("error", path, f"poses differ from the annotation XML by {err:.4f} "
                                        f"(tolerance {self.cfg.pose_tolerance})")
        return meta

    def check_rect(self, path: Path) -> None:
        if self.cfg.deep:
            self.guard(read_rect_labels, path)
            return
        header = self.guard(npy_header, path)
        if header is None:
            return
        shape, dtype = header
        if len(shape) == 1 and shape[0] == 0:
            return
        if len(shape) != 2 or shape[1] not in (6, 7) or dtype.kind != "f":
            self.add("error", path, f"expected rectangle grasps (N, 7) float32, found {dtype} {shape}")
        elif shape[1] == 6:
            self.add("note", path, "legacy 6-column rect labels (converted on read)")


def _compatibility_notes(checker: _Checker, root: Path, scene_ids: list[int], present_scenes: list[int]) -> None:
    """Notes (not errors) where a root is valid but graspnetAPI's hard-coded assumptions do not hold."""
    short = sorted({(s, c) for s in scene_ids if s in present_scenes for c in CAMERAS
                    if camera_dir(root, s, c).is_dir()
                    and len(list_frames(root, s, c)) != _GRASPNET_API_FRAMES})
    if short:
        counts = sorted({len(list_frames(root, s, c)) for s, c in short})
        checker.add("note", scenes_dir(root), f"{len(short)} scene camera(s) have {', '.join(map(str, counts))} "
                                              f"frames; graspnetAPI hard-codes {_GRASPNET_API_FRAMES}")
    models = list_models(root)
    if models and models != list(range(_GRASPNET_API_OBJECTS)):
        checker.add("note", models_dir(root), f"{len(models)} models (ids {models[0]}..{models[-1]}); graspnetAPI's "
                                              f"completeness check expects ids 0..{_GRASPNET_API_OBJECTS - 1}")
    no_sdf = [i for i in models if not (model_dir(root, i) / "textured.sdf").is_file()]
    if no_sdf:
        checker.add("note", models_dir(root), f"{len(no_sdf)} model(s) have no textured.sdf (only graspnetAPI's "
                                              "dex-net evaluation needs it)")


def check_root(cfg: CheckConfig) -> CheckReport:
    """Report what is present, missing or malformed under a GraspNet-1Billion root.

    Fast by default: file existence plus headers (PNG IHDR/IEND, npy headers, npz member headers via
    :mod:`zipfile`), and the small files decoded and validated (meta.mat, XML, camera matrices: finite,
    rigid poses, positive focal lengths). ``deep`` decodes everything; ``poses``
    checks the pose invariants. Problems are listed one per file, with paths relative to the root.
    """
    cfg.validate()
    root = Path(cfg.root)
    checker = _Checker(cfg)
    counts: dict[str, Any] = {
        "scenes": 0, "frames": dict.fromkeys(CAMERAS, 0), "models": 0, "grasp_labels": 0,
        "collision_labels": 0, "rect_labels": dict.fromkeys(CAMERAS, 0), "part_ground_truth": 0,
    }
    for folder in ("scenes", "models", "grasp_label", "collision_label"):
        if not (root / folder).is_dir():
            checker.add("error", root / folder, "missing folder")
    catalog = None
    if catalog_path(root).is_file():
        from rgtools.catalog import read_catalog

        catalog = checker.guard(read_catalog, catalog_path(root))

    present_scenes = list_scenes(root)
    scene_ids = list(cfg.scenes) if cfg.scenes is not None else present_scenes
    used: set[int] = set()
    workers = cfg.workers or (min(8, os.cpu_count() or 1) if cfg.deep else 1)
    with ThreadPoolExecutor(workers) if workers > 1 else contextlib.nullcontext() as pool:
        checker.pool = pool
        for scene_id in scene_ids:
            if scene_id in present_scenes:
                counts["scenes"] += 1
            used |= checker.check_scene(scene_id, counts)
    checker.pool = None

    models, labels, parts_gt = list_models(root), list_grasp_labels(root), list_part_ground_truth(root)
    if cfg.scenes is None:
        model_ids, label_ids, gt_ids = set(models) | used, set(labels) | used, set(parts_gt)
    else:
        model_ids = label_ids = used
        gt_ids = used & set(parts_gt)
    for obj_id in progress.track(sorted(model_ids), desc="models", unit="object"):
        if model_dir(root, obj_id).is_dir():
            checker.check_model(obj_id)
        else:
            checker.add("error", model_dir(root, obj_id), "missing model folder (object used by a scene)")
    for obj_id in progress.track(sorted(label_ids), desc="grasp labels", unit="object"):
        checker.grasp_grid(obj_id)
    for obj_id in sorted(gt_ids):
        checker.check_part_gt(obj_id)
    if cfg.scenes is None:
        for obj_id in sorted(set(labels) - set(models)):
            checker.add("warning", grasp_label_path(root, obj_id), f"grasp labels for object {obj_id}, which has no model")
    counts["models"] = len([i for i in model_ids if i in set(models)])
    counts["grasp_labels"] = len([i for i in label_ids if i in set(labels)])
    counts["part_ground_truth"] = len(gt_ids)
    if catalog is not None:
        # a scene object the catalog does not know has no name or parts: export and stats would drop it
        unknown = sorted(i for i in used if i not in catalog)
        if unknown:
            checker.add("error", catalog_path(root), f"object(s) {unknown[:10]} used by scenes have no catalog entry")
        unnamed = sorted(i for i in model_ids if i not in catalog and i not in used)
        if unnamed:
            checker.add("warning", catalog_path(root), f"no entry for object(s) {unnamed[:10]} (models without a name)")
    _compatibility_notes(checker, root, scene_ids, present_scenes)
    log.debug("checked %s: %d problem(s)", root, len(checker.problems))
    return CheckReport(root=root, counts=counts, problems=checker.problems)
