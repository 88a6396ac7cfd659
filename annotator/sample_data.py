"""A tiny dataset root for tests, benchmarks and screenshots: a two-part mug mesh and a point-cloud ball.

``make_sample_root(path)`` writes the GraspNet-1Billion model layout the annotator reads::

    <path>/catalog.json                       object 0 "mug" (handle, rim, body), object 1 "ball" (top, bottom)
    <path>/models/000/nontextured.ply         triangle mesh, metres, z up
    <path>/models/001/nontextured.ply         point cloud (vertices only)
    <path>/parts_gt/000.npz                   face_labels (F,) int16 + parts, like ``rgtools synth`` writes
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from rgtools import fileio

MUG_PARTS = ["handle", "rim", "body"]


def mug_mesh():
    """A mug: an open cylinder body with a thick rim band and a torus handle.

    Returns
    -------
    mesh : trimesh.Trimesh
    face_labels : (F,) int16
        1 = handle, 2 = rim (body faces above 0.085 m), 3 = body.
    """
    import trimesh

    body = trimesh.creation.cylinder(radius=0.04, height=0.1, sections=48)
    body.apply_translation([0, 0, 0.05])
    body = body.subdivide().subdivide()
    handle = trimesh.creation.torus(major_radius=0.025, minor_radius=0.007, major_sections=32, minor_sections=12)
    handle.apply_transform(trimesh.transformations.rotation_matrix(np.pi / 2, [1, 0, 0]))
    handle.apply_translation([0.055, 0, 0.05])
    mesh = trimesh.util.concatenate([body, handle])
    labels = np.full(len(mesh.faces), 3, dtype=np.int16)
    centroids = mesh.triangles_center
    labels[: len(body.faces)][centroids[: len(body.faces), 2] > 0.085] = 2
    labels[len(body.faces):] = 1
    return mesh, labels


def ball_points(num_points: int = 5000, seed: int = 0) -> np.ndarray:
    """(N, 3) float32 points on a 5 cm sphere centred at z = 0.05."""
    rng = np.random.default_rng(seed)
    v = rng.normal(size=(num_points, 3))
    v /= np.linalg.norm(v, axis=1, keepdims=True)
    return (v * 0.05 + [0, 0, 0.05]).astype(np.float32)


def _write_ply(path: Path, geometry) -> None:
    fileio.write_bytes(path, geometry.export(file_type="ply"))


def make_sample_root(path: str | Path, ball_size: int = 5000) -> Path:
    """Write the two-object sample root at ``path`` (created) and return it."""
    import trimesh

    root = Path(path)
    mesh, labels = mug_mesh()
    _write_ply(root / "models" / "000" / "nontextured.ply", mesh)
    _write_ply(root / "models" / "001" / "nontextured.ply", trimesh.PointCloud(ball_points(ball_size)))
    fileio.write_json(root / "catalog.json", {
        "dataset": "sample", "version": 1,
        "objects": [{"id": 0, "category": "mug", "name": "mug", "parts": MUG_PARTS},
                    {"id": 1, "category": "ball", "name": "ball", "parts": ["top", "bottom"]}],
    })

    def write_gt(f):
        np.savez_compressed(f, face_labels=labels, parts=np.array(MUG_PARTS))

    fileio.write_with(root / "parts_gt" / "000.npz", write_gt)
    return root
