"""Pose assignment: give every grasp of an object's ``grasp_label`` file the part nearest to its centre.

The paper assigns each annotated grasp "to the nearest part" of the segmented object. Here the parts are
the labelled annotation points of :mod:`rgtools.parts` (model frame, metres) and "nearest" is the
Euclidean distance from the grasp centre to the closest labelled point of each part (one KD-tree per
part, so the answer is exact and the gap to the second-nearest part is known).

Two centres are assigned, both stored in ``<ws>/assign/%03d.npz``:

* ``point_parts (Np,) int16``: the part nearest to each grasp *point* (the label's ``points``; every
  view, angle and depth of the point shares it).
* ``grasp_parts (Np, V, D) int16``: the part nearest to each grasp's *centre between the fingers*,
  ``c = point + depth · approach`` (the centre graspnetAPI's evaluation uses, ``t + R·[depth, 0, 0]``).
  It moves with the view (approach = −view) and the depth, not with the in-plane angle (a rotation about
  the approach axis), so the angle axis is left out: (Np, V, D) instead of (Np, V, A, D), 12× smaller.
  :meth:`PartAssignment.parts_of` looks a grasp up by its flat (point, view, angle, depth) index.

The pipeline uses ``grasp_parts``: a grasp whose surface point lies on a mug's rim but whose fingers
close around the body belongs to the body. The report says how many valid grasps the two centres
disagree on.
"""

from __future__ import annotations

import hashlib
import logging
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from scipy.spatial import cKDTree

from rgtools import fileio, graspnet, grasps
from rgtools import parts as parts_mod
from rgtools.catalog import catalog_for_root
from rgtools.errors import ConfigError, DataError
from rgtools.formats import (  # noqa: F401  (the format lives in rgtools.formats; these names stay importable here)
    ASSIGN_FORMAT_VERSION,
    PartAssignment,
    assignment_source_hash,
    load_assignment,
    save_assignment,
)
from rgtools.progress import track
from rgtools.validate import require_dataset_root
from rgtools.workspace import Workspace

log = logging.getLogger(__name__)



# ----------------------------------------------------------------------------- maths (arrays in, arrays out)


@dataclass(frozen=True)
class NearestParts:
    """Nearest part per query point.

    Attributes
    ----------
    parts : (M,) int16
        1-based part index of the nearest labelled point (0 when no part is labelled).
    distances : (M,) float32
        Distance to that part, metres.
    gaps : (M,) float32
        Distance to the second-nearest part minus ``distances`` (inf with fewer than two parts).
    """

    parts: np.ndarray
    distances: np.ndarray
    gaps: np.ndarray

    def ambiguous(self, margin: float) -> np.ndarray:
        """(M,) bool: the two nearest parts are closer than ``margin`` metres to each other's distance."""
        return self.gaps < margin


def nearest_parts(queries: np.ndarray, points: np.ndarray, point_labels: np.ndarray,
                  workers: int = 1) -> NearestParts:
    """Assign each query point to the part of its nearest labelled point.

    Parameters
    ----------
    queries : (M, 3) float
        Query points, model frame, metres.
    points : (N, 3) float
        Annotation points, model frame, metres.
    point_labels : (N,) int
        1-based part index per annotation point; 0 (unlabelled) points are ignored.
    workers : int
        Threads for the KD-tree queries (−1 = all cores).

    Returns
    -------
    NearestParts
        ``parts`` (M,) int16, ``distances`` (M,) float32, ``gaps`` (M,) float32.
    """
    queries = np.asarray(queries, dtype=np.float64).reshape(-1, 3)
    points = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    point_labels = np.asarray(point_labels).reshape(-1)
    if len(point_labels) != len(points):
        raise ValueError(f"point_labels has {len(point_labels)} entries, points has {len(points)}")
    part_ids = np.unique(point_labels[point_labels > 0])
    m = len(queries)
    if len(part_ids) == 0:
        return NearestParts(np.zeros(m, np.int16), np.full(m, np.inf, np.float32), np.full(m, np.inf, np.float32))
    # One tree per part: the exact distance to every part, hence the exact gap to the runner-up. A running
    # best / second-best keeps memory at O(M) (ties go to the lower part index).
    best_d = np.full(m, np.inf)
    second_d = np.full(m, np.inf)
    best_p = np.zeros(m, np.int16)
    for part in part_ids:
        # Sliding-midpoint trees (unbalanced, not compacted) answer these off-surface queries ~1.7× faster.
        tree = cKDTree(points[point_labels == part], balanced_tree=False, compact_nodes=False)
        d, _ = tree.query(queries, k=1, workers=workers)
        better = d < best_d
        second_d = np.where(better, best_d, np.minimum(second_d, d))
        best_d = np.where(better, d, best_d)
        best_p[better] = part
    return NearestParts(best_p, best_d.astype(np.float32), (second_d - best_d).astype(np.float32))


def grasp_centres(points: np.ndarray, approaches: np.ndarray, depths: np.ndarray) -> np.ndarray:
    """Centres between the fingers of every (point, view, depth) grasp.

    Parameters
    ----------
    points : (Np, 3) float
        Grasp points, model frame, metres.
    approaches : (V, 3) float
        Unit approach vectors per view, model frame (approach = −view).
    depths : (D,) float
        Grasp depths, metres.

    Returns
    -------
    centres : (Np, V, D, 3) float32
        ``points[p] + depths[d] · approaches[v]``.
    """
    points = np.asarray(points, np.float32)
    approaches = np.asarray(approaches, np.float32)
    depths = np.asarray(depths, np.float32)
    return points[:, None, None, :] + depths[None, None, :, None] * approaches[None, :, None, :]


# ----------------------------------------------------------------------------- stored result


# ----------------------------------------------------------------------------- the stage


@dataclass
class AssignConfig:
    """Settings of ``rgtools assign``."""

    root: Path
    """Dataset root (GraspNet-1Billion layout)."""
    workspace: Path | None = None
    """Workspace folder; default ``<root parent>/<root name>.rgtools``."""
    margin: float = 0.005
    """Metres: a grasp is ambiguous when its two nearest parts are closer than this to each other."""
    objects: list[int] | None = None
    """Object ids to assign; default every object that has a grasp label."""
    workers: int = 1
    """Threads for the KD-tree queries (−1 = all cores)."""
    force: bool = False
    """Recompute objects whose assignment is up to date."""

    def validate(self) -> None:
        require_dataset_root(self.root)
        if not (0 <= self.margin < 1):
            raise ConfigError(f"--margin {self.margin}: expected metres in [0, 1)")
        if self.workers == 0 or self.workers < -1:
            raise ConfigError(f"--workers {self.workers}: expected a positive count or -1")

    def settings(self) -> dict[str, Any]:
        """The settings that change the output (hashed into every file)."""
        return {"margin": self.margin, "format_version": ASSIGN_FORMAT_VERSION}


@dataclass
class ObjectReport:
    """What ``assign`` found for one object (one entry of ``assign/report.json``)."""

    obj_id: int
    name: str
    parts: list[str]
    num_points: int
    num_valid_grasps: int
    point_counts: dict[str, int] = field(default_factory=dict)
    grasp_counts: dict[str, int] = field(default_factory=dict)
    ambiguous_points: int = 0
    ambiguous_grasps: int = 0
    moved_grasps: int = 0
    parts_without_grasps: list[str] = field(default_factory=list)
    skipped: bool = False


@dataclass
class AssignReport:
    """The result of :func:`run_assign`, also written to ``<ws>/assign/report.json``."""

    objects: list[ObjectReport]
    objects_without_parts: list[int]
    settings: dict[str, Any]

    def to_json(self) -> dict[str, Any]:
        return {"settings": self.settings, "objects_without_parts": self.objects_without_parts,
                "objects": [asdict(o) for o in self.objects]}


def assign_object(obj_id: int, parts: list[str], ann_points: np.ndarray, ann_labels: np.ndarray,
                  grasp_points: np.ndarray, label_shape: tuple[int, int, int, int], approaches: np.ndarray,
                  depths: np.ndarray, margin: float, workers: int = 1) -> PartAssignment:
    """Assign one object's grasps to its parts (pure arrays; see the module docstring).

    Parameters
    ----------
    ann_points : (N, 3) float, ann_labels : (N,) int
        Annotation points (model frame, metres) and their 1-based part labels.
    grasp_points : (Np, 3) float
        The grasp label's points (model frame, metres).
    label_shape : (Np, V, A, D)
    approaches : (V, 3) float
        Unit approach vector per view (model frame).
    depths : (D,) float
        Grasp depth per depth index, metres.
    """
    num_points, num_views, _, num_depths = label_shape
    if approaches.shape != (num_views, 3) or len(depths) != num_depths or len(grasp_points) != num_points:
        raise ValueError(f"label shape {label_shape} does not match approaches {approaches.shape}, "
                         f"depths {len(depths)}, points {len(grasp_points)}")
    at_points = nearest_parts(grasp_points, ann_points, ann_labels, workers)
    centres = grasp_centres(grasp_points, approaches, depths).reshape(-1, 3)
    at_centres = nearest_parts(centres, ann_points, ann_labels, workers)
    grid = (num_points, num_views, num_depths)
    return PartAssignment(
        obj_id=obj_id, parts=list(parts), label_shape=tuple(label_shape),  # type: ignore[arg-type]
        point_parts=at_points.parts, grasp_parts=at_centres.parts.reshape(grid),
        point_ambiguous=at_points.ambiguous(margin), grasp_ambiguous=at_centres.ambiguous(margin).reshape(grid),
    )


def summarise_assignment(assignment: PartAssignment, scores: np.ndarray, name: str) -> ObjectReport:
    """Counts over the *valid* grasps (raw μ > 0) of one object.

    Parameters
    ----------
    scores : (Np, V, A, D) float
        Raw friction coefficients μ of the label (−1 = no force closure).
    """
    valid = np.asarray(scores) > 0
    per_cell = valid.sum(axis=2)  # (Np, V, D): valid angles per centre
    num_parts = len(assignment.parts)
    grasp_hist = np.bincount(assignment.grasp_parts.ravel(), weights=per_cell.ravel(),
                             minlength=num_parts + 1).astype(np.int64)
    point_hist = np.bincount(assignment.point_parts, minlength=num_parts + 1)
    moved = per_cell * (assignment.grasp_parts != assignment.point_parts[:, None, None])
    names = ["none", *assignment.parts]
    return ObjectReport(
        obj_id=assignment.obj_id, name=name, parts=list(assignment.parts),
        num_points=int(len(assignment.point_parts)), num_valid_grasps=int(per_cell.sum()),
        point_counts={names[k]: int(point_hist[k]) for k in range(num_parts + 1)},
        grasp_counts={names[k]: int(grasp_hist[k]) for k in range(num_parts + 1)},
        ambiguous_points=int(assignment.point_ambiguous.sum()),
        ambiguous_grasps=int((per_cell * assignment.grasp_ambiguous).sum()),
        moved_grasps=int(moved.sum()),
        parts_without_grasps=[assignment.parts[k - 1] for k in range(1, num_parts + 1) if grasp_hist[k] == 0],
    )


def labels_hash(points: np.ndarray, point_labels: np.ndarray) -> str:
    """sha256 of an object's annotation points (float32) and point labels (int16): which labels an
    assignment was made from (``rgtools project`` refuses a stale assignment)."""
    h = hashlib.sha256(np.ascontiguousarray(points, np.float32).tobytes())
    h.update(np.ascontiguousarray(point_labels, np.int16).tobytes())
    return h.hexdigest()


def _source_hash(settings: dict[str, Any], ann_points: np.ndarray, ann_labels: np.ndarray,
                 label_path: Path) -> str:
    h = hashlib.sha256(fileio.canonical_json(settings).encode())
    h.update(np.ascontiguousarray(ann_points, np.float32).tobytes())
    h.update(np.ascontiguousarray(ann_labels, np.int16).tobytes())
    h.update(fileio.file_stamp(label_path).encode())
    return h.hexdigest()


def run_assign(cfg: AssignConfig) -> AssignReport:
    """Assign the grasps of every object with usable part labels; write ``<ws>/assign/``.

    Objects without usable part labels (none, or not approved / auto) are listed in the report and
    logged; they stay usable at object level. Up-to-date objects are skipped unless ``cfg.force``.
    """
    cfg.validate()
    ws = Workspace.for_root(cfg.root, cfg.workspace)
    with fileio.exclusive_output(ws.assign_dir, "assign"):  # one run per workspace; a killed run's temps go
        return _run_assign(cfg, ws)


def _run_assign(cfg: AssignConfig, ws: Workspace) -> AssignReport:
    labels_dir = graspnet.grasp_labels_dir(cfg.root)
    if not labels_dir.is_dir():  # else nothing would be assigned, silently
        raise DataError(labels_dir, "missing folder (expected the grasp labels, <id>_labels.npz)")
    catalog = catalog_for_root(cfg.root)
    obj_ids = sorted(cfg.objects) if cfg.objects is not None else sorted(graspnet.list_grasp_labels(cfg.root))
    settings = cfg.settings()
    approaches = -np.asarray(grasps.generate_views(grasps.NUM_VIEWS), np.float64)
    depths = np.asarray(grasps.DEPTHS, np.float64)
    reports: list[ObjectReport] = []
    without: list[int] = []
    for obj_id in track(obj_ids, desc="assign", unit="obj"):
        obj_parts = parts_mod.load_object_parts(ws, obj_id)
        if obj_parts is None or not parts_mod.is_usable(obj_parts) or not np.any(obj_parts.point_labels > 0):
            without.append(obj_id)
            continue
        name = catalog[obj_id].name if obj_id in catalog else f"object {obj_id}"
        label_path = graspnet.grasp_label_path(cfg.root, obj_id)
        source_hash = _source_hash(settings, obj_parts.points, obj_parts.point_labels, label_path)
        out_path = ws.assign(obj_id)
        label = graspnet.read_grasp_label(cfg.root, obj_id, collision=False)
        scores = np.asarray(label.scores)
        if not cfg.force and out_path.is_file() and assignment_source_hash(out_path) == source_hash:
            assignment = load_assignment(out_path)
            report = summarise_assignment(assignment, scores, name)
            report.skipped = True
        else:
            shape = tuple(scores.shape)
            if len(shape) != 4 or shape[1] != len(approaches) or shape[3] != len(depths):
                raise DataError(label_path, f"scores have shape {shape}, expected (Np, {len(approaches)}, A, "
                                            f"{len(depths)})")
            assignment = assign_object(obj_id, list(obj_parts.parts), obj_parts.points, obj_parts.point_labels,
                                       np.asarray(label.points), shape, approaches, depths, cfg.margin,
                                       cfg.workers)
            assignment = PartAssignment(**{**assignment.__dict__, "source_hash": source_hash,
                                           "parts_hash": labels_hash(obj_parts.points, obj_parts.point_labels)})
            save_assignment(out_path, assignment)
            report = summarise_assignment(assignment, scores, name)
        reports.append(report)
        if report.parts_without_grasps:
            log.warning("object %d (%s): no valid grasps on part(s) %s", obj_id, name,
                        ", ".join(report.parts_without_grasps))
    if without:
        log.warning("objects without usable part labels (kept at object level only): %s",
                    ", ".join(str(i) for i in without))
    result = AssignReport(reports, without, settings)
    fileio.write_json(ws.assign_dir / "report.json", result.to_json())
    return result

