"""rgtools.grasps: known values of the format document, geometric invariants, and naive references."""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from rgtools import grasps as G
from rgtools.errors import ConfigError, DataError

finite = st.floats(-10, 10, allow_nan=False, width=64)
angle_values = st.floats(-20, 20, allow_nan=False, width=64)
FAST = settings(max_examples=40, deadline=None)


def random_rotations(n: int, rng: np.random.Generator) -> np.ndarray:
    q, r = np.linalg.qr(rng.normal(size=(n, 3, 3)))
    q = q * np.sign(np.diagonal(r, axis1=1, axis2=2))[:, None, :]
    q[np.linalg.det(q) < 0, :, 0] *= -1
    return q


def random_pose(rng: np.random.Generator) -> np.ndarray:
    pose = np.eye(4)
    pose[:3, :3] = random_rotations(1, rng)[0]
    pose[:3, 3] = rng.uniform([-0.2, -0.2, 0.4], [0.2, 0.2, 0.8])
    return pose


def make_grasps(n: int, rng: np.random.Generator, top_down: bool = False) -> np.ndarray:
    towards = rng.normal(size=(n, 3))
    if top_down:
        towards = np.array([0.0, 0.0, 1.0]) + 0.03 * towards
    g = np.zeros((n, G.GRASP_ARRAY_LEN), dtype=np.float32)
    g[:, G.SCORE] = rng.choice(1.1 - G.FRICTION_LADDER, n)
    g[:, G.WIDTH] = rng.uniform(0.01, 0.1, n)
    g[:, G.HEIGHT] = G.GRASP_HEIGHT
    g[:, G.DEPTH] = rng.choice(G.DEPTHS, n)
    g[:, G.ROTATION] = G.viewpoint_to_matrix(towards, rng.uniform(0, np.pi, n)).reshape(-1, 9)
    g[:, G.TRANSLATION] = rng.uniform([-0.2, -0.2, 0.4], [0.2, 0.2, 0.8], (n, 3))
    g[:, G.OBJECT_ID] = rng.integers(0, 5, n)
    return g


def tiny_label(num_points: int, rng: np.random.Generator, on_grid: bool = True) -> SimpleNamespace:
    shape = (num_points, G.NUM_VIEWS, G.NUM_ANGLES, G.NUM_DEPTHS)
    offsets = np.empty((*shape, 3), dtype=np.float32)
    offsets[..., 0] = G.ANGLES[None, None, :, None]
    offsets[..., 1] = G.DEPTHS[None, None, None, :]
    offsets[..., 2] = rng.uniform(0.01, 0.1, shape)
    if not on_grid:  # a few entries with angles off the k·π/12 grid
        flat = offsets.reshape(-1, 3)
        flat[rng.choice(len(flat), 200, replace=False), 0] = rng.uniform(0, 2 * np.pi, 200)
    scores = rng.choice(
        np.array([-1.0, 0.1, 0.2, 0.4, 0.6, 1.0], np.float32), shape, p=[0.5, 0.1, 0.1, 0.1, 0.1, 0.1]
    )
    points = rng.uniform(-0.05, 0.05, (num_points, 3)).astype(np.float32)
    return SimpleNamespace(points=points, offsets=offsets, scores=scores)


def naive_object_grasps(label, pose, collision, thresh, obj_id):
    """graspnetAPI loadGrasp written as a loop over every label entry."""
    views = G.generate_views(G.NUM_VIEWS)
    rows = []
    for p, v, a, d in np.ndindex(label.scores.shape):
        mu = label.scores[p, v, a, d]
        if not (0 < mu <= thresh) or (collision is not None and collision[p, v, a, d]):
            continue
        theta, depth, width = label.offsets[p, v, a, d]
        x = -views[v] / np.linalg.norm(views[v])
        y = np.array([-x[1], x[0], 0.0])
        y = np.array([0.0, 1.0, 0.0]) if np.linalg.norm(y) == 0 else y / np.linalg.norm(y)
        z = np.cross(x, y)
        r1 = np.array([[1, 0, 0], [0, np.cos(theta), -np.sin(theta)], [0, np.sin(theta), np.cos(theta)]])
        rotation = pose[:3, :3] @ np.stack([x, y, z], axis=1) @ r1
        t = pose[:3, :3] @ label.points[p] + pose[:3, 3]
        rows.append(np.r_[1.1 - mu, width, 0.02, depth, rotation.ravel(), t, obj_id])
    return np.array(rows).reshape(-1, 17)


# --- views and rotations ---------------------------------------------------------------------------------


def test_views_known_values():
    views = G.generate_views()
    assert views.shape == (300, 3)
    np.testing.assert_allclose(views[0], [0.081582, 0, -0.996667], atol=1e-6)
    np.testing.assert_allclose(views[1], [-0.104019, -0.095290, -0.990000], atol=1e-6)
    np.testing.assert_allclose(np.linalg.norm(views, axis=1), 1.0, atol=1e-12)


def test_rotation_known_values():
    r = G.viewpoint_to_matrix(np.array([[0.0, 0.0, 1.0]]), np.zeros(1))
    assert r.dtype == np.float32
    np.testing.assert_allclose(r[0], [[0, 0, -1], [0, 1, 0], [1, 0, 0]], atol=1e-7)
    v0 = G.generate_views()[:1]
    r = G.viewpoint_to_matrix(-v0, np.zeros(1))
    expected = [[-0.081582, 0, 0.996667], [0, -1, 0], [0.996667, 0, 0.081582]]
    np.testing.assert_allclose(r[0], expected, atol=1e-6)


@FAST
@given(
    towards=arrays(np.float64, (8, 3), elements=finite).filter(
        lambda a: (np.linalg.norm(a, axis=1) > 1e-3).all()
    ),
    angles=arrays(np.float64, (8,), elements=angle_values),
)
def test_rotations_are_proper_and_approach_is_towards(towards, angles):
    r = G.viewpoint_to_matrix(towards, angles).astype(np.float64)
    np.testing.assert_allclose(r @ r.transpose(0, 2, 1), np.broadcast_to(np.eye(3), r.shape), atol=1e-5)
    np.testing.assert_allclose(np.linalg.det(r), 1.0, atol=1e-5)
    unit = towards / np.linalg.norm(towards, axis=1, keepdims=True)
    np.testing.assert_allclose(r[:, :, 0], unit, atol=1e-6)
    # the in-plane angle turns the closing axis about the approach by θ from its θ = 0 position
    r0 = G.viewpoint_to_matrix(towards, np.zeros(8)).astype(np.float64)
    cos = np.sum(r0[:, :, 1] * r[:, :, 1], axis=1)
    np.testing.assert_allclose(cos, np.cos(angles), atol=1e-5)


def test_vertical_approach_uses_y_axis():
    r = G.viewpoint_to_matrix(np.array([[0.0, 0.0, -2.0], [0.0, 0.0, 3.0]]), np.array([0.3, 0.0]))
    np.testing.assert_allclose(np.linalg.det(r), 1.0, atol=1e-6)
    np.testing.assert_allclose(r[1, :, 1], [0, 1, 0], atol=1e-7)


def test_template_rotations_match_direct_computation():
    templates = G.template_rotations()
    assert templates.shape == (300, 12, 3, 3) and templates.dtype == np.float32
    assert not templates.flags.writeable
    assert G.template_rotations() is templates  # cached
    views = G.generate_views()
    v, a = np.meshgrid(np.arange(300), np.arange(12), indexing="ij")
    direct = G.viewpoint_to_matrix(-views[v.ravel()], G.ANGLES[a.ravel()]).reshape(300, 12, 3, 3)
    np.testing.assert_allclose(templates, direct, atol=1e-7)


def test_rotation_angles():
    rng = np.random.default_rng(3)
    r = random_rotations(5, rng)
    np.testing.assert_allclose(G.rotation_angles(r, r), 0, atol=1e-6)
    theta = rng.uniform(0, np.pi, 5)
    rx = np.zeros((5, 3, 3))
    rx[:, 0, 0] = 1
    rx[:, 1, 1] = rx[:, 2, 2] = np.cos(theta)
    rx[:, 2, 1], rx[:, 1, 2] = np.sin(theta), -np.sin(theta)
    np.testing.assert_allclose(G.rotation_angles(r, r @ rx), theta, atol=1e-6)


def test_grid_constants():
    np.testing.assert_allclose(G.ANGLES, np.arange(12) * np.pi / 12)
    np.testing.assert_allclose(G.DEPTHS, [0.01, 0.02, 0.03, 0.04])
    np.testing.assert_allclose(G.FRICTION_LADDER, np.arange(1, 11) / 10)
    assert G.ROTATION == slice(4, 13) and G.TRANSLATION == slice(13, 16) and G.OBJECT_ID == 16


# --- camera -----------------------------------------------------------------------------------------------


def test_camera_matrix():
    np.testing.assert_allclose(G.camera_matrix("kinect")[0, 0], 631.54864502)
    np.testing.assert_allclose(G.camera_matrix("realsense", hardcoded_intrinsics=True)[1, 2], 349.62)
    with pytest.raises(ConfigError, match="camera"):
        G.camera_matrix("webcam")
    with pytest.raises(ConfigError, match="camera name"):
        G.camera_matrix(np.eye(3), hardcoded_intrinsics=True)
    with pytest.raises(ValueError, match=r"\(3, 3\)"):
        G.camera_matrix(np.eye(4))


@FAST
@given(
    xy=arrays(np.float64, (6, 2), elements=st.floats(-1, 1)),
    z=arrays(np.float64, (6,), elements=st.floats(0.1, 3)),
    camera=st.sampled_from(["kinect", "realsense"]),
)
def test_projection_back_projection_identity(xy, z, camera):
    points = np.column_stack([xy, z])
    uv = G.project_points(points, camera)
    np.testing.assert_allclose(G.pixels_to_points(uv, z, camera), points, atol=1e-9)


def test_depth_to_points_projects_back_to_its_pixel():
    K = G.camera_matrix("kinect")
    rng = np.random.default_rng(0)
    depth = rng.integers(0, 2000, (36, 64)).astype(np.uint16)
    points = G.depth_to_points(depth, K)
    assert points.shape == (36, 64, 3) and points.dtype == np.float32
    np.testing.assert_allclose(points[..., 2], depth / 1000.0, rtol=1e-6)
    valid = depth > 0
    uv = G.project_points(points[valid].astype(np.float64), K)
    rows, cols = np.nonzero(valid)
    np.testing.assert_allclose(uv, np.column_stack([cols, rows]), atol=1e-3)
    assert np.isnan(G.project_points(np.array([[0.0, 0.0, 0.0]]), K)).all()


# --- angles and rect helpers -----------------------------------------------------------------------------


@FAST
@given(theta=angle_values, k=st.integers(-5, 5))
def test_wrap_angle_range_and_period(theta, k):
    w = G.wrap_angle(theta)
    assert -np.pi / 2 < w <= np.pi / 2
    assert G.angle_difference(w, theta) < 1e-9
    assert G.angle_difference(G.wrap_angle(theta + k * np.pi), w) < 1e-9


@FAST
@given(a=angle_values, b=angle_values, k=st.integers(-3, 3))
def test_angle_difference_symmetric_and_periodic(a, b, k):
    d = G.angle_difference(a, b)
    assert 0 <= d <= np.pi / 2 + 1e-12
    assert abs(d - G.angle_difference(b, a)) < 1e-9
    assert abs(d - G.angle_difference(a + k * np.pi, b)) < 1e-9


def test_rect_from_center_angle_and_accessors():
    rects = G.rect_from_center_angle(
        [100, 200], [50, 60], [0.3, -1.2], [40, 20], [10, 5], score=0.7, obj_id=[3, 4]
    )
    assert rects.shape == (2, 7) and rects.dtype == np.float32
    np.testing.assert_allclose(G.rect_angles(rects), [0.3, -1.2], atol=1e-6)
    np.testing.assert_allclose(G.rect_widths(rects), [40, 20], atol=1e-4)
    corners = G.rect_corners(rects)
    assert corners.shape == (2, 4, 2)
    np.testing.assert_allclose(corners.mean(axis=1), rects[:, :2], atol=1e-4)
    edge = np.linalg.norm(corners - np.roll(corners, -1, axis=1), axis=2)  # 0–1, 1–2 (jaw), 2–3, 3–0 (jaw)
    np.testing.assert_allclose(edge, [[40, 10, 40, 10], [20, 5, 20, 5]], atol=1e-4)
    group = G.RectGraspGroup(rects)
    np.testing.assert_array_equal(group.object_ids, [3, 4])
    np.testing.assert_allclose(group.angles, [0.3, -1.2], atol=1e-6)


def rasterised_iou(a: np.ndarray, b: np.ndarray, step: float = 0.25) -> float:
    """IoU of two convex polygons by counting sample points (independent of the exact method)."""
    lo = np.minimum(a.min(axis=0), b.min(axis=0))
    hi = np.maximum(a.max(axis=0), b.max(axis=0))
    xs, ys = np.meshgrid(np.arange(lo[0], hi[0], step) + step / 2, np.arange(lo[1], hi[1], step) + step / 2)
    pts = np.column_stack([xs.ravel(), ys.ravel()])

    def inside(poly):
        edge = np.roll(poly, -1, axis=0) - poly
        rel = pts[:, None, :] - poly[None]
        side = edge[None, :, 0] * rel[..., 1] - edge[None, :, 1] * rel[..., 0]
        return np.all(side >= 0, axis=1) | np.all(side <= 0, axis=1)

    ia, ib = inside(a), inside(b)
    union = np.count_nonzero(ia | ib)
    return np.count_nonzero(ia & ib) / union if union else 0.0


rect_params = st.tuples(
    st.floats(20, 60), st.floats(20, 60), st.floats(-np.pi, np.pi), st.floats(2, 40), st.floats(2, 20)
)


@settings(max_examples=25, deadline=None)
@given(ra=rect_params, rb=rect_params)
def test_rect_iou_matches_rasterised_estimate_and_is_symmetric(ra, rb):
    a = G.rect_from_center_angle(*ra)
    b = G.rect_from_center_angle(*rb)
    iou = G.rect_iou(a, b)
    assert iou.shape == (1,)
    assert abs(iou[0] - G.rect_iou(b, a)[0]) < 1e-9
    assert 0 <= iou[0] <= 1
    step = min(0.25, min(ra[3], ra[4], rb[3], rb[4]) / 25)  # fine enough for the thinnest rectangle
    expected = rasterised_iou(G.rect_corners(a)[0], G.rect_corners(b)[0], step)
    assert abs(iou[0] - expected) < 0.03


def test_rect_iou_identical_disjoint_flipped_and_broadcast():
    rng = np.random.default_rng(1)
    rects = G.rect_from_center_angle(
        rng.uniform(0, 500, 20), rng.uniform(0, 500, 20), rng.uniform(-3, 3, 20), rng.uniform(5, 50, 20), 10.0
    )
    np.testing.assert_allclose(G.rect_iou(rects, rects), 1.0, atol=1e-9)
    flipped = rects.copy()
    flipped[:, 2:4] = 2 * rects[:, 0:2] - rects[:, 2:4]  # the other jaw: the same rectangle
    np.testing.assert_allclose(G.rect_iou(rects, flipped), 1.0, atol=1e-6)
    far = rects.copy()
    far[:, [0, 2]] += 1000
    np.testing.assert_array_equal(G.rect_iou(rects, far), 0.0)
    matrix = G.rect_iou(rects[:, None], rects[None, :5])
    assert matrix.shape == (20, 5)
    np.testing.assert_allclose(np.diagonal(matrix[:5]), 1.0, atol=1e-9)
    # an axis-aligned square against the same square shifted by half its side: IoU = 1/3
    square = G.rect_from_center_angle(10, 10, 0, 10, 10)
    shifted = G.rect_from_center_angle(15, 10, 0, 10, 10)
    np.testing.assert_allclose(G.rect_iou(square, shifted), 1 / 3, atol=1e-9)
    zero = G.rect_from_center_angle(10, 10, 0, 0, 10)
    np.testing.assert_array_equal(G.rect_iou(zero, square), 0.0)


# --- 6D <-> rect ----------------------------------------------------------------------------------------


def test_grasps_to_rects_key_points_and_filter():
    rng = np.random.default_rng(2)
    g = np.concatenate([make_grasps(50, rng, top_down=True), make_grasps(50, rng)])
    K = G.camera_matrix("kinect")
    rects, kept = G.grasps_to_rects(g, K)
    expected_kept = np.flatnonzero(g[:, G.ROTATION][:, 6] > 0.99)  # R[2, 0]
    np.testing.assert_array_equal(kept, expected_kept)
    assert rects.dtype == np.float32 and rects.shape == (len(kept), 7)
    sub = g[kept].astype(np.float64)
    r, t, w = sub[:, G.ROTATION].reshape(-1, 3, 3), sub[:, G.TRANSLATION], sub[:, G.WIDTH]
    k0 = t - 0.02 * r[:, :, 0]
    k1 = k0 - (w / 2)[:, None] * r[:, :, 1]
    k2, k3 = k1 + 0.01 * r[:, :, 2], k1 - 0.01 * r[:, :, 2]
    np.testing.assert_allclose(rects[:, 0:2], G.project_points(k0, K), atol=1e-3)
    np.testing.assert_allclose(rects[:, 2:4], G.project_points(k1, K), atol=1e-3)
    height = np.linalg.norm(G.project_points(k2, K) - G.project_points(k3, K), axis=1)
    np.testing.assert_allclose(rects[:, 4], height, rtol=1e-4)
    np.testing.assert_allclose(rects[:, 5], sub[:, G.SCORE], rtol=1e-6)
    np.testing.assert_array_equal(rects[:, 6], sub[:, G.OBJECT_ID])
    # hard-coded intrinsics: the same formulas with graspnetAPI's rounded values
    hard, _ = G.grasps_to_rects(g, "kinect", hardcoded_intrinsics=True)
    np.testing.assert_allclose(hard[:, 0:2], G.project_points(k0, G.camera_matrix("kinect", True)), atol=1e-3)
    assert not np.allclose(hard[:, 0:2], rects[:, 0:2], atol=1e-3)
    empty, none_kept = G.grasps_to_rects(g[:0], "kinect")
    assert empty.shape == (0, 7) and none_kept.shape == (0,)


def test_grasps_to_rects_chunks_filtered_as_converted(monkeypatch):
    """The one-pass path (first chunk all kept) with later chunks partly or wholly rejected."""
    from rgtools.grasps import rects as rect_module

    rng = np.random.default_rng(12)
    g = make_grasps(400, rng, top_down=True)
    g[:, G.ROTATION.start + 6] = np.maximum(g[:, G.ROTATION.start + 6], 0.995)  # R[2, 0]: all kept ...
    g[40:400:7, G.ROTATION.start + 6] = 0.5  # ... except every 7th row after the first chunk
    g[96:128, G.ROTATION.start + 6] = 0.5  # and a whole chunk
    expected_kept = np.flatnonzero(g[:, G.ROTATION.start + 6] > 0.99)
    reference, _ = G.grasps_to_rects(g[expected_kept], "kinect")  # every row kept: no filtering involved
    monkeypatch.setattr(rect_module, "_CHUNK", 32)
    for grasps in (g, g.astype(np.float64)):
        rects, kept = G.grasps_to_rects(grasps, "kinect")
        np.testing.assert_array_equal(kept, expected_kept)
        assert kept.dtype == np.int64 and rects.dtype == np.float32 and rects.shape == (len(kept), 7)
        if grasps.dtype == np.float32:
            np.testing.assert_array_equal(rects.view(np.uint32), reference.view(np.uint32))
        else:
            np.testing.assert_allclose(rects, reference, rtol=1e-5, atol=1e-3)
    # the first row rejected: the filter is applied first, with the same rects
    g[0, G.ROTATION.start + 6] = 0.5
    rects, kept = G.grasps_to_rects(g, "kinect")
    np.testing.assert_array_equal(kept, expected_kept[1:])
    np.testing.assert_array_equal(rects.view(np.uint32), reference[1:].view(np.uint32))


@pytest.mark.parametrize("camera", ["kinect", "realsense"])
def test_rect_round_trip_is_the_grasp_turned_about_its_approach(camera):
    """6D → rect → 6D: same centre pixel and width; approach kept, closing/height axes flipped (180°)."""
    rng = np.random.default_rng(4)
    n = 30
    g = make_grasps(n, rng)
    # approach exactly along +z, closing axis in the image plane
    g[:, G.ROTATION] = G.viewpoint_to_matrix(np.tile([0.0, 0, 1], (n, 1)), rng.uniform(0, np.pi, n)).reshape(
        -1, 9
    )
    K = np.array([[600.0, 0, 320], [0, 600.0, 240], [0, 0, 1]])  # square pixels: pixel turns are metric
    # put each finger base (the centre key point) on a whole millimetre, the depth the image will show
    t = g[:, G.TRANSLATION]  # a view
    t[:, 2] = np.round((t[:, 2] - 0.02) * 1000) / 1000 + 0.02
    t[:, :2] = rng.uniform(-0.1, 0.1, (n, 2))
    rects, kept = G.grasps_to_rects(g, K)
    assert len(kept) == n
    depth = np.zeros((480, 640), np.uint16)
    cols, rows = np.round(rects[:, 0]).astype(int), np.round(rects[:, 1]).astype(int)
    depth[rows, cols] = np.round((t[:, 2] - 0.02) * 1000).astype(np.uint16)
    back, kept_back = G.rects_to_grasps(rects, depth, K)
    np.testing.assert_array_equal(kept_back, np.arange(n))
    np.testing.assert_allclose(
        G.project_points(back[:, G.TRANSLATION].astype(np.float64), K), rects[:, :2], atol=1e-3
    )
    np.testing.assert_allclose(back[:, G.WIDTH], g[:, G.WIDTH], rtol=1e-4)
    np.testing.assert_allclose(back[:, G.HEIGHT], 0.02, rtol=1e-4)
    np.testing.assert_allclose(back[:, G.DEPTH], 0.02)
    expected_t = g[:, G.TRANSLATION] - 0.02 * g[:, G.ROTATION].reshape(-1, 3, 3)[:, :, 0]
    np.testing.assert_allclose(back[:, G.TRANSLATION], expected_t, atol=1e-5)
    r = g[:, G.ROTATION].reshape(-1, 3, 3).astype(np.float64)
    r_back = back[:, G.ROTATION].reshape(-1, 3, 3).astype(np.float64)
    np.testing.assert_allclose(r_back, r @ np.diag([1.0, -1.0, -1.0]), atol=1e-5)
    np.testing.assert_allclose(G.rotation_angles(r, r_back), np.pi, atol=1e-3)
    # moved forward by the depth base again, the rebuilt grasp projects to the same rectangle (the other jaw
    # is now "open")
    forward = back.copy()
    forward[:, G.TRANSLATION] += 0.02 * r_back[:, :, 0]
    again, _ = G.grasps_to_rects(forward, K)
    np.testing.assert_allclose(again[:, 2:4], 2 * rects[:, 0:2] - rects[:, 2:4], atol=1e-2)
    np.testing.assert_allclose(G.rect_iou(again, rects), 1.0, atol=1e-4)


def test_rects_to_grasps_drops_invalid_rects():
    K = G.camera_matrix("kinect")
    depth = np.full((720, 1280), 500, np.uint16)
    depth[100, 200] = 0
    rects = G.rect_from_center_angle([640, 200, 640, 5000], [360, 100, 360, 360], 0.2, [50, 50, 0, 50], 20)
    grasps, kept = G.rects_to_grasps(rects, depth, K)
    np.testing.assert_array_equal(kept, [0])  # no depth, zero width, outside the image
    assert grasps.shape == (1, 17)
    np.testing.assert_allclose(grasps[0, 15], 0.5)
    r = grasps[0, G.ROTATION].reshape(3, 3)
    np.testing.assert_allclose(r[:, 0], [0, 0, 1])
    np.testing.assert_allclose(np.linalg.det(r), 1.0, atol=1e-3)


# --- NMS ------------------------------------------------------------------------------------------------


def brute_force_nms(g: np.ndarray, t_th: float, r_th: float) -> np.ndarray:
    order = np.argsort(-g[:, G.SCORE], kind="stable")
    removed = np.zeros(len(g), bool)
    keep = []
    for a, i in enumerate(order):
        if removed[a]:
            continue
        keep.append(i)
        for b in range(a + 1, len(order)):
            j = order[b]
            dist = np.linalg.norm(g[i, G.TRANSLATION].astype(np.float64) - g[j, G.TRANSLATION])
            ri = g[i, G.ROTATION].reshape(3, 3).astype(np.float64)
            rj = g[j, G.ROTATION].reshape(3, 3).astype(np.float64)
            angle = np.arccos(np.clip((np.trace(ri @ rj.T) - 1) / 2, -1, 1))
            if dist < t_th and angle < r_th:
                removed[b] = True
    return np.array(keep, dtype=np.int64)


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_nms_matches_brute_force(seed):
    rng = np.random.default_rng(seed)
    n = 300
    g = make_grasps(n, rng)
    g[:, G.TRANSLATION] = rng.uniform(0, 0.1, (n, 3))  # dense: many neighbours per cell
    g[:, G.ROTATION] = G.viewpoint_to_matrix(  # approaches near +z so rotations are often close
        np.array([0.0, 0, 1]) + 0.3 * rng.normal(size=(n, 3)), rng.uniform(0, 0.6, n)
    ).reshape(-1, 9)
    g[: n // 3, G.SCORE] = 0.5  # ties
    for t_th, r_th in [(0.03, np.pi / 6), (0.05, np.pi / 3), (0.5, np.pi)]:
        kept_grasps, kept = G.nms_grasps(g, t_th, r_th)
        np.testing.assert_array_equal(kept, brute_force_nms(g, t_th, r_th))
        np.testing.assert_array_equal(kept_grasps, g[kept])
        assert np.all(np.diff(kept_grasps[:, G.SCORE]) <= 0)


def test_nms_handles_non_finite_and_far_apart_grasps():
    rng = np.random.default_rng(9)
    g = make_grasps(60, rng)
    g[:20, G.TRANSLATION] = rng.uniform(0, 0.05, (20, 3))
    g[20:40, G.TRANSLATION] = rng.uniform(1e7, 1e7 + 0.05, (20, 3))  # huge extent: wider cells
    g[40:45, G.TRANSLATION.start] = np.nan
    np.testing.assert_array_equal(G.nms_grasps(g, 0.03, np.pi)[1], brute_force_nms(g, 0.03, np.pi))


def test_nms_comparisons_are_strict():
    g = np.zeros((2, 17), np.float32)
    g[:, G.ROTATION] = np.eye(3).ravel()
    g[:, G.SCORE] = [0.9, 0.8]
    g[1, G.TRANSLATION.start] = 0.25  # exactly representable: |Δt| = 0.25
    assert len(G.nms_grasps(g, 0.25, 0.1)[1]) == 2  # not < 0.25: both kept
    assert len(G.nms_grasps(g, 0.2500001, 0.1)[1]) == 1
    assert len(G.GraspGroup(g).nms(0.3, 1e-9)) == 1  # identical rotations (angle 0 < 1e-9)
    assert len(G.nms_grasps(g, 0.0, 1.0)[1]) == 2


# --- scene grasps ---------------------------------------------------------------------------------------


@pytest.mark.parametrize("on_grid", [True, False])
def test_object_grasps_matches_naive_loop(on_grid):
    rng = np.random.default_rng(5)
    label = tiny_label(2, rng, on_grid=on_grid)
    collision = rng.random(label.scores.shape) < 0.3
    pose = random_pose(rng)
    grasps, index = G.object_grasps(label, pose, collision, 0.4, obj_id=7, return_label_index=True)
    expected = naive_object_grasps(label, pose, collision, 0.4, 7)
    assert grasps.dtype == np.float32 and grasps.shape == expected.shape
    np.testing.assert_allclose(grasps, expected, atol=2e-6)
    mask = (label.scores > 0) & (label.scores <= 0.4) & ~collision
    np.testing.assert_array_equal(index, np.flatnonzero(mask))
    assert index.dtype == np.int64
    # no collision array: only the friction mask
    no_coll = G.object_grasps(label, pose, None, 0.2)
    assert len(no_coll) == np.count_nonzero((label.scores > 0) & (label.scores <= 0.2))


def test_select_label_grasps_boundaries():
    scores = np.array([-1.0, 0.0, 0.1, 0.4, 0.4000001, 1.0, np.nan], np.float32).reshape(1, 7, 1, 1)
    np.testing.assert_array_equal(G.select_label_grasps(scores, None, 0.4), [2, 3])
    collision = np.zeros(scores.shape, bool)
    collision[0, 3] = True
    np.testing.assert_array_equal(G.select_label_grasps(scores, collision, 0.4), [2])
    np.testing.assert_array_equal(G.select_label_grasps(scores, None, 1.0), [2, 3, 4, 5])


def test_scene_grasps_streams_objects_in_order():
    rng = np.random.default_rng(6)
    labels = [tiny_label(n, rng) for n in (1, 2, 1)]
    poses = [random_pose(rng) for _ in labels]
    collisions = [rng.random(lab.scores.shape) < 0.3 for lab in labels]
    consumed = []

    def objects():
        for i, (lab, pose, coll) in enumerate(zip(labels, poses, collisions, strict=True)):
            consumed.append(i)
            yield 10 + i, lab, pose, coll

    group, index = G.scene_grasps(objects(), 0.4, return_label_index=True)
    parts = [
        G.object_grasps(lab, p, c, 0.4, 10 + i, True)
        for i, (lab, p, c) in enumerate(zip(labels, poses, collisions, strict=True))
    ]
    np.testing.assert_array_equal(group.array, np.concatenate([g for g, _ in parts]))
    np.testing.assert_array_equal(index, np.concatenate([k for _, k in parts]))
    np.testing.assert_array_equal(np.unique(group.object_ids), [10, 11, 12])
    assert consumed == [0, 1, 2]
    assert len(G.scene_grasps(iter(()))) == 0


def test_load_scene_grasps_on_a_root(tiny_graspnet_root):
    from rgtools import graspnet

    tiny = tiny_graspnet_root
    scene, camera, ann = tiny.scene_ids[1], "realsense", 2
    group, index = G.load_scene_grasps(
        tiny.root, scene, camera, ann, fric_coef_thresh=0.4, return_label_index=True
    )
    obj_ids, poses = graspnet.read_annotation(
        graspnet.frame_path(tiny.root, scene, camera, "annotations", ann)
    )
    collisions = graspnet.read_collision_labels(tiny.root, scene)
    expected = []
    for i, obj_id in enumerate(obj_ids):
        label = graspnet.read_grasp_label(tiny.root, int(obj_id))
        expected.append(naive_object_grasps(label, poses[i], collisions[i], 0.4, obj_id))
    np.testing.assert_allclose(group.array, np.concatenate(expected), atol=2e-6)
    assert len(index) == len(group)
    only = G.load_scene_grasps(tiny.root, scene, camera, ann, obj_ids=[tiny.obj_ids[1]])
    assert set(only.object_ids.tolist()) == {tiny.obj_ids[1]}
    assert len(only) == len(expected[1])


def test_scene_grasps_chunk_boundaries_give_the_same_rows(monkeypatch):
    """Select and fill chunks far smaller than one object's grasps, and the huge-page growth path."""
    from rgtools.grasps import scene

    rng = np.random.default_rng(8)
    labels = [tiny_label(n, rng, on_grid=False) for n in (2, 1)]
    poses = [random_pose(rng) for _ in labels]
    collisions = [rng.random(lab.scores.shape) < 0.3 for lab in labels]

    def run():
        objects = (
            (3 + i, lab, p, c) for i, (lab, p, c) in enumerate(zip(labels, poses, collisions, strict=True))
        )
        return G.scene_grasps(objects, 0.4, return_label_index=True)

    group, index = run()
    assert len(group) > 1000
    monkeypatch.setattr(scene, "_FILL_CHUNK", 97)
    monkeypatch.setattr(scene, "_SELECT_CHUNK", 1000)
    monkeypatch.setattr(scene, "_HUGE_PAGE_MIN_BYTES", 1)
    small, small_index = run()
    np.testing.assert_array_equal(small.array.view(np.uint32), group.array.view(np.uint32))
    np.testing.assert_array_equal(small_index, index)
    expected = [
        naive_object_grasps(lab, p, c, 0.4, 3 + i)
        for i, (lab, p, c) in enumerate(zip(labels, poses, collisions, strict=True))
    ]
    np.testing.assert_allclose(small.array, np.concatenate(expected), atol=2e-6)


@pytest.mark.parametrize("first_rows", [3, 600_000])  # a small first block, or one of 40.8 MB
def test_growing_array_keeps_rows_and_advises_huge_pages(first_rows):
    import sys

    from rgtools.grasps import scene

    grown = scene._GrowingArray((17,), np.float32)
    assert grown.grow(first_rows).shape == (first_rows, 17)
    grown.array[:] = 1
    rows = 600_000 + first_rows  # over 32 MiB: a memory mapping of its own
    grown.grow(rows)[:] = 2
    grown.grow(2 * rows)[:] = 3
    assert grown.array.shape == (2 * rows, 17) and grown.array.flags.c_contiguous
    assert (grown.array[:first_rows] == 1).all() and (grown.array[first_rows:rows] == 2).all()
    assert (grown.array[rows:] == 3).all()
    if not sys.platform.startswith("linux") or scene._madvise is None or not grown._huge:
        return  # the advice is best effort: where the allocator's mappings do not allow it, none is given
    # an advised buffer starts in a mapping flagged for huge pages ("hg"); whether later growth stays in
    # one mapping is up to the allocator and the kernel, so only the flag is checked
    start = grown.array.ctypes.data
    with open("/proc/self/smaps") as smaps:
        text = smaps.read()
    mapping = None
    for line in text.splitlines():
        head = line.split()[0]
        if "-" in head and ":" not in head:
            low, high = (int(x, 16) for x in head.split("-"))
            mapping = (low, high) if low <= start < high else None
        elif mapping is not None and line.startswith("VmFlags:"):
            assert "hg" in line.split()
            return
    raise AssertionError("no mapping holds the grown buffer")


# --- groups ---------------------------------------------------------------------------------------------


def test_grasp_group_accessors_indexing_and_transform():
    # bare column numbers on purpose: the accessors must follow the documented 17-column layout
    rng = np.random.default_rng(7)
    g = make_grasps(20, rng)
    group = G.GraspGroup(g)
    assert len(group) == 20
    np.testing.assert_array_equal(group.scores, g[:, 0])
    np.testing.assert_array_equal(group.widths, g[:, 1])
    np.testing.assert_array_equal(group.depths, g[:, 3])
    np.testing.assert_array_equal(group.rotations, g[:, 4:13].reshape(-1, 3, 3))
    np.testing.assert_array_equal(group.translations, g[:, 13:16])
    assert group.object_ids.dtype == np.int32
    for index in (3, np.int64(3), -1):
        assert isinstance(group[index], G.GraspGroup) and len(group[index]) == 1
    assert len(group[group.scores > 0.5]) == np.count_nonzero(g[:, 0] > 0.5)
    assert len(group[2:5]) == 3 and len(group[[0, 2]]) == 2
    assert np.all(np.diff(group.sort_by_score().scores) <= 0)
    assert np.all(np.diff(group.sort_by_score(descending=False).scores) >= 0)
    pose = random_pose(rng)
    moved = group.transform(pose)
    np.testing.assert_allclose(moved.translations, g[:, 13:16] @ pose[:3, :3].T + pose[:3, 3], atol=1e-6)
    np.testing.assert_allclose(moved.transform(np.linalg.inv(pose)).array, g, atol=1e-6)
    assert len(G.GraspGroup()) == 0
    with pytest.raises(ValueError, match="17"):
        G.GraspGroup(np.zeros((3, 16)))
    assert len(G.GraspGroup.concatenate([group, group[:3]])) == 23


def test_group_npy_round_trip_and_bad_files(tmp_path):
    rng = np.random.default_rng(8)
    group = G.GraspGroup(make_grasps(10, rng, top_down=True))
    group.save_npy(tmp_path / "g.npy")
    np.testing.assert_array_equal(G.GraspGroup.from_npy(tmp_path / "g.npy").array, group.array)
    np.testing.assert_array_equal(G.GraspGroup(str(tmp_path / "g.npy")).array, group.array)
    assert np.load(tmp_path / "g.npy").shape == (10, 17)  # plain np.save, as graspnetAPI writes
    rects = group.to_rect("kinect")
    rects.save_npy(tmp_path / "r.npy")
    np.testing.assert_array_equal(G.RectGraspGroup.from_npy(tmp_path / "r.npy").array, rects.array)
    with pytest.raises(DataError, match="missing.npy: file not found"):
        G.GraspGroup.from_npy(tmp_path / "missing.npy")
    with pytest.raises(DataError, match=r"shape \(10, 7\)"):
        G.GraspGroup.from_npy(tmp_path / "r.npy")
    (tmp_path / "bad.npy").write_bytes(b"\x93NUMPY garbage")
    with pytest.raises(DataError, match="bad.npy"):
        G.RectGraspGroup.from_npy(tmp_path / "bad.npy")


def test_rect_group_to_grasps():
    depth = np.full((720, 1280), 700, np.uint16)
    rects = G.RectGraspGroup(
        G.rect_from_center_angle([640, 300], [360, 200], [0.0, 1.0], 60, 20, 0.9, [1, 2])
    )
    grasps = rects.to_grasps(depth, "kinect")
    assert len(grasps) == 2
    np.testing.assert_allclose(grasps.translations[:, 2], 0.7)
    np.testing.assert_array_equal(grasps.object_ids, [1, 2])
    np.testing.assert_allclose(grasps.scores, 0.9)
    assert len(grasps.to_rect("kinect")) == 2
