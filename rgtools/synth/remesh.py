"""Dense, scan-like object models: conforming edge subdivision of closed triangle meshes.

graspnetAPI reads ``models/%03d/nontextured.ply`` as the object's *point cloud* (its evaluator voxel-samples
the vertices at 8 mm for the collision test), so a low-poly mesh with 8 vertices on a box leaves the box's
faces empty. :func:`subdivide` splits every edge longer than ``max_edge`` at its midpoint, the same way in
both faces that share it (no T-junctions: the mesh stays closed and manifold), until no edge is longer.
Every new face lies inside exactly one old face, so per-face data (part labels, colours) is carried over
exactly by ``parent``; vertices are convex combinations of old vertices (``weights``).

Coverage: in a triangle whose edges are all ≤ L, every point is within L/√3 of a vertex (the bound is met
by the centre of an equilateral triangle), so ``max_edge`` = 5 mm puts every surface point within 2.9 mm
of a vertex.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import scipy.sparse
from scipy.sparse.csgraph import connected_components

from rgtools.errors import DataError

#: Longest edge of a written model (m): every surface point within MAX_EDGE/√3 = 2.9 mm of a vertex.
MAX_EDGE = 0.005
#: Most faces of a remeshed model (about 4 MB of binary PLY); a larger result stops the run.
MAX_FACES = 300_000
#: Safety limit on subdivision passes (each halves the longest edge).
_MAX_PASSES = 24


@dataclass(frozen=True)
class Remeshed:
    """Result of :func:`subdivide`.

    Attributes
    ----------
    vertices : (V', 3) float64
        Old vertices first (same order), then the new edge midpoints; metres.
    faces : (F', 3) int32
        Counter-clockwise as the face they come from.
    parent : (F',) int64
        Index of the input face that contains each new face.
    weights : (V', V) scipy.sparse.csr_matrix
        ``vertices == weights @ old_vertices``; use it to interpolate per-vertex data.
    """

    vertices: np.ndarray
    faces: np.ndarray
    parent: np.ndarray
    weights: scipy.sparse.csr_matrix


def _edges(faces: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Unique undirected edges (E, 2) and, per face, the id of edge k = (v_k, v_{k+1}): (F, 3)."""
    directed = np.stack([faces, np.roll(faces, -1, axis=1)], axis=2).reshape(-1, 2)
    lo, hi = directed.min(axis=1), directed.max(axis=1)
    n = int(hi.max()) + 1
    keys, inverse = np.unique(lo * n + hi, return_inverse=True)  # 1-D keys: much faster than unique(axis=0)
    return np.stack(np.divmod(keys, n), axis=1), inverse.reshape(-1, 3)


def check_manifold(faces: np.ndarray, source: str | Path) -> None:
    """Raise DataError naming ``source`` unless ``faces`` is a closed, consistently oriented 2-manifold.

    Closed and oriented: every directed edge occurs exactly once and its reverse exactly once. Manifold at
    the vertices: the faces around each vertex form one fan (no two cones touching at a point).
    """
    faces = np.asarray(faces, dtype=np.int64)
    f = len(faces)
    directed = np.stack([faces, np.roll(faces, -1, axis=1)], axis=2).reshape(-1, 2)
    if np.any(directed[:, 0] == directed[:, 1]):
        raise DataError(source, "non-manifold mesh: a face repeats a vertex")
    n = int(faces.max()) + 1
    key = directed[:, 0] * n + directed[:, 1]
    order = np.argsort(key, kind="stable")
    if np.any(np.diff(key[order]) == 0):
        raise DataError(source, "non-manifold mesh: an edge is used twice in the same direction "
                        "(more than two faces on an edge, or inconsistent winding)")
    twin_key = directed[:, 1] * n + directed[:, 0]
    pos = np.searchsorted(key[order], twin_key)
    pos = np.minimum(pos, len(key) - 1)
    twin = order[pos]
    if np.any(key[twin] != twin_key):
        raise DataError(source, f"non-manifold mesh: {int(np.sum(key[twin] != twin_key))} edges have no "
                        "opposite face (the mesh is not closed)")
    # corners c = 3·face + k sit at vertex faces[face, k]; half-edge h = (v_k → v_{k+1}) of face h // 3 and its
    # twin (v_{k+1} → v_k) join the corners at v_k of both faces: one fan per vertex <=> one component per vertex
    h = np.arange(3 * f)
    twin_face, twin_k = np.divmod(twin, 3)
    corner_at_start = h
    twin_corner_at_start = 3 * twin_face + (twin_k + 1) % 3  # the twin's end vertex = our start vertex
    graph = scipy.sparse.coo_matrix((np.ones(3 * f), (corner_at_start, twin_corner_at_start)), shape=(3 * f, 3 * f))
    components, _ = connected_components(graph, directed=False)
    used = len(np.unique(faces))
    if components != used:
        raise DataError(source, f"non-manifold mesh: {components - used} vertices join separate fans of faces "
                        "(surfaces touching at a point)")


def subdivide(vertices: np.ndarray, faces: np.ndarray, max_edge: float = MAX_EDGE, *,
              max_faces: int = MAX_FACES, source: str | Path = "mesh") -> Remeshed:
    """Split edges longer than ``max_edge`` (m) at their midpoints until none is longer.

    Parameters
    ----------
    vertices : (V, 3) float
        Metres.
    faces : (F, 3) int
        Closed triangle mesh (any orientation is kept).
    max_edge : float
        Longest edge of the result, metres.
    max_faces : int
        Raise instead of making more faces than this.
    source : str or Path
        Named in the error (the mesh's file).

    Raises
    ------
    DataError
        One line naming ``source`` when the result would have more than ``max_faces`` faces.
    """
    if max_edge <= 0:
        raise ValueError(f"max_edge must be > 0, got {max_edge}")
    verts = np.asarray(vertices, dtype=np.float64)
    tri = np.asarray(faces, dtype=np.int64)
    parent = np.arange(len(tri))
    # basis: row = vertex of the result, as weights over the original vertices
    basis = scipy.sparse.identity(len(verts), format="csr")
    for _ in range(_MAX_PASSES):
        edges, face_edge = _edges(tri)
        length = np.linalg.norm(verts[edges[:, 0]] - verts[edges[:, 1]], axis=1)
        split = length > max_edge
        if not split.any():
            break
        s = split[face_edge]  # (F, 3): edge k of each face is split
        count = s.sum(axis=1)
        total = int(len(tri) + count.sum())
        if total > max_faces:
            raise DataError(source, f"remeshing to {max_edge * 1000:g} mm edges needs more than {max_faces:,} faces "
                            f"(got to {total:,}); the mesh is too large for a model (metres expected)")
        # new vertex per split edge
        mid_id = np.full(len(edges), -1, dtype=np.int64)
        mid_id[split] = len(verts) + np.arange(int(split.sum()))
        e = edges[split]
        verts = np.concatenate([verts, 0.5 * (verts[e[:, 0]] + verts[e[:, 1]])])
        midpoint_rows = basis[e[:, 0]] * 0.5 + basis[e[:, 1]] * 0.5
        basis = scipy.sparse.vstack([basis, midpoint_rows], format="csr")
        mids = mid_id[face_edge]  # (F, 3), -1 where not split

        new_faces, new_parent = [tri[count == 0]], [parent[count == 0]]
        # canonical rotation r: rotated corner j = original corner (r + j) % 3, rotated edge j = edge (r + j) % 3
        for c in (1, 2, 3):
            idx = np.nonzero(count == c)[0]
            if not len(idx):
                continue
            if c == 1:
                r = np.argmax(s[idx], axis=1)  # the split edge becomes edge 0
            elif c == 2:
                r = (np.argmin(s[idx], axis=1) + 1) % 3  # the unsplit edge becomes edge 2
            else:
                r = np.zeros(len(idx), dtype=np.int64)
            order = (r[:, None] + np.arange(3)) % 3
            a, b, cc = np.take_along_axis(tri[idx], order, axis=1).T
            m0, m1, m2 = np.take_along_axis(mids[idx], order, axis=1).T
            if c == 1:
                parts = [(a, m0, cc), (m0, b, cc)]
            elif c == 2:
                # corner triangle at b, then the quad a-m0-m1-c split along its shorter diagonal
                short = (np.linalg.norm(verts[a] - verts[m1], axis=1) <= np.linalg.norm(verts[m0] - verts[cc], axis=1))
                q1 = np.where(short[:, None], np.stack([a, m0, m1], 1), np.stack([a, m0, cc], 1))
                q2 = np.where(short[:, None], np.stack([a, m1, cc], 1), np.stack([m0, m1, cc], 1))
                parts = [(m0, b, m1), tuple(q1.T), tuple(q2.T)]
            else:
                parts = [(a, m0, m2), (m0, b, m1), (m2, m1, cc), (m0, m1, m2)]
            for p in parts:
                new_faces.append(np.stack(p, axis=1))
                new_parent.append(parent[idx])
        tri = np.concatenate(new_faces)
        parent = np.concatenate(new_parent)
    else:
        raise DataError(source, f"remeshing did not converge in {_MAX_PASSES} passes")
    # keep a stable face order: grouped by parent, in input order (labels line up with the input runs)
    order = np.argsort(parent, kind="stable")
    return Remeshed(verts, tri[order].astype(np.int32), parent[order], basis.tocsr())


def surface_gaps(vertices: np.ndarray, faces: np.ndarray, samples: int = 20_000,
                 rng: np.random.Generator | None = None) -> np.ndarray:
    """Distance (m) from uniform surface samples to the nearest vertex: (samples,) float64.

    The figure graspnetAPI's "point cloud" view of a model depends on (its 95th percentile is the
    coverage target of the written models).
    """
    from scipy.spatial import cKDTree

    from rgtools.synth.antipodal import sample_surface

    rng = np.random.default_rng(0) if rng is None else rng
    points = sample_surface(vertices, faces, samples, rng)
    dist, _ = cKDTree(np.asarray(vertices, dtype=np.float64)).query(points)
    return dist


def remesh_object(obj, max_edge: float = MAX_EDGE, *, max_faces: int = MAX_FACES, source: str | Path | None = None,
                  check: bool = False):
    """A :class:`rgtools.synth.objects.SynthObject` with its mesh subdivided (:func:`subdivide`).

    Every ndarray field named ``face_*`` (part labels, colours) is carried to the new faces through
    ``parent`` and every ``vertex_*`` field is interpolated with ``weights``; ``vertices`` and ``faces`` are
    replaced. ``check`` also verifies that the input is a closed manifold (:func:`check_manifold`; user meshes).
    An object whose edges are already short enough comes back unchanged.
    """
    source = obj.name if source is None else source
    if check:
        check_manifold(obj.faces, source)
    result = subdivide(obj.vertices, obj.faces, max_edge, max_faces=max_faces, source=source)
    if len(result.faces) == len(obj.faces):
        return obj
    changes = {"vertices": result.vertices.astype(np.float32), "faces": result.faces}
    for f in dataclasses.fields(obj):
        value = getattr(obj, f.name)
        if not isinstance(value, np.ndarray) or f.name in changes:
            continue
        if f.name.startswith("face_") and len(value) == len(obj.faces):
            changes[f.name] = value[result.parent]
        elif f.name.startswith("vertex_") and len(value) == len(obj.vertices):
            mixed = result.weights @ value.reshape(len(value), -1).astype(np.float64)
            if np.issubdtype(value.dtype, np.integer):
                mixed = np.rint(mixed)
            changes[f.name] = mixed.reshape(-1, *value.shape[1:]).astype(value.dtype)
    return dataclasses.replace(obj, **changes)


#: dex-net's SDF settings (``sdf_dim``, ``sdf_padding``): grid spacing = longest extent / SDF_DIM, SDF_PADDING
#: cells around the bounding box (about 1 mm for a 10 cm object).
SDF_DIM, SDF_PADDING = 100, 5
#: Cells from the surface within which SDF values are exact distances.
_SDF_BAND = 4


def signed_distance_field(vertices: np.ndarray, faces: np.ndarray, dim: int = SDF_DIM, padding: int = SDF_PADDING,
                          nthreads: int = 0):
    """dex-net's signed distance field of a closed mesh (``models/%03d/textured.sdf``).

    Grid as SDFGen makes it: spacing dx = longest bounding-box extent / ``dim``, origin = box minimum −
    ``padding``·dx, ``floor(extent / dx) + 2·padding`` nodes per axis; values in metres, negative inside.
    Inside/outside comes from Open3D's ray-parity occupancy; the distance is exact (Open3D's closest point)
    within ``_SDF_BAND`` cells (at least 2.5 true cells) of the surface, where dex-net's contact search reads it, and from a Euclidean
    distance transform of the occupancy (within 1.5 cells) farther out, which is 20× cheaper than
    exact distances at every node.

    Returns
    -------
    rgtools.graspnet.SignedDistanceField
    """
    import open3d as o3d
    from scipy.ndimage import distance_transform_edt

    from rgtools.graspnet import SignedDistanceField
    from rgtools.synth.antipodal import _raycasting_scene

    verts = np.asarray(vertices, dtype=np.float64)
    lo, hi = verts.min(axis=0), verts.max(axis=0)
    dx = float((hi - lo).max()) / dim
    dims = tuple(int(n) for n in np.floor((hi - lo) / dx + 1e-6).astype(np.int64) + 2 * padding)
    origin = lo - padding * dx
    axes = [origin[a] + dx * np.arange(dims[a]) for a in range(3)]
    grid = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, 3).astype(np.float32)
    scene = _raycasting_scene(verts, faces)
    inside = scene.compute_occupancy(o3d.core.Tensor(grid), nthreads=nthreads).numpy().reshape(dims) > 0.5
    # distance to the nearest node of the other side, minus half a cell: within one cell of the true distance
    far = np.where(inside, -distance_transform_edt(inside), distance_transform_edt(~inside)) * dx
    far -= np.sign(far) * 0.5 * dx
    values = far.ravel()
    band = np.abs(values) < _SDF_BAND * dx
    exact = scene.compute_distance(o3d.core.Tensor(grid[band]), nthreads=nthreads).numpy()
    values[band] = np.where(inside.ravel()[band], -exact, exact)
    return SignedDistanceField(values.reshape(dims).astype(np.float32), origin, dx)
