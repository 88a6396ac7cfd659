"""The per-object grasp candidates of ``rgtools project``: ``<ws>/candidates/%03d.npz``.

An object's candidates are the entries of its grasp label that pass ``--fric-thresh`` (``0 < μ ≤ t``), with
their μ and offsets (:class:`rgtools.formats.GraspCandidates`). Every frame of every scene needs exactly
these entries minus the ones that collide in its scene, so they are gathered once per object instead of
once per frame: a frame then reads the scene's collision flags only at the candidates' flat indices
(``rgtools.grasps.candidate_grasps``), and never touches the (Np, V, A, D) label grid (at GraspNet's
density 50M entries, 800 MB of μ and offsets per object).

A candidates file is keyed by its ``source_hash``: the label file's stamp (name, size, modification time,
as ``rgtools assign`` keys its assignments) and the friction threshold. ``rgtools project`` rebuilds a file
whose hash differs (the label was replaced, another ``--fric-thresh``) or that is missing, before any frame
runs, and puts every object's hash into the frames' settings hash, so those frames are re-projected too.
"""

from __future__ import annotations

import hashlib
import logging
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from rgtools import fileio, graspnet
from rgtools.formats import (
    CANDIDATES_FORMAT_VERSION,
    GraspCandidates,
    candidates_source_hash,
    save_candidates,
)
from rgtools.grasps import label_candidates
from rgtools.jobs import run_jobs
from rgtools.progress import bar
from rgtools.workspace import Workspace

log = logging.getLogger(__name__)


def candidates_hash(label_path: str | Path, fric_thresh: float) -> str:
    """The ``source_hash`` a candidates file of this label and threshold must carry (stat only, no read)."""
    h = hashlib.sha256(fileio.canonical_json({"format_version": CANDIDATES_FORMAT_VERSION,
                                              "fric_thresh": float(fric_thresh)}).encode())
    h.update(fileio.file_stamp(label_path).encode())
    return h.hexdigest()


def build_candidates(root: str | Path, obj_id: int, fric_thresh: float, source_hash: str = "") -> GraspCandidates:
    """An object's candidates from its grasp label (one pass over the label's μ, then a sorted gather)."""
    label = graspnet.read_grasp_label(root, obj_id, collision=False)
    flat, mu, offsets = label_candidates(label, fric_thresh)
    return GraspCandidates(obj_id=int(obj_id), label_shape=label.grid_shape, fric_thresh=float(fric_thresh),
                           points=np.array(label.points, np.float32), flat=flat, mu=mu, offsets=offsets,
                           source_hash=source_hash)


def _build_job(task: tuple[str, int, float, str, str]) -> int:
    """Build and write one object's candidates (a worker job); returns their number."""
    root, obj_id, fric_thresh, out, source_hash = task
    candidates = build_candidates(root, obj_id, fric_thresh, source_hash)
    save_candidates(out, candidates)
    return len(candidates.flat)


def candidate_files(root: str | Path, ws: Workspace, obj_ids: Sequence[int],
                    fric_thresh: float) -> dict[int, tuple[Path, str]]:
    """obj_id → (``<ws>/candidates/%03d.npz``, the source hash it must carry); only stats the labels."""
    return {int(o): (ws.candidates(o), candidates_hash(graspnet.grasp_label_path(root, o), fric_thresh))
            for o in obj_ids}


def build_stale_candidates(root: str | Path, files: dict[int, tuple[Path, str]], fric_thresh: float,
                           workers: int = 1) -> list[int]:
    """Build every candidates file of ``files`` that is missing or carries another hash; returns their ids.

    A current file is kept after reading only its hash. The stale ones are built in a process pool of
    ``workers`` on this machine (one object's label at a time per worker). The caller holds the ``project``
    lock of the workspace.
    """
    stale = [(str(root), obj_id, float(fric_thresh), str(path), source_hash)
             for obj_id, (path, source_hash) in sorted(files.items())
             if candidates_source_hash(path) != source_hash]
    if not stale:
        return []
    for folder in {Path(task[3]).parent for task in stale}:
        fileio.clean_orphan_temps(folder, recursive=False)  # a killed run's half-written candidates
    log.info("project: building the grasp candidates of %d object(s)", len(stale))
    executor = "serial" if workers <= 1 or len(stale) <= 1 else "process"
    with bar(len(stale), "candidates", unit="obj") as progress:
        for _ in run_jobs(_build_job, stale, executor, workers):
            progress.update()
    return [task[1] for task in stale]
