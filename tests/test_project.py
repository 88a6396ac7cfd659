"""rgtools.project: a hand-built two-part scene with a known answer, and a run over the synthetic dataset."""

from __future__ import annotations

import json
from types import SimpleNamespace

import numpy as np
import pytest
import trimesh

from rgtools import formats, project
from rgtools.project import PartModel, ProjectFilters
from rgtools.testing import run_cli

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
    for name in formats.FRAME_ARRAYS:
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
    # The grasp part rule gives each rect its 6D grasp's part: here the same as the mask under the centre.
    from rgtools.grasps.part_rects import RectRule

    by_grasp = project.project_frame(label, K, [0, 1, 2], poses, {0: two_box_model()}, grasps, grasp_parts,
                                     ProjectFilters(min_mask_area=50, min_part_area=1, max_grasps_per_part=0,
                                                    rect_rule=RectRule(part_rule="grasp")))
    np.testing.assert_array_equal(by_grasp.rect_parts, out.rect_parts)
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


# ----------------------------------------------------------------------------- a whole root, end to end

MINI_K = np.array([[160.0, 0, 79.5], [0, 160.0, 59.5], [0, 0, 1]])
MINI_H, MINI_W = 120, 160


def cylinder_model():
    mesh = trimesh.creation.cylinder(radius=0.03, height=0.09, sections=32).subdivide()
    z = mesh.triangles_center[:, 2]
    return mesh, (1 + (z > -0.015) + (z > 0.015)).astype(np.int16)


def render_gt(meshes, face_labels, poses, K, shape):
    """(label png, depth mm, GT part mask) by ray casting the posed meshes (test-side, independent)."""
    import open3d as o3d

    scene = o3d.t.geometry.RaycastingScene()
    for mesh, pose in zip(meshes, poses, strict=True):
        v = np.asarray(mesh.vertices) @ pose[:3, :3].T + pose[:3, 3]
        scene.add_triangles(o3d.core.Tensor(v.astype(np.float32)), o3d.core.Tensor(mesh.faces.astype(np.uint32)))
    v, u = np.mgrid[0 : shape[0], 0 : shape[1]]
    d = np.stack([(u - K[0, 2]) / K[0, 0], (v - K[1, 2]) / K[1, 1], np.ones(u.shape)], -1).reshape(-1, 3)
    rays = np.concatenate([np.zeros_like(d), d], axis=1).astype(np.float32)
    hit = scene.cast_rays(o3d.core.Tensor(rays))
    gid = hit["geometry_ids"].numpy().astype(np.int64)
    prim = hit["primitive_ids"].numpy().astype(np.int64)
    valid = gid != o3d.t.geometry.RaycastingScene.INVALID_ID
    label = np.where(valid, gid + 1, 0)
    gt = np.zeros(len(gid), np.int64)
    for g, fl in enumerate(face_labels):
        sel = valid & (gid == g)
        if fl is not None:
            gt[sel] = fl[prim[sel]]
    depth = np.where(valid, np.rint(hit["t_hit"].numpy() * 1000), 0)
    return label.reshape(shape), depth.reshape(shape).astype(np.uint16), gt.reshape(shape)


@pytest.fixture(scope="module")
def mini_root(tmp_path_factory):
    """A root with a two-box object (0), a three-part cylinder (1) and a box without parts (2): one scene,
    kinect only, 3 frames of 160×120 px in which the cylinder hides part of the two-box object."""
    from scipy.spatial.transform import Rotation

    from rgtools import graspnet as g
    from rgtools.grasps import ANGLES, DEPTHS

    root = tmp_path_factory.mktemp("parts") / "mini"
    rng = np.random.default_rng(0)
    m0 = two_box_model()
    mesh0 = trimesh.Trimesh(m0.vertices, m0.faces, process=False)
    mesh1, fl1 = cylinder_model()
    mesh2 = trimesh.creation.box((0.05, 0.05, 0.05))
    meshes, face_labels = [mesh0, mesh1, mesh2], [m0.face_labels, fl1, None]
    names = [("twobox", ["left", "right"]), ("can", ["base", "body", "top"]), ("block", [])]
    fileio_catalog = {"dataset": "mini", "version": 1, "objects": [
        {"id": i, "name": n, "category": n, "parts": p} for i, (n, p) in enumerate(names)]}
    from rgtools import fileio

    fileio.write_json(g.catalog_path(root), fileio_catalog)
    for obj_id, (mesh, fl) in enumerate(zip(meshes, face_labels, strict=True)):
        g.write_model(root, obj_id, trimesh.Trimesh(mesh.vertices, mesh.faces, process=False))
        if fl is not None:
            g.write_part_ground_truth(root, obj_id, fl, names[obj_id][1])
        n = 12
        points, _ = trimesh.sample.sample_surface(mesh, n, seed=obj_id)
        shape = (n, 300, 12, 4)
        offsets = np.empty((*shape, 3), np.float32)
        offsets[..., 0] = ANGLES[None, None, :, None]
        offsets[..., 1] = DEPTHS
        offsets[..., 2] = 0.04
        scores = np.where(rng.random(shape) < 0.3, rng.choice([0.1, 0.2, 0.4, 0.8], shape), -1.0)
        g.write_grasp_label(root, obj_id, points, offsets, scores, np.zeros(shape, bool))
    obj_ids = [0, 1, 2]
    X0 = np.tile(np.eye(4), (3, 1, 1))
    X0[0, :3, 3] = (-0.02, 0.0, 0.55)
    X0[1, :3, :3] = Rotation.from_euler("x", 80, degrees=True).as_matrix()
    X0[1, :3, 3] = (0.04, 0.01, 0.45)
    X0[2, :3, :3] = Rotation.from_euler("xyz", (20, 30, 10), degrees=True).as_matrix()
    X0[2, :3, 3] = (-0.13, -0.06, 0.6)
    cams = np.tile(np.eye(4), (3, 1, 1))  # C_i = T_cam0<-cam_i
    for i in (1, 2):
        cams[i, :3, :3] = Rotation.from_euler("y", 4 * i, degrees=True).as_matrix()
        cams[i, :3, 3] = (0.03 * i, 0.0, 0.0)
    g.write_object_id_list(g.object_id_list_path(root, 0), obj_ids)
    collisions = np.zeros((len(obj_ids), 12, 300, 12, 4), bool)
    collisions[:, :2] = True  # the first two grasp points of every object collide in this scene
    g.write_collision_labels(root, 0, list(collisions))
    g.write_camK(g.camera_file(root, 0, "kinect", "camK"), MINI_K)
    g.write_camera_poses(g.camera_file(root, 0, "kinect", "camera_poses"), cams)
    g.write_cam0_wrt_table(g.camera_file(root, 0, "kinect", "cam0_wrt_table"), np.eye(4))
    gts = []
    for a in range(3):
        X = np.linalg.inv(cams[a]) @ X0
        label, depth, gt = render_gt(meshes, face_labels, X, MINI_K, (MINI_H, MINI_W))
        g.write_rgb(g.frame_path(root, 0, "kinect", "rgb", a), np.zeros((MINI_H, MINI_W, 3), np.uint8))
        g.write_depth(g.frame_path(root, 0, "kinect", "depth", a), depth)
        g.write_label(g.frame_path(root, 0, "kinect", "label", a), label.astype(np.uint8))
        g.write_meta(g.frame_path(root, 0, "kinect", "meta", a), X, obj_ids, MINI_K)
        g.write_annotation(g.frame_path(root, 0, "kinect", "annotations", a), obj_ids, X)
        gts.append((label, gt))
    return SimpleNamespace(root=root, gts=gts, names=names)


def part_ious(fl, label, gt, names):
    """IoU per visible GT part, matched by part name (object, part name) -> IoU."""
    out = {}
    for obj_id, (_, part_names) in enumerate(names):
        for k, name in enumerate(part_names, start=1):
            gt_mask = (label == obj_id + 1) & (gt == k)
            if gt_mask.sum() == 0 or obj_id not in fl.obj_ids:
                continue
            rows = (fl.part_obj_ids == obj_id) & (fl.part_names == name)
            pk = int(fl.part_indices[rows][0])
            mask = fl.part_pixels(label, obj_id, pk)
            out[(obj_id, name)] = (mask & gt_mask).sum() / (mask | gt_mask).sum()
    return out


def test_run_over_a_root_matches_ground_truth_and_resumes(mini_root, tmp_path):
    from rgtools import assign as assign_mod
    from rgtools import graspnet, grasps, parts
    from rgtools.workspace import Workspace

    root = mini_root.root
    ws = Workspace.for_root(root, tmp_path / "ws")
    parts.import_ground_truth(root, ws)
    report = assign_mod.run_assign(assign_mod.AssignConfig(root=root, workspace=ws.path))
    assert report.objects_without_parts == [2]
    assert [o.obj_id for o in report.objects] == [0, 1]
    cfg = project.ProjectConfig(root=root, workspace=ws.path, min_mask_area=10, min_part_area=0)
    first = project.run_project(cfg)
    assert (first.frames_written, first.frames_skipped) == (3, 0)
    assert first.objects_without_parts == [2]
    for a, (label, gt) in enumerate(mini_root.gts):
        fl = project.load_frame_labels(ws.frame(0, "kinect", a))
        assert fl.obj_ids.tolist() == [0, 1, 2] and fl.obj_has_parts.tolist() == [True, True, False]
        ious = part_ious(fl, label, gt, mini_root.names)
        assert len(ious) >= 4 and min(ious.values()) >= 0.98, ious  # rendered exactly: near 1
        assert not fl.part_mask[label == 3].any()  # the object without parts has no part pixels
        # 6D grasps: the friction filter and the scene's collision labels hold, parts follow the assignment.
        assert (fl.grasps[:, grasps.SCORE] >= 1.1 - 0.4 - 1e-6).all()
        label_shape = (12, 300, 12, 4)
        for obj_id in (0, 1, 2):
            gl = graspnet.read_grasp_label(root, obj_id)
            mu = np.asarray(gl.scores)
            expected = int(((mu > 0) & (mu <= 0.4))[2:].sum())
            assert fl.obj_num_grasps[fl.obj_ids == obj_id].tolist() == [expected]
        a0 = assign_mod.load_assignment(ws.assign(0))
        assert a0.label_shape == label_shape
        # Rects (default part rule "grasp"): a part only with the centre on the same object and the part
        # visible; it agrees with the part mask under the centre for nearly every rect.
        c = np.rint(fl.rects[:, :2]).astype(int)
        on_obj = label[c[:, 1], c[:, 0]] == fl.rects[:, 6] + 1
        assert not fl.rect_parts[~on_obj].any()
        visible = {(int(o), int(k))
                   for o, k, area in zip(fl.part_obj_ids, fl.part_indices, fl.part_areas, strict=True) if area}
        on_part = fl.rect_parts > 0
        assert {(int(o), int(k)) for o, k in zip(fl.rects[on_part, 6], fl.rect_parts[on_part], strict=True)} <= visible
        assert (fl.rect_parts == np.where(on_obj, fl.part_mask[c[:, 1], c[:, 0]], 0)).mean() > 0.9
    # Resume: nothing to do; a removed frame is rewritten alone; a changed setting re-runs everything.
    assert project.run_project(cfg).frames_written == 0
    ws.frame(0, "kinect", 1).unlink()
    assert project.run_project(cfg).frames_written == 1
    cfg.min_part_area = 5
    assert project.run_project(cfg).frames_written == 3
    # The "mask" part rule: the part mask at the centre pixel, on the same object.
    cfg.rect_part_rule = "mask"
    assert project.run_project(cfg).frames_written == 3
    for a, (label, _) in enumerate(mini_root.gts):
        fl = project.load_frame_labels(ws.frame(0, "kinect", a))
        c = np.rint(fl.rects[:, :2]).astype(int)
        on_obj = label[c[:, 1], c[:, 0]] == fl.rects[:, 6] + 1
        np.testing.assert_array_equal(fl.rect_parts, np.where(on_obj, fl.part_mask[c[:, 1], c[:, 0]], 0))
    # A truncated frame file is rewritten, not trusted.
    path = ws.frame(0, "kinect", 2)
    path.write_bytes(path.read_bytes()[:50])
    assert project.run_project(cfg).frames_written == 1
    project.load_frame_labels(path)
    # Part labels edited after `assign`: the stale assignment is refused with a clear message.
    obj = parts.load_object_parts(ws, 0)
    obj.point_labels = np.where(obj.point_labels == 1, 2, obj.point_labels).astype(np.int16)
    parts.save_object_parts(ws, obj)
    with pytest.raises(project.DataError, match="rgtools assign"):
        project.run_project(cfg)


def test_cli_runs_the_pipeline(mini_root, tmp_path, capsys):
    from rgtools import parts
    from rgtools.workspace import Workspace

    root, wsp = mini_root.root, tmp_path / "ws"
    parts.import_ground_truth(root, Workspace.for_root(root, wsp))
    assert run_cli(["assign", "--root", str(root), "--workspace", str(wsp)]) == 0
    out = capsys.readouterr().out
    assert "twobox" in out and "without usable part labels" in out and "2" in out.splitlines()[-1]
    assert "up to date" not in out
    assert run_cli(["assign", "--root", str(root), "--workspace", str(wsp)]) == 0
    assert capsys.readouterr().out.count("(up to date)") == 2
    report = json.loads((wsp / "assign" / "report.json").read_text())
    assert report["objects_without_parts"] == [2] and report["settings"]["margin"] == 0.005
    assert run_cli(["project", "--root", str(root), "--workspace", str(wsp), "--workers", "2",
                   "--drop-objects", "2"]) == 0
    assert "3 frame(s) written" in capsys.readouterr().out
    fl = project.load_frame_labels(Workspace.for_root(root, wsp).frame(0, "kinect", 0))
    assert 2 not in fl.obj_ids and 2 in fl.dropped_obj_ids
    assert run_cli(["stats", "--root", str(root), "--workspace", str(wsp)]) == 0
    assert "Num. samples: 3" in capsys.readouterr().out
    assert run_cli(["project", "--root", str(root), "--workspace", str(wsp), "--drop-objects", "x"]) == 1
    assert "--drop-objects" in capsys.readouterr().err


def test_synthetic_dataset_part_masks_match_ground_truth(tiny_dataset, tmp_path):
    """GT parts imported as "auto" → assign → project; every visible part's mask has IoU ≥ 0.9 with the GT
    part mask ray-cast here from the ground-truth face labels."""
    from rgtools import assign as assign_mod
    from rgtools import graspnet, parts
    from rgtools.catalog import catalog_for_root
    from rgtools.workspace import Workspace

    root = tiny_dataset
    ws = Workspace.for_root(root, tmp_path / "ws")
    parts.import_ground_truth(root, ws)
    assign_mod.run_assign(assign_mod.AssignConfig(root=root, workspace=ws.path))
    project.run_project(project.ProjectConfig(root=root, workspace=ws.path, min_mask_area=0, min_part_area=0,
                                              workers=2))
    catalog = catalog_for_root(root)
    gt_ids = graspnet.list_part_ground_truth(root)
    assert gt_ids, "the synthetic dataset has part ground truth"
    meshes = {o: graspnet.read_model_mesh(root, o) for o in graspnet.list_models(root)}
    gt_parts = {o: graspnet.read_part_ground_truth(root, o) for o in gt_ids}
    checked = 0
    for scene_id, camera, ann_id in project.list_frame_tasks(root):
        label = graspnet.read_label(graspnet.frame_path(root, scene_id, camera, "label", ann_id))
        meta = graspnet.read_meta(graspnet.frame_path(root, scene_id, camera, "meta", ann_id))
        K = graspnet.read_camK(graspnet.camera_file(root, scene_id, camera, "camK"))
        obj_ids = [int(o) for o in meta.obj_ids]
        rendered, _, gt = render_gt([meshes[o] for o in obj_ids],
                                    [gt_parts[o][0] if o in gt_parts else None for o in obj_ids],
                                    meta.poses, K, label.shape)
        rendered_ids = np.where(rendered > 0, np.asarray(obj_ids)[np.maximum(rendered - 1, 0)] + 1, 0)
        fl = project.load_frame_labels(ws.frame(scene_id, camera, ann_id))
        for o in obj_ids:
            if o not in gt_parts:
                assert not fl.part_mask[label == o + 1].any()
                continue
            face_labels, names = gt_parts[o]
            for k, name in enumerate(names, start=1):
                gt_mask = (label == o + 1) & (rendered_ids == o + 1) & (gt == k)
                if gt_mask.sum() < 20:
                    continue
                row = (fl.part_obj_ids == o) & (fl.part_names == name)
                assert row.sum() == 1, (o, name, fl.part_names)
                mask = fl.part_pixels(label, o, int(fl.part_indices[row][0]))
                iou = (mask & gt_mask).sum() / (mask | gt_mask).sum()
                assert iou >= 0.9, (scene_id, camera, ann_id, catalog[o].name, name, iou)
                checked += 1
    assert checked >= 10


def test_bad_frame_in_a_worker_is_a_one_line_error(mini_root, tmp_path):
    import shutil

    from rgtools import graspnet
    from rgtools.errors import RgtoolsError

    root = tmp_path / "copy"
    shutil.copytree(mini_root.root, root)
    bad = graspnet.frame_path(root, 0, "kinect", "label", 1)
    bad.write_bytes(bad.read_bytes()[:40])
    cfg = project.ProjectConfig(root=root, workspace=tmp_path / "ws", workers=2)
    with pytest.raises(RgtoolsError, match="label/0001.png"):
        project.run_project(cfg)
    assert not (cfg.workspace / "frames/scene_0000/kinect/0001.npz").exists()


def test_6d_grasp_parts_follow_the_grasp_centre():
    """assign + scene grasps: each 6D grasp's part is the part of the annotation point nearest to its centre
    t + R·[depth, 0, 0], recomputed here from the 17 columns by brute force."""
    from rgtools import assign as assign_mod
    from rgtools import grasps as grasps_mod

    model = two_box_model()
    rng = np.random.default_rng(3)
    points = np.array([[-0.01, 0.0, -HALF_Z], [0.005, 0.01, -HALF_Z], [0.03, -0.02, HALF_Z]], np.float32)
    shape = (3, grasps_mod.NUM_VIEWS, grasps_mod.NUM_ANGLES, grasps_mod.NUM_DEPTHS)
    offsets = np.empty((*shape, 3), np.float32)
    offsets[..., 0] = grasps_mod.ANGLES[None, None, :, None]
    offsets[..., 1] = grasps_mod.DEPTHS
    offsets[..., 2] = 0.03
    scores = np.where(rng.random(shape) < 0.05, 0.2, -1.0).astype(np.float32)
    label = SimpleNamespace(points=points, offsets=offsets, scores=scores)
    a = assign_mod.assign_object(0, model.parts, model.points, model.point_labels, points, shape,
                                 -grasps_mod.generate_views(), grasps_mod.DEPTHS, 0.005)
    pose = POSE.copy()
    pose[:3, :3] = trimesh.transformations.rotation_matrix(0.7, (0.3, 1, 0.2))[:3, :3]
    g, parts = project.scene_part_grasps([0], pose[None], {0: label}, {0: a})
    assert len(g) == int((scores > 0).sum()) > 500
    sample = rng.choice(len(g), 400, replace=False)  # the brute force below is O(grasps × points)
    g, parts = g[sample], parts[sample]
    rot = g[:, grasps_mod.ROTATION].reshape(-1, 3, 3).astype(np.float64)
    centres_cam = g[:, grasps_mod.TRANSLATION] + rot[:, :, 0] * g[:, grasps_mod.DEPTH, None]
    centres = (centres_cam - pose[:3, 3]) @ pose[:3, :3]
    nearest = np.linalg.norm(centres[:, None, :] - model.points[None], axis=2).argmin(axis=1)
    expected = model.point_labels[nearest]
    np.testing.assert_array_equal(parts, expected)
    assert set(parts.tolist()) == {1, 2}


def test_empty_frame(tmp_path):
    out = project.project_frame(np.zeros((H, W), np.uint8), K, [], np.zeros((0, 4, 4)), {}, np.zeros((0, 17)),
                                np.zeros(0), ProjectFilters())
    assert out.obj_ids.size == 0 and out.rects.shape == (0, 7) and out.grasps.shape == (0, 17)
    assert not out.part_mask.any() and out.part_mask.shape == (H, W)
    project.save_frame_labels(tmp_path / "e.npz", out)
    assert project.load_frame_labels(tmp_path / "e.npz").part_names.size == 0


def test_docs_commands_parse():
    """Every ``rgtools`` line in docs/parts-pipeline.md's bash blocks parses against the real CLI."""
    import re
    import shlex
    from pathlib import Path

    import typer

    from rgtools.cli import app

    doc = Path(__file__).resolve().parent.parent / "docs" / "parts-pipeline.md"
    root = typer.main.get_command(app)
    lines = [line.split("  #")[0].strip() for block in re.findall(r"```bash\n(.*?)```", doc.read_text(), re.S)
             for line in block.splitlines()]
    commands = [shlex.split(line)[1:] for line in lines if line.startswith("rgtools ")]
    assert {c[0] for c in commands} >= {"assign", "project", "stats"}
    for args in commands:
        ctx = root.make_context("rgtools", list(args))
        rest = [*getattr(ctx, "_protected_args", []), *ctx.args]
        _, sub, sub_args = root.resolve_command(ctx, rest)
        if hasattr(sub, "resolve_command"):  # a group such as `rgtools parts`
            sub_ctx = sub.make_context(sub.name, list(sub_args), parent=ctx)
            _, sub, sub_args = sub.resolve_command(sub_ctx, [*getattr(sub_ctx, "_protected_args", []),
                                                             *sub_ctx.args])
        sub.make_context(sub.name, list(sub_args), parent=ctx)


def test_bounded_model_caches_give_the_same_frames(mini_root, tmp_path, monkeypatch):
    """A worker keeps at most MAX_BUILT_MODELS ray-casting scenes (and ASSIGN_CACHE_BYTES of assignments,
    CANDIDATES_CACHE_BYTES of grasp candidates); with room for one of each, every frame is rebuilt from
    dropped caches and must not change."""
    import zipfile

    from rgtools import assign as assign_mod
    from rgtools import parts
    from rgtools.workspace import Workspace

    def members(folder):
        out = {}
        for path in sorted(folder.glob("scene_*/*/[0-9][0-9][0-9][0-9].npz")):
            with zipfile.ZipFile(path) as z:  # the zip headers carry the write time: compare the arrays
                out[path.name] = {n: z.read(n) for n in z.namelist()}
        return out

    frames = {}
    for name, built, assigned in (("roomy", 24, 256 << 20), ("tight", 1, 1)):
        ws = Workspace.for_root(mini_root.root, tmp_path / name)
        parts.import_ground_truth(mini_root.root, ws)
        assign_mod.run_assign(assign_mod.AssignConfig(root=mini_root.root, workspace=ws.path))
        monkeypatch.setattr(project, "MAX_BUILT_MODELS", built)
        monkeypatch.setattr(project, "ASSIGN_CACHE_BYTES", assigned)
        monkeypatch.setattr(project, "CANDIDATES_CACHE_BYTES", assigned)
        project.run_project(project.ProjectConfig(root=mini_root.root, workspace=ws.path, min_mask_area=10))
        frames[name] = members(ws.frames_dir)
        if name == "tight":
            assert len(project._worker["built"]) == 1 and len(project._worker["assignments"]) == 1
            assert len(project._worker["candidates"]) == 1
    assert len(frames["roomy"]) == 3 and frames["tight"] == frames["roomy"]


def test_executor_and_address_are_checked(mini_root):
    from rgtools.errors import ConfigError

    with pytest.raises(ConfigError, match="--address"):
        project.ProjectConfig(root=mini_root.root, address="auto").validate()
    with pytest.raises(ConfigError, match="--executor"):
        project.ProjectConfig(root=mini_root.root, executor="dask").validate()  # type: ignore[arg-type]
    project.ProjectConfig(root=mini_root.root, executor="ray", address="auto").validate()
