"""Procedural, part-aware object library of ``rgtools synth``, and loading of users' own meshes.

Every category of ``manifests/synthetic/catalog.json`` has a builder that makes one seeded instance from
manifold3d solids (so the result is watertight by construction). Each solid is tagged with a part; the
union keeps manifold3d's per-triangle origin ids, which give the ground-truth part label of every face.

Model frame: metres, z up, the object rests on the plane z = 0 in a stable pose, its bounding box is
centred on the z axis (x = y = 0).
"""

from __future__ import annotations

import logging
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from manifold3d import Manifold

from rgtools.catalog import Catalog, CatalogObject
from rgtools.errors import DataError
from rgtools.synth.library import SHAPES
from rgtools.synth.library.primitives import Parts

log = logging.getLogger(__name__)

@dataclass(frozen=True)
class SynthObject:
    """One object of a synthetic dataset.

    Attributes
    ----------
    obj_id : int
        0-based object id (``models/%03d``).
    name, category : str
        As in the catalog.
    parts : tuple of str
        Part names; part index k (1-based) in ``face_labels`` is ``parts[k - 1]``.
    vertices : (V, 3) float32
        Metres, model frame (z up, resting on z = 0).
    faces : (F, 3) int32
        Triangles, counter-clockwise seen from outside (outward normals).
    face_labels : (F,) uint8
        Ground-truth part index per face, 0 = unlabelled (all 0 for part-less objects).
    face_colors : (F, 3) uint8
        Base colour per face (RGB, one per part; parts may share one), as written in the model files. The
        rendered appearance is procedural: :func:`surface_of`.
    """

    obj_id: int
    name: str
    category: str
    parts: tuple[str, ...]
    vertices: np.ndarray
    faces: np.ndarray
    face_labels: np.ndarray
    face_colors: np.ndarray

    def catalog_entry(self) -> CatalogObject:
        return CatalogObject(self.obj_id, self.name, self.category, list(self.parts))

    def to_trimesh(self):
        """The mesh as a ``trimesh.Trimesh`` (no processing: face order equals ``faces``)."""
        import trimesh

        return trimesh.Trimesh(self.vertices, self.faces, face_colors=self.face_colors, process=False)


#: Categories that also rest lying on their side in scenes (turned 90° about the model x axis).
LYING_CATEGORIES = frozenset({"cup", "shampoo_bottle", "soap_bottle", "cleanser_bottle", "pump_bottle",
                              "power_drill", "cracker_box", "soup_can", "travel_mug", "spray_bottle",
                              "water_bottle", "beer_bottle", "conditioner_bottle", "cream_tube",
                              "mouthwash_bottle", "mustard_bottle", "chips_can", "salt_shaker"})

#: The demo's default subset of the library (``rgtools demo``): 24 of the 64 objects, 49 parts, chosen to
#: keep the demo's synth and export time where it was with the first 24-object library while including
#: look-alike instances (two mugs, two knives, two drills, shampoo vs conditioner). ``rgtools synth`` makes
#: the whole library unless told otherwise.
DEMO_OBJECT_IDS: tuple[int, ...] = (0, 1, 2, 3, 4, 5, 7, 10, 11, 12, 13, 14, 15, 16, 17, 19, 24, 26, 30, 38, 39,
                                    46, 52, 59)

#: Builder of every shape (catalog ``shape``, default the category); see :mod:`rgtools.synth.library`.
BUILDERS: dict[str, Callable] = SHAPES


def shape_of(entry: CatalogObject) -> str:
    """The builder name of a catalog entry: its ``shape``, else its category."""
    return getattr(entry, "shape", "") or entry.category


# --------------------------------------------------------------------------------------------------
# colours


def _part_colors(rng: np.random.Generator, num_parts: int) -> np.ndarray:
    """One saturated colour per part (index 0 = the part-less/unlabelled colour), (num_parts + 1, 3) uint8."""
    hues = (rng.uniform() + np.arange(num_parts + 1) * 0.61803398875) % 1.0
    sat = rng.uniform(0.45, 0.85, size=num_parts + 1)
    val = rng.uniform(0.55, 0.95, size=num_parts + 1)
    return _hsv_to_rgb(hues, sat, val)


def _hsv_to_rgb(h: np.ndarray, s: np.ndarray, v: np.ndarray) -> np.ndarray:
    """(N,) HSV in [0, 1] → (N, 3) uint8 RGB."""
    i = np.floor(h * 6.0).astype(int) % 6
    f = h * 6.0 - np.floor(h * 6.0)
    p, q, t = v * (1 - s), v * (1 - f * s), v * (1 - (1 - f) * s)
    table = np.stack([np.stack(c, -1) for c in ((v, t, p), (q, v, p), (p, v, t), (p, q, v), (t, p, v), (v, p, q))])
    rgb = table[i, np.arange(len(h))]
    return np.round(rgb * 255).astype(np.uint8)


# --------------------------------------------------------------------------------------------------
# assembling objects


def _finish(solid: Manifold, tag: Parts) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Rest ``solid`` on z = 0, centre it in xy; return vertices (V,3) f32, faces (F,3) i32, labels (F,) u8."""
    xmin, ymin, zmin, xmax, ymax, zmax = solid.bounding_box()
    solid = solid.translate((-(xmin + xmax) / 2, -(ymin + ymax) / 2, -zmin))
    mesh = solid.to_mesh()
    vertices = np.asarray(mesh.vert_properties, dtype=np.float32)[:, :3]
    faces = np.asarray(mesh.tri_verts, dtype=np.int32)
    run_index = np.asarray(mesh.run_index, dtype=np.int64) // 3
    run_ids = np.asarray(mesh.run_original_id, dtype=np.int64)
    labels = np.zeros(len(faces), dtype=np.uint8)
    for k, oid in enumerate(run_ids):
        labels[run_index[k]:run_index[k + 1]] = tag.index_of.get(int(oid), 0)
    return vertices, faces, labels


def build_object(entry: CatalogObject, seed: int) -> SynthObject:
    """Build the seeded instance of catalog object ``entry`` (its shape, else its category, picks the builder).

    The instance depends only on ``(seed, entry.id)``.
    """
    builder = BUILDERS.get(shape_of(entry))
    if builder is None:
        raise DataError("catalog.json", f"object {entry.id}: no builder for shape {shape_of(entry)!r}, "
                        f"expected one of {sorted(BUILDERS)}")
    rng = np.random.default_rng([seed, 1, entry.id])
    tag = Parts(tuple(entry.parts))
    vertices, faces, labels = _finish(builder(rng, tag), tag)
    obj = SynthObject(entry.id, entry.name, entry.category, tuple(entry.parts), vertices, faces, labels,
                      np.zeros((len(faces), 3), np.uint8))
    _, base = _appearance(obj, seed)
    return SynthObject(obj.obj_id, obj.name, obj.category, obj.parts, vertices, faces, labels, base)


#: Seed stream of object appearance: ``default_rng([seed, APPEARANCE_STREAM, obj_id])``.
APPEARANCE_STREAM = 8


def _appearance(obj: SynthObject, seed: int):
    from rgtools.synth.appearance import object_surface

    return object_surface(obj.vertices, obj.faces, obj.face_labels, obj.parts, obj.category,
                          np.random.default_rng([seed, APPEARANCE_STREAM, obj.obj_id]))


def surface_of(obj: SynthObject, seed: int):
    """The procedural appearance (:class:`rgtools.synth.appearance.Surface`) of an object instance: its
    seeded colour scheme and per-part patterns, the same in every scene."""
    return _appearance(obj, seed)[0]


def build_library(catalog: Catalog, seed: int) -> list[SynthObject]:
    """All objects of ``catalog`` (normally ``bundled_catalog("synthetic")``), in id order."""
    return [build_object(entry, seed) for entry in catalog]


def load_user_object(path: str | Path, obj_id: int, seed: int) -> SynthObject:
    """Load a user's mesh (metres) as a part-less object resting in its most stable pose on z = 0.

    Raises
    ------
    DataError
        One line naming ``path`` when the mesh cannot be read, is not watertight, is degenerate (no
        volume, fewer than 4 faces) or has an implausible size for metres.
    """
    import trimesh

    path = Path(path)
    try:
        mesh = trimesh.load(path, force="mesh", process=True)
    except Exception as exc:  # trimesh raises many types for unreadable files
        raise DataError(path, f"cannot read the mesh ({exc})") from exc
    if not isinstance(mesh, trimesh.Trimesh) or len(mesh.faces) < 4:
        raise DataError(path, "degenerate mesh: expected a triangle mesh with at least 4 faces")
    mesh.update_faces(mesh.nondegenerate_faces())
    mesh.remove_unreferenced_vertices()
    if not mesh.is_watertight:
        raise DataError(path, "mesh is not watertight (every edge must be shared by exactly two faces); "
                        "repair it, e.g. with trimesh.repair.fill_holes or manifold3d")
    with np.errstate(invalid="ignore", divide="ignore"):  # trimesh divides by a zero volume
        volume = float(mesh.volume)
    if not mesh.is_winding_consistent or not abs(volume) >= 1e-9:
        raise DataError(path, f"degenerate mesh: volume {volume:.3g} m^3 with "
                        f"{'consistent' if mesh.is_winding_consistent else 'inconsistent'} winding")
    if volume < 0:
        mesh.invert()
    extent = float(np.max(mesh.extents))
    if not 0.005 <= extent <= 0.5:
        raise DataError(path, f"largest extent is {extent:.4g}, expected 0.005-0.5 (metres; scale the mesh)")
    transforms, _ = trimesh.poses.compute_stable_poses(mesh, n_samples=1, threshold=0.0)
    mesh.apply_transform(transforms[0])
    lo, hi = mesh.bounds
    mesh.apply_translation([-(lo[0] + hi[0]) / 2, -(lo[1] + hi[1]) / 2, -lo[2]])
    faces = np.asarray(mesh.faces, dtype=np.int32)
    return SynthObject(obj_id, path.stem, path.stem, (), np.asarray(mesh.vertices, dtype=np.float32), faces,
                       np.zeros(len(faces), dtype=np.uint8), user_object_colors(seed, obj_id, len(faces)))


def user_object_colors(seed: int, obj_id: int, num_faces: int) -> np.ndarray:
    """The seeded single colour of a user's mesh, per face: (num_faces, 3) uint8."""
    color = _part_colors(np.random.default_rng([seed, 1, obj_id]), 0)[0]
    return np.tile(color, (num_faces, 1))
