"""Procedural appearance of synthetic scenes: object materials, table textures and lighting.

Flat colours would give the answer away (a part in its own colour is readable from RGB alone), so every
object instance gets a colour scheme and patterns evaluated per pixel at the surface point in the
object's model frame (they move with the object and look the same from every camera):

- **Colour scheme per instance** (seeded by ``(seed, object id)``): 1–3 base colours for the whole
  object; each part takes one of them, so parts often share a colour (a mug's body and handle alike) and
  part boundaries follow the geometry, not a colour change.
- **Pattern per part**: mottled noise, stripes, a printed label band (bottles, tubes, cans and boxes
  mostly get one), speckles or wood-like grain, each with a second colour, plus fine brightness noise.
- **Table** (per scene): wood planks, tiles or cloth-like noise in a random colour.
- **Lighting** (per scene): key light direction and strength, ambient and headlight levels and a
  slight colour tint.

Materials are rows of :data:`MATERIAL_SIZE` floats (see :func:`material`); the renderer
(:class:`rgtools.synth.render.SceneRenderer`) evaluates them with :func:`shade_albedo`. Everything is
vectorised NumPy; noise is hashed value noise, so results depend only on the inputs (no global state).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

#: Floats per material row: c1 (3), c2 (3), pattern, frequency (1/m), axis (3), phase, noise amplitude,
#: band z0, band z1 (m, model frame), spare.
MATERIAL_SIZE = 16
PATTERNS = ("noise", "stripes", "label", "speckle", "grain")
#: Categories whose body (or whole object, when part-less) usually carries a printed label band.
LABELLED = ("bottle", "tube", "can", "box", "toothpaste", "shaker", "mug", "cup")


@dataclass(frozen=True)
class Surface:
    """Procedural appearance of one mesh.

    Attributes
    ----------
    corners : (F, 3, 3) float32
        Model-frame corners of each triangle (metres): the pattern is evaluated in the model frame.
    face_material : (F,) int32
        Row of ``materials`` of each face.
    materials : (M, MATERIAL_SIZE) float32
    """

    corners: np.ndarray
    face_material: np.ndarray
    materials: np.ndarray


@dataclass(frozen=True)
class Lighting:
    """Scene lighting: unit key-light direction (table frame), intensities and an RGB tint."""

    key_direction: np.ndarray
    ambient: float
    key: float
    headlight: float
    tint: np.ndarray

    @staticmethod
    def default() -> Lighting:
        d = np.array([0.35, -0.45, 0.82])
        return Lighting(d / np.linalg.norm(d), 0.28, 0.5, 0.3, np.ones(3))


def random_lighting(rng: np.random.Generator) -> Lighting:
    """Key light from a random azimuth, 35–80° high; ambient 0.2–0.35, key 0.35–0.6, headlight 0.15–0.35;
    tint within ±8 % per channel."""
    az, el = rng.uniform(0, 2 * np.pi), np.deg2rad(rng.uniform(35, 80))
    d = np.array([np.cos(el) * np.cos(az), np.cos(el) * np.sin(az), np.sin(el)])
    tint = rng.uniform(0.92, 1.08, 3)
    return Lighting(d, float(rng.uniform(0.2, 0.35)), float(rng.uniform(0.35, 0.6)), float(rng.uniform(0.15, 0.35)),
                    tint / tint.mean())


# --------------------------------------------------------------------------------------------------
# noise


def _hash(ix: np.ndarray, iy: np.ndarray, iz: np.ndarray) -> np.ndarray:
    """Integer lattice coordinates → uniform values in [0, 1) (float32). uint32 arithmetic (wraps)."""
    u = np.uint32
    h = (ix.astype(np.int32).view(u) * u(73856093)) ^ (iy.astype(np.int32).view(u) * u(19349663))
    h ^= iz.astype(np.int32).view(u) * u(83492791)
    h ^= h >> np.uint32(13)
    h *= np.uint32(1274126177)
    h ^= h >> np.uint32(16)
    return (h & np.uint32(0xFFFF)).astype(np.float32) / np.float32(65536.0)


#: Lattice period of :func:`value_noise` (cells per axis).
_LATTICE = 64


def _lattice() -> np.ndarray:
    """Fixed random lattice values, (L+1)³ flattened, with the first plane repeated at L on each axis (so a
    cell's 8 corners are base index + constant strides, no wrap per corner)."""
    if _LATTICE_CACHE:
        return _LATTICE_CACHE[0]
    n = _LATTICE
    i = np.arange(n + 1) % n
    ix, iy, iz = np.meshgrid(i, i, i, indexing="ij")
    table = _hash(ix.ravel(), iy.ravel(), iz.ravel()).astype(np.float32)
    _LATTICE_CACHE.append(table)
    return table


_LATTICE_CACHE: list[np.ndarray] = []


def value_noise(p: np.ndarray) -> np.ndarray:
    """Smooth value noise of points ``p`` (N, 3) in lattice units: (N,) float32 in [0, 1), periodic every
    64 units."""
    p = np.asarray(p, dtype=np.float32)
    i = np.floor(p)
    f = p - i
    f = f * f * (3.0 - 2.0 * f)
    i = i.astype(np.int32) & (_LATTICE - 1)
    n1 = _LATTICE + 1
    base = (i[:, 0] * n1 + i[:, 1]) * n1 + i[:, 2]
    table = _lattice()
    fx, fy, fz = f[:, 0], f[:, 1], f[:, 2]
    out = np.zeros(len(p), dtype=np.float32)
    for dx in (0, 1):
        wx = fx if dx else 1.0 - fx
        for dy in (0, 1):
            wxy = wx * (fy if dy else 1.0 - fy)
            row = base + (dx * n1 + dy) * n1
            c0, c1 = np.take(table, row), np.take(table, row + 1)
            out += wxy * (c0 + fz * (c1 - c0))
    return out


def fbm(p: np.ndarray, octaves: int = 2) -> np.ndarray:
    """Two-octave fractal value noise, (N,) float32 in [0, 1)."""
    total, amp, norm = np.zeros(len(p), np.float32), 1.0, 0.0
    for o in range(octaves):
        total += amp * value_noise(np.asarray(p, np.float32) * (2.0**o) + 17.0 * o)
        norm += amp
        amp *= 0.5
    return total / norm


# --------------------------------------------------------------------------------------------------
# materials


def hsv_to_rgb(h: np.ndarray, s: np.ndarray, v: np.ndarray) -> np.ndarray:
    """(N,) HSV in [0, 1] → (N, 3) float RGB in [0, 1]."""
    h, s, v = (np.atleast_1d(np.asarray(x, dtype=np.float64)) for x in (h, s, v))
    i = np.floor(h * 6.0).astype(int) % 6
    f = h * 6.0 - np.floor(h * 6.0)
    p, q, t = v * (1 - s), v * (1 - f * s), v * (1 - (1 - f) * s)
    table = np.stack([np.stack(c, -1) for c in ((v, t, p), (q, v, p), (p, v, t), (p, q, v), (t, p, v), (v, p, q))])
    return table[i, np.arange(len(h))]


def _random_color(rng: np.random.Generator) -> np.ndarray:
    # mostly saturated colours, some greys / whites / near-blacks as real packaging and tools have
    if rng.random() < 0.2:
        return np.full(3, rng.uniform(0.12, 0.9))
    return hsv_to_rgb(rng.uniform(), rng.uniform(0.35, 0.9), rng.uniform(0.35, 0.95))[0]


def material(c1, c2, pattern: str, freq: float, axis=(0.0, 0.0, 1.0), phase: float = 0.0, noise: float = 0.15,
             band: tuple[float, float] = (0.0, 0.0)) -> np.ndarray:
    """One material row (MATERIAL_SIZE,) float32; colours in [0, 1], ``freq`` in cycles per metre."""
    row = np.zeros(MATERIAL_SIZE, dtype=np.float32)
    row[0:3], row[3:6] = c1, c2
    row[6], row[7] = PATTERNS.index(pattern), freq
    row[8:11] = np.asarray(axis, float) / (np.linalg.norm(axis) + 1e-12)
    row[11], row[12], row[13], row[14] = phase, noise, band[0], band[1]
    return row


def object_surface(vertices: np.ndarray, faces: np.ndarray, face_labels: np.ndarray, parts: tuple[str, ...],
                   category: str, rng: np.random.Generator) -> tuple[Surface, np.ndarray]:
    """The seeded colour scheme and per-part patterns of one object instance.

    Returns the :class:`Surface` (material row k = part index k, row 0 = unlabelled / part-less) and the
    base colour of each face, (F, 3) uint8, for the model files.
    """
    num = len(parts) + 1
    palette = [_random_color(rng) for _ in range(int(rng.integers(1, 4)))]
    z = np.asarray(vertices, dtype=np.float32)[:, 2]
    height = float(z.max() - z.min()) or 0.01
    labelled = any(word in category for word in LABELLED)
    rows = []
    for k in range(num):
        c1 = palette[int(rng.integers(len(palette)))]
        c2 = _random_color(rng)
        name = parts[k - 1] if k else ""
        body_like = name in ("body", "") and labelled
        pattern = "label" if body_like and rng.random() < 0.75 else str(rng.choice(
            ["noise", "stripes", "speckle", "grain", "label"], p=[0.4, 0.2, 0.15, 0.15, 0.1]))
        z0 = float(z.min() + height * rng.uniform(0.15, 0.45))
        band = (z0, z0 + height * rng.uniform(0.2, 0.4))
        axis = rng.normal(size=3) if rng.random() < 0.5 else np.array([0.0, 0.0, 1.0])
        freq = {"noise": rng.uniform(30, 90), "stripes": rng.uniform(25, 80), "label": rng.uniform(40, 120),
                "speckle": rng.uniform(150, 400), "grain": rng.uniform(40, 120)}[pattern]
        rows.append(material(c1, c2, pattern, freq, axis, rng.uniform(0, 2 * np.pi), rng.uniform(0.08, 0.25), band))
    materials = np.stack(rows)
    labels = np.asarray(face_labels, dtype=np.int32)
    corners = np.asarray(vertices, dtype=np.float32)[np.asarray(faces)]
    base = np.round(materials[labels, 0:3] * 255).astype(np.uint8)
    return Surface(corners, labels, materials), base


def shade_albedo(points: np.ndarray, materials: np.ndarray) -> np.ndarray:
    """Albedo of surface points under their materials.

    Parameters
    ----------
    points : (N, 3) float
        Model-frame points, metres.
    materials : (N, MATERIAL_SIZE) float32
        The material row of each point.

    Returns
    -------
    albedo : (N, 3) float32 in [0, 1]
    """
    q = np.asarray(points, dtype=np.float32)
    m = materials
    c1, c2, pattern, freq = m[:, 0:3], m[:, 3:6], m[:, 6].astype(np.int32), m[:, 7]
    axis, phase, amp = m[:, 8:11], m[:, 11], m[:, 12]
    along = np.einsum("nk,nk->n", q, axis)
    t = np.zeros(len(q), dtype=np.float32)
    for pid, name in enumerate(PATTERNS):
        sel = pattern == pid
        if not sel.any():
            continue
        qs, fs = q[sel], freq[sel][:, None]
        if name == "noise":
            t[sel] = np.clip((fbm(qs * fs) - 0.3) * 1.4, 0, 1) * 0.6
        elif name == "stripes":
            t[sel] = (np.sin(2 * np.pi * along[sel] * freq[sel] + phase[sel]) > 0.2).astype(np.float32)
        elif name == "speckle":
            t[sel] = (value_noise(qs * fs) > 0.8).astype(np.float32)
        elif name == "grain":
            rings = along[sel] * freq[sel] + 3.0 * fbm(qs * 40.0)
            t[sel] = (rings - np.floor(rings)) * 0.7
        else:  # label: a band of the second colour with lines of "print" on it
            zq = qs[:, 2]
            inside = (zq > m[sel, 13]) & (zq < m[sel, 14])
            lines = (np.sin(2 * np.pi * zq * freq[sel]) > 0.55) & (value_noise(qs * 300.0) > 0.45)
            t[sel] = np.where(inside, np.where(lines, 0.35, 1.0), 0.0)
    albedo = c1 + (c2 - c1) * t[:, None]
    grain = 1.0 + amp * (value_noise(q * 250.0) - 0.5) * 2.0
    return np.clip(albedo * grain[:, None], 0.0, 1.0).astype(np.float32)


# --------------------------------------------------------------------------------------------------
# table


@dataclass(frozen=True)
class TableTexture:
    """A square texture tiled over the table plane: ``image`` (T, T, 3) float32 in [0, 1] covering
    ``size`` metres (T a power of two)."""

    image: np.ndarray
    size: float

    def index(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        """Flat texel index (row-major, tiled) of table-frame points (x, y), any shape, int32."""
        n = self.image.shape[0]
        scale = np.float32(n / self.size)
        u = np.floor(x * scale + np.float32(n / 2)).astype(np.int32) & (n - 1)
        v = np.floor(y * scale + np.float32(n / 2)).astype(np.int32) & (n - 1)
        return v * n + u

    def sample(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        """Colours (..., 3) at table-frame points (x, y) (nearest texel, tiled)."""
        return self.image.reshape(-1, 3)[self.index(np.asarray(x), np.asarray(y))]


def random_table(rng: np.random.Generator, texels: int = 512, size: float = 1.2) -> TableTexture:
    """Wood planks, tiles or cloth in a random colour, ``texels``² over ``size`` metres (tiled beyond)."""
    kind = int(rng.integers(3))
    base = hsv_to_rgb(rng.uniform(0.02, 0.14) if kind == 0 else rng.uniform(), rng.uniform(0.1, 0.6),
                      rng.uniform(0.35, 0.85))[0]
    other = np.clip(base * rng.uniform(0.6, 0.85), 0, 1)
    c = (np.arange(texels) + 0.5) / texels * size - size / 2
    X, Y = np.meshgrid(c, c)
    pts = np.stack([X.ravel(), Y.ravel(), np.zeros(X.size)], axis=1)
    if kind == 0:  # planks along x, each with its own shade, and grain
        width = rng.uniform(0.08, 0.16)
        plank = np.floor(pts[:, 1] / width)
        shade = 0.85 + 0.3 * _hash(plank.astype(np.int64), np.zeros_like(plank, np.int64) + 7,
                                   np.zeros_like(plank, np.int64))
        rings = fbm(pts * [6.0, 60.0, 0.0] + plank[:, None] * 13.0) * 6.0
        t = (rings - np.floor(rings)) * 0.6
        seam = np.abs(pts[:, 1] / width - np.round(pts[:, 1] / width)) * width < 0.0015
        color = (base + (other - base) * t[:, None]) * shade[:, None]
        color[seam] *= 0.55
    elif kind == 1:  # square tiles with grout
        tile = rng.uniform(0.1, 0.2)
        ix, iy = np.floor(pts[:, 0] / tile), np.floor(pts[:, 1] / tile)
        checker = ((ix + iy) % 2 == 0)
        color = np.where(checker[:, None], base, other) * (0.9 + 0.2 * fbm(pts * 30.0))[:, None]
        fx, fy = pts[:, 0] / tile - ix, pts[:, 1] / tile - iy
        grout = (np.minimum(fx, 1 - fx) * tile < 0.002) | (np.minimum(fy, 1 - fy) * tile < 0.002)
        color[grout] = 0.8
    else:  # cloth: fine weave plus blotchy noise
        weave = 0.5 + 0.5 * np.sin(pts[:, 0] * 2 * np.pi * 400) * np.sin(pts[:, 1] * 2 * np.pi * 400)
        color = base * (0.8 + 0.15 * weave + 0.15 * fbm(pts * 12.0))[:, None]
    return TableTexture(np.clip(color, 0, 1).reshape(texels, texels, 3).astype(np.float32), size)
