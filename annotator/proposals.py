"""Part proposals from geometry alone: split an object's annotation points into K regions.

Method (a locally-convex-connected-patches decomposition, after Stein et al., "Object partitioning using
local convexity", CVPR 2014, on the annotation points instead of supervoxels):

1. a symmetric kNN graph over the points (k = :data:`KNN`);
2. every edge is classified *concave* when the two normals turn towards each other across it
   (``(n_i - n_j) · (p_i - p_j) < 0``) by more than ``concave_deg``; parts made by gluing primitives
   (a handle on a mug, a cap on a bottle, a chuck on a drill) meet along such concave creases, while a
   part's own edges (a box edge, a cylinder rim) are convex;
3. the points touching a concave edge are set aside as *boundary* (one stray kNN edge across a seam
   would otherwise join two parts); connected components over the edges between non-boundary points are
   the patches, and patches below ``min_fraction`` of the points are dropped to the boundary;
4. boundary points go to the geodesically nearest patch (crease-aware, :func:`assists.propagate_seeds`);
5. while there are more than ``num_parts + extra`` regions, the two with the strongest contact (kNN edges
   between them relative to the smaller one's size) are merged. Fewer regions than parts stay: a part
   that meets its neighbour without a crease (a mug's rim on its body) needs a plane cut or the brush.

Needs oriented normals (mesh samples carry face normals); for point clouds with PCA normals the concavity
test is replaced by a plain normal-angle test (``oriented=False``). The user then names the regions
(click a region, press Shift+k) or merges them (name two regions alike).
"""

from __future__ import annotations

import numpy as np
from rgtools.annotator.assists import knn

KNN = 10


def _edges(points: np.ndarray, k: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Unique undirected kNN edges ``(i, j, length)`` with i < j."""
    dist, idx = knn(points, k)
    n = len(points)
    i = np.repeat(np.arange(n), idx.shape[1])
    j = idx.ravel()
    lo, hi = np.minimum(i, j), np.maximum(i, j)
    key = np.unique(lo * n + hi)
    a, b = key // n, key % n
    length = np.linalg.norm(points[a] - points[b], axis=1)
    return a, b, length


def concave_edges(points: np.ndarray, normals: np.ndarray, a: np.ndarray, b: np.ndarray, concave_deg: float,
                  oriented: bool) -> np.ndarray:
    """(E,) bool: edges across a crease where the surface folds inwards (or any crease when not ``oriented``)."""
    na, nb = normals[a].astype(np.float64), normals[b].astype(np.float64)
    cos = np.einsum("ij,ij->i", na, nb)
    if not oriented:
        return np.abs(cos) < np.cos(np.deg2rad(concave_deg))
    d = points[a].astype(np.float64) - points[b].astype(np.float64)
    converge = np.einsum("ij,ij->i", na - nb, d) < 0  # normals point towards each other: a valley
    return converge & (cos < np.cos(np.deg2rad(concave_deg)))


def _components(n: int, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components

    g = coo_matrix((np.ones(len(a), dtype=np.int8), (a, b)), shape=(n, n))
    _, comp = connected_components(g, directed=False)
    return comp.astype(np.int64)


def _contact(labels: np.ndarray, a: np.ndarray, b: np.ndarray, num: int) -> np.ndarray:
    """(R, R) number of kNN edges between every pair of regions (symmetric, zero diagonal)."""
    la, lb = labels[a], labels[b]
    cross = la != lb
    m = np.zeros((num, num), dtype=np.int64)
    np.add.at(m, (la[cross], lb[cross]), 1)
    return m + m.T


def _relabel(labels: np.ndarray) -> np.ndarray:
    _, out = np.unique(labels, return_inverse=True)
    return out.astype(np.int64)


def propose_parts(points: np.ndarray, normals: np.ndarray, num_parts: int, *, oriented: bool = True,
                  concave_deg: float = 25.0, min_fraction: float = 0.01, extra: int = 2) -> np.ndarray:
    """(N,) int64 region id per point, at most ``num_parts + extra`` regions; see the module doc.

    Parameters
    ----------
    points : (N, 3) float
        Annotation points, metres.
    normals : (N, 3) float
        Unit normals (outward when ``oriented``).
    num_parts : int
        The object's part count (regions beyond ``num_parts + extra`` are merged).
    """
    from rgtools.annotator.assists import propagate_seeds

    points = np.asarray(points, dtype=np.float64)
    normals = np.asarray(normals, dtype=np.float64)
    n = len(points)
    if n < 4:
        return np.zeros(n, dtype=np.int64)
    a, b, _ = _edges(points, KNN)
    concave = concave_edges(points, normals, a, b, concave_deg, oriented)
    boundary = np.zeros(n, dtype=bool)
    boundary[a[concave]] = True
    boundary[b[concave]] = True
    inner = ~boundary[a] & ~boundary[b]
    comp = _components(n, a[inner], b[inner])
    comp[boundary] = -1
    ids, counts = np.unique(comp[comp >= 0], return_counts=True)
    comp[np.isin(comp, ids[counts < max(int(min_fraction * n), 2)])] = -1
    seeds = np.flatnonzero(comp >= 0)
    if seeds.size == 0:
        return np.zeros(n, dtype=np.int64)
    labels = propagate_seeds(points, normals, seeds, (_relabel(comp[seeds]) + 1).astype(np.int16),
                             oriented=oriented).astype(np.int64)
    labels = _relabel(labels)  # points no seed reaches (other islands) keep a region of their own (0 → first)
    sizes = np.bincount(labels)
    while len(sizes) > max(int(num_parts), 1) + extra:
        contact = _contact(labels, a, b, len(sizes)).astype(np.float64)
        strength = contact / np.sqrt(np.minimum.outer(sizes, sizes).clip(1))
        np.fill_diagonal(strength, -1.0)
        r, q = np.unravel_index(int(np.argmax(strength)), strength.shape)
        labels[labels == max(r, q)] = min(r, q)
        labels = _relabel(labels)
        sizes = np.bincount(labels)
    return labels


def best_assignment_accuracy(proposal: np.ndarray, truth: np.ndarray) -> tuple[float, dict[int, int]]:
    """Point accuracy when every proposal region is named after the true part most of its points carry.

    This is what naming each region once achieves (several regions may get the same part: a merge).
    Returns ``(accuracy, {region: part})``; ``truth`` uses 0 for unlabelled points, which count as errors.
    """
    proposal = np.asarray(proposal, dtype=np.int64)
    truth = np.asarray(truth, dtype=np.int64)
    num_r, num_p = int(proposal.max()) + 1, int(truth.max()) + 1
    confusion = np.zeros((num_r, num_p), dtype=np.int64)
    np.add.at(confusion, (proposal, truth), 1)
    naming = {r: int(np.argmax(confusion[r])) for r in range(num_r) if confusion[r].sum()}
    correct = sum(int(confusion[r, p]) for r, p in naming.items() if p > 0)
    return correct / max(len(truth), 1), naming
