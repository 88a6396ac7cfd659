"""rgtools.assign: nearest-part assignment of grasp points and grasp centres."""

from __future__ import annotations

import numpy as np
import pytest

from rgtools import assign
from rgtools.errors import DataError


def brute_force_nearest(queries, points, labels):
    parts = np.unique(labels[labels > 0])
    d = np.linalg.norm(queries[:, None, :] - points[None, :, :], axis=2)
    per_part = np.stack([d[:, labels == p].min(axis=1) for p in parts], axis=1)
    order = np.sort(per_part, axis=1)
    return parts[per_part.argmin(axis=1)], order[:, 0], order[:, 1] - order[:, 0]


def test_nearest_parts_matches_brute_force():
    rng = np.random.default_rng(0)
    points = rng.uniform(-0.05, 0.05, (400, 3))
    labels = rng.integers(0, 4, 400).astype(np.int16)  # 0 = unlabelled, ignored
    queries = rng.uniform(-0.06, 0.06, (300, 3))
    got = assign.nearest_parts(queries, points, labels)
    parts, dist, gap = brute_force_nearest(queries, points, labels)
    np.testing.assert_array_equal(got.parts, parts)
    np.testing.assert_allclose(got.distances, dist, rtol=1e-5)
    np.testing.assert_allclose(got.gaps, gap, rtol=1e-4, atol=1e-7)
    assert got.parts.dtype == np.int16
    np.testing.assert_array_equal(got.ambiguous(0.002), gap < 0.002)


def test_nearest_parts_without_labels_or_with_one_part():
    q = np.zeros((3, 3))
    none = assign.nearest_parts(q, np.ones((5, 3)), np.zeros(5, np.int16))
    assert none.parts.tolist() == [0, 0, 0] and np.isinf(none.distances).all()
    one = assign.nearest_parts(q, np.ones((5, 3)), np.full(5, 2, np.int16))
    assert one.parts.tolist() == [2, 2, 2] and not one.ambiguous(1.0).any()


def test_grasp_centres():
    points = np.array([[0.0, 0, 0], [1, 2, 3]])
    approaches = np.array([[1.0, 0, 0], [0, 0, -1]])
    depths = np.array([0.01, 0.02, 0.03])
    c = assign.grasp_centres(points, approaches, depths)
    assert c.shape == (2, 2, 3, 3)
    np.testing.assert_allclose(c[1, 1, 2], [1, 2, 3 - 0.03], rtol=1e-6)
    np.testing.assert_allclose(c[0, 0, 0], [0.01, 0, 0], rtol=1e-6)


def two_part_annotation():
    """A dense grid on the plane z = 0: part 1 where x < 0, part 2 where x > 0 (1 mm spacing, no x = 0)."""
    xs = np.arange(-0.0395, 0.04, 0.001)
    ys = np.arange(-0.02, 0.0201, 0.001)
    gx, gy = np.meshgrid(xs, ys)
    points = np.stack([gx.ravel(), gy.ravel(), np.zeros(gx.size)], axis=1)
    return points, np.where(points[:, 0] < 0, 1, 2).astype(np.int16)


def test_assign_object_known_answer():
    ann_points, ann_labels = two_part_annotation()
    # Two grasp points on part 1, 5 mm and 30 mm left of the boundary; views approach along +x, −x, −z.
    grasp_points = np.array([[-0.005, 0.0, 0.0], [-0.03, 0.0, 0.0]])
    approaches = np.array([[1.0, 0, 0], [-1.0, 0, 0], [0, 0, -1.0]])
    depths = np.array([0.002, 0.01])
    shape = (2, 3, 4, 2)
    a = assign.assign_object(5, ["left", "right"], ann_points, ann_labels, grasp_points, shape, approaches,
                             depths, margin=0.004)
    assert a.point_parts.tolist() == [1, 1]
    assert a.grasp_parts.shape == (2, 3, 2)
    # Only the +x approach at depth 0.01 from the first point moves the centre (x = +0.005) onto part 2.
    expected = np.ones((2, 3, 2), np.int16)
    expected[0, 0, 1] = 2
    np.testing.assert_array_equal(a.grasp_parts, expected)
    # Gaps: the point at x = −0.005 has 5 mm (not ambiguous at 4 mm), the +x / 2 mm centre (x = −0.003) 3 mm.
    assert a.point_ambiguous.tolist() == [False, False]
    assert a.grasp_ambiguous[0, 0, 0] and not a.grasp_ambiguous[0, 0, 1] and not a.grasp_ambiguous[1].any()
    centres = assign.grasp_centres(grasp_points, approaches, depths).reshape(-1, 3)
    _, _, gaps = brute_force_nearest(centres, ann_points, ann_labels)
    np.testing.assert_array_equal(a.grasp_ambiguous.ravel(), gaps < 0.004)
    # Flat (point, view, angle, depth) indices: the angle does not matter.
    flat = np.ravel_multi_index(([0, 0, 0, 1], [0, 0, 1, 0], [0, 3, 3, 2], [1, 1, 1, 0]), shape)
    assert a.parts_of(flat).tolist() == [2, 2, 1, 1]
    assert a.parts_of(flat, per_grasp=False).tolist() == [1, 1, 1, 1]


def test_summary_counts_valid_grasps_only():
    ann_points, ann_labels = two_part_annotation()
    grasp_points = np.array([[-0.005, 0.0, 0.0], [-0.03, 0.0, 0.0]])
    approaches = np.array([[1.0, 0, 0], [-1.0, 0, 0], [0, 0, -1.0]])
    depths = np.array([0.002, 0.01])
    a = assign.assign_object(5, ["left", "right", "lid"], ann_points, ann_labels, grasp_points, (2, 3, 4, 2),
                             approaches, depths, margin=0.002)
    scores = np.full((2, 3, 4, 2), -1.0)
    scores[0, 0, :2, 1] = 0.2   # 2 valid grasps whose centre is on part 2
    scores[1, 2, :, 0] = 0.4    # 4 valid grasps on part 1
    r = assign.summarise_assignment(a, scores, "thing")
    assert r.num_valid_grasps == 6
    assert r.grasp_counts == {"none": 0, "left": 4, "right": 2, "lid": 0}
    assert r.moved_grasps == 2
    assert r.parts_without_grasps == ["lid"]
    assert r.point_counts["left"] == 2


def test_assignment_round_trip_and_bad_file(tmp_path):
    ann_points, ann_labels = two_part_annotation()
    a = assign.assign_object(1, ["a", "b"], ann_points, ann_labels, np.array([[0.01, 0, 0]]), (1, 2, 3, 2),
                             np.array([[1.0, 0, 0], [0, 1.0, 0]]), np.array([0.01, 0.02]), margin=0.001)
    path = tmp_path / "001.npz"
    assign.save_assignment(path, a)
    b = assign.load_assignment(path)
    assert (b.obj_id, b.parts, b.label_shape) == (1, ["a", "b"], (1, 2, 3, 2))
    np.testing.assert_array_equal(b.grasp_parts, a.grasp_parts)
    np.testing.assert_array_equal(b.point_ambiguous, a.point_ambiguous)
    path.write_bytes(b"not a zip")
    with pytest.raises(DataError, match="001.npz"):
        assign.load_assignment(path)
    with pytest.raises(DataError, match="rgtools assign"):
        assign.load_assignment(tmp_path / "missing.npz")
