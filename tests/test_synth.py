"""Tests of ``rgtools synth`` on the tiny dataset: it reads back, its poses, images and labels agree."""

from __future__ import annotations

import cv2
import numpy as np
import pytest

from rgtools import graspnet
from rgtools.catalog import bundled_catalog, catalog_for_root
from rgtools.grasps import FRICTION_LADDER, camera_matrix, grasps_to_rects, load_scene_grasps

TOL = 2e-3  # pose tolerance: the XML stores 4 decimals


def _frames(root):
    for scene_id in graspnet.list_scenes(root):
        for camera in graspnet.CAMERAS:
            for ann_id in graspnet.list_frames(root, scene_id, camera):
                yield scene_id, camera, ann_id


def test_reads_back_through_the_checker(tiny_dataset):
    report = graspnet.check_root(graspnet.CheckConfig(root=tiny_dataset, deep=True, poses=True))
    assert report.ok, [str(p) for p in report.errors]
    assert graspnet.list_scenes(tiny_dataset) == [0, 1]
    for camera in graspnet.CAMERAS:
        assert graspnet.list_frames(tiny_dataset, 0, camera) == [0, 1, 2]
    frame = graspnet.load_frame(tiny_dataset, 1, "realsense", 2)
    assert frame.rgb.shape == (720, 1280, 3) and frame.depth.shape == frame.label.shape == (720, 1280)


def test_catalog_matches_the_bundled_library(tiny_dataset):
    own, bundled = catalog_for_root(tiny_dataset), bundled_catalog("synthetic")
    assert sorted(own.objects) == [0, 2, 7, 11, 16, 17]
    for obj in own:
        assert obj == bundled[obj.id]
    assert graspnet.list_models(tiny_dataset) == sorted(own.objects)


def test_pose_invariants(tiny_dataset):
    for scene_id in graspnet.list_scenes(tiny_dataset):
        obj_ids = graspnet.read_object_id_list(graspnet.object_id_list_path(tiny_dataset, scene_id))
        collisions = graspnet.read_collision_labels(tiny_dataset, scene_id)
        assert len(collisions) == len(obj_ids) >= 4
        for obj_id, coll in zip(obj_ids, collisions, strict=True):
            assert coll.shape == graspnet.read_grasp_label(tiny_dataset, int(obj_id)).scores.shape
        for camera in graspnet.CAMERAS:
            C = graspnet.read_camera_poses(graspnet.camera_file(tiny_dataset, scene_id, camera, "camera_poses"))
            A = graspnet.read_cam0_wrt_table(graspnet.camera_file(tiny_dataset, scene_id, camera, "cam0_wrt_table"))
            np.testing.assert_allclose(C[0], np.eye(4), atol=1e-12)
            first = None
            for ann_id in range(len(C)):
                ids, X = graspnet.read_annotation(graspnet.frame_path(tiny_dataset, scene_id, camera,
                                                                      "annotations", ann_id))
                meta = graspnet.read_meta(graspnet.frame_path(tiny_dataset, scene_id, camera, "meta", ann_id))
                np.testing.assert_array_equal(ids, obj_ids)
                np.testing.assert_array_equal(meta.obj_ids, obj_ids)
                np.testing.assert_allclose(meta.poses, X, atol=TOL)
                in_cam0 = C[ann_id] @ X
                first = in_cam0 if first is None else first
                np.testing.assert_allclose(in_cam0, first, atol=TOL)
                # objects rest on the table: the lowest model vertex is at table height 0
                for k, obj_id in enumerate(obj_ids):
                    v = graspnet.read_model_points(tiny_dataset, int(obj_id)).astype(np.float64)
                    z = (v @ (A @ in_cam0[k])[:3, :3].T + (A @ in_cam0[k])[:3, 3])[:, 2]
                    assert abs(z.min()) < 3 * TOL


def _painter_labels(root, scene_id, camera, ann_id, shape):
    """Label image drawn independently of the renderer: every object triangle filled far to near with cv2."""
    ids, X = graspnet.read_annotation(graspnet.frame_path(root, scene_id, camera, "annotations", ann_id))
    K = graspnet.read_camK(graspnet.camera_file(root, scene_id, camera, "camK"))
    tris, values = [], []
    for obj_id, pose in zip(ids, X, strict=True):
        mesh = graspnet.read_model_mesh(root, int(obj_id))
        cam = np.asarray(mesh.vertices, np.float64) @ pose[:3, :3].T + pose[:3, 3]
        tri = cam[np.asarray(mesh.faces)]
        tris.append(tri)
        values.append(np.full(len(tri), int(obj_id) + 1))
    tris, values = np.concatenate(tris), np.concatenate(values)
    order = np.argsort(-tris[..., 2].mean(axis=1))
    uv = np.stack([K[0, 0] * tris[..., 0] / tris[..., 2] + K[0, 2], K[1, 1] * tris[..., 1] / tris[..., 2] + K[1, 2]], -1)
    # cv2 fills every pixel a polygon touches; drawing at 3x and keeping the sub-pixel at each pixel
    # centre (u -> 3u + 1) reduces that bias to a third of a pixel (thin parts such as blades need it)
    image = np.zeros((3 * shape[0], 3 * shape[1]), np.uint8)
    for t in order:
        cv2.fillPoly(image, [np.round((3 * uv[t] + 1) * 16).astype(np.int32)], int(values[t]), cv2.LINE_8, shift=4)
    return image[1::3, 1::3]


def test_label_png_matches_projected_meshes(tiny_dataset):
    checked = 0
    for scene_id, camera, ann_id in [(0, "kinect", 0), (1, "realsense", 2), (1, "kinect", 1)]:
        label = graspnet.read_label(graspnet.frame_path(tiny_dataset, scene_id, camera, "label", ann_id))
        drawn = _painter_labels(tiny_dataset, scene_id, camera, ann_id, label.shape)
        values = set(np.unique(label).tolist()) | set(np.unique(drawn).tolist())
        for value in sorted(values - {0}):
            a, b = label == value, drawn == value
            if max(a.sum(), b.sum()) < 300:  # barely visible (cut by the image border or hidden)
                continue
            iou = (a & b).sum() / (a | b).sum()
            assert iou >= 0.95, (scene_id, camera, ann_id, value - 1, iou)
            checked += 1
    assert checked >= 8


def test_depth_lies_on_mesh_surfaces_and_table(tiny_dataset):
    import open3d as o3d

    for scene_id, camera, ann_id in [(0, "realsense", 1), (1, "kinect", 0)]:
        frame = graspnet.load_frame(tiny_dataset, scene_id, camera, ann_id)
        z = frame.depth.astype(np.float64) / 1000.0
        v, u = np.nonzero(frame.depth > 0)
        K = frame.K
        points = np.stack([(u - K[0, 2]) * z[v, u] / K[0, 0], (v - K[1, 2]) * z[v, u] / K[1, 1], z[v, u]], -1)
        labels = frame.label[v, u].astype(int)
        assert (labels > 0).sum() > 2000
        for k, obj_id in enumerate(frame.obj_ids):
            mine = points[labels == obj_id + 1]
            if len(mine) < 50:
                continue
            inv = np.linalg.inv(frame.poses[k])
            local = mine @ inv[:3, :3].T + inv[:3, 3]
            mesh = graspnet.read_model_mesh(tiny_dataset, int(obj_id))
            scene = o3d.t.geometry.RaycastingScene()
            scene.add_triangles(o3d.core.Tensor(np.asarray(mesh.vertices, np.float32)),
                                o3d.core.Tensor(np.asarray(mesh.faces, np.uint32)))
            dist = scene.compute_distance(o3d.core.Tensor(local.astype(np.float32))).numpy()
            assert np.median(dist) < 1e-3 and np.quantile(dist, 0.95) < 3e-3, (obj_id, np.quantile(dist, 0.95))
        A = graspnet.read_cam0_wrt_table(graspnet.camera_file(tiny_dataset, scene_id, camera, "cam0_wrt_table"))
        T = A @ frame.camera_pose
        table = points[labels == 0] @ T[:3, :3].T + T[:3, 3]
        assert np.quantile(np.abs(table[:, 2]), 0.95) < 3e-3


def test_rect_labels_are_the_projected_scene_grasps(tiny_dataset):
    total = 0
    for scene_id, camera, ann_id in _frames(tiny_dataset):
        stored = graspnet.read_rect_labels(graspnet.frame_path(tiny_dataset, scene_id, camera, "rect", ann_id))
        grasps = load_scene_grasps(tiny_dataset, scene_id, camera, ann_id, fric_coef_thresh=1.0)
        K = graspnet.read_camK(graspnet.camera_file(tiny_dataset, scene_id, camera, "camK"))
        rects, _ = grasps_to_rects(grasps, K)
        np.testing.assert_array_equal(stored, rects)
        total += len(stored)
    assert total > 0


def test_grasp_label_values_are_in_range(tiny_dataset):
    ladder = np.asarray(FRICTION_LADDER, np.float32)
    for obj_id in graspnet.list_grasp_labels(tiny_dataset):
        label = graspnet.read_grasp_label(tiny_dataset, obj_id)
        assert label.scores.shape[1:] == (300, 12, 4) and label.points.shape[1:] == (3,)
        gt = graspnet.read_part_ground_truth(tiny_dataset, obj_id)
        if gt is None or not gt[1]:
            assert len(label.points) == 12  # part-less: the whole-surface points only
        else:  # 12 whole-surface points, then every part raised to the fixture's floor of 4
            import open3d as o3d

            mesh = graspnet.read_model_mesh(tiny_dataset, obj_id)
            scene = o3d.t.geometry.RaycastingScene()
            scene.add_triangles(o3d.core.Tensor(np.asarray(mesh.vertices, np.float32)),
                                o3d.core.Tensor(np.asarray(mesh.faces, np.uint32)))
            closest = scene.compute_closest_points(o3d.core.Tensor(label.points.astype(np.float32)))
            face = closest["primitive_ids"].numpy().astype(np.int64)  # the face each point lies on
            per_part = np.bincount(gt[0][face], minlength=len(gt[1]) + 1)[1:]
            assert len(label.points) >= 12 and (per_part >= 4).all(), (obj_id, per_part)
        angles, depths, widths = np.moveaxis(label.offsets, -1, 0)
        k = angles / (np.pi / 12)
        np.testing.assert_allclose(k, np.round(k), atol=1e-4)
        assert set(np.round(k).astype(int).ravel().tolist()) == set(range(12))
        np.testing.assert_allclose(np.unique(depths), [0.01, 0.02, 0.03, 0.04], atol=1e-6)
        good = label.scores > 0
        assert np.isin(label.scores[good], ladder).all()
        assert np.all(label.scores[~good] == -1)
        assert good.mean() > 0.02  # every object has force-closure grasps
        assert widths[good].max() <= 0.1 + 1e-6 and widths[good].min() > 0
        assert (good & ~label.collision).any()
        assert label.collision[~good].sum() == 0  # collision is tested for force-closure grasps only


def test_image_value_ranges(tiny_dataset):
    for scene_id, camera, ann_id in _frames(tiny_dataset):
        obj_ids = graspnet.read_object_id_list(graspnet.object_id_list_path(tiny_dataset, scene_id))
        label = graspnet.read_label(graspnet.frame_path(tiny_dataset, scene_id, camera, "label", ann_id))
        assert set(np.unique(label).tolist()) <= {0, *(obj_ids + 1).tolist()}
        depth = graspnet.read_depth(graspnet.frame_path(tiny_dataset, scene_id, camera, "depth", ann_id))
        valid = depth[depth > 0]
        assert valid.size > 0.9 * depth.size and 200 < np.median(valid) < 1000
        assert np.all(depth[label > 0] > 0)


def test_part_ground_truth_matches_the_catalog(tiny_dataset):
    catalog = catalog_for_root(tiny_dataset)
    for obj in catalog:
        labels, parts = graspnet.read_part_ground_truth(tiny_dataset, obj.id)
        assert parts == obj.parts
        assert len(labels) == len(graspnet.read_model_mesh(tiny_dataset, obj.id).faces)
        if obj.parts:
            assert set(np.unique(labels).tolist()) == set(range(1, len(obj.parts) + 1))
        else:
            assert not labels.any()


def test_camera_intrinsics_are_graspnets(tiny_dataset):
    for camera in graspnet.CAMERAS:
        K = graspnet.read_camK(graspnet.camera_file(tiny_dataset, 0, camera, "camK"))
        np.testing.assert_allclose(K, camera_matrix(camera))


@pytest.mark.parametrize("camera", graspnet.CAMERAS)
def test_trajectory_looks_at_the_table(tiny_dataset, camera):
    A = graspnet.read_cam0_wrt_table(graspnet.camera_file(tiny_dataset, 0, camera, "cam0_wrt_table"))
    C = graspnet.read_camera_poses(graspnet.camera_file(tiny_dataset, 0, camera, "camera_poses"))
    T = A[None] @ C
    assert np.all(T[:, 2, 3] > 0.2)  # above the table
    assert np.all(T[:, 2, 2] < -0.5)  # optical axis pointing down at it
    np.testing.assert_allclose(np.linalg.det(T[:, :3, :3]), 1.0, atol=1e-9)
