"""A tiny dataset root for tests, benchmarks and screenshots: a two-part mug mesh and a point-cloud ball.

``make_sample_root(path)`` writes the GraspNet-1Billion model layout the annotator reads::

    <path>/catalog.json                       object 0 "mug" (handle, rim, body), object 1 "ball" (top, bottom)
    <path>/models/000/nontextured.ply         triangle mesh, metres, z up (+ textured.obj)
    <path>/models/001/nontextured.ply         point cloud (vertices only)
    <path>/parts_gt/000.npz                   face_labels (F,) int16 + parts, like ``rgtools synth`` writes
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from rgtools import fileio, graspnet

MUG_PARTS = ["handle", "rim", "body"]


def _drop_cap(mesh, z: float):
    """Remove the flat cap faces of a cylinder at height ``z`` (so two tubes can be joined there)."""
    centres = mesh.triangles_center
    keep = ~((np.abs(centres[:, 2] - z) < 1e-6) & (np.abs(mesh.face_normals[:, 2]) > 0.99))
    mesh.update_faces(keep)
    mesh.remove_unreferenced_vertices()
    return mesh


def mug_mesh():
    """A mug: a cylinder body with a rim band joined on top and a torus handle touching its side.

    Returns
    -------
    mesh : trimesh.Trimesh
        Metres, z up, standing on z = 0; three connected components (handle, rim, body).
    face_labels : (F,) int16
        1 = handle, 2 = rim (z 0.085–0.1 m), 3 = body.
    """
    import trimesh

    body = trimesh.creation.cylinder(radius=0.04, height=0.085, sections=48)
    body.apply_translation([0, 0, 0.0425])
    body = _drop_cap(body, 0.085).subdivide().subdivide()
    rim = trimesh.creation.cylinder(radius=0.04, height=0.015, sections=48)
    rim.apply_translation([0, 0, 0.0925])
    rim = _drop_cap(rim, 0.085).subdivide()
    handle = trimesh.creation.torus(major_radius=0.025, minor_radius=0.007, major_sections=32, minor_sections=12)
    handle.apply_transform(trimesh.transformations.rotation_matrix(np.pi / 2, [1, 0, 0]))
    handle.apply_translation([0.0725, 0, 0.045])
    mesh = trimesh.util.concatenate([handle, rim, body])
    labels = np.repeat(np.array([1, 2, 3], dtype=np.int16), [len(handle.faces), len(rim.faces), len(body.faces)])
    return mesh, labels


def ball_points(num_points: int = 5000, seed: int = 0) -> np.ndarray:
    """(N, 3) float32 points on a 5 cm sphere centred at z = 0.05."""
    rng = np.random.default_rng(seed)
    v = rng.normal(size=(num_points, 3))
    v /= np.linalg.norm(v, axis=1, keepdims=True)
    return (v * 0.05 + [0, 0, 0.05]).astype(np.float32)


def make_sample_root(path: str | Path, ball_size: int = 5000) -> Path:
    """Write the two-object sample root at ``path`` (created) and return it."""
    import trimesh

    root = Path(path)
    mesh, labels = mug_mesh()
    graspnet.write_model(root, 0, mesh)
    fileio.write_bytes(graspnet.model_mesh_path(root, 1), trimesh.PointCloud(ball_points(ball_size)).export(file_type="ply"))
    fileio.write_json(root / "catalog.json", {
        "dataset": "sample", "version": 1,
        "objects": [{"id": 0, "category": "mug", "name": "mug", "parts": MUG_PARTS},
                    {"id": 1, "category": "ball", "name": "ball", "parts": ["top", "bottom"]}],
    })

    graspnet.write_part_ground_truth(root, 0, labels, MUG_PARTS)
    return root
