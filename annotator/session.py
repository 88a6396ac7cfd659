"""One object being annotated: selection, edits with unlimited undo/redo, assists, review, autosave.

:class:`AnnotationSession` is the whole annotator without a browser. The viser app (:mod:`rgtools.annotator.app`)
calls exactly these methods from its callbacks, and scripts and tests call them directly::

    from rgtools.annotator.session import AnnotationSession
    from rgtools.annotator.selection import Camera

    s = AnnotationSession.open(root, ws, obj_id=0, user="ana")
    cam = Camera.looking_at(eye=(0.3, 0, 0.2), target=(0, 0, 0.05))
    s.select_rect(cam, (0.4, 0.3), (0.6, 0.7))      # visible-only by default
    s.commit(part=1)                                 # labels + autosave + event log
    s.undo(); s.redo()
    s.submit()                                       # warns (returns the count) when points are unlabelled

Every label change goes through :meth:`AnnotationSession.apply`, which records an :class:`Edit` (indices,
old labels, new labels, part names before/after), so undo/redo are exact inverses. Mutating methods take
the session lock: viser runs plain callbacks in a thread pool.
"""

from __future__ import annotations

import logging
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from rgtools.annotator import assists
from rgtools.annotator import selection as sel

from rgtools import parts as P
from rgtools.errors import ConfigError
from rgtools.workspace import Workspace

log = logging.getLogger(__name__)


@dataclass
class Edit:
    """One undoable change: ``labels[indices]`` went from ``old`` to ``new`` (and the part list)."""

    op: str
    indices: np.ndarray
    old: np.ndarray
    new: np.ndarray
    parts_before: list[str] | None = None
    parts_after: list[str] | None = None
    info: dict[str, Any] = field(default_factory=dict)

    def label(self, parts: list[str]) -> str:
        """A name for the undo history: ``"commit 1,204 → handle"``, ``"propagate seeds (3,100)"``."""
        n = f"{int(self.indices.size):,}"
        part = self.info.get("part")
        name = parts[part - 1] if isinstance(part, int) and 1 <= part <= len(parts) else None
        titles = {"commit": f"commit {n} → {name}" if name else f"commit {n}", "erase": f"erase {n}",
                  "propagate": f"propagate seeds ({n})", "smooth": f"smooth ({n})", "fill": f"fill unlabelled ({n})",
                  "import_gt": f"import ground truth ({n})", "add_part": f"add part {self.info.get('name')!r}",
                  "rename_part": f"rename part → {self.info.get('name')!r}",
                  "remove_part": f"remove part {self.info.get('index')}", "fill_rest": f"label the rest ({n}) → {name}"}
        return titles.get(self.op, f"{self.op} ({n})")


class ReadOnlyError(ConfigError):
    """The session is read-only (reviewer mode or another editor holds the object)."""


class AnnotationSession:
    """Editing state of one object. See the module docstring for an example."""

    def __init__(self, root: str | Path, ws: Workspace, obj: P.ObjectParts, *, user: str | None = None,
                 read_only: bool = False, autosave: bool = True):
        self.root = Path(root)
        self.ws = ws
        self.obj = obj
        self.user = user
        self.read_only = read_only
        self.autosave = autosave
        n = obj.num_points
        self.selection = np.zeros(n, dtype=bool)
        self.active_part = 1
        self.visible_only = True
        self.lock_labelled = False
        self.hidden: set[int] = set()  # part indices (0 = unlabelled) not drawn and not selectable
        self.undo_stack: list[Edit] = []
        self.redo_stack: list[Edit] = []
        self.seeds: dict[int, int] = {}  # point index -> part for seed propagation
        self.segments: np.ndarray | None = None  # over-segmentation id per point
        self.segments_method: str | None = None  # "components", "supervoxels" or "proposals"
        self.segments_note: str | None = None  # why this over-segmentation (e.g. a one-piece mesh)
        self.point_size: float | None = None  # rendered size, metres (for the z-buffer)
        self.dirty = False
        self.before_save: Callable[[], None] | None = None  # the app checks its edit lock here
        self._mesh = None
        self._proxy: tuple[np.ndarray, np.ndarray] | None = None
        self._knn_normals: np.ndarray | None = None
        self._nbrs: np.ndarray | None = None
        self._columns: tuple[np.ndarray, np.ndarray, np.ndarray] | None = None
        self._lock = threading.RLock()
        self._opened = time.monotonic()

    # ---------------------------------------------------------------- opening and saving

    @classmethod
    def open(cls, root: str | Path, ws: Workspace, obj_id: int, *, user: str | None = None,
             read_only: bool = False, num_points: int = P.DEFAULT_NUM_POINTS, autosave: bool = True,
             ) -> AnnotationSession:
        """Load the stored annotation of ``obj_id`` or start a fresh one (sampling the model)."""
        obj_id = P.check_obj_id(obj_id)
        if not read_only:
            P.recover(ws, obj_id)  # finish a commit that was killed after its commit point
        obj = P.load_or_new(root, ws, obj_id, num_points=num_points, annotator=user)
        session = cls(root, ws, obj, user=user, read_only=read_only, autosave=autosave)
        if obj.is_mesh and obj.face_fill is None:
            mesh = session.mesh()
            if mesh is not None and len(mesh.faces) == len(obj.face_labels):
                obj.face_fill = P.face_fill_map(mesh, obj.point_faces)
        return session

    @property
    def num_points(self) -> int:
        return self.obj.num_points

    @property
    def labels(self) -> np.ndarray:
        """(N,) int16 current point labels (the live array; do not modify)."""
        return self.obj.point_labels

    def mesh(self):
        """The object's model mesh (loaded once) or None for point clouds."""
        if self._mesh is None and self.obj.is_mesh:
            self._mesh = P.read_model(self.root, self.obj.obj_id)
        return self._mesh

    def proxy_mesh(self, max_faces: int, faces: int) -> tuple[np.ndarray, np.ndarray]:
        """``(vertices float32, faces int32)`` of the mesh, or a vertex-clustered copy with at most ``faces``
        faces when it has more than ``max_faces`` (cached: the proxy is redrawn with the object)."""
        if self._proxy is None:
            mesh = self.mesh()
            v, f = np.asarray(mesh.vertices), np.asarray(mesh.faces)
            self._proxy = assists.cluster_vertices(v, f, faces) if len(f) > max_faces else (
                v.astype(np.float32), f.astype(np.int32))
        return self._proxy

    def normals(self) -> np.ndarray:
        """(N, 3) float32 normals: stored ones (mesh faces) or PCA estimates (point clouds)."""
        if self.obj.normals is not None:
            return self.obj.normals
        if self._knn_normals is None:
            self._knn_normals = assists.estimate_normals(self.obj.points)
        return self._knn_normals

    def neighbours(self, k: int = 8) -> np.ndarray:
        """(N, k) int64 nearest neighbours of every point (cached; selection outlines and region growing)."""
        if self._nbrs is None or self._nbrs.shape[1] < k:
            self._nbrs = assists.knn(self.obj.points, max(k, 10))[1]
        return self._nbrs[:, :k]

    def project(self, camera: sel.Camera) -> tuple[np.ndarray, np.ndarray]:
        """``(uv (N, 2), depth (N,))`` of the annotation points in ``camera`` (see :func:`selection.project`)."""
        if self._columns is None:  # contiguous x / y / z columns project about twice as fast
            self._columns = tuple(np.ascontiguousarray(self.obj.points[:, j], dtype=np.float32) for j in range(3))
        return sel.project_columns(self._columns, camera)

    def history(self) -> list[str]:
        """Names of the undoable edits, oldest first (the redo stack is not included)."""
        return [edit.label(self.obj.parts) for edit in self.undo_stack]

    def _check_writable(self) -> None:
        if self.read_only:
            raise ReadOnlyError(f"object {self.obj.obj_id} is open read-only")

    def save(self, op: str = "save", **info: Any) -> None:
        """Write labels and manifest atomically and log ``op`` (autosave calls this after every edit)."""
        with self._lock:
            self._check_writable()
            if self.before_save is not None:
                self.before_save()
            spent = time.monotonic() - self._opened
            self._opened = time.monotonic()
            self.obj.manifest["time_spent_s"] = round(float(self.obj.manifest.get("time_spent_s", 0.0)) + spent, 1)
            if self.user:
                self.obj.manifest["annotator"] = self.obj.manifest.get("annotator") or self.user
            P.save_object_parts(self.ws, self.obj, event={"op": op, "user": self.user, **info})
            self.dirty = False

    # ---------------------------------------------------------------- selection

    def selectable(self) -> np.ndarray:
        """(N,) bool: points drawn (their part is not hidden)."""
        if not self.hidden:
            return np.ones(self.num_points, dtype=bool)
        return ~np.isin(self.obj.point_labels, list(self.hidden))

    def _visible(self, camera: sel.Camera, uv: np.ndarray, depth: np.ndarray, candidates: np.ndarray) -> np.ndarray:
        drawn = self.selectable() if self.hidden else None
        cand = candidates if drawn is None else candidates & drawn
        if not self.visible_only:
            return cand
        vis = sel.visible_mask(uv, depth, camera, cand, occluders=drawn, point_size=self.point_size)
        if self.obj.normals is not None:  # mesh samples: drop back faces too
            idx = np.flatnonzero(vis)
            vis[idx] = sel.facing_mask(self.obj.points[idx], self.obj.normals[idx], camera)
        return vis

    def set_selection(self, mask: np.ndarray, mode: str = "add") -> int:
        """Combine ``mask`` (N,) bool with the selection; returns the number of selected points."""
        with self._lock:
            self.selection = sel.combine(self.selection, np.asarray(mask, dtype=bool), mode)
            return int(self.selection.sum())

    def clear_selection(self) -> None:
        with self._lock:
            self.selection[:] = False

    def rect_mask(self, camera: sel.Camera, screen_min, screen_max) -> np.ndarray:
        """(N,) bool the rectangle tool would select (visible-only and hidden parts applied)."""
        uv, depth = self.project(camera)
        return self._visible(camera, uv, depth, sel.rect_mask(uv, depth, screen_min, screen_max))

    def select_rect(self, camera: sel.Camera, screen_min, screen_max, mode: str = "add") -> int:
        return self.set_selection(self.rect_mask(camera, screen_min, screen_max), mode)

    def select_lasso(self, camera: sel.Camera, polygon, mode: str = "add") -> int:
        uv, depth = self.project(camera)
        mask = self._visible(camera, uv, depth, sel.lasso_mask(uv, depth, np.asarray(polygon), camera))
        return self.set_selection(mask, mode)

    def select_brush(self, camera: sel.Camera, stroke, radius_px: float, mode: str = "add") -> int:
        uv, depth = self.project(camera)
        mask = self._visible(camera, uv, depth, sel.brush_mask(uv, depth, np.asarray(stroke), radius_px, camera))
        return self.set_selection(mask, mode)

    def pick(self, camera: sel.Camera, screen_pos, radius_px: float = 8.0) -> int | None:
        """Index of the front-most drawn point under ``screen_pos``, or None."""
        uv, depth = self.project(camera)
        return sel.pick(uv, depth, screen_pos, camera, radius_px, eligible=self.selectable())

    def segment_mask(self, index: int) -> np.ndarray:
        """(N,) bool: the drawn points of the segment holding point ``index`` (computes segments if needed)."""
        segments = self.compute_segments() if self.segments is None else self.segments
        return (segments == segments[index]) & self.selectable()

    def select_segment(self, index: int, mode: str = "add") -> int:
        """Select the over-segmentation segment holding point ``index`` (computes segments if needed)."""
        return self.set_selection(self.segment_mask(index), mode)

    def click_mask(self, tool: str, index: int, camera: sel.Camera, screen_pos, *, angle_deg: float = 20.0,
                   radius_px: float = 20.0) -> np.ndarray:
        """(N,) bool: what a click of ``tool`` on point ``index`` at ``screen_pos`` takes (the hover preview)."""
        if tool == "segment":
            return self.segment_mask(index)
        if tool == "region":
            return self.region_mask(index, angle_deg)
        if tool == "seed":
            mask = np.zeros(self.num_points, dtype=bool)
            mask[index] = True
            return mask
        if tool == "point":
            uv, depth = self.project(camera)
            return self._visible(camera, uv, depth, sel.brush_mask(uv, depth, np.asarray([screen_pos]), radius_px, camera))
        raise ConfigError(f"click tool: expected segment, region, seed or point, found {tool!r}")

    # ---------------------------------------------------------------- edits

    def apply(self, indices: np.ndarray, new_labels: np.ndarray | int, op: str, *,
              respect_lock: bool = True, parts_after: list[str] | None = None, **info: Any) -> Edit | None:
        """The single write path: set ``labels[indices]`` and record the edit (None if nothing changed)."""
        with self._lock:
            self._check_writable()
            labels = self.obj.point_labels
            idx = np.asarray(indices, dtype=np.int64).ravel()
            new = np.broadcast_to(np.asarray(new_labels, dtype=np.int16), idx.shape).copy()
            if respect_lock and self.lock_labelled:
                free = labels[idx] == 0
                idx, new = idx[free], new[free]
            changed = labels[idx] != new
            idx, new = idx[changed], new[changed]
            parts_before = list(self.obj.parts) if parts_after is not None else None
            if idx.size == 0 and parts_after is None:
                return None
            if new.size and (new.min() < 0 or new.max() > len(parts_after or self.obj.parts)):
                raise ConfigError(f"part index: expected 0..{len(self.obj.parts)}, found {int(new.max())}")
            edit = Edit(op, idx, labels[idx].copy(), new, parts_before, parts_after, info)
            self._do(edit)
            self.undo_stack.append(edit)
            self.redo_stack.clear()
            self.obj.status = "in_progress"  # any edit reopens the object (see rgtools.parts.TRANSITIONS)
            self._after_edit(op, n_points=int(idx.size), **info)
            return edit

    def _do(self, edit: Edit, reverse: bool = False) -> None:
        labels = self.obj.point_labels
        labels[edit.indices] = edit.old if reverse else edit.new
        names = edit.parts_before if reverse else edit.parts_after
        if names is not None:
            self.obj.parts = list(names)

    def _after_edit(self, op: str, **info: Any) -> None:
        self.dirty = True
        if self.autosave:
            self.save(op, **info)

    def commit(self, part: int | None = None) -> int:
        """Label the selected points with ``part`` (default: the active part), clear the selection, autosave.

        Returns the number of points whose label changed.
        """
        part = self.active_part if part is None else int(part)
        if not 0 <= part <= len(self.obj.parts):
            raise ConfigError(f"part: expected 1..{len(self.obj.parts)}, found {part}")
        with self._lock:
            idx = np.flatnonzero(self.selection)
            edit = self.apply(idx, part, "commit", part=part)
            self.selection[:] = False
            return 0 if edit is None else int(edit.indices.size)

    def erase(self) -> int:
        """Unlabel the selected points (lock mode does not apply)."""
        with self._lock:
            edit = self.apply(np.flatnonzero(self.selection), 0, "erase", respect_lock=False)
            self.selection[:] = False
            return 0 if edit is None else int(edit.indices.size)

    def undo(self) -> Edit | None:
        return self._replay("undo", self.undo_stack, self.redo_stack, reverse=True)

    def redo(self) -> Edit | None:
        return self._replay("redo", self.redo_stack, self.undo_stack, reverse=False)

    def _replay(self, op: str, source: list[Edit], target: list[Edit], reverse: bool) -> Edit | None:
        """Move the last edit of ``source`` to ``target``, undoing (``reverse``) or redoing it."""
        with self._lock:
            self._check_writable()
            if not source:
                return None
            edit = source.pop()
            self._do(edit, reverse=reverse)
            target.append(edit)
            self._after_edit(op, of=edit.op, n_points=int(edit.indices.size))
            return edit

    # ---------------------------------------------------------------- parts

    def add_part(self, name: str) -> int:
        after = list(self.obj.parts)
        probe = P.ObjectParts(self.obj.obj_id, after, self.obj.points[:0], None, self.obj.point_labels[:0], None)
        index = P.add_part(probe, name)
        self.apply(np.zeros(0, dtype=np.int64), 0, "add_part", parts_after=after, name=name)
        return index

    def rename_part(self, index: int, name: str) -> None:
        after = list(self.obj.parts)
        probe = P.ObjectParts(self.obj.obj_id, after, self.obj.points[:0], None, self.obj.point_labels[:0], None)
        P.rename_part(probe, index, name)
        self.apply(np.zeros(0, dtype=np.int64), 0, "rename_part", parts_after=after, index=index, name=name)

    def remove_part(self, index: int) -> None:
        """Remove part ``index``: its points become unlabelled, later parts shift down (undoable)."""
        if not 1 <= index <= len(self.obj.parts):
            raise ConfigError(f"part index: expected 1..{len(self.obj.parts)}, found {index}")
        labels = self.obj.point_labels
        idx = np.flatnonzero(labels >= index)
        new = labels[idx].copy()
        new[new == index] = 0
        new[new > index] -= 1
        after = [p for k, p in enumerate(self.obj.parts, start=1) if k != index]
        self.apply(idx, new, "remove_part", respect_lock=False, parts_after=after, index=index)
        self.active_part = min(self.active_part, max(len(self.obj.parts), 1))
        self.hidden = {h for h in self.hidden if h != index}

    # ---------------------------------------------------------------- visibility

    def hide(self, part: int, hidden: bool = True) -> None:
        (self.hidden.add if hidden else self.hidden.discard)(int(part))

    def isolate(self, part: int | None) -> None:
        """Show only ``part`` (None shows everything)."""
        self.hidden = set() if part is None else {k for k in range(len(self.obj.parts) + 1) if k != part}

    # ---------------------------------------------------------------- assists

    def compute_segments(self, method: str = "auto", num_segments: int = 300) -> np.ndarray:
        """Over-segmentation for the click tool: ``components`` (mesh connected components), ``supervoxels``,
        ``proposals`` (:meth:`propose`) or ``auto`` (components when the mesh has more than one, else
        supervoxels). A one-piece mesh asked for components falls back to supervoxels and says so in
        :attr:`segments_note`."""
        seg = None
        note = None
        if method == "proposals":
            self.propose()
            return self.segments
        if method in ("auto", "components") and self.obj.is_mesh:
            seg = assists.mesh_components(self.mesh(), self.obj.point_faces)
            if len(np.unique(seg)) < 2:
                seg = None
                note = "the mesh is one connected piece, so components cannot split it: using supervoxels"
        elif method == "components":
            note = "a point cloud has no mesh components: using supervoxels"
        if seg is None:
            seg = assists.supervoxels(self.obj.points, self.normals(), num_segments=num_segments)
            method = "supervoxels"
        else:
            method = "components"
        self.segments, self.segments_method, self.segments_note = seg, method, note
        return seg

    def propose(self, num_parts: int | None = None) -> int:
        """Part proposals from geometry (:func:`rgtools.annotator.proposals.propose_parts`) as the segments:
        the click tool then takes one proposed region, to be named with a part key. Returns the region count."""
        from rgtools.annotator.proposals import propose_parts

        k = int(num_parts) if num_parts else max(len(self.obj.parts), 2)
        seg = propose_parts(self.obj.points, self.normals(), k, oriented=self.obj.normals is not None)
        self.segments, self.segments_method, self.segments_note = seg, "proposals", None
        return int(seg.max()) + 1

    def label_rest(self, part: int | None = None) -> int:
        """Label every unlabelled drawn point with ``part`` (default: the active part); returns the count."""
        part = self.active_part if part is None else int(part)
        if not 1 <= part <= len(self.obj.parts):
            raise ConfigError(f"part: expected 1..{len(self.obj.parts)}, found {part}")
        idx = np.flatnonzero((self.obj.point_labels == 0) & self.selectable())
        edit = self.apply(idx, part, "fill_rest", part=part)
        return 0 if edit is None else int(edit.indices.size)

    def _proposal(self, labels: np.ndarray, op: str, respect_lock: bool = True, **info: Any) -> int:
        changed = np.flatnonzero(labels != self.obj.point_labels)
        edit = self.apply(changed, labels[changed], op, respect_lock=respect_lock, **info)
        return 0 if edit is None else int(edit.indices.size)

    def region_mask(self, seed_index: int, max_angle_deg: float = 20.0) -> np.ndarray:
        """(N,) bool: the smooth region around ``seed_index`` (normal angle below ``max_angle_deg``)."""
        mask = assists.grow_region(self.obj.points, self.normals(), int(seed_index), max_angle_deg,
                                   eligible=self.selectable(), oriented=self.obj.normals is not None,
                                   knn_idx=self.neighbours(10))
        return mask & self.selectable()

    def grow_region(self, seed_index: int, max_angle_deg: float = 20.0, mode: str = "add") -> int:
        """Select the smooth region around ``seed_index`` (normal angle below ``max_angle_deg``)."""
        return self.set_selection(self.region_mask(seed_index, max_angle_deg), mode)

    def plane_select(self, origin, normal, scope: np.ndarray | None = None, mode: str = "replace") -> int:
        """Select the drawn points on the normal's side of a plane, limited to ``scope`` (N,) bool if given
        (the app passes the selection from when the plane was placed)."""
        side = assists.plane_side(self.obj.points, origin, normal) & self.selectable()
        if scope is not None:
            side &= scope
        return self.set_selection(side, mode)

    def cut_preview(self, origin, normal):
        """``(vertices, faces)`` of the mesh piece on the normal's side (manifold3d) or None."""
        mesh = self.mesh()
        if mesh is None:
            return None
        v, f = assists.merge_close_vertices(mesh.vertices, mesh.faces)
        return assists.cut_mesh(v, f, origin, normal)

    def add_seed(self, index: int, part: int | None = None) -> None:
        self.seeds[int(index)] = self.active_part if part is None else int(part)

    def propagate(self, overwrite: bool = False) -> int:
        """Label points from the seeds (and already-labelled points act as seeds too).

        Only unlabelled points change unless ``overwrite``. Returns the number of points changed.
        """
        labels = self.obj.point_labels
        seeds = dict(self.seeds)
        if not seeds and not labels.any():
            raise ConfigError("propagate: add seed clicks (or label some points) first")
        labelled = np.flatnonzero(labels)
        seed_idx = np.concatenate([labelled, np.fromiter(seeds.keys(), dtype=np.int64, count=len(seeds))])
        seed_lab = np.concatenate([labels[labelled], np.fromiter(seeds.values(), dtype=np.int16, count=len(seeds))])
        prop = assists.propagate_seeds(self.obj.points, self.normals(), seed_idx, seed_lab,
                                       oriented=self.obj.normals is not None)
        out = prop if overwrite else np.where(labels > 0, labels, prop)
        for i, k in seeds.items():
            out[i] = k
        n = self._proposal(out.astype(np.int16), "propagate", n_seeds=len(seeds))
        self.seeds.clear()
        return n

    def smooth(self, k: int = 8) -> int:
        return self._proposal(assists.smooth_labels(self.obj.points, self.obj.point_labels, k), "smooth",
                              respect_lock=False, k=k)

    def fill_unlabelled(self) -> int:
        return self._proposal(assists.fill_from_nearest(self.obj.points, self.obj.point_labels), "fill")

    def import_ground_truth(self) -> int:
        """Label every point from ``<root>/parts_gt`` (undoable); part names are matched by name."""
        gt = P.read_part_ground_truth(self.root, self.obj.obj_id)
        if gt is None:
            raise ConfigError(f"object {self.obj.obj_id}: no part ground truth under {self.root / 'parts_gt'}")
        if not self.obj.is_mesh:
            raise ConfigError(f"object {self.obj.obj_id}: ground truth needs a mesh (this is a point cloud)")
        face_labels, names = gt
        after = list(self.obj.parts)
        remap = np.zeros(len(names) + 1, dtype=np.int16)
        for k, name in enumerate(names, start=1):
            if name not in after:
                after.append(P.check_part_name(name))
            remap[k] = after.index(name) + 1
        new = remap[face_labels.astype(np.int64)][self.obj.point_faces]
        changed = np.flatnonzero(new != self.obj.point_labels)
        edit = self.apply(changed, new[changed], "import_gt", respect_lock=False,
                          parts_after=after if after != self.obj.parts else None)
        return 0 if edit is None else int(edit.indices.size)

    # ---------------------------------------------------------------- review

    def submit(self, force: bool = False) -> int:
        """Submit for review. Returns the number of unlabelled points; with some and not ``force``, the
        status is unchanged (the caller warns and asks)."""
        with self._lock:
            self._check_writable()
            unlabelled = int(np.count_nonzero(self.obj.point_labels == 0))
            if unlabelled and not force:
                return unlabelled
            P.set_status(self.obj, "submitted", user=self.user)
            self.save("submit", unlabelled=unlabelled)
            return unlabelled

    def review(self, decision: str, comment: str | None = None, reviewer: str | None = None) -> None:
        """Approve or reject (rejecting needs a comment). Allowed in reviewer (read-only) mode."""
        if decision not in ("approved", "rejected"):
            raise ConfigError(f"review decision: expected approved or rejected, found {decision!r}")
        with self._lock:
            # the annotator may have edited since this (read-only) view was opened: never approve labels the
            # reviewer did not see, and never write the old labels back over newer ones
            fresh = P.load_object_parts(self.ws, self.obj.obj_id)
            if fresh is None or fresh.manifest.get("labels_sha256") != self.obj.manifest.get("labels_sha256") \
                    or fresh.status != self.obj.status or fresh.parts != self.obj.parts:
                raise ConfigError(f"object {self.obj.obj_id:03d} changed since it was opened for review; "
                                  "reopen it (N or the object list) and review again")
            fresh.face_fill = self.obj.face_fill
            P.set_status(fresh, decision, user=reviewer or self.user, comment=comment)
            P.save_object_parts(self.ws, fresh, event={"op": "review", "user": reviewer or self.user,
                                                       "decision": decision, "comment": comment})
            self.obj.status, self.obj.manifest = fresh.status, fresh.manifest

    def summary(self) -> dict[str, Any]:
        counts = self.obj.counts()
        return {"obj_id": self.obj.obj_id, "status": self.obj.status, "selected": int(self.selection.sum()),
                "labelled": self.obj.labelled_fraction(), **counts,
                "undo": len(self.undo_stack), "redo": len(self.redo_stack)}
