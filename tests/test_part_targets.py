"""Every part a grasp target: per-part grasp-point sampling and the part rect rules."""

from __future__ import annotations

import numpy as np
import pytest
import trimesh

from rgtools.errors import ConfigError
from rgtools.grasps import grasps_to_rects
from rgtools.grasps.part_rects import RectRule, cone_rects, frame_rects
from rgtools.project import ProjectConfig
from rgtools.synth import antipodal

K = np.array([[600.0, 0, 320.0], [0, 600.0, 240.0], [0, 0, 1]])


# ----------------------------------------------------------------------------- per-part sampling


def _two_part_box():
    """A 5×4×10 cm box whose top face (2 of 12 triangles, 9 % of the area) is part 2, the rest part 1."""
    box = trimesh.creation.box((0.05, 0.04, 0.1))
    box.apply_translation([0, 0, 0.05])
    vertices, faces = np.asarray(box.vertices, np.float32), np.asarray(box.faces, np.int32)
    top = np.isclose(vertices[faces][:, :, 2], 0.1).all(axis=1)
    return vertices, faces, np.where(top, 2, 1).astype(np.uint8)


def test_label_object_samples_every_part_up_to_its_floor():
    vertices, faces, face_labels = _two_part_box()
    # whole-surface points first: with the same generator, the same points as without parts
    plain = antipodal.label_object(vertices, faces, 2, np.random.default_rng(0), nthreads=1)
    lab = antipodal.label_object(vertices, faces, 2, np.random.default_rng(0), nthreads=1,
                                 face_labels=face_labels, min_part_points=2, min_part_grasps=0)
    on_top = np.isclose(lab.points[:, 2], 0.1, atol=1e-6)
    assert not np.isclose(plain.points[:, 2], 0.1, atol=1e-6).all()
    # the small top face (9 % of the area) is raised to the floor of 2, the sides keep theirs
    assert on_top.sum() == 2 and len(lab.points) == 2 + 2 - int(np.isclose(plain.points[:, 2], 0.1).sum())
    for p in plain.points:
        assert np.isclose(lab.points, p, atol=1e-6).all(axis=1).any()
    assert on_top[-2:].all()  # points are ordered by part
    good = (lab.scores > 0) & ~lab.collision
    assert good[on_top].any() and good[~on_top].any()
    # no floor: exactly the whole-surface points
    none = antipodal.label_object(vertices, faces, 2, np.random.default_rng(0), nthreads=1,
                                  face_labels=face_labels, min_part_points=0, min_part_grasps=0)
    np.testing.assert_array_equal(np.sort(none.points, axis=0), np.sort(plain.points, axis=0))


def test_label_object_tops_up_parts_short_of_good_grasps():
    vertices, faces, face_labels = _two_part_box()
    base = antipodal.label_object(vertices, faces, 2, np.random.default_rng(0), nthreads=1,
                                  face_labels=face_labels, min_part_points=1, min_part_grasps=0)
    lab = antipodal.label_object(vertices, faces, 2, np.random.default_rng(0), nthreads=1,
                                 face_labels=face_labels, min_part_points=1, min_part_grasps=10**9,
                                 top_up_rounds=1)
    # one round: each part short of 10⁹ good grasps gets as many points again, away from its points
    assert len(lab.points) == 2 * len(base.points)
    on_top = np.isclose(lab.points[:, 2], 0.1, atol=1e-6)
    assert on_top.sum() == 2 * np.isclose(base.points[:, 2], 0.1, atol=1e-6).sum()
    assert np.linalg.norm(lab.points[on_top][0] - lab.points[on_top][1]) > 0.01


def test_farthest_points_fill_the_gaps_of_existing_points():
    line = np.stack([np.linspace(0, 1, 101), np.zeros(101), np.zeros(101)], axis=1)
    picked = antipodal.farthest_points(line, 2, existing=np.array([[0.0, 0, 0], [1.0, 0, 0]]))
    assert sorted(np.round(picked[:, 0], 2).tolist()) in ([0.25, 0.5], [0.5, 0.75])


# ----------------------------------------------------------------------------- rect rules


def grasp(approach, closing, t, depth=0.02, width=0.04, score=0.9, obj_id=3):
    """One 6D grasp row (camera frame) from its approach and closing axes."""
    a = np.asarray(approach, float) / np.linalg.norm(approach)
    b = np.asarray(closing, float)
    b = b - (b @ a) * a
    b /= np.linalg.norm(b)
    R = np.stack([a, b, np.cross(a, b)], axis=1)
    return np.r_[score, width, 0.02, depth, R.ravel(), t, obj_id].astype(np.float32)


def tilted(deg, closing=(0, 1, 0)):
    """Approach turned by ``deg`` from camera +z towards +x."""
    r = np.deg2rad(deg)
    return grasp([np.sin(r), 0, np.cos(r)], closing, [0.01, -0.02, 0.5])


def test_cone_rule_draws_the_executed_rect_at_the_grasp_centre():
    g = tilted(30)
    rects, kept = cone_rects(g[None], K, cone_deg=45)
    assert kept.tolist() == [0]
    a = g[4:13].reshape(3, 3)[:, 0]
    c = g[13:16] + 0.02 * a  # centre between the fingertips
    np.testing.assert_allclose(rects[0, :2], c[:2] / c[2] * 600 + [320, 240], rtol=1e-5)
    # closing along camera y, in the image plane: the full 4 cm width at the centre's depth
    half = rects[0, 2:4] - rects[0, :2]
    np.testing.assert_allclose(np.abs(half), [0, 0.02 * 600 / c[2]], atol=1e-3)
    assert rects[0, 4] == pytest.approx(0.02 * 600 / c[2], rel=1e-5)
    assert rects[0, 5] == pytest.approx(0.9) and rects[0, 6] == 3


def test_cone_rule_keeps_what_the_graspnet_rule_misses_and_rejects_bad_closings():
    near, wide, outside = tilted(5), tilted(30), tilted(60)
    steep_closing = tilted(30, closing=(1, 0, 0))  # closing axis 30° out of the image plane at 30° tilt
    g = np.stack([near, wide, outside, steep_closing])
    assert grasps_to_rects(g, K)[1].tolist() == [0]  # graspnetAPI: approach within ~8.1° only
    assert cone_rects(g, K, cone_deg=45, closing_tilt_deg=20)[1].tolist() == [0, 1]
    assert cone_rects(g, K, cone_deg=45, closing_tilt_deg=40)[1].tolist() == [0, 1, 3]
    assert cone_rects(g, K, cone_deg=70, closing_tilt_deg=40)[1].tolist() == [0, 1, 2, 3]
    # frame_rects dispatches; the graspnet rule is exactly grasps_to_rects
    np.testing.assert_array_equal(frame_rects(g, K, RectRule("graspnet"))[0], grasps_to_rects(g, K)[0])
    assert len(frame_rects(g, K)[0]) == 3  # default: cone 45°, closing tilt 45°


def test_rect_rule_is_validated_and_changes_the_settings(tmp_path):
    with pytest.raises(ConfigError, match="rect-rule"):
        RectRule("sideways").validate()
    with pytest.raises(ConfigError, match="rect-cone-deg"):
        ProjectConfig(root=tmp_path, rect_cone_deg=95).validate()
    cone, gn = ProjectConfig(root=tmp_path).settings(), ProjectConfig(root=tmp_path, rect_rule="graspnet").settings()
    assert cone["rect_rule"] == "cone" and gn["rect_rule"] == "graspnet" and gn["approach_thresh"] == 0.99
    assert ProjectConfig(root=tmp_path, rect_cone_deg=30).settings() != cone


def test_grasp_part_rule_keeps_the_assigned_part_of_visible_parts_on_their_object():
    from rgtools.constants import part_key
    from rgtools.project import rect_parts_from_grasps

    label = np.zeros((10, 20), np.uint8)
    label[:, :10] = 4  # object 3 on the left half
    rects = np.zeros((4, 7), np.float32)
    rects[:, 6] = 3
    rects[:, :2] = [[2, 5], [3, 5], [15, 5], [4, 4]]  # the third centre is on the background
    grasp_parts = np.array([2, 1, 2, 0])
    visible = np.array([part_key(3, 2)])  # part 1 of object 3 is hidden in this frame
    assert rect_parts_from_grasps(rects, grasp_parts, label, visible).tolist() == [2, 0, 0, 0]


# ----------------------------------------------------------------------------- the topdown fallback


def _overhead_camera(height=0.5):
    """``T_table←cam`` of a camera ``height`` m above the table origin looking straight down (image x = table x)."""
    T = np.eye(4)
    T[:3, :3] = np.diag([1.0, -1.0, -1.0])
    T[2, 3] = height
    return T


def _flat_blade_scene(obstacle=False):
    """Depth (m) of a 2 cm wide, 2 mm thick blade lying along table y under an overhead camera, and a
    force-closure grasp across it whose own approach is horizontal (in scene collision as a 6D grasp)."""
    T = _overhead_camera()
    H, W = 480, 640
    depth = np.full((H, W), 0.5)
    cols = np.arange(W)
    x = (cols - 320) / 600 * 0.5
    depth[:, np.abs(x) <= 0.01] = 0.498
    if obstacle:  # a 5 cm tall box where the +x finger comes down
        depth[200:280, (x > 0.016) & (x < 0.024)] = 0.45
    c_table = np.array([0.0, 0.0, 0.001])       # contact centre at the blade's mid-thickness
    c_cam = np.linalg.inv(T)[:3] @ np.r_[c_table, 1]
    approach = np.array([0.0, 1.0, 0.0])          # camera y: along the table, the 6D grasp's own approach
    g = grasp(approach, (1, 0, 0), c_cam - 0.02 * approach, width=0.03, depth=0.02, score=0.9, obj_id=5)
    return T, depth, g


def test_topdown_fallback_re_executes_a_grasp_straight_down_and_draws_it():
    from rgtools.grasps.part_rects import topdown_rects

    T, depth, g = _flat_blade_scene()
    rects, kept = topdown_rects(g[None], K, T, depth)
    assert kept.tolist() == [0]
    z = 0.499
    np.testing.assert_allclose(rects[0, :2], [320, 240], atol=1e-3)        # π(c)
    np.testing.assert_allclose(np.abs(rects[0, 2:4] - rects[0, :2]), [0.015 * 600 / z, 0], atol=1e-3)
    assert rects[0, 4] == pytest.approx(0.02 * 600 / z, rel=1e-5) and rects[0, 6] == 5
    # a tall object in a finger's column, or a closing axis that is not horizontal: no rect
    T, depth, g = _flat_blade_scene(obstacle=True)
    assert len(topdown_rects(g[None], K, T, depth)[0]) == 0
    T, depth, g = _flat_blade_scene()
    steep = grasp([0, 1, 0], (1, 0, 1.5), g[13:16], width=0.03, depth=0.02)
    assert len(topdown_rects(steep[None], K, T, depth, closing_tilt_deg=45)[0]) == 0
    # the blade's own top surface is not in the finger columns (they stand outside the 3 cm opening)
    assert len(topdown_rects(g[None], K, T, depth, clearance=0.0)[0]) == 1


def test_project_frame_falls_back_to_topdown_rects_only_for_parts_without_a_rect():
    from rgtools.project import PartModel, ProjectFilters, project_frame

    T, depth, g = _flat_blade_scene()
    # object 5: a blade (part 1) seen from overhead; its model is a thin box in its own frame = the table's
    box = trimesh.creation.box((0.02, 0.16, 0.002))
    box.apply_translation([0, 0, 0.001])
    model = PartModel(obj_id=5, parts=["blade"], vertices=np.asarray(box.vertices, np.float32),
                      faces=np.asarray(box.faces), face_labels=np.ones(len(box.faces), np.int16),
                      points=np.asarray(box.vertices, np.float32), point_labels=np.ones(len(box.vertices), np.int16))
    pose = np.linalg.inv(T)                              # T_cam←obj with the object at the table origin
    label = np.where(depth < 0.4999, 6, 0).astype(np.uint8)[:, :]
    label[:160], label[320:] = 0, 0                        # the blade's 16 cm in the image rows 160–320
    depth_mm = np.rint(depth * 1000).astype(np.uint16)
    no_rect = np.zeros((0, 17), np.float32)              # the scene's only 6D grasp of it collides

    def fallback(obj_id):
        assert obj_id == 5
        return g[None], np.array([1], np.int16)

    run = dict(label=label, K=K, obj_ids=[5], poses=pose[None], models={5: model}, grasp_parts=np.zeros(0),
               depth_mm=depth_mm, table_from_cam=T, fallback_grasps=fallback)
    out = project_frame(grasps=no_rect, filters=ProjectFilters(), **run)
    assert out.part_areas[0] > 0 and out.part_num_rects.tolist() == [1] and out.rect_fallback.tolist() == [True]
    assert out.rect_parts.tolist() == [1]
    none = project_frame(grasps=no_rect, filters=ProjectFilters(rect_rule=RectRule(fallback="none")), **run)
    assert len(none.rects) == 0 and none.part_num_rects.tolist() == [0]
    # a part that already has a rect from the rule gets no fallback rects
    own = g.copy()
    own[4:13] = grasp([0, 0, 1], (1, 0, 0), g[13:16])[4:13]
    ruled = project_frame(grasps=own[None], filters=ProjectFilters(), **{**run, "grasp_parts": np.ones(1)})
    assert ruled.part_num_rects.tolist() == [1] and ruled.rect_fallback.tolist() == [False]
