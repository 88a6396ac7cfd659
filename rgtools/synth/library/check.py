"""Per-part graspability of library objects: does every part get force-closure grasps that are free of
collisions with the object itself and with the table it stands on?

This checks the geometry, independently of how ``rgtools synth`` picks its grasp points: grasp points are
spread over each part's own faces, labelled like :func:`rgtools.synth.antipodal.label_object` (scores,
self-collision) and tested against the table top (the object upright in its model pose, z = 0).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from rgtools.grasps.columns import DEPTHS, NUM_ANGLES, NUM_VIEWS
from rgtools.grasps.rotations import template_rotations
from rgtools.synth import antipodal


@dataclass(frozen=True)
class PartGrasps:
    """Graspability of one part (or of a part-less object, ``part`` = "")."""

    part: str
    points: int
    """Grasp points tried on the part's faces."""
    graspable_points: int
    """Points with at least one collision-free force-closure grasp."""
    grasps: int
    """Collision-free force-closure grasps over all points (views × angles × depths)."""


def part_grasps(obj, points_per_part: int, rng: np.random.Generator, nthreads: int = 0) -> list[PartGrasps]:
    """:class:`PartGrasps` of every part of ``obj`` (a :class:`rgtools.synth.objects.SynthObject`).

    Parameters
    ----------
    points_per_part : int
        Grasp points per part: a farthest-point subset of surface samples of the part's faces.
    """
    rotations = template_rotations(NUM_VIEWS, NUM_ANGLES).reshape(-1, 3, 3)
    depths = np.asarray(DEPTHS, dtype=np.float32)
    cloud = antipodal.collision_cloud(obj.vertices, obj.faces, rng)
    out = []
    labels = range(1, len(obj.parts) + 1) if obj.parts else [0]
    for k in labels:
        faces = obj.faces[obj.face_labels == k]
        samples = antipodal.sample_surface(obj.vertices, faces, max(20 * points_per_part, 200), rng)
        points = antipodal.farthest_points(samples, points_per_part)
        scores, widths = antipodal.antipodal_scores(obj.vertices, obj.faces, points, rotations, depths, nthreads)
        ok = scores > 0
        ok &= ~antipodal.gripper_collisions(points, rotations, depths, widths, cloud, candidates=ok)
        ok &= ~antipodal.table_collisions(points, rotations, depths, widths, np.array([0.0, 0.0, 1.0]), 0.0)
        out.append(PartGrasps(obj.parts[k - 1] if k else "", len(points), int(ok.any(axis=(1, 2)).sum()),
                              int(ok.sum())))
    return out
