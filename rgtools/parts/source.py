"""Reading the dataset root for part annotation: model meshes, catalog part names, part ground truth,
and sampling a fresh (unlabelled) annotation of an object."""

import logging
import os
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from rgtools import graspnet
from rgtools.errors import ConfigError, DataError
from rgtools.parts.schema import (
    DEFAULT_NUM_POINTS,
    SCHEMA_VERSION,
    ObjectParts,
    check_obj_id,
    check_part_name,
    now_iso,
    sha256_file,
)

log = logging.getLogger(__name__)


def model_path(root: str | Path, obj_id: int) -> Path:
    """``<root>/models/%03d/nontextured.ply``."""
    return graspnet.model_mesh_path(root, obj_id)


def list_models(root: str | Path) -> list[int]:
    """Object ids that have a model folder under the root."""
    return sorted(int(i) for i in graspnet.list_models(root))


def read_model(root: str | Path, obj_id: int):
    """The object's ``nontextured.ply``: a ``trimesh.Trimesh`` (faces in file order) or, for a PLY without
    faces, a ``trimesh.PointCloud``."""
    import trimesh

    try:
        return graspnet.read_model_mesh(root, obj_id)
    except DataError:
        path = model_path(root, obj_id)
        if not path.is_file():
            raise
        try:
            cloud = trimesh.load(path, file_type="ply", process=False)
        except Exception:  # trimesh raises many types; the mesh reader's error says it better
            cloud = None
        if isinstance(cloud, trimesh.PointCloud) and len(cloud.vertices) > 0:
            return cloud
        raise


def read_part_ground_truth(root: str | Path, obj_id: int) -> tuple[np.ndarray, list[str]] | None:
    """``(face_labels (F,) int16, part names)`` from ``<root>/parts_gt/%03d.npz``, or None when absent."""
    return graspnet.read_part_ground_truth(root, obj_id)


def catalog_parts(root: str | Path, obj_id: int) -> tuple[str | None, list[str]]:
    """``(object name, part names)`` from the root's catalog; ``(None, [])`` if the object is not listed."""
    from rgtools.catalog import catalog_for_root

    try:
        cat = catalog_for_root(root)
    except DataError as exc:
        log.warning("no catalog for %s (%s); parts start empty", root, exc)
        return None, []
    if obj_id not in cat:
        return None, []
    entry = cat[obj_id]
    return entry.name, list(entry.parts)




def sample_mesh_points(mesh, num_points: int, seed: int = 0) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Area-uniform surface samples of a mesh.

    Returns
    -------
    points : (N, 3) float32
    point_faces : (N,) int32
        Index of the face each point lies on.
    normals : (N, 3) float32
        The face normals of those faces.
    """
    import trimesh

    if len(mesh.faces) == 0:
        raise ConfigError("cannot sample points from a mesh without faces")
    points, faces = trimesh.sample.sample_surface(mesh, int(num_points), seed=int(seed))
    normals = np.array(mesh.face_normals, dtype=np.float32)[faces]
    # plain ndarrays (trimesh returns TrackedArray, which hashes itself on every change)
    return np.array(points, dtype=np.float32), np.array(faces, dtype=np.int32), normals


def new_object_parts(
    root: str | Path,
    obj_id: int,
    *,
    num_points: int = DEFAULT_NUM_POINTS,
    seed: int = 0,
    parts: Sequence[str] | None = None,
    annotator: str | None = None,
) -> ObjectParts:
    """A fresh, unlabelled annotation of one object (not yet saved).

    Meshes get ``num_points`` area-uniform samples that keep their face index; a point-cloud PLY keeps its
    own points. Part names come from the catalog unless ``parts`` is given.
    """
    import trimesh

    obj_id = check_obj_id(obj_id)
    model = read_model(root, obj_id)
    path = model_path(root, obj_id)
    name, cat_parts = catalog_parts(root, obj_id)
    names = [check_part_name(p) for p in (parts if parts is not None else cat_parts)]
    face_labels = point_faces = normals = face_fill = None
    if isinstance(model, trimesh.Trimesh) and len(model.faces) > 0:
        points, point_faces, normals = sample_mesh_points(model, num_points, seed)
        face_labels = np.zeros(len(model.faces), dtype=np.int16)
        face_fill = face_fill_map(model, point_faces)
        source = {"kind": "mesh", "num_faces": int(len(model.faces)), "num_vertices": int(len(model.vertices))}
        sampling = {"method": "trimesh.sample.sample_surface", "num_points": int(num_points), "seed": int(seed)}
    else:
        vertices = np.asarray(getattr(model, "vertices", np.zeros((0, 3))), dtype=np.float32)
        if len(vertices) == 0:
            raise DataError(path, "the model has no points")
        points = vertices
        vn = getattr(model, "vertex_normals", None) if isinstance(model, trimesh.Trimesh) else None
        normals = None if vn is None or len(vn) != len(points) else np.asarray(vn, dtype=np.float32)
        source = {"kind": "points", "num_vertices": int(len(points))}
        sampling = {"method": "file points", "num_points": int(len(points))}
    rel = os.path.relpath(path, root) if path.is_file() else str(path)
    source.update(path=rel, sha256=sha256_file(path) if path.is_file() else None)
    obj = ObjectParts(
        obj_id=obj_id,
        parts=names,
        points=np.ascontiguousarray(points, dtype=np.float32),
        point_faces=point_faces,
        point_labels=np.zeros(len(points), dtype=np.int16),
        face_labels=face_labels,
        status="todo",
        normals=normals,
        face_fill=face_fill,
    )
    t = now_iso()
    obj.manifest = {
        "schema_version": SCHEMA_VERSION,
        "obj_id": obj_id,
        "name": name,
        "annotator": annotator,
        "created": t,
        "updated": t,
        "review": None,
        "source": source,
        "sampling": sampling,
        "time_spent_s": 0.0,
    }
    return obj




def face_fill_map(mesh, point_faces: np.ndarray) -> np.ndarray:
    """(F,) int64: for each face of ``mesh``, the sampled face (one holding an annotation point) nearest to it
    by centroid, itself when it holds points. Faces without samples take that face's label."""
    from scipy.spatial import cKDTree

    centres = np.asarray(mesh.triangles_center, dtype=np.float64)
    sampled = np.unique(np.asarray(point_faces, dtype=np.int64))
    if sampled.size == 0:
        return np.arange(len(centres), dtype=np.int64)
    _, nearest = cKDTree(centres[sampled]).query(centres, workers=-1)
    fill = sampled[nearest].astype(np.int64)
    fill[sampled] = sampled
    return fill
