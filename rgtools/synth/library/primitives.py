"""Solid primitives of the procedural library (manifold3d, metres) and the part tagger.

Every builder makes its object from these watertight solids; :class:`Parts` tags each solid with a part so
that the boolean result keeps the part of every face (manifold3d's per-triangle origin ids).
"""

from __future__ import annotations

import numpy as np
from manifold3d import CrossSection, Manifold

#: Segments of a full circle for cylinders, cones and revolved profiles.
SEGMENTS = 40
#: Segments of a sphere's great circle.
SPHERE_SEGMENTS = 24


def cyl(height: float, radius: float, radius_top: float | None = None) -> Manifold:
    """Cylinder or cone along +z from z = 0."""
    return Manifold.cylinder(height, radius, radius if radius_top is None else radius_top, SEGMENTS)


def ellipsoid(a: float, b: float, c: float) -> Manifold:
    """Ellipsoid with semi-axes a, b, c centred at the origin."""
    return Manifold.sphere(1.0, SPHERE_SEGMENTS).scale((a, b, c))


def sphere(radius: float, center=(0.0, 0.0, 0.0)) -> Manifold:
    return Manifold.sphere(radius, SPHERE_SEGMENTS).translate(center)


def box(sx: float, sy: float, sz: float, center=(0.0, 0.0, 0.0)) -> Manifold:
    """Axis-aligned box of size (sx, sy, sz) centred at ``center``."""
    return Manifold.cube((sx, sy, sz), True).translate(center)


def rounded_box(sx: float, sy: float, sz: float, radius: float, center=(0.0, 0.0, 0.0)) -> Manifold:
    """Box with rounded edges: the hull of eight corner spheres."""
    hx, hy, hz = sx / 2 - radius, sy / 2 - radius, sz / 2 - radius
    corners = [Manifold.sphere(radius, 12).translate((x, y, z))
               for x in (-hx, hx) for y in (-hy, hy) for z in (-hz, hz)]
    return Manifold.batch_hull(corners).translate(center)


def polygon(points: list[tuple[float, float]]) -> CrossSection:
    """A simple polygon in either winding order (manifold3d fills counter-clockwise contours)."""
    pts = np.asarray(points, dtype=float)
    x, y = pts[:, 0], pts[:, 1]
    signed_area = 0.5 * float(np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y))
    return CrossSection([pts if signed_area > 0 else pts[::-1]])


def revolve(profile: list[tuple[float, float]]) -> Manifold:
    """Solid of revolution about z of a polygon given as (radius, height) points."""
    return polygon(profile).revolve(SEGMENTS)


def extrude(points: list[tuple[float, float]], thickness: float, z0: float = 0.0) -> Manifold:
    """Prism of a polygon in the xy plane, from z0 to z0 + thickness."""
    return Manifold.extrude(polygon(points), thickness).translate((0, 0, z0))


def along_x(m: Manifold) -> Manifold:
    """Turn a solid built along +z so that it lies along +x."""
    return m.rotate((0.0, 90.0, 0.0))


def torus(major: float, minor: float) -> Manifold:
    """Torus around the z axis."""
    return CrossSection.circle(minor, 16).translate((major, 0.0)).revolve(SEGMENTS)


class Parts:
    """Tags solids with part names; manifold3d keeps the tag (origin id) on every resulting face."""

    def __init__(self, parts: tuple[str, ...]):
        self.parts = parts
        self.index_of: dict[int, int] = {}

    def __call__(self, solid: Manifold, part: str | None) -> Manifold:
        solid = solid.as_original()
        self.index_of[solid.original_id()] = self.parts.index(part) + 1 if part else 0
        return solid




def capsule(p0, p1, radius: float, segments: int = 16) -> Manifold:
    """Hull of two spheres: a rod with round ends from ``p0`` to ``p1`` (3-vectors, metres)."""
    return Manifold.batch_hull([Manifold.sphere(radius, segments).translate(tuple(p0)),
                                Manifold.sphere(radius, segments).translate(tuple(p1))])


def rod_x(length: float, radius: float, radius_end: float | None = None, x0: float = 0.0, y: float = 0.0,
          z: float | None = None, segments: int = SEGMENTS) -> Manifold:
    """Cylinder (or cone) along +x from ``x0``, its axis at height ``z`` (default: resting on z = 0)."""
    r1 = radius if radius_end is None else radius_end
    solid = along_x(Manifold.cylinder(length, radius, r1, segments))
    return solid.translate((x0, y, max(radius, r1) if z is None else z))


def shell(solid: Manifold, inner: Manifold) -> Manifold:
    """``solid`` minus ``inner``: a hollow vessel."""
    return solid - inner
