"""Geometric assists: turn a few clicks into whole parts.

All functions take arrays and return arrays (labels or masks over the N annotation points); the session
(:mod:`rgtools.annotator.session`) turns their output into one undoable edit.

- over-segmentation: :func:`mesh_components` (connected components of a mesh, mapped to its points) and
  :func:`supervoxels` (k-means-like clustering on position + weighted normal),
- :func:`grow_region`: flood over the kNN graph while neighbouring normals differ by less than an angle,
- :func:`plane_side` and :func:`cut_mesh` (manifold3d): a cutting plane placed with a transform gizmo,
- :func:`propagate_seeds`: a few seed clicks per part → every point, by crease-aware geodesic distance,
- :func:`smooth_labels` (kNN majority) and :func:`fill_from_nearest`.
"""

from __future__ import annotations

import logging

import numpy as np

log = logging.getLogger(__name__)


def knn(points: np.ndarray, k: int) -> tuple[np.ndarray, np.ndarray]:
    """k nearest neighbours of every point (itself excluded).

    Returns
    -------
    distances : (N, k) float32
    indices : (N, k) int64
    """
    from scipy.spatial import cKDTree

    k = int(min(k, max(len(points) - 1, 1)))
    dist, idx = cKDTree(points).query(points, k=k + 1, workers=-1)
    return dist[:, 1:].astype(np.float32), idx[:, 1:].astype(np.int64)


def estimate_normals(points: np.ndarray, k: int = 16) -> np.ndarray:
    """(N, 3) float32 unit normals of each point's k-neighbourhood plane (PCA, Open3D), unoriented."""
    import open3d as o3d

    cloud = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(np.asarray(points, dtype=np.float64)))
    cloud.estimate_normals(o3d.geometry.KDTreeSearchParamKNN(int(k)))
    return np.asarray(cloud.normals, dtype=np.float32)


def mesh_components(mesh, point_faces: np.ndarray) -> np.ndarray:
    """(N,) int64 segment id per point = connected component of its face (vertices merged by position)."""
    import trimesh

    merged = trimesh.Trimesh(np.asarray(mesh.vertices), np.asarray(mesh.faces), process=False)
    merged.merge_vertices()
    face_comp = trimesh.graph.connected_component_labels(merged.face_adjacency, node_count=len(merged.faces))
    return np.asarray(face_comp, dtype=np.int64)[np.asarray(point_faces, dtype=np.int64)]


def supervoxels(points: np.ndarray, normals: np.ndarray | None, num_segments: int = 300,
                normal_weight: float = 0.5, iterations: int = 5, seed: int = 0) -> np.ndarray:
    """(N,) int64 segment ids: Lloyd iterations on ``[xyz, w · s · normal]`` (s = object size).

    Seeds are spread by farthest-point-like voxel sampling; assignments use a KD-tree, so this is
    O(N log K) per iteration. Unoriented normals are sign-aligned to the seed's normal.
    """
    from scipy.spatial import cKDTree

    points = np.asarray(points, dtype=np.float64)
    n = len(points)
    k = int(min(num_segments, n))
    if k <= 1:
        return np.zeros(n, dtype=np.int64)
    size = float(np.linalg.norm(points.max(axis=0) - points.min(axis=0))) or 1.0
    rng = np.random.default_rng(seed)
    # voxel grid sampling: one seed per occupied voxel, the grid refined until about k voxels are occupied
    # (a surface occupies far fewer voxels than the volume around it)
    voxel = size / np.cbrt(k)
    for _ in range(12):
        keys = np.floor((points - points.min(axis=0)) / voxel).astype(np.int64)
        _, first = np.unique(keys, axis=0, return_index=True)
        if len(first) >= k:
            break
        voxel *= 0.75
    seeds = first if len(first) <= k else rng.choice(first, size=k, replace=False)
    use_normals = normals is not None and normal_weight > 0
    feats = points
    if use_normals:
        feats = np.hstack([points, normal_weight * size * 0.1 * np.asarray(normals, dtype=np.float64)])
    centres = feats[seeds]
    labels = np.zeros(n, dtype=np.int64)
    for _ in range(iterations):
        if use_normals:  # unoriented normals: flip to agree with the nearest centre's normal
            _, near = cKDTree(centres[:, :3]).query(points, workers=-1)
            sign = np.sign(np.einsum("ij,ij->i", feats[:, 3:], centres[near, 3:]))
            sign[sign == 0] = 1
            f = feats.copy()
            f[:, 3:] *= sign[:, None]
        else:
            f = feats
        _, labels = cKDTree(centres).query(f, workers=-1)
        counts = np.bincount(labels, minlength=len(centres))
        sums = np.zeros_like(centres)
        np.add.at(sums, labels, f)
        keep = counts > 0
        centres = sums[keep] / counts[keep, None]
    _, labels = np.unique(labels, return_inverse=True)
    return labels.astype(np.int64)


def _normal_graph(points: np.ndarray, normals: np.ndarray, k: int, max_angle_deg: float,
                  oriented: bool, knn_idx: np.ndarray | None = None):
    from scipy.sparse import coo_matrix

    idx = knn(points, k)[1] if knn_idx is None else knn_idx
    n = len(points)
    rows = np.repeat(np.arange(n), idx.shape[1])
    cols = idx.ravel()
    cos = np.einsum("ij,ij->i", normals[rows], normals[cols])
    if not oriented:
        cos = np.abs(cos)
    keep = cos >= np.cos(np.deg2rad(max_angle_deg))
    return coo_matrix((np.ones(int(keep.sum()), dtype=np.int8), (rows[keep], cols[keep])), shape=(n, n)).tocsr()


def grow_region(points: np.ndarray, normals: np.ndarray, seed_index: int, max_angle_deg: float = 20.0,
                k: int = 10, eligible: np.ndarray | None = None, oriented: bool = True,
                knn_idx: np.ndarray | None = None) -> np.ndarray:
    """(N,) bool: points reachable from ``seed_index`` over kNN edges whose normals differ by < angle.

    ``eligible`` limits the flood (e.g. not hidden, not locked); ``oriented=False`` for PCA normals;
    ``knn_idx`` (N, k) reuses neighbours computed before (the session caches them).
    """
    from scipy.sparse.csgraph import connected_components

    graph = _normal_graph(points, normals, k, max_angle_deg, oriented, knn_idx)
    if eligible is not None:
        keep = np.asarray(eligible, dtype=bool)
        keep = keep.copy()
        keep[seed_index] = True
        graph = graph.multiply(keep[:, None]).multiply(keep[None, :]).tocsr()
    _, comp = connected_components(graph, directed=False)
    return comp == comp[seed_index]


def plane_side(points: np.ndarray, origin, normal) -> np.ndarray:
    """(N,) bool: points on the side the plane normal points to (``(p - origin) · normal > 0``)."""
    normal = np.asarray(normal, dtype=np.float64)
    normal = normal / np.linalg.norm(normal)
    return (np.asarray(points, dtype=np.float64) - np.asarray(origin, dtype=np.float64)) @ normal > 0


def cut_mesh(vertices: np.ndarray, faces: np.ndarray, origin, normal) -> tuple[np.ndarray, np.ndarray] | None:
    """The part of a closed mesh on the normal's side of the plane, capped (manifold3d), for previews.

    Returns ``(vertices (V, 3) float32, faces (F, 3) int32)``, or None when the mesh is not a manifold
    solid (open or self-intersecting) — the point test :func:`plane_side` still works then.
    """
    import manifold3d

    normal = np.asarray(normal, dtype=np.float64)
    normal = normal / np.linalg.norm(normal)
    try:
        solid = manifold3d.Manifold(manifold3d.Mesh(vert_properties=np.asarray(vertices, dtype=np.float32),
                                                    tri_verts=np.asarray(faces, dtype=np.uint32)))
    except Exception as exc:  # manifold3d raises on malformed input
        log.debug("manifold3d rejected the mesh: %s", exc)
        return None
    if solid.status() != manifold3d.Error.NoError or solid.is_empty():
        return None
    piece = solid.trim_by_plane(tuple(normal), float(np.dot(normal, origin))).to_mesh()
    return np.asarray(piece.vert_properties[:, :3], dtype=np.float32), np.asarray(piece.tri_verts, dtype=np.int32)


def merge_close_vertices(vertices: np.ndarray, faces: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Weld duplicated vertices (PLY exports often split them) so manifold3d sees a closed surface."""
    import trimesh

    m = trimesh.Trimesh(np.asarray(vertices), np.asarray(faces), process=False)
    m.merge_vertices()
    return np.asarray(m.vertices), np.asarray(m.faces)


def cluster_vertices(vertices: np.ndarray, faces: np.ndarray, max_faces: int) -> tuple[np.ndarray, np.ndarray]:
    """A coarse copy of a triangle mesh with at most ``max_faces`` faces, by vertex clustering: vertices in
    one cell of a cubic grid merge into their mean, faces that collapse are dropped, duplicates kept once.

    ``vertices`` (V, 3) float, ``faces`` (F, 3) int. Returns ``(vertices (V', 3) float32, faces (F', 3) int32)``.
    The surface moves by less than one cell (concavities stay, unlike a convex hull: a dense scan that is
    nearly convex has a hull as dense as itself). The cell starts at the mean edge length × sqrt(F /
    max_faces) and grows until the face count fits. Used for the invisible gesture proxy of dense scans.
    """
    v = np.asarray(vertices, dtype=np.float64)
    f = np.asarray(faces, dtype=np.int64)
    if len(f) <= max_faces:
        return v.astype(np.float32), f.astype(np.int32)
    sample = f[:: max(1, len(f) // 20_000)]
    edge = float(np.linalg.norm(v[sample[:, 0]] - v[sample[:, 1]], axis=1).mean()) or 1e-6
    cell_size = edge * np.sqrt(len(f) / max_faces)
    lo = v.min(axis=0)
    cell_size = max(cell_size, float((v.max(axis=0) - lo).max()) / (2**21 - 2))
    for _ in range(12):
        cells = np.floor((v - lo) / cell_size).astype(np.int64)  # < 2^21 per axis: one int64 key per cell
        _, cluster = np.unique((cells[:, 0] << 42) | (cells[:, 1] << 21) | cells[:, 2], return_inverse=True)
        num = int(cluster.max()) + 1
        count = np.bincount(cluster, minlength=num).astype(np.float64)
        coarse = np.stack([np.bincount(cluster, weights=v[:, j], minlength=num) for j in range(3)], axis=1)
        coarse /= count[:, None]
        g = cluster[f]
        g = g[(g[:, 0] != g[:, 1]) & (g[:, 1] != g[:, 2]) & (g[:, 0] != g[:, 2])]
        key = np.sort(g, axis=1)  # a face once, whatever its winding
        if num < 2_000_000:  # num³ fits in an int64
            _, first = np.unique((key[:, 0] * num + key[:, 1]) * num + key[:, 2], return_index=True)
        else:
            _, first = np.unique(key, axis=0, return_index=True)
        g = g[np.sort(first)]
        if len(g) <= max_faces:
            used, remap = np.unique(g, return_inverse=True)
            return coarse[used].astype(np.float32), remap.reshape(-1, 3).astype(np.int32)
        cell_size *= np.sqrt(len(g) / max_faces) * 1.05
    raise ValueError(f"cluster_vertices: could not reduce {len(f):,} faces to {max_faces:,}")


def propagate_seeds(points: np.ndarray, normals: np.ndarray | None, seeds: np.ndarray, seed_labels: np.ndarray,
                    k: int = 10, crease_weight: float = 20.0, oriented: bool = False,
                    concave_weight: float = 200.0) -> np.ndarray:
    """(N,) int16 labels: each point takes the label of its geodesically nearest seed.

    Geodesics run over the symmetric kNN graph; an edge costs its length × (1 + crease_weight ·
    (1 − |n_i · n_j|)), so fronts slow down at creases where parts usually meet. With ``oriented`` normals
    (mesh samples) the term is (1 − n_i · n_j), so touching surfaces that face each other are far apart, and
    an edge across a concave crease (normals turning towards each other by > 20°: where glued parts meet)
    costs ``concave_weight`` times more, so a front does not leak from one part into the next.
    Points not connected to any seed get 0.
    """
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import dijkstra

    seeds = np.asarray(seeds, dtype=np.int64)
    seed_labels = np.asarray(seed_labels, dtype=np.int16)
    n = len(points)
    out = np.zeros(n, dtype=np.int16)
    if seeds.size == 0:
        return out
    dist, idx = knn(points, k)
    rows = np.repeat(np.arange(n), idx.shape[1])
    cols = idx.ravel()
    w = dist.ravel().astype(np.float64) + 1e-9
    if normals is not None:
        cos = np.einsum("ij,ij->i", normals[rows], normals[cols]).astype(np.float64)
        w *= 1.0 + crease_weight * (1.0 - (cos if oriented else np.abs(cos)))
        if oriented:  # a concave crease (the normals turn towards each other) is where glued parts meet
            d = points[rows].astype(np.float64) - points[cols].astype(np.float64)
            valley = (np.einsum("ij,ij->i", normals[rows] - normals[cols], d) < 0) & (cos < np.cos(np.deg2rad(20.0)))
            w[valley] *= concave_weight
    graph = coo_matrix((np.concatenate([w, w]), (np.concatenate([rows, cols]), np.concatenate([cols, rows]))),
                       shape=(n, n)).tocsr()
    d, _, sources = dijkstra(graph, directed=False, indices=seeds, min_only=True, return_predecessors=True)
    reached = np.isfinite(d) & (sources >= 0)
    label_of_seed = np.zeros(n, dtype=np.int16)
    label_of_seed[seeds] = seed_labels
    out[reached] = label_of_seed[sources[reached]]
    return out


def smooth_labels(points: np.ndarray, labels: np.ndarray, k: int = 8, include_unlabelled: bool = False) -> np.ndarray:
    """(N,) int16 labels after a kNN majority vote (the point itself votes too; ties keep the current label).

    Unlabelled neighbours do not vote unless ``include_unlabelled``; unlabelled points stay unlabelled.
    """
    labels = np.asarray(labels, dtype=np.int16)
    n = len(labels)
    if n < 2:
        return labels.copy()
    _, idx = knn(points, k)
    votes_of = np.concatenate([labels[:, None], labels[idx]], axis=1).astype(np.int64)  # (N, k+1)
    num = int(labels.max()) + 1
    counts = np.zeros((n, num), dtype=np.int32)
    np.add.at(counts, (np.repeat(np.arange(n), votes_of.shape[1]), votes_of.ravel()), 1)
    if not include_unlabelled:
        counts[:, 0] = 0
    best = counts.argmax(axis=1)
    current = counts[np.arange(n), labels.astype(np.int64)]
    keep = current >= counts[np.arange(n), best]
    out = np.where(keep, labels, best).astype(np.int16)
    out[labels == 0] = 0
    return out


def fill_from_nearest(points: np.ndarray, labels: np.ndarray) -> np.ndarray:
    """(N,) int16 labels where every unlabelled point takes the label of the nearest labelled one."""
    from scipy.spatial import cKDTree

    labels = np.asarray(labels, dtype=np.int16)
    out = labels.copy()
    done = labels > 0
    if not done.any() or done.all():
        return out
    _, near = cKDTree(points[done]).query(points[~done], workers=-1)
    out[~done] = labels[done][near]
    return out
