"""Tests of rgtools.maps: target drawing and decoding back to rectangles."""

import numpy as np
import pytest

from rgtools.maps import WIDTH_SCALE, decode_width, encode_width, find_peaks, maps_to_rects, rects_to_maps


def make_rect(cx, cy, theta, opening, height, score=1.0, obj=3.0):
    ox = cx + 0.5 * opening * np.cos(theta)
    oy = cy + 0.5 * opening * np.sin(theta)
    return np.array([cx, cy, ox, oy, height, score, obj], dtype=np.float32)


def test_empty_rects_give_background():
    maps = rects_to_maps(np.zeros((0, 7), np.float32), 32)
    assert maps.shape == (4, 32, 32) and maps.dtype == np.float32
    assert maps[0].sum() == 0 and np.all(maps[1] == 1) and np.all(maps[2] == 0) and np.all(maps[3] == 0)


def test_compact_band_is_middle_third_of_opening():
    # Horizontal grasp: opening 60 px along x, jaw height 10 px along y.
    maps = rects_to_maps(make_rect(50, 40, 0.0, 60, 10)[None], 100)
    rows, cols = np.nonzero(maps[0])
    assert cols.min() == 40 and cols.max() == 60  # |x − 50| ≤ 10 = 60 / 6
    assert rows.min() == 35 and rows.max() == 45  # |y − 40| ≤ 5
    assert np.allclose(maps[3][maps[0] > 0], 60 / WIDTH_SCALE)
    assert np.allclose(maps[1][maps[0] > 0], 1.0) and np.allclose(maps[2][maps[0] > 0], 0.0)


def test_angle_encoding_and_pi_periodicity():
    theta = 0.6
    a = rects_to_maps(make_rect(30, 30, theta, 40, 12)[None], 64)
    b = rects_to_maps(make_rect(30, 30, theta + np.pi, 40, 12)[None], 64)
    inside = a[0] > 0
    assert np.allclose(a[1][inside], np.cos(2 * theta), atol=1e-6)
    assert np.allclose(a[2][inside], np.sin(2 * theta), atol=1e-6)
    assert np.allclose(a, b, atol=1e-6)


def test_later_rect_overwrites_overlap():
    r1 = make_rect(32, 32, 0.0, 60, 10)
    r2 = make_rect(32, 32, np.pi / 2, 30, 10)
    maps = rects_to_maps(np.stack([r1, r2]), 64)
    assert maps[2, 32, 32] == pytest.approx(np.sin(np.pi))
    assert maps[1, 32, 32] == pytest.approx(np.cos(np.pi))
    assert maps[3, 32, 32] == pytest.approx(30 / WIDTH_SCALE)
    maps_rev = rects_to_maps(np.stack([r2, r1]), 64)
    assert maps_rev[3, 32, 32] == pytest.approx(60 / WIDTH_SCALE)


def test_rect_outside_crop_and_degenerate_are_safe():
    rects = np.stack([make_rect(-50, -50, 0.3, 30, 10), make_rect(10, 10, 0.0, 0.0, 10)])
    maps = rects_to_maps(rects, 32)
    assert maps[0].sum() == 0
    tiny = rects_to_maps(make_rect(5, 7, 0.0, 1.0, 0.5)[None], 16)
    assert tiny[0, 7, 5] == 1.0


def test_width_normaliser_round_trip():
    w = np.array([0.0, 10.0, 75.5, WIDTH_SCALE, 2 * WIDTH_SCALE], np.float32)
    back = decode_width(encode_width(w))
    assert np.allclose(back, np.clip(w, 0, WIDTH_SCALE))


@pytest.mark.parametrize("theta", [-1.2, -0.3, 0.0, 0.7, 1.5])
def test_decode_recovers_drawn_grasp(theta):
    rect = make_rect(60.0, 50.0, theta, 48.0, 16.0)
    maps = rects_to_maps(rect[None], 128)
    out = maps_to_rects(*maps, k=1, min_distance=5)
    assert out.shape == (1, 7) and out.dtype == np.float32
    cx, cy, ox, oy, h, score, obj = out[0]
    assert abs(cx - 60) <= 1.5 and abs(cy - 50) <= 1.5
    dtheta = np.arctan2(oy - cy, ox - cx) - theta
    dtheta = (dtheta + np.pi / 2) % np.pi - np.pi / 2
    assert abs(dtheta) < np.deg2rad(5)
    assert abs(2 * np.hypot(ox - cx, oy - cy) - 48.0) < 2.0
    assert h == pytest.approx(0.5 * 2 * np.hypot(ox - cx, oy - cy), rel=1e-4)
    assert 0 < score <= 1 and obj == -1


def test_topk_sorted_and_separated():
    rects = np.stack([make_rect(30, 30, 0.0, 40, 12), make_rect(90, 90, 0.5, 40, 12),
                      make_rect(30, 90, 1.0, 20, 6)])
    maps = rects_to_maps(rects, 128)
    maps[0] *= np.float32(0.5)
    maps[0][maps[0] > 0] += np.linspace(0, 0.4, int((maps[0] > 0).sum()), dtype=np.float32)
    out = maps_to_rects(*maps, k=3, min_distance=10)
    assert len(out) == 3
    assert np.all(np.diff(out[:, 5]) <= 0)
    centers = out[:, :2]
    d = np.linalg.norm(centers[:, None] - centers[None], axis=-1)
    assert d[np.triu_indices(3, 1)].min() > 10


def test_find_peaks_border_and_threshold():
    q = np.zeros((50, 50), np.float32)
    q[2, 2] = 5.0  # within the border: excluded
    q[25, 30] = 1.0
    q[10, 10] = 0.1
    peaks = find_peaks(q, 3, min_distance=5, threshold=0.2)
    assert peaks.tolist() == [[25, 30]]
    assert find_peaks(np.zeros((20, 20), np.float32), 2, min_distance=3, threshold=0.2).shape == (0, 2)
    assert len(find_peaks(np.zeros((20, 20), np.float32), 2, min_distance=3)) == 1


def test_bad_shapes_raise():
    with pytest.raises(ValueError):
        rects_to_maps(np.zeros((3, 5), np.float32), 16)
    with pytest.raises(ValueError):
        maps_to_rects(np.zeros((8, 8)), np.zeros((8, 8)), np.zeros((8, 9)), np.zeros((8, 8)))


def _dense_reference_maps(rects: np.ndarray, size: int) -> np.ndarray:
    """Every pixel centre against every rectangle, the last covering rectangle wins (the definition)."""
    maps = np.zeros((4, size, size), np.float32)
    maps[1] = 1.0
    ys, xs = np.mgrid[0:size, 0:size].astype(np.float64)
    for r in rects.astype(np.float64):
        c, a = r[0:2], r[2:4] - r[0:2]
        half_open = np.hypot(*a)
        if half_open <= 1e-6:
            continue
        u = a / half_open
        dx, dy = xs - c[0], ys - c[1]
        inside = (np.abs(dx * u[0] + dy * u[1]) <= max(2 * half_open / 6, 0.5)) & \
                 (np.abs(-dx * u[1] + dy * u[0]) <= max(abs(r[4]) / 2, 0.5))
        theta = np.arctan2(a[1], a[0])
        maps[0][inside] = 1.0
        maps[1][inside] = np.cos(2 * theta)
        maps[2][inside] = np.sin(2 * theta)
        maps[3][inside] = encode_width(2 * half_open)
    return maps


@pytest.mark.parametrize("seed", range(4))
def test_windowed_drawing_equals_the_dense_definition(seed):
    # rects_to_maps tests each rectangle against its own window only; overlaps, crop edges, big and tiny
    # rectangles and more rectangles than one chunk must give exactly the dense per-pixel result
    rng = np.random.default_rng(seed)
    n, size = 700, 96
    center = rng.uniform(-10, size + 10, (n, 2))
    theta = rng.uniform(-np.pi, np.pi, n)
    half_open = rng.choice([0.0, 0.3, 3.0, 12.0, 40.0], n) * rng.uniform(0.5, 1.0, n)
    rects = np.zeros((n, 7), np.float32)
    rects[:, 0:2] = center
    rects[:, 2] = center[:, 0] + half_open * np.cos(theta)
    rects[:, 3] = center[:, 1] + half_open * np.sin(theta)
    rects[:, 4] = rng.uniform(0.2, 20, n)
    rects = rects.astype(np.float32)
    np.testing.assert_array_equal(rects_to_maps(rects, size), _dense_reference_maps(rects, size))
