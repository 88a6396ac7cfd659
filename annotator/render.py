"""Drawing one browser's scene: a point cloud per part, segments, selection and hover overlays, the
transparent gesture proxy and the camera framing.

- One point cloud per part plus one for unlabelled points, so hiding, isolating and recolouring a part
  are cheap. Unlabelled points are coloured by segment once segments exist (proposals in pastel hues,
  components / supervoxels in grey shades), so a user sees what a click will take.
- The selection is drawn as a **tint and an outline**: small yellow dots on the selected points (the part
  colour stays visible around them) and full-size yellow points on the selection's border. The hover
  preview (what a click at the pointer takes) uses the same style in cyan.
- A transparent proxy (the mesh itself, or a sphere around a point cloud) receives brush / lasso drags.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np
from rgtools.annotator.state import ClientState, View

#: Part colours (RGB 0–255), part k uses PALETTE[(k - 1) % len].
PALETTE = [(250, 82, 82), (34, 139, 230), (64, 192, 87), (250, 176, 5), (121, 80, 242), (21, 170, 191),
           (230, 73, 128), (253, 126, 20), (130, 201, 30), (190, 75, 219), (18, 184, 134), (76, 110, 245)]
UNLABELLED = (170, 170, 170)
SELECTED = (255, 230, 0)
HOVER = (0, 230, 255)
SCOPE = (255, 0, 255)  # the outline of a plane cut's scope
#: Meshes with more faces get a vertex-clustered copy of at most this many faces as the (invisible)
#: gesture proxy (:func:`~rgtools.annotator.assists.cluster_vertices`).
PROXY_MAX_FACES = 50_000
PROXY_FACES = 20_000
LIGHT = np.array([0.5, -0.7, 0.5]) / np.linalg.norm([0.5, -0.7, 0.5])


def part_color(k: int) -> tuple[int, int, int]:
    return UNLABELLED if k == 0 else PALETTE[(k - 1) % len(PALETTE)]


def lambert(normals: np.ndarray) -> np.ndarray:
    """(N,) float32 brightness in [0.35, 1] from a fixed light (two-sided, so unoriented normals work)."""
    return (0.35 + 0.65 * np.abs(np.asarray(normals, dtype=np.float32) @ LIGHT.astype(np.float32))).astype(np.float32)


def shade(color: tuple[int, int, int] | np.ndarray, brightness: np.ndarray) -> np.ndarray:
    """(N, 3) uint8 colours: ``color`` (3,) or (N, 3) scaled by ``brightness`` (N,)."""
    c = np.asarray(color, dtype=np.float32)
    out = brightness[:, None] * c if c.ndim == 2 else np.outer(brightness, c)
    return np.clip(out, 0, 255).astype(np.uint8)


def segment_colors(segments: np.ndarray, method: str | None) -> np.ndarray:
    """(S, 3) float32 colour per segment id: pastel hues for proposals, grey shades otherwise."""
    num = int(segments.max()) + 1 if segments.size else 0
    ids = np.arange(num)
    if method == "proposals":
        hue = (ids * 0.618034 + 0.1) % 1.0  # golden-ratio hues: neighbours differ
        rgb = np.stack([np.abs(hue * 6 - 3) - 1, 2 - np.abs(hue * 6 - 2), 2 - np.abs(hue * 6 - 4)], axis=1)
        rgb = np.clip(rgb, 0, 1)
        return (0.45 * 170 + 0.55 * 255 * rgb).astype(np.float32)
    grey = 120 + 100 * ((ids * 7919) % 11) / 10.0  # scattered shades so adjacent segments differ
    return np.repeat(grey[:, None], 3, axis=1).astype(np.float32)


def default_point_size(points: np.ndarray, sample: int = 20_000) -> float:
    """A rendered point size (metres) that closes the gaps between neighbouring points: 3 × the median
    nearest-neighbour distance, estimated on a random subset (on a surface the distance scales with
    1 / sqrt(density), so a subset's distance is rescaled by sqrt(m / N))."""
    from scipy.spatial import cKDTree

    pts = np.asarray(points, dtype=np.float64)
    n = len(pts)
    if n < 2:
        return 0.002
    m = min(n, sample)
    subset = pts if m == n else pts[np.random.default_rng(0).choice(n, size=m, replace=False)]
    dist, _ = cKDTree(subset).query(subset[: min(m, 2000)], k=2)
    return float(max(np.median(dist[:, 1]) * np.sqrt(m / n) * 3.0, 1e-5))


def size(state: ClientState) -> float:
    """Rendered point size in metres (the session's default × the View slider)."""
    scale = float(state.ui.point_size.value) if state.ui is not None else 1.0
    return float(state.session.point_size * scale)


def draw_object(state: ClientState, bind: Callable[[Callable], Any], on_brush: Callable, on_lasso: Callable) -> None:
    """(Re)draw every part cloud, the proxy and the overlays of the open object."""
    for handle in state.clouds.values():
        handle.remove()
    state.clouds = {}
    if state.proxy is not None:
        state.proxy.remove()
        state.proxy = None
    s = state.session
    labels = s.obj.point_labels
    for k in range(len(s.obj.parts) + 1):
        draw_part(state, k, labels)
    if not s.read_only:
        state.proxy = add_proxy(state, bind, on_brush, on_lasso)
    draw_selection(state)


def draw_part(state: ClientState, k: int, labels: np.ndarray) -> None:
    s = state.session
    old = state.clouds.pop(k, None)
    if old is not None:
        old.remove()
    members = labels == k
    if not members.any():
        return
    brightness = state.shading[members] if state.shading is not None else np.ones(int(members.sum()), np.float32)
    if k == 0 and s.segments is not None:
        colors = shade(segment_colors(s.segments, s.segments_method)[s.segments[members]], brightness)
    else:
        colors = shade(part_color(k), brightness)
    state.clouds[k] = state.client.scene.add_point_cloud(
        f"/object/part_{k}", s.obj.points[members], colors, point_size=size(state),
        point_shape="circle", precision="float32", visible=k not in s.hidden)


def redraw_labels(state: ClientState, before: np.ndarray) -> None:
    """Resend only the clouds of parts whose membership changed."""
    labels = state.session.obj.point_labels
    changed = before != labels
    touched = set(np.unique(before[changed]).tolist()) | set(np.unique(labels[changed]).tolist())
    for k in sorted(touched):
        draw_part(state, int(k), labels)
    draw_selection(state)


def _mask_clouds(state: ClientState, name: str, mask: np.ndarray, color: tuple[int, int, int], *,
                 tint: bool = True) -> list[Any]:
    """A tint (small dots) inside ``mask`` (unless ``tint`` is False) and an outline (full-size points) on
    its border."""
    s = state.session
    idx = np.flatnonzero(mask)
    if idx.size == 0:
        return []
    nbrs = s.neighbours()
    border = idx[~mask[nbrs[idx]].all(axis=1)]
    inner = np.setdiff1d(idx, border, assume_unique=True)
    scene = state.client.scene
    out = []
    if inner.size and tint:
        out.append(scene.add_point_cloud(f"{name}/tint", s.obj.points[inner], color, point_size=size(state) * 0.55,
                                         point_shape="circle", precision="float32"))
    if border.size:
        out.append(scene.add_point_cloud(f"{name}/outline", s.obj.points[border], color,
                                         point_size=size(state) * 1.25, point_shape="circle", precision="float32"))
    return out


def draw_selection(state: ClientState) -> None:
    s = state.session
    for handle in state.overlay:
        handle.remove()
    state.overlay = _mask_clouds(state, "/selection", s.selection, SELECTED)
    seeds, state.seeds_cloud = state.seeds_cloud, None
    if seeds is not None:
        seeds.remove()
    if s.seeds:
        ids = np.fromiter(s.seeds.keys(), dtype=np.int64)
        colors = np.array([part_color(s.seeds[i]) for i in ids], dtype=np.uint8)
        state.seeds_cloud = state.client.scene.add_point_cloud(
            "/seeds", s.obj.points[ids], colors, point_size=size(state) * 4, point_shape="diamond",
            precision="float32")
    if state.ui is not None:
        state.ui.selected.content = f"**{int(s.selection.sum()):,} selected** · {state.mode} mode · {state.click_tool} tool"


def draw_hover(state: ClientState, mask: np.ndarray | None) -> None:
    """Show (or clear, with None) what a click at the pointer would take."""
    for handle in state.hover_handles:
        handle.remove()
    state.hover_handles = [] if mask is None else _mask_clouds(state, "/hover", mask, HOVER)


def draw_plane_preview(state: ClientState, side: np.ndarray, scope: np.ndarray | None) -> None:
    """A plane cut's preview: the side *Select side* takes (``side`` (N,) bool, cyan as the hover preview)
    and, when the cut is limited to a ``scope`` (N,) bool, that scope's outline in magenta."""
    draw_hover(state, side)
    if scope is not None:
        state.hover_handles += _mask_clouds(state, "/hover/scope", scope, SCOPE, tint=False)


def add_proxy(state: ClientState, bind: Callable[[Callable], Any], on_brush: Callable, on_lasso: Callable):
    """Transparent mesh that receives brush (Alt) and lasso (Ctrl+Alt) drags."""
    s = state.session
    mesh = s.mesh()
    if mesh is not None:
        # a dense scan: sending every face for an invisible target costs seconds, and its convex hull (nearly
        # convex scans) can be as dense as the scan itself; a clustered copy keeps the shape with few faces
        vertices, faces = s.proxy_mesh(PROXY_MAX_FACES, PROXY_FACES)
    else:
        import trimesh

        lo, hi = s.obj.points.min(axis=0), s.obj.points.max(axis=0)
        sphere = trimesh.creation.icosphere(subdivisions=2, radius=float(np.linalg.norm(hi - lo)) * 0.55)
        vertices = (sphere.vertices + (lo + hi) / 2).astype(np.float32)
        faces = sphere.faces.astype(np.int32)
    proxy = state.client.scene.add_mesh_simple("/proxy", vertices, faces, opacity=0.0, side="double",
                                               color=(255, 255, 255))
    proxy.on_drag("left", modifier="alt")(bind(on_brush))
    proxy.on_drag("left", modifier="cmd/ctrl+alt")(bind(on_lasso))
    return proxy


def frame_camera(state: ClientState, view: View = "Front") -> None:
    pts = state.session.obj.points
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    centre = (lo + hi) / 2
    radius = float(np.linalg.norm(hi - lo)) / 2 or 0.1
    direction = {"Front": (0.0, -1.0, 0.45), "Top": (0.0, -0.01, 1.0), "Side": (1.0, 0.0, 0.3)}[view]
    d = np.asarray(direction) / np.linalg.norm(direction)
    cam = state.client.camera
    cam.up_direction = (0.0, 0.0, 1.0)
    cam.position = tuple(centre + d * radius * 2.6)  # position first: it drags look_at along
    cam.look_at = tuple(centre)
