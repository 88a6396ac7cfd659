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
from manifold3d import CrossSection, Manifold

from rgtools.catalog import Catalog, CatalogObject
from rgtools.errors import DataError

log = logging.getLogger(__name__)

#: Segments of a full circle for cylinders, cones and revolved profiles.
SEGMENTS = 40
#: Segments of a sphere's great circle.
SPHERE_SEGMENTS = 24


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
        Albedo per face (RGB), one colour per part.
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


# --------------------------------------------------------------------------------------------------
# primitives (all in metres)


def _cyl(height: float, radius: float, radius_top: float | None = None) -> Manifold:
    """Cylinder or cone along +z from z = 0."""
    return Manifold.cylinder(height, radius, radius if radius_top is None else radius_top, SEGMENTS)


def _ellipsoid(a: float, b: float, c: float) -> Manifold:
    """Ellipsoid with semi-axes a, b, c centred at the origin."""
    return Manifold.sphere(1.0, SPHERE_SEGMENTS).scale((a, b, c))


def _sphere(radius: float, center=(0.0, 0.0, 0.0)) -> Manifold:
    return Manifold.sphere(radius, SPHERE_SEGMENTS).translate(center)


def _box(sx: float, sy: float, sz: float, center=(0.0, 0.0, 0.0)) -> Manifold:
    """Axis-aligned box of size (sx, sy, sz) centred at ``center``."""
    return Manifold.cube((sx, sy, sz), True).translate(center)


def _rounded_box(sx: float, sy: float, sz: float, radius: float, center=(0.0, 0.0, 0.0)) -> Manifold:
    """Box with rounded edges: the hull of eight corner spheres."""
    hx, hy, hz = sx / 2 - radius, sy / 2 - radius, sz / 2 - radius
    corners = [Manifold.sphere(radius, 12).translate((x, y, z))
               for x in (-hx, hx) for y in (-hy, hy) for z in (-hz, hz)]
    return Manifold.batch_hull(corners).translate(center)


def _polygon(points: list[tuple[float, float]]) -> CrossSection:
    """A simple polygon in either winding order (manifold3d fills counter-clockwise contours)."""
    pts = np.asarray(points, dtype=float)
    x, y = pts[:, 0], pts[:, 1]
    signed_area = 0.5 * float(np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y))
    return CrossSection([pts if signed_area > 0 else pts[::-1]])


def _revolve(profile: list[tuple[float, float]]) -> Manifold:
    """Solid of revolution about z of a polygon given as (radius, height) points."""
    return _polygon(profile).revolve(SEGMENTS)


def _extrude(polygon: list[tuple[float, float]], thickness: float, z0: float = 0.0) -> Manifold:
    """Prism of a polygon in the xy plane, from z0 to z0 + thickness."""
    return Manifold.extrude(_polygon(polygon), thickness).translate((0, 0, z0))


def _along_x(m: Manifold) -> Manifold:
    """Turn a solid built along +z so that it lies along +x."""
    return m.rotate((0.0, 90.0, 0.0))


def _torus(major: float, minor: float) -> Manifold:
    """Torus around the z axis."""
    return CrossSection.circle(minor, 16).translate((major, 0.0)).revolve(SEGMENTS)


class _Parts:
    """Tags solids with part names; manifold3d keeps the tag (origin id) on every resulting face."""

    def __init__(self, parts: tuple[str, ...]):
        self.parts = parts
        self.index_of: dict[int, int] = {}

    def __call__(self, solid: Manifold, part: str | None) -> Manifold:
        solid = solid.as_original()
        self.index_of[solid.original_id()] = self.parts.index(part) + 1 if part else 0
        return solid


# --------------------------------------------------------------------------------------------------
# category builders: (rng, tag) -> Manifold


def _mug(rng, tag):
    r, h = rng.uniform(0.035, 0.045), rng.uniform(0.08, 0.105)
    wall, base, rim_h = 0.005, 0.007, 0.008
    body = tag(_cyl(h - rim_h, r), "body")
    rim = tag(_cyl(rim_h, r).translate((0, 0, h - rim_h)), "rim")
    major = min(rng.uniform(0.022, 0.03), h / 2 - 0.012)
    handle = tag(_torus(major, 0.006).rotate((90.0, 0.0, 0.0)).translate((r, 0, h / 2)), "handle")
    cut_body = tag(_cyl(h - rim_h - base, r - wall).translate((0, 0, base)), "body")
    cut_rim = tag(_cyl(rim_h + 0.01, r - wall).translate((0, 0, h - rim_h)), "rim")
    return (body + rim + handle) - (cut_body + cut_rim)


def _cup(rng, tag):
    r0, h = rng.uniform(0.027, 0.034), rng.uniform(0.08, 0.11)
    r1 = r0 + rng.uniform(0.01, 0.017)
    wall, base, rim_h = 0.004, 0.006, 0.008

    def radius(z):
        return r0 + (r1 - r0) * z / h

    zr = h - rim_h
    body = tag(_cyl(zr, r0, radius(zr)), "body")
    rim = tag(_cyl(rim_h, radius(zr), r1).translate((0, 0, zr)), "rim")
    cut_body = tag(_cyl(zr - base, radius(base) - wall, radius(zr) - wall).translate((0, 0, base)), "body")
    cut_rim = tag(_cyl(rim_h + 0.01, radius(zr) - wall, radius(h + 0.01) - wall).translate((0, 0, zr)), "rim")
    return (body + rim) - (cut_body + cut_rim)


def _knife(rng, tag):
    lh, lb, bw = rng.uniform(0.09, 0.11), rng.uniform(0.1, 0.13), rng.uniform(0.018, 0.026)
    handle = tag(_rounded_box(lh, 0.021, 0.016, 0.005, center=(-lh / 2, 0, 0.008)), "handle")
    blade_poly = [(-0.006, -bw / 2), (0.75 * lb, -bw / 2), (lb, bw / 2), (-0.006, bw / 2)]
    blade = tag(_extrude(blade_poly, 0.002, 0.007), "blade")
    return handle + blade


def _scissors(rng, tag):
    lb = rng.uniform(0.07, 0.1)
    ring = CrossSection.circle(0.016, SEGMENTS) - CrossSection.circle(0.0105, SEGMENTS)
    handle = Manifold()
    for side in (-1.0, 1.0):
        handle += Manifold.extrude(ring, 0.006).translate((-0.05, side * 0.018, 0))
        handle += _box(0.03, 0.007, 0.006, center=(-0.027, side * 0.009, 0.003))
    handle = tag(handle, "handle")
    blades = _extrude([(-0.02, -0.001), (lb, -0.002), (lb, 0.003), (-0.02, 0.013)], 0.003, 0.0015)
    blades += _extrude([(-0.02, 0.001), (lb, 0.002), (lb, -0.003), (-0.02, -0.013)], 0.003, 0.0015)
    return handle + tag(blades, "blade")


def _screwdriver(rng, tag):
    lh, ls, rh = rng.uniform(0.08, 0.1), rng.uniform(0.08, 0.12), rng.uniform(0.012, 0.016)
    handle = tag(_along_x(Manifold.cylinder(lh, rh, rh * 0.85, 10)).translate((-lh, 0, 0)), "handle")
    shaft = tag(_along_x(_cyl(ls + 0.005, 0.003)).translate((-0.005, 0, 0)), "shaft")
    return handle + shaft


def _marker(rng, tag):
    lb, r = rng.uniform(0.1, 0.12), rng.uniform(0.0075, 0.0095)
    body = tag(_along_x(_cyl(lb, r)), "body")
    cap = _along_x(_cyl(0.035, r + 0.001)).translate((lb - 0.005, 0, 0))
    cap += _box(0.025, 0.003, 0.004, center=(lb + 0.012, 0, r + 0.002))
    return body + tag(cap, "cap")


def _toothpaste(rng, tag):
    lb, r = rng.uniform(0.13, 0.17), rng.uniform(0.015, 0.019)
    disc = _along_x(_cyl(0.004, r))
    crimp = _box(0.008, 2.6 * r, 0.002, center=(lb, 0, 0))
    body = tag(Manifold.batch_hull([disc, crimp]), "body")
    cap = tag(_along_x(_cyl(0.018, 0.009)).translate((-0.017, 0, 0)), "cap")
    return (body + cap).scale((1.0, 1.0, 0.75))


def _shampoo_bottle(rng, tag):
    w, d, h = rng.uniform(0.06, 0.075), rng.uniform(0.035, 0.045), rng.uniform(0.15, 0.19)
    body = tag(_rounded_box(w, d, h, 0.012, center=(0, 0, h / 2)), "body")
    cap = _cyl(0.026, 0.014).translate((0, 0, h - 0.004))
    cap += _box(0.02, 0.012, 0.008, center=(0.006, 0, h + 0.024))
    return body + tag(cap, "cap")


def _soap_bottle(rng, tag):
    r, h = rng.uniform(0.028, 0.034), rng.uniform(0.1, 0.13)
    body = tag(_cyl(h, r).scale((1.0, rng.uniform(0.6, 0.75), 1.0)), "body")
    cap = _cyl(0.006, 0.015).translate((0, 0, h - 0.002)) + _cyl(0.02, 0.011).translate((0, 0, h + 0.003))
    return body + tag(cap, "cap")


def _cleanser_bottle(rng, tag):
    r, h = rng.uniform(0.03, 0.037), rng.uniform(0.16, 0.2)
    body = tag(_revolve([(0.0, 0.0), (r, 0.0), (r, 0.72 * h), (0.4 * r, h), (0.0, h)]), "body")
    cap = tag(_cyl(0.032, 0.4 * r + 0.002, 0.005).translate((0, 0, h - 0.004)), "cap")
    return body + cap


def _pump_bottle(rng, tag):
    r, h = rng.uniform(0.03, 0.038), rng.uniform(0.11, 0.14)
    body = tag(_revolve([(0.0, 0.0), (r, 0.0), (r, 0.85 * h), (0.45 * r, h), (0.0, h)]), "body")
    pump = _cyl(0.032, 0.008).translate((0, 0, h - 0.004))
    pump += _cyl(0.014, 0.013).translate((0, 0, h + 0.026))
    pump += _box(0.036, 0.008, 0.008, center=(0.02, 0, h + 0.034))
    return body + tag(pump, "pump")


def _banana(rng, tag):
    radius, arc, r_max = rng.uniform(0.1, 0.13), np.deg2rad(rng.uniform(60, 80)), rng.uniform(0.016, 0.02)
    n = 9
    angles = np.linspace(-arc / 2, arc / 2, n)
    centers = [(radius * np.cos(a), radius * np.sin(a), 0.0) for a in angles]
    radii = r_max * (0.35 + 0.65 * np.sin(np.linspace(0.0, np.pi, n)) ** 0.6)
    spheres = [_sphere(float(rk), c) for rk, c in zip(radii, centers, strict=True)]
    flesh = Manifold()
    for a, b in zip(spheres[:-1], spheres[1:], strict=True):
        flesh += Manifold.batch_hull([a, b])
    end = np.array(centers[-1])
    tangent = np.array([-np.sin(angles[-1]), np.cos(angles[-1]), 0.0])
    stem = Manifold.batch_hull([_sphere(0.004, tuple(end)), _sphere(0.0035, tuple(end + 0.022 * tangent))])
    return tag(flesh, "flesh") + tag(stem, "stem")


def _power_drill(rng, tag):
    lb, rb = rng.uniform(0.15, 0.18), rng.uniform(0.027, 0.033)
    battery = tag(_rounded_box(0.085, 0.07, 0.036, 0.006, center=(0, 0, 0.018)), "battery pack")
    zh = 0.034 + 0.11
    handle = tag(_rounded_box(0.036, 0.032, 0.12, 0.008).rotate((0, -12.0, 0)).translate((0.004, 0, 0.09)),
                 "handle")
    body = tag(_along_x(_cyl(lb, rb)).translate((-0.06, 0, zh + rb - 0.01)), "body")
    chuck = tag(_along_x(_cyl(0.045, 0.018, 0.011)).translate((lb - 0.062, 0, zh + rb - 0.01)), "chuck")
    return battery + handle + body + chuck


def _toy_dog(rng, tag):
    s = rng.uniform(0.85, 1.15)
    body = tag(_ellipsoid(0.06 * s, 0.03 * s, 0.03 * s).translate((0, 0, 0.06 * s)), "body")
    body += tag(_along_x(_cyl(0.035 * s, 0.005 * s)).rotate((0, -30.0, 0)).translate((-0.085 * s, 0, 0.065 * s)),
                "body")
    legs = Manifold()
    for x in (-0.035, 0.035):
        for y in (-0.017, 0.017):
            legs += _cyl(0.062 * s, 0.008 * s).translate((x * s, y * s, 0))
    head = _sphere(0.026 * s, (0.068 * s, 0, 0.092 * s)) + _ellipsoid(0.02 * s, 0.013 * s, 0.012 * s).translate(
        (0.09 * s, 0, 0.085 * s))
    return body + tag(legs, "legs") + tag(head, "head")


def _dish(rng, tag):
    rad, h = rng.uniform(0.085, 0.115), rng.uniform(0.02, 0.03)
    r_in = 0.6 * rad
    body = tag(_revolve([(0.0, 0.0), (r_in, 0.0), (r_in, 0.006), (0.0, 0.006)]), "body")
    rim = tag(_revolve([(r_in - 0.002, 0.0), (r_in + 0.004, 0.0), (rad, h - 0.004), (rad, h),
                        (rad - 0.004, h), (r_in - 0.002, 0.006)]), "rim")
    return body + rim


def _cracker_box(rng, tag):
    sx, sy, sz = rng.uniform(0.15, 0.17), rng.uniform(0.05, 0.065), rng.uniform(0.19, 0.22)
    return tag(_box(sx, sy, sz, center=(0, 0, sz / 2)), None)


def _soup_can(rng, tag):
    return tag(_cyl(rng.uniform(0.095, 0.105), rng.uniform(0.031, 0.035)), None)


def _ball(rng, tag):
    return tag(_sphere(rng.uniform(0.03, 0.045)), None)


def _peach(rng, tag):
    r = rng.uniform(0.028, 0.033)
    return tag(_ellipsoid(r, r * 0.97, r * 0.92), None)


def _pear(rng, tag):
    r = rng.uniform(0.03, 0.036)
    return tag(Manifold.batch_hull([_sphere(r), _sphere(0.6 * r, (0, 0, 1.45 * r))]), None)


def _orange(rng, tag):
    r = rng.uniform(0.034, 0.04)
    return tag(_ellipsoid(r, r, 0.93 * r), None)


def _strawberry(rng, tag):
    r = rng.uniform(0.015, 0.019)
    return tag(Manifold.batch_hull([_sphere(r), _sphere(0.35 * r, (1.7 * r, 0, 0))]), None)


def _tape(rng, tag):
    ro, h = rng.uniform(0.045, 0.055), rng.uniform(0.04, 0.05)
    ring = CrossSection.circle(ro, SEGMENTS) - CrossSection.circle(ro - rng.uniform(0.012, 0.016), SEGMENTS)
    return tag(Manifold.extrude(ring, h), None)


def _mouse(rng, tag):
    a, b, c = rng.uniform(0.055, 0.062), rng.uniform(0.029, 0.033), rng.uniform(0.033, 0.04)
    dome = _ellipsoid(a, b, c) ^ _box(0.2, 0.2, 0.1, center=(0, 0, 0.05))
    return tag(dome, None)


#: Categories that also rest lying on their side in scenes (turned 90° about the model x axis).
LYING_CATEGORIES = frozenset({"cup", "shampoo_bottle", "soap_bottle", "cleanser_bottle", "pump_bottle",
                              "power_drill", "cracker_box", "soup_can"})

BUILDERS: dict[str, Callable] = {
    "mug": _mug, "cup": _cup, "knife": _knife, "scissors": _scissors, "screwdriver": _screwdriver,
    "marker": _marker, "toothpaste": _toothpaste, "shampoo_bottle": _shampoo_bottle,
    "soap_bottle": _soap_bottle, "cleanser_bottle": _cleanser_bottle, "pump_bottle": _pump_bottle,
    "banana": _banana, "power_drill": _power_drill, "toy_dog": _toy_dog, "dish": _dish,
    "cracker_box": _cracker_box, "soup_can": _soup_can, "ball": _ball, "peach": _peach, "pear": _pear,
    "orange": _orange, "strawberry": _strawberry, "tape": _tape, "mouse": _mouse,
}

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


def _finish(solid: Manifold, tag: _Parts) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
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
    """Build the seeded instance of catalog object ``entry`` (its category picks the builder).

    The instance depends only on ``(seed, entry.id)``.
    """
    builder = BUILDERS.get(entry.category)
    if builder is None:
        raise DataError("catalog.json", f"object {entry.id}: no builder for category {entry.category!r}, "
                        f"expected one of {sorted(BUILDERS)}")
    rng = np.random.default_rng([seed, 1, entry.id])
    tag = _Parts(tuple(entry.parts))
    vertices, faces, labels = _finish(builder(rng, tag), tag)
    colors = _part_colors(rng, len(entry.parts))
    return SynthObject(entry.id, entry.name, entry.category, tuple(entry.parts), vertices, faces, labels,
                       colors[labels])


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
