"""Picture grid of the object library: every object rendered alone, coloured by part (for the docs).

Uses the synth renderer (:class:`rgtools.synth.render.SceneRenderer`) with flat part colours, so the
picture shows exactly the meshes and part labels that ``rgtools synth`` writes.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from rgtools.catalog import Catalog

#: Part colours of the grid (part index 1, 2, ...; index 0 = part-less objects).
PART_PALETTE = np.array([[170, 170, 170], [228, 26, 28], [55, 126, 184], [77, 175, 74], [255, 127, 0],
                         [152, 78, 163]], dtype=np.uint8)


def render_object(obj, size: int = 160) -> np.ndarray:
    """One object seen from a fixed oblique view, its faces coloured by part: (size, size, 3) uint8."""
    from rgtools.synth.render import SceneRenderer
    from rgtools.synth.scenes import look_at

    extent = float(np.linalg.norm(obj.vertices.max(0) - obj.vertices.min(0)))
    center = (obj.vertices.max(0) + obj.vertices.min(0)) / 2
    eye = center + extent * 1.5 * np.array([0.55, -0.65, 0.52]) / np.linalg.norm([0.55, -0.65, 0.52])
    K = np.array([[size * 1.25, 0, size / 2], [0, size * 1.25, size / 2], [0, 0, 1.0]])
    colors = PART_PALETTE[np.minimum(obj.face_labels, len(PART_PALETTE) - 1)]
    renderer = SceneRenderer([(obj.vertices.astype(np.float64), obj.faces)], np.array([obj.obj_id]), [colors],
                             np.array([235, 235, 235], np.uint8), nthreads=1)
    return renderer.render(K, np.linalg.inv(look_at(eye, center)), size, size).rgb


def library_grid(catalog: Catalog, seed: int, out: str | Path, columns: int = 8, size: int = 160) -> Path:
    """Write a PNG grid of every catalog object (id and name under each picture); returns ``out``."""
    from PIL import Image, ImageDraw

    from rgtools import fileio
    from rgtools.synth.objects import build_object

    entries = list(catalog)
    rows = -(-len(entries) // columns)
    label_h = 28
    grid = Image.new("RGB", (columns * size, rows * (size + label_h)), (255, 255, 255))
    draw = ImageDraw.Draw(grid)
    for k, entry in enumerate(entries):
        obj = build_object(entry, seed)
        r, c = divmod(k, columns)
        x, y = c * size, r * (size + label_h)
        grid.paste(Image.fromarray(render_object(obj, size)), (x, y))
        draw.text((x + 4, y + size + 1), f"{entry.id} {entry.name}", fill=(0, 0, 0))
        draw.text((x + 4, y + size + 14), ", ".join(entry.parts) or "(object)", fill=(90, 90, 90))
    out = Path(out)
    fileio.write_bytes(out, _png_bytes(grid))
    return out


def _png_bytes(image) -> bytes:
    import io

    buf = io.BytesIO()
    image.save(buf, format="PNG", optimize=True)
    return buf.getvalue()
