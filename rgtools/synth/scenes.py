"""Scene layouts of ``rgtools synth``: objects on a table, camera trajectories, the frame poses.

Frames (``docs/conventions.md``): the table frame has its top surface at z = 0, +z up, and the workspace
centred on the origin. Objects rest on the table in their model frame's stable pose (z up) or, for
elongated objects, lying on their side (:func:`lying_pose`), turned by a random yaw; their footprints (convex hulls of the vertices projected on the table, grown by a margin)
never overlap, so the objects never interpenetrate. Cameras (OpenCV: x right, y down, z forward) look
at the workspace from an arc above the table.

Everything here is deterministic given the ``numpy.random.Generator`` passed in.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass

import numpy as np
from scipy.spatial import ConvexHull

log = logging.getLogger(__name__)

#: Half size of the square in which object footprints must lie (m).
WORKSPACE_HALF = 0.22
#: Clearance between object footprints (m).
FOOTPRINT_MARGIN = 0.006
#: Placement tries per object before it is left out of the scene.
MAX_TRIES = 60


@dataclass(frozen=True)
class SceneLayout:
    """Objects of one scene on the table.

    Attributes
    ----------
    obj_ids : (N,) int64
        0-based object ids, in ``object_id_list.txt`` order.
    poses : (N, 4, 4) float64
        ``T_table←obj``, metres.
    """

    obj_ids: np.ndarray
    poses: np.ndarray


def footprint(vertices: np.ndarray) -> np.ndarray:
    """Convex hull of the vertices projected on the table plane: (H, 2) float64, counter-clockwise."""
    xy = np.asarray(vertices, dtype=np.float64)[:, :2]
    hull = ConvexHull(xy)
    return xy[hull.vertices]


def _yaw_pose(yaw: float, x: float, y: float) -> np.ndarray:
    c, s = np.cos(yaw), np.sin(yaw)
    pose = np.eye(4)
    pose[:2, :2] = [[c, -s], [s, c]]
    pose[:2, 3] = x, y
    return pose


def _separated(a: np.ndarray, b: np.ndarray, margin: float) -> bool:
    """True when convex polygons ``a`` (n, 2) and ``b`` (m, 2) are at least ``margin`` apart along some
    edge normal (separating axis test)."""
    for poly in (a, b):
        edges = np.roll(poly, -1, axis=0) - poly
        normals = np.stack([edges[:, 1], -edges[:, 0]], axis=1)
        normals /= np.linalg.norm(normals, axis=1, keepdims=True) + 1e-12
        pa, pb = a @ normals.T, b @ normals.T  # (n, E), (m, E)
        gap = np.maximum(pb.min(0) - pa.max(0), pa.min(0) - pb.max(0))
        if np.any(gap >= margin):
            return True
    return False


def lying_pose(vertices: np.ndarray, side: int) -> np.ndarray:
    """The model frame turned ±90° about its x axis (``side`` = +1 or −1) and lowered onto z = 0: the
    object lies on its side. Returns ``T_table←obj`` (4, 4) before any yaw or shift."""
    c = float(np.sign(side))
    pose = np.eye(4)
    pose[1:3, 1:3] = [[0.0, -c], [c, 0.0]]
    z = np.asarray(vertices, dtype=np.float64) @ pose[2, :3]
    pose[2, 3] = -z.min()
    return pose


def place_objects(obj_ids: np.ndarray, footprints: dict[int, np.ndarray], rng: np.random.Generator,
                  half: float = WORKSPACE_HALF, margin: float = FOOTPRINT_MARGIN,
                  rests: dict[int, np.ndarray] | None = None) -> SceneLayout:
    """Place objects one after the other at random positions and yaws without overlapping footprints.

    Parameters
    ----------
    obj_ids : (N,) int
        Objects to place, in order; one that finds no free spot in ``MAX_TRIES`` tries is left out.
    footprints : dict obj_id -> (H, 2) float
        Footprint polygons (:func:`footprint`) of each object in its resting pose.
    rests : dict obj_id -> (4, 4) float, optional
        Resting pose of an object (e.g. :func:`lying_pose`), applied before the yaw; default: the model
        frame as it is (upright on z = 0).

    Returns
    -------
    SceneLayout
    """
    rests = rests or {}
    placed_ids, poses, polygons = [], [], []
    for obj_id in np.asarray(obj_ids).tolist():
        hull = footprints[obj_id]
        rest = rests.get(obj_id, np.eye(4))
        for _ in range(MAX_TRIES):
            yaw = rng.uniform(0.0, 2 * np.pi)
            pose = _yaw_pose(yaw, 0.0, 0.0)
            turned = hull @ pose[:2, :2].T
            lo, hi = turned.min(0), turned.max(0)
            if np.any(hi - lo > 2 * half):
                break
            xy = rng.uniform(-half - lo, half - hi)
            poly = turned + xy
            if all(_separated(poly, other, margin) for other in polygons):
                pose[:2, 3] = xy
                placed_ids.append(obj_id)
                poses.append(pose @ rest)
                polygons.append(poly)
                break
        else:
            log.debug("object %d: no free spot after %d tries; left out", obj_id, MAX_TRIES)
    return SceneLayout(np.asarray(placed_ids, dtype=np.int64), np.asarray(poses, dtype=np.float64).reshape(-1, 4, 4))


def look_at(eye: np.ndarray, target: np.ndarray, up: np.ndarray = np.array([0.0, 0.0, 1.0])) -> np.ndarray:
    """``T_table←cam`` of an OpenCV camera at ``eye`` looking at ``target`` (image up ≈ ``up``): (4, 4)."""
    forward = np.asarray(target, float) - np.asarray(eye, float)
    forward /= np.linalg.norm(forward)
    right = np.cross(forward, up)
    right /= np.linalg.norm(right)
    down = np.cross(forward, right)
    pose = np.eye(4)
    pose[:3, 0], pose[:3, 1], pose[:3, 2], pose[:3, 3] = right, down, forward, eye
    return pose


#: Camera distance factor: the realsense's narrower view (fx 927 vs 631 px) needs to stand farther back.
DISTANCE_SCALE = {"kinect": 1.0, "realsense": 1.25}


def camera_trajectory(num_frames: int, rng: np.random.Generator, distance_scale: float = 1.0) -> np.ndarray:
    """Camera poses ``T_table←cam_i`` on an arc above the table, all looking at the workspace.

    The azimuth sweeps about 150° over the trajectory, the elevation oscillates between about 40° and 75°
    and the distance between about 0.4 and 0.56 m times ``distance_scale`` (GraspNet's depths are mostly
    0.3–0.6 m).

    Returns
    -------
    poses : (num_frames, 4, 4) float64
    """
    t = np.linspace(0.0, 1.0, num_frames) if num_frames > 1 else np.zeros(1)
    azimuth = rng.uniform(0, 2 * np.pi) + np.deg2rad(rng.uniform(120, 170)) * t
    phase = rng.uniform(0, 2 * np.pi)
    elevation = np.deg2rad(57.5 + 17.5 * np.sin(phase + 2 * np.pi * t))
    distance = distance_scale * (rng.uniform(0.4, 0.48) + 0.08 * np.sin(phase + np.pi * t) ** 2)
    target = np.array([*rng.uniform(-0.03, 0.03, 2), 0.03])
    poses = np.empty((num_frames, 4, 4))
    for i in range(num_frames):
        direction = np.array([np.cos(elevation[i]) * np.cos(azimuth[i]),
                              np.cos(elevation[i]) * np.sin(azimuth[i]), np.sin(elevation[i])])
        jitter = rng.normal(0.0, 0.01, 3)
        poses[i] = look_at(target + distance[i] * direction, target + jitter)
    return poses


def frame_poses(table_from_cams: np.ndarray, table_from_objs: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The GraspNet pose files of one camera (GRASPNET_FORMAT.md §2.3).

    Parameters
    ----------
    table_from_cams : (F, 4, 4) float
        ``T_table←cam_i``.
    table_from_objs : (N, 4, 4) float
        ``T_table←obj``.

    Returns
    -------
    cam0_wrt_table : (4, 4) float64
        ``A = T_table←cam_0``.
    camera_poses : (F, 4, 4) float64
        ``C_i = A⁻¹ · T_table←cam_i`` (``C_0 = I``).
    object_poses : (F, N, 4, 4) float64
        ``X_i = (T_table←cam_i)⁻¹ · T_table←obj``, i.e. ``T_cam_i←obj``.
    """
    A = table_from_cams[0]
    camera_poses = np.linalg.inv(A)[None] @ table_from_cams
    camera_poses[0] = np.eye(4)
    cams_from_table = np.linalg.inv(table_from_cams)
    object_poses = cams_from_table[:, None] @ table_from_objs[None]
    return A.copy(), camera_poses, object_poses


def scene_objects(ids: list[int], scene_id: int, low: int, high: int, seed: int, stream: int) -> np.ndarray:
    """The objects of scene ``scene_id``: the next ``count`` objects of one seeded cycle through ``ids``.

    Each scene's count (``low``..``high``) comes from its own generator ``default_rng([seed, stream,
    scene + 1])``, and the scenes take consecutive windows of a seeded permutation of ``ids``, repeated:
    every object appears before any appears twice (with random draws a 64-object library left about a
    sixth of its objects out of 15 scenes). Depends only on the arguments, so scenes can be made in any
    order or process.

    Returns
    -------
    obj_ids : (count,) int64, distinct (count ≤ len(ids))
    """
    ids = np.asarray(sorted(ids), dtype=np.int64)
    low, high = min(low, len(ids)), min(high, len(ids))
    counts = [int(np.random.default_rng([seed, stream, s + 1]).integers(low, high + 1))
              for s in range(scene_id + 1)]
    order = np.random.default_rng([seed, stream, 0]).permutation(ids)
    start = sum(counts[:-1])
    return order[(start + np.arange(counts[-1])) % len(ids)]
