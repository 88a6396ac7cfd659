"""rgtools.project: a hand-built two-part scene with a known answer, and a run over the synthetic dataset."""

from __future__ import annotations

import numpy as np
import pytest
import trimesh

from rgtools import project
from rgtools.project import PartModel, ProjectFilters

# A two-box object: part 1 is the box x in [-0.04, 0], part 2 the box x in [0, 0.04] (model frame, metres),
# 0.06 tall in y and 0.04 deep in z. It sits 0.5 m in front of a camera that looks straight at it, so the
# visible surface is the front face z = 0.48 and the part of a pixel is the sign of X on that plane.
HALF_X, HALF_Y, HALF_Z, DIST = 0.04, 0.03, 0.02, 0.5
H, W = 60, 80
K = np.array([[300.0, 0, 39.6], [0, 300.0, 29.7], [0, 0, 1]])
POSE = np.eye(4)
POSE[:3, 3] = (0, 0, DIST)


def two_box_model(obj_id: int = 0) -> PartModel:
    left = trimesh.creation.box((HALF_X, 2 * HALF_Y, 2 * HALF_Z))
    left.apply_translation((-HALF_X / 2, 0, 0))
    right = trimesh.creation.box((HALF_X, 2 * HALF_Y, 2 * HALF_Z))
    right.apply_translation((HALF_X / 2, 0, 0))
    vertices = np.concatenate([left.vertices, right.vertices]).astype(np.float32)
    faces = np.concatenate([left.faces, right.faces + len(left.vertices)])
    face_labels = np.repeat(np.array([1, 2], np.int16), [len(left.faces), len(right.faces)])
    points, faces_idx = trimesh.sample.sample_surface_even(trimesh.Trimesh(vertices, faces, process=False), 4000,
                                                           seed=0)
    return PartModel(obj_id=obj_id, parts=["left", "right"], vertices=vertices, faces=faces,
                     face_labels=face_labels, points=points.astype(np.float32),
                     point_labels=face_labels[faces_idx])


def expected_masks() -> tuple[np.ndarray, np.ndarray]:
    """(object mask, part mask) from the geometry: the front face, split at X = 0."""
    v, u = np.mgrid[0:H, 0:W]
    z = DIST - HALF_Z
    x = (u - K[0, 2]) * z / K[0, 0]
    y = (v - K[1, 2]) * z / K[1, 1]
    obj = (np.abs(x) < HALF_X) & (np.abs(y) < HALF_Y)
    parts = np.where(obj, np.where(x < 0, 1, 2), 0).astype(np.uint8)
    return obj, parts


def top_down_grasps(xs, ys, obj_id=0, score=1.0) -> np.ndarray:
    """6D grasps approaching along camera +z with their point on the front face at (x, y)."""
    g = np.zeros((len(xs), 17), np.float32)
    rot = np.array([[0, 0, -1], [0, 1, 0], [1, 0, 0]], np.float32)  # columns: approach = +z, closing = +y
    g[:, 0], g[:, 1], g[:, 2], g[:, 3] = score, 0.03, 0.02, 0.02
    g[:, 4:13] = rot.reshape(-1)
    g[:, 13], g[:, 14], g[:, 15], g[:, 16] = xs, ys, DIST - HALF_Z, obj_id
    return g


def test_part_mask_is_exact():
    obj, parts = expected_masks()
    label = obj.astype(np.uint8)  # object 0 -> value 1
    mask = project.render_part_mask(label, K, [0], POSE[None], {0: two_box_model()})
    assert obj.sum() > 500 and (parts == 1).any() and (parts == 2).any()
    np.testing.assert_array_equal(mask, parts)


def test_occluded_part_gets_no_pixels():
    obj, parts = expected_masks()
    label = obj.astype(np.uint8)
    label[parts == 2] = 2  # an occluder (object 1) covers the whole right part
    label[:5, :5] = 2
    mask = project.render_part_mask(label, K, [0], POSE[None], {0: two_box_model()})
    assert not (mask == 2).any()
    np.testing.assert_array_equal(mask == 1, parts == 1)


def test_pose_moves_the_parts():
    # Turn the object 180° about the camera axis: the left part now shows on the right of the image.
    obj, parts = expected_masks()
    pose = POSE.copy()
    pose[:3, :3] = np.diag([-1.0, -1.0, 1.0])
    mask = project.render_part_mask(obj.astype(np.uint8), K, [0], pose[None], {0: two_box_model()})
    flipped = np.where(parts == 1, 2, np.where(parts == 2, 1, 0))
    # The flip maps pixel centres about (cx, cy), which is not a pixel centre: compare away from the seam.
    v, u = np.mgrid[0:H, 0:W]
    away = np.abs(u - K[0, 2]) > 1
    np.testing.assert_array_equal((mask * away)[obj], (flipped * away)[obj])


def test_depth_fallback_for_rays_that_miss():
    model = two_box_model()
    # A pixel just outside the silhouette (the label png says object, the ray misses) with a measured
    # depth on the left part's front face.
    u, v = 14.0, 29.0  # X = -0.0408 on the front plane: outside the box by 0.8 mm
    parts = project.object_pixel_parts(model, np.array([[u, v]]), K, POSE, depth_m=np.array([DIST - HALF_Z]))
    assert parts.tolist() == [1]
    parts = project.object_pixel_parts(model, np.array([[u, v]]), K, POSE, depth_m=np.array([0.0]))
    assert parts.tolist() == [0]


def test_rect_parts_from_mask():
    obj, parts = expected_masks()
    label = obj.astype(np.uint8)
    label[:, 70:] = 2  # object 1 on the far right
    rects = np.array([
        [20.2, 30.4, 25, 30, 5, 1, 0],   # left part
        [50.6, 20.0, 55, 20, 5, 1, 0],   # right part
        [72.0, 30.0, 75, 30, 5, 1, 0],   # centre on object 1, rect of object 0 -> 0
        [-3.0, 30.0, 0, 30, 5, 1, 0],    # outside the image -> 0
        [5.0, 5.0, 8, 5, 5, 1, 0],       # background -> 0
    ], np.float32)
    got = project.rect_parts_from_mask(rects, label, parts)
    assert got.tolist() == [1, 2, 0, 0, 0]


def test_cap_per_group_is_seeded_and_bounded():
    groups = np.repeat([3, 1, 2], [10, 2, 7])
    keep = project.cap_per_group(groups, 4, seed=1)
    assert np.all(np.diff(keep) > 0)
    assert np.bincount(groups[keep]).tolist() == [0, 2, 4, 4]
    np.testing.assert_array_equal(keep, project.cap_per_group(groups, 4, seed=1))
    assert len(project.cap_per_group(groups, 0, seed=1)) == len(groups)


def test_frame_labels_round_trip(tmp_path):
    obj, parts = expected_masks()
    labels = project.FrameLabels(
        scene_id=3, camera="kinect", ann_id=7, obj_ids=np.array([0], np.int32), obj_has_parts=np.array([True]),
        obj_mask_areas=np.array([obj.sum()], np.int32), obj_num_grasps=np.array([2], np.int32),
        obj_num_rects=np.array([0], np.int32), dropped_obj_ids=np.zeros(0, np.int32), part_mask=parts,
        rects=np.zeros((0, 7), np.float32), rect_parts=np.zeros(0, np.int16),
        grasps=top_down_grasps([-0.02, 0.02], [0, 0]), grasp_parts=np.array([1, 2], np.int16),
        part_obj_ids=np.array([0, 0], np.int32), part_indices=np.array([1, 2], np.int16),
        part_names=np.array(["left", "right"]), part_areas=np.array([10, 12], np.int32),
        part_num_grasps=np.array([1, 1], np.int32), part_num_rects=np.array([0, 0], np.int32), settings_hash="abc")
    path = tmp_path / "f.npz"
    project.save_frame_labels(path, labels)
    back = project.load_frame_labels(path)
    for name in project._FRAME_ARRAYS:
        np.testing.assert_array_equal(getattr(back, name), getattr(labels, name))
    assert (back.scene_id, back.camera, back.ann_id, back.settings_hash) == (3, "kinect", 7, "abc")
    assert project.frame_settings_hash(path) == "abc"
    path.write_bytes(path.read_bytes()[:100])
    with pytest.raises(project.DataError, match="f.npz"):
        project.load_frame_labels(path)


def known_scene():
    """The two-box object (id 0) plus a small object 1 (no parts) and an occluder strip of object 2."""
    obj, parts = expected_masks()
    label = obj.astype(np.uint8)
    label[50:60, 0:10] = 2           # object 1: 100 px
    label[0:3, 0:10] = 3             # object 2: 30 px (below a 50 px minimum)
    xs = np.array([-0.03, -0.01, 0.01, 0.03, -0.02, 0.02], np.float32)
    ys = np.array([0.0, 0.01, -0.01, 0.0, 0.02, -0.02], np.float32)
    g0 = top_down_grasps(xs, ys, obj_id=0)
    g1 = top_down_grasps([0.1], [0.1], obj_id=1)
    g2 = top_down_grasps([0.1], [-0.1], obj_id=2)
    grasps = np.concatenate([g0, g1, g2])
    grasp_parts = np.r_[np.where(xs < 0, 1, 2), 0, 0].astype(np.int16)
    poses = np.stack([POSE, POSE, POSE])
    return label, parts, grasps, grasp_parts, poses


def test_project_frame_known_answer():
    label, parts, grasps, grasp_parts, poses = known_scene()
    filters = ProjectFilters(min_mask_area=50, min_part_area=1, max_grasps_per_part=0)
    out = project.project_frame(label, K, [0, 1, 2], poses, {0: two_box_model()}, grasps, grasp_parts, filters)
    assert out.obj_ids.tolist() == [0, 1]
    assert out.dropped_obj_ids.tolist() == [2]
    assert out.obj_has_parts.tolist() == [True, False]
    np.testing.assert_array_equal(out.part_mask, parts)
    # 6D: every grasp of the kept objects, with its assigned part.
    assert len(out.grasps) == 7 and out.grasp_parts.tolist() == [*np.where(grasps[:6, 13] < 0, 1, 2), 0]
    # Rects: the top-down grasps of object 0 project inside the image onto the part under their centre.
    on_obj0 = out.rects[:, 6] == 0
    assert on_obj0.sum() == 6
    cols = np.rint(out.rects[:, 0]).astype(int)
    rows = np.rint(out.rects[:, 1]).astype(int)
    inside = (cols >= 0) & (cols < W) & (rows >= 0) & (rows < H)
    assert inside.all()
    expected = np.where(label[rows, cols] == out.rects[:, 6] + 1, parts[rows, cols], 0)
    np.testing.assert_array_equal(out.rect_parts, expected)
    assert set(out.rect_parts[on_obj0].tolist()) == {1, 2}
    # Counts.
    assert out.part_areas.tolist() == [int((parts == 1).sum()), int((parts == 2).sum())]
    assert out.part_num_grasps.tolist() == [3, 3]
    assert out.obj_num_grasps.tolist() == [6, 1]
    assert out.obj_mask_areas.tolist() == [int((label == 1).sum()), 100]


def test_filters_remove_what_they_should():
    label, parts, grasps, grasp_parts, poses = known_scene()
    models = {0: two_box_model()}
    # The drop list removes object 0 with its grasps, rects and part pixels.
    out = project.project_frame(label, K, [0, 1, 2], poses, models, grasps, grasp_parts,
                                ProjectFilters(drop_objects=(0,), min_mask_area=0))
    assert out.obj_ids.tolist() == [1, 2] and 0 in out.dropped_obj_ids
    assert not (out.grasps[:, 16] == 0).any() and not (out.rects[:, 6] == 0).any() and not out.part_mask.any()
    # A minimum part area between the two parts' visible areas clears the smaller part only.
    partly = label.copy()
    partly[(parts == 2) & (np.arange(W) > 52)[None, :]] = 2  # object 1 hides half of the right part
    right_area = int(((partly == 1) & (parts == 2)).sum())
    assert 0 < right_area < (parts == 1).sum()
    out = project.project_frame(partly, K, [0, 1, 2], poses, models, grasps, grasp_parts,
                                ProjectFilters(min_part_area=right_area + 1, min_mask_area=0))
    assert not (out.part_mask == 2).any() and (out.part_mask == 1).sum() == (parts == 1).sum()
    assert 2 not in out.rect_parts.tolist() and 1 in out.rect_parts.tolist()
    assert out.part_areas.tolist() == [int((parts == 1).sum()), 0]
    # The cap keeps at most n 6D grasps per (object, part) but counts them all.
    out = project.project_frame(label, K, [0, 1, 2], poses, models, grasps, grasp_parts,
                                ProjectFilters(max_grasps_per_part=1, min_mask_area=0))
    assert len(out.grasps) == 4 and out.part_num_grasps.tolist() == [3, 3]
    # The minimum mask area drops the small object 1 (100 px) at 101 px.
    out = project.project_frame(label, K, [0, 1, 2], poses, models, grasps, grasp_parts,
                                ProjectFilters(min_mask_area=101))
    assert out.obj_ids.tolist() == [0] and not (out.grasps[:, 16] == 1).any()
