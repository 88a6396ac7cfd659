"""rgtools.graspnet: paths, discovery, write → read identity for every file kind, bad input."""

from __future__ import annotations

import shutil
import xml.etree.ElementTree as ET
import zipfile

import cv2
import numpy as np
import pytest
import scipy.io
import trimesh
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

from rgtools import graspnet as g
from rgtools.errors import ConfigError, DataError


def random_poses(n: int, seed: int = 0) -> np.ndarray:
    rng = np.random.default_rng(seed)
    poses = np.tile(np.eye(4), (n, 1, 1))
    poses[:, :3, :3] = Rotation.random(n, random_state=seed).as_matrix()
    poses[:, :3, 3] = rng.uniform(-0.5, 0.5, (n, 3))
    return poses


def assert_one_line(exc: DataError, path) -> None:
    text = str(exc)
    assert "\n" not in text
    assert str(path) in text


# --- paths and splits ---------------------------------------------------------------------------------


def test_package_re_exports_each_modules_public_names():
    import importlib

    for name in ("check", "files", "frames", "layout", "objects", "sdf"):
        module = importlib.import_module(f"rgtools.graspnet.{name}")
        assert module.__all__ and len(set(module.__all__)) == len(module.__all__)
        for public in module.__all__:
            assert getattr(g, public) is getattr(module, public), (name, public)
    assert g.load_frame is g.frames.load_frame and g.frame_path is g.layout.frame_path
    assert g.parse_scene_ids("test_seen") == list(range(100, 130))


def test_paths_use_graspnet_names_and_padding(tmp_path):
    assert g.frame_path(tmp_path, 3, "kinect", "rgb", 7) == tmp_path / "scenes/scene_0003/kinect/rgb/0007.png"
    assert g.frame_path(tmp_path, 120, "realsense", "meta", 255).as_posix().endswith(
        "scenes/scene_0120/realsense/meta/0255.mat")
    assert g.frame_path(tmp_path, 0, "kinect", "annotations", 0).name == "0000.xml"
    assert g.frame_path(tmp_path, 0, "kinect", "rect", 1).as_posix().endswith("kinect/rect/0001.npy")
    assert g.camera_file(tmp_path, 1, "kinect", "camK") == tmp_path / "scenes/scene_0001/kinect/camK.npy"
    assert g.model_dir(tmp_path, 5) == tmp_path / "models/005"
    assert g.grasp_label_path(tmp_path, 18) == tmp_path / "grasp_label/018_labels.npz"
    assert g.collision_label_path(tmp_path, 9) == tmp_path / "collision_label/scene_0009/collision_labels.npz"
    assert g.part_ground_truth_path(tmp_path, 4) == tmp_path / "parts_gt/004.npz"
    assert g.catalog_path(tmp_path) == tmp_path / "catalog.json"
    with pytest.raises(ConfigError, match="camera"):
        g.frame_path(tmp_path, 0, "webcam", "rgb", 0)
    with pytest.raises(ConfigError, match="kind"):
        g.frame_path(tmp_path, 0, "kinect", "normals", 0)


def test_splits_and_intersection_with_root(tiny_graspnet_root):
    assert g.split_scene_ids("train") == list(range(100))
    assert g.split_scene_ids("test") == list(range(100, 190))
    seen, similar, novel = (g.split_scene_ids(s) for s in ("test_seen", "test_similar", "test_novel"))
    assert seen + similar + novel == g.split_scene_ids("test")
    assert len(g.split_scene_ids("all")) == 190
    assert g.split_scene_ids("train", tiny_graspnet_root.root) == tiny_graspnet_root.scene_ids
    assert g.split_scene_ids("test", tiny_graspnet_root.root) == []
    with pytest.raises(ConfigError, match="unknown split"):
        g.split_scene_ids("val")


def test_discovery_counts_come_from_the_data(tiny_graspnet_root, tmp_path):
    t = tiny_graspnet_root
    assert g.list_scenes(t.root) == t.scene_ids
    assert g.list_frames(t.root, 0, "kinect") == list(range(t.num_frames))
    assert g.list_models(t.root) == t.obj_ids
    assert g.list_grasp_labels(t.root) == t.obj_ids
    assert g.list_part_ground_truth(t.root) == t.obj_ids
    # non-matching names are ignored; a frame with only some files still counts
    root = tmp_path / "r"
    (root / "scenes" / "scene_0004" / "kinect" / "depth").mkdir(parents=True)
    (root / "scenes" / "notes").mkdir()
    (root / "scenes" / "scene_0004" / "kinect" / "depth" / "0009.png").write_bytes(b"x")
    (root / "scenes" / "scene_0004" / "kinect" / "depth" / "readme.txt").write_bytes(b"x")
    (root / "scenes" / "scene_0004" / "kinect" / "depth" / "00012.png").write_bytes(b"x")  # not 0012.png
    (root / "scenes" / "scene_0004" / "kinect" / "depth" / "0013.mat").write_bytes(b"x")  # wrong kind
    (root / "scenes" / "scene_04").mkdir()
    assert g.list_scenes(root) == [4]
    assert g.list_frames(root, 4, "kinect") == [9]
    assert g.list_frames(root, 4, "realsense") == []
    assert g.list_models(root) == [] and g.list_grasp_labels(root) == []


# --- images -------------------------------------------------------------------------------------------


def test_rgb_round_trip_is_byte_identical(tmp_path):
    rgb = np.random.default_rng(1).integers(0, 256, (20, 30, 3), dtype=np.uint8)
    rgb[0, 0] = (255, 0, 0)
    g.write_rgb(tmp_path / "a.png", rgb)
    back = g.read_rgb(tmp_path / "a.png")
    assert back.dtype == np.uint8 and back.shape == (20, 30, 3)
    np.testing.assert_array_equal(back, rgb)
    # channel order on disk is what any PNG reader calls RGB (cv2 gives BGR)
    assert tuple(cv2.imread(str(tmp_path / "a.png"))[0, 0]) == (0, 0, 255)
    g.write_rgb(tmp_path / "b.png", back)
    assert (tmp_path / "a.png").read_bytes() == (tmp_path / "b.png").read_bytes()
    assert g.png_header(tmp_path / "a.png") == (30, 20, 8, 2)


def test_depth_round_trip_uint16_mm(tmp_path):
    depth = np.random.default_rng(2).integers(0, 65536, (16, 12)).astype(np.uint16)
    g.write_depth(tmp_path / "d.png", depth)
    back = g.read_depth(tmp_path / "d.png")
    assert back.dtype == np.uint16
    np.testing.assert_array_equal(back, depth)
    assert g.png_header(tmp_path / "d.png")[2:] == (16, 0)
    g.write_depth(tmp_path / "e.png", back)
    assert (tmp_path / "d.png").read_bytes() == (tmp_path / "e.png").read_bytes()
    g.write_depth(tmp_path / "i.png", depth.astype(np.int32))  # integer mm are accepted
    np.testing.assert_array_equal(g.read_depth(tmp_path / "i.png"), depth)
    with pytest.raises(ValueError):
        g.write_depth(tmp_path / "f.png", depth.astype(np.float32))
    with pytest.raises(ValueError):
        g.write_depth(tmp_path / "f.png", np.full((2, 2), 70000))


def test_label_8_and_16_bit(tmp_path):
    small = np.random.default_rng(3).integers(0, 89, (10, 11))
    g.write_label(tmp_path / "l8.png", small)
    assert g.png_header(tmp_path / "l8.png")[2:] == (8, 0)
    back = g.read_label(tmp_path / "l8.png")
    assert back.dtype == np.uint16
    np.testing.assert_array_equal(back, small)
    large = small.copy()
    large[0, 0] = 300
    g.write_label(tmp_path / "l16.png", large)
    assert g.png_header(tmp_path / "l16.png")[2:] == (16, 0)
    np.testing.assert_array_equal(g.read_label(tmp_path / "l16.png"), large)
    # a 16-bit label written by another tool is read as well
    cv2.imwrite(str(tmp_path / "other.png"), small.astype(np.uint16))
    np.testing.assert_array_equal(g.read_label(tmp_path / "other.png"), small)
    g.write_label(tmp_path / "again.png", back)
    assert (tmp_path / "again.png").read_bytes() == (tmp_path / "l8.png").read_bytes()


# --- meta.mat -----------------------------------------------------------------------------------------


def test_meta_round_trip_and_exact_keys_and_dtypes(tmp_path):
    poses, ids = random_poses(3), np.array([4, 0, 17])
    K = np.array([[631.5, 0, 638.4], [0, 631.2, 366.5], [0, 0, 1]])
    path = tmp_path / "meta" / "0000.mat"
    g.write_meta(path, poses, ids, K)
    raw = scipy.io.loadmat(path)
    assert raw["poses"].dtype == np.float32 and raw["poses"].shape == (3, 4, 3)
    assert raw["cls_indexes"].dtype == np.int64 and raw["cls_indexes"].shape == (1, 3)
    np.testing.assert_array_equal(raw["cls_indexes"], [[5, 1, 18]])
    assert raw["intrinsic_matrix"].dtype == np.float64 and raw["intrinsic_matrix"].shape == (3, 3)
    assert raw["factor_depth"].dtype == np.float64 and raw["factor_depth"].shape == (1, 1)
    assert raw["factor_depth"][0, 0] == 1000.0
    assert path.read_bytes()[:19] == b"MATLAB 5.0 MAT-file"
    meta = g.read_meta(path)
    np.testing.assert_array_equal(meta.obj_ids, ids)
    assert meta.poses.dtype == np.float64 and meta.poses.shape == (3, 4, 4)
    np.testing.assert_allclose(meta.poses, poses, atol=1e-6)
    np.testing.assert_array_equal(meta.intrinsics, K)
    assert meta.factor_depth == 1000.0


def test_meta_single_object_and_squeezed_poses(tmp_path):
    pose = random_poses(1, seed=4)
    g.write_meta(tmp_path / "one.mat", pose, [7], np.eye(3))
    assert g.read_meta(tmp_path / "one.mat").obj_ids.tolist() == [7]
    # a MATLAB-written file may drop the trailing singleton dimension
    scipy.io.savemat(tmp_path / "sq.mat", {"poses": pose[0, :3].astype(np.float32), "cls_indexes": np.array([[8]]),
                                           "intrinsic_matrix": np.eye(3), "factor_depth": np.array([[1000.0]])})
    meta = g.read_meta(tmp_path / "sq.mat")
    assert meta.obj_ids.tolist() == [7] and meta.poses.shape == (1, 4, 4)


# --- annotation XML -----------------------------------------------------------------------------------


def test_annotation_round_trip_child_order_and_format(tmp_path):
    poses, ids = random_poses(4, seed=5), [3, 14, 0, 87]
    path = tmp_path / "0000.xml"
    g.write_annotation(path, ids, poses)
    text = path.read_text()
    assert text.startswith('<?xml version="1.0" ?>\n<scene>\n    <obj>\n        <obj_id>3</obj_id>')
    assert all(line.strip() for line in text.splitlines())
    top = ET.parse(path).getroot()
    assert top.tag == "scene" and len(top) == 4
    for obj in top:
        assert [c.tag for c in obj] == ["obj_id", "obj_name", "obj_path", "pos_in_world", "ori_in_world"]
        assert all(len(v.split(".")[1]) == 4 for v in obj[3].text.split() + obj[4].text.split())
        assert float(obj[4].text.split()[0]) >= 0  # w ≥ 0
    read_ids, read_poses = g.read_annotation(path)
    assert read_ids.tolist() == ids and read_poses.dtype == np.float64
    np.testing.assert_allclose(read_poses, poses, atol=3e-4)  # 4-decimal text
    R = read_poses[:, :3, :3]
    np.testing.assert_allclose(R @ R.transpose(0, 2, 1), np.broadcast_to(np.eye(3), R.shape), atol=1e-12)


def test_annotation_children_read_by_position_and_quaternion_normalised(tmp_path):
    q = Rotation.from_euler("xyz", [0.3, -0.2, 1.0]).as_quat()  # x y z w
    wxyz = 2.5 * np.array([q[3], q[0], q[1], q[2]])  # not unit length
    path = tmp_path / "odd.xml"
    path.write_text(
        "<scene><obj><a>6</a><b>x</b><c>y</c><d>0.1 0.2 0.3</d>"
        f"<e>{' '.join(f'{v:.6f}' for v in wxyz)}</e></obj></scene>")
    ids, poses = g.read_annotation(path)
    assert ids.tolist() == [6]
    np.testing.assert_allclose(poses[0, :3, :3], Rotation.from_quat(q).as_matrix(), atol=1e-6)
    np.testing.assert_allclose(poses[0, :3, 3], [0.1, 0.2, 0.3])
    np.testing.assert_allclose(poses[0, 3], [0, 0, 0, 1])


@settings(max_examples=50, deadline=None)
@given(st.lists(st.floats(-1, 1, allow_nan=False), min_size=4, max_size=4).filter(
    lambda v: np.linalg.norm(v) > 0.1), st.floats(0.1, 10))
def test_quaternion_conversion_properties(q, scale):
    q = np.array(q) / np.linalg.norm(q)
    R = g.quat_wxyz_to_matrix(scale * q[None])[0]
    np.testing.assert_allclose(R @ R.T, np.eye(3), atol=1e-9)
    assert np.linalg.det(R) == pytest.approx(1.0)
    back = g.matrix_to_quat_wxyz(R[None])[0]
    assert back[0] >= 0
    np.testing.assert_allclose(np.abs(back @ q), 1.0, atol=1e-9)  # same rotation (q ≡ −q)


@settings(max_examples=25, deadline=None)
@given(st.integers(0, 2**32 - 1), st.integers(1, 6))
def test_annotation_round_trip_property(seed, n):
    import tempfile
    from pathlib import Path

    poses = random_poses(n, seed=seed % 10_000)
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "a.xml"
        g.write_annotation(path, list(range(n)), poses)
        _, back = g.read_annotation(path)
    np.testing.assert_allclose(back[:, :3, 3], poses[:, :3, 3], atol=5e-5 + 1e-12)  # '%.4f'
    np.testing.assert_allclose(back[:, :3, :3], poses[:, :3, :3], atol=5e-4)
    R = back[:, :3, :3]
    np.testing.assert_allclose(R @ R.transpose(0, 2, 1), np.broadcast_to(np.eye(3), R.shape), atol=1e-12)


# --- per-scene files ----------------------------------------------------------------------------------


@pytest.mark.parametrize("writer, reader, value", [
    (g.write_camK, g.read_camK, np.array([[927.17, 0, 651.32], [0, 927.37, 349.62], [0, 0, 1]])),
    (g.write_camera_poses, g.read_camera_poses, random_poses(5, seed=6)),
    (g.write_cam0_wrt_table, g.read_cam0_wrt_table, random_poses(1, seed=7)[0]),
    (g.write_rs_wrt_kn, g.read_rs_wrt_kn, random_poses(4, seed=8)),
])
def test_npy_matrices_round_trip_byte_identical(tmp_path, writer, reader, value):
    writer(tmp_path / "a.npy", value)
    back = reader(tmp_path / "a.npy")
    assert back.dtype == np.float64
    np.testing.assert_array_equal(back, value)
    writer(tmp_path / "b.npy", back)
    assert (tmp_path / "a.npy").read_bytes() == (tmp_path / "b.npy").read_bytes()


def test_float32_pose_files_are_accepted(tmp_path):
    np.save(tmp_path / "p.npy", random_poses(2).astype(np.float32))
    assert g.read_camera_poses(tmp_path / "p.npy").dtype == np.float64


def test_object_id_list_round_trip(tmp_path):
    g.write_object_id_list(tmp_path / "ids.txt", [5, 0, 87])
    assert (tmp_path / "ids.txt").read_text() == "5\n0\n87\n"
    assert g.read_object_id_list(tmp_path / "ids.txt").tolist() == [5, 0, 87]
    (tmp_path / "crlf.txt").write_bytes(b"1\r\n2\r\n\r\n")
    assert g.read_object_id_list(tmp_path / "crlf.txt").tolist() == [1, 2]


# --- rect labels --------------------------------------------------------------------------------------


def test_rect_labels_round_trip_and_empty(tmp_path):
    rects = np.random.default_rng(9).random((6, 7))
    g.write_rect_labels(tmp_path / "r.npy", rects)
    back = g.read_rect_labels(tmp_path / "r.npy")
    assert back.dtype == np.float32
    np.testing.assert_array_equal(back, rects.astype(np.float32))
    g.write_rect_labels(tmp_path / "s.npy", back)
    assert (tmp_path / "r.npy").read_bytes() == (tmp_path / "s.npy").read_bytes()
    g.write_rect_labels(tmp_path / "e.npy", np.zeros((0, 7)))
    assert g.read_rect_labels(tmp_path / "e.npy").shape == (0, 7)
    np.save(tmp_path / "flat.npy", np.zeros(0, np.float32))
    assert g.read_rect_labels(tmp_path / "flat.npy").shape == (0, 7)


def test_legacy_6_column_rects_are_converted(tmp_path):
    legacy = np.array([[10, 20, 30, 40, 5, 0.2], [1, 2, 3, 4, 6, 1.0]], dtype=np.float32)
    np.save(tmp_path / "legacy.npy", legacy)
    rects = g.read_rect_labels(tmp_path / "legacy.npy")
    assert rects.shape == (2, 7) and rects.dtype == np.float32
    np.testing.assert_array_equal(rects[:, :5], legacy[:, :5])
    np.testing.assert_allclose(rects[:, 5], [0.9, 0.1], atol=1e-6)
    np.testing.assert_array_equal(rects[:, 6], [-1, -1])


# --- models, grasp labels, collision labels, part ground truth ----------------------------------------


def test_model_round_trip_keeps_vertex_and_face_order(tmp_path):
    mesh = trimesh.creation.icosphere(2)
    perm = np.random.default_rng(10).permutation(len(mesh.faces))
    mesh = trimesh.Trimesh(mesh.vertices * 0.05, mesh.faces[perm], process=False)
    g.write_model(tmp_path, 7, mesh)
    back = g.read_model_mesh(tmp_path, 7)
    np.testing.assert_array_equal(back.faces, mesh.faces)
    np.testing.assert_allclose(back.vertices, mesh.vertices, atol=1e-7)
    points = g.read_model_points(tmp_path, 7)
    assert points.dtype == np.float32 and points.shape == (len(mesh.vertices), 3)
    obj = trimesh.load(g.model_obj_path(tmp_path, 7), process=False, force="mesh")
    assert len(obj.faces) == len(mesh.faces)
    assert g.model_mesh_path(tmp_path, 7).read_bytes()[:4] == b"ply\n"


@pytest.mark.parametrize("compress", [True, False])
def test_grasp_label_round_trip(tmp_path, compress):
    rng = np.random.default_rng(11)
    points, offsets = rng.random((4, 3)), rng.random((4, 300, 12, 4, 3))
    scores, collision = rng.choice([-1.0, 0.2, 0.6], (4, 300, 12, 4)), rng.random((4, 300, 12, 4)) < 0.4
    g.write_grasp_label(tmp_path, 3, points, offsets, scores, collision, compress=compress)
    with zipfile.ZipFile(g.grasp_label_path(tmp_path, 3)) as zf:
        assert sorted(zf.namelist()) == ["collision.npy", "offsets.npy", "points.npy", "scores.npy"]
        stored = {i.compress_type for i in zf.infolist()}
    assert stored == ({zipfile.ZIP_DEFLATED} if compress else {zipfile.ZIP_STORED})
    label = g.read_grasp_label(tmp_path, 3)
    assert label.obj_id == 3 and label.num_points == 4 and label.grid_shape == (4, 300, 12, 4)
    for name, value in [("points", points), ("offsets", offsets), ("scores", scores)]:
        arr = getattr(label, name)
        assert arr.dtype == np.float32
        np.testing.assert_array_equal(arr, value.astype(np.float32))
    assert label.collision.dtype == bool
    np.testing.assert_array_equal(label.collision, collision)
    assert isinstance(label.offsets, np.memmap) == (not compress)
    assert not label.scores.flags.writeable or compress  # mapped arrays are read-only
    with np.load(g.grasp_label_path(tmp_path, 3), allow_pickle=False) as raw:  # plain numpy reads it
        np.testing.assert_array_equal(raw["scores"], scores.astype(np.float32))
        assert raw["collision"].dtype == bool and raw["points"].dtype == np.float32
    assert g.read_grasp_label(tmp_path, 3, collision=False).collision is None
    assert not isinstance(g.read_grasp_label(tmp_path, 3, mmap=False).offsets, np.memmap)


def test_grasp_label_compress_level(tmp_path):
    rng = np.random.default_rng(12)
    scores = rng.choice([-1.0, 0.2], (3, 300, 12, 4))
    args = (rng.random((3, 3)), rng.random((3, 300, 12, 4, 3)), scores, scores > 0)
    g.write_grasp_label(tmp_path / "fast", 1, *args, compress_level=1)
    g.write_grasp_label(tmp_path / "small", 1, *args, compress_level=9)
    sizes = [g.grasp_label_path(tmp_path / d, 1).stat().st_size for d in ("fast", "small")]
    assert sizes[1] < sizes[0]
    np.testing.assert_array_equal(g.read_grasp_label(tmp_path / "fast", 1).scores, scores.astype(np.float32))
    with pytest.raises(ValueError, match="compress_level"):
        g.write_grasp_label(tmp_path, 1, *args, compress_level=12)


def test_grasp_label_writer_rejects_inconsistent_shapes(tmp_path):
    with pytest.raises(ValueError, match="offsets"):
        g.write_grasp_label(tmp_path, 0, np.zeros((2, 3)), np.zeros((2, 300, 12, 4, 2)),
                            np.zeros((2, 300, 12, 4)), np.zeros((2, 300, 12, 4), bool))
    assert not g.grasp_label_path(tmp_path, 0).exists()


def test_collision_labels_keep_object_order_beyond_ten(tmp_path):
    arrays = [np.full((k + 1, 2, 3, 4), k % 2 == 0) for k in range(12)]
    g.write_collision_labels(tmp_path, 5, arrays)
    with zipfile.ZipFile(g.collision_label_path(tmp_path, 5)) as zf:
        assert sorted(zf.namelist()) == sorted(f"arr_{k}.npy" for k in range(12))
    back = g.read_collision_labels(tmp_path, 5)
    assert [a.shape[0] for a in back] == list(range(1, 13))  # arr_10 after arr_9, not after arr_1
    assert all(a.dtype == bool for a in back)
    np.testing.assert_array_equal(g.read_collision_label(tmp_path, 5, 11), arrays[11])


def test_part_ground_truth_round_trip(tmp_path):
    assert g.read_part_ground_truth(tmp_path, 1) is None
    g.write_part_ground_truth(tmp_path, 1, np.array([0, 1, 3, 2, 2]), ["handle", "rim", "body"])
    raw = np.load(g.part_ground_truth_path(tmp_path, 1), allow_pickle=False)
    assert raw["face_labels"].dtype == np.int16 and raw["parts"].dtype.kind == "U"
    labels, parts = g.read_part_ground_truth(tmp_path, 1)
    assert labels.tolist() == [0, 1, 3, 2, 2] and parts == ["handle", "rim", "body"]
    with pytest.raises(ValueError, match=r"\[0, 3\]"):
        g.write_part_ground_truth(tmp_path, 2, np.array([4]), ["a", "b", "c"])
    g.write_part_ground_truth(tmp_path, 3, np.zeros(4, int), [])
    assert g.read_part_ground_truth(tmp_path, 3)[1] == []


def test_load_frame(tiny_graspnet_root):
    t = tiny_graspnet_root
    frame = g.load_frame(t.root, 1, "realsense", 2)
    w, h = t.image_size
    assert frame.rgb.shape == (h, w, 3) and frame.depth.shape == (h, w) and frame.label.shape == (h, w)
    np.testing.assert_array_equal(frame.K, t.K)
    assert frame.obj_ids.tolist() == t.obj_ids
    np.testing.assert_allclose(frame.meta.poses, frame.poses, atol=1e-3)
    # static scene: C_i · X_i equals C_0 · X_0 = X_0
    frame0 = g.load_frame(t.root, 1, "realsense", 0)
    np.testing.assert_allclose(frame.camera_pose @ frame.poses, frame0.poses, atol=2e-3)
    np.testing.assert_allclose(frame0.camera_pose, np.eye(4), atol=1e-12)


# --- bad input ----------------------------------------------------------------------------------------


@pytest.mark.parametrize("reader", [g.read_rgb, g.read_depth, g.read_label, g.read_meta, g.read_annotation,
                                    g.read_camK, g.read_camera_poses, g.read_cam0_wrt_table,
                                    g.read_object_id_list, g.read_rect_labels])
def test_missing_file_is_one_line_naming_the_path(tmp_path, reader):
    path = tmp_path / "scene_0000" / "nothing.bin"
    with pytest.raises(DataError, match="missing file") as info:
        reader(path)
    assert_one_line(info.value, path)
    assert info.value.path == path


def test_missing_object_files_name_the_path(tmp_path):
    for call, path in [(lambda: g.read_grasp_label(tmp_path, 4), g.grasp_label_path(tmp_path, 4)),
                       (lambda: g.read_collision_labels(tmp_path, 2), g.collision_label_path(tmp_path, 2)),
                       (lambda: g.read_model_mesh(tmp_path, 1), g.model_mesh_path(tmp_path, 1))]:
        with pytest.raises(DataError, match="missing file") as info:
            call()
        assert_one_line(info.value, path)


def test_truncated_png_is_reported(tmp_path):
    g.write_depth(tmp_path / "d.png", np.arange(400, dtype=np.uint16).reshape(20, 20))
    data = (tmp_path / "d.png").read_bytes()
    (tmp_path / "cut.png").write_bytes(data[: len(data) // 2])
    with pytest.raises(DataError, match="truncated PNG") as info:
        g.read_depth(tmp_path / "cut.png")
    assert_one_line(info.value, tmp_path / "cut.png")
    with pytest.raises(DataError, match="truncated PNG"):
        g.png_header(tmp_path / "cut.png")
    (tmp_path / "trailer.png").write_bytes(data + b"extra bytes after IEND")
    np.testing.assert_array_equal(g.read_depth(tmp_path / "trailer.png"), g.read_depth(tmp_path / "d.png"))
    assert g.png_header(tmp_path / "trailer.png") == (20, 20, 16, 0)
    (tmp_path / "text.png").write_text("not an image")
    with pytest.raises(DataError, match="not a PNG"):
        g.read_rgb(tmp_path / "text.png")


def test_wrong_image_kind_is_reported(tmp_path):
    g.write_label(tmp_path / "label.png", np.ones((4, 4), int))
    with pytest.raises(DataError, match=r"16-bit .* found uint8 \(4, 4\)") as info:
        g.read_depth(tmp_path / "label.png")
    assert_one_line(info.value, tmp_path / "label.png")
    with pytest.raises(DataError, match="RGB"):
        g.read_rgb(tmp_path / "label.png")
    g.write_rgb(tmp_path / "rgb.png", np.zeros((4, 4, 3), np.uint8))
    with pytest.raises(DataError, match="single-channel"):
        g.read_label(tmp_path / "rgb.png")


def test_wrong_shape_npy_is_reported(tmp_path):
    np.save(tmp_path / "camK.npy", np.eye(4))
    with pytest.raises(DataError, match=r"expected camera matrix \(3, 3\) float, found float64 \(4, 4\)") as info:
        g.read_camK(tmp_path / "camK.npy")
    assert_one_line(info.value, tmp_path / "camK.npy")
    np.save(tmp_path / "poses.npy", np.zeros((3, 3, 4)))
    with pytest.raises(DataError, match=r"\(F, 4, 4\)"):
        g.read_camera_poses(tmp_path / "poses.npy")
    poses = random_poses(3)
    poses[2, 3, 0] = 0.5
    np.save(tmp_path / "bottom.npy", poses)
    with pytest.raises(DataError, match=r"matrix 2 has last row \[0.5, 0.0, 0.0, 1.0\]"):
        g.read_camera_poses(tmp_path / "bottom.npy")
    np.save(tmp_path / "nan.npy", np.full((3, 3), np.nan))
    with pytest.raises(DataError, match="NaN"):
        g.read_camK(tmp_path / "nan.npy")
    np.save(tmp_path / "rect.npy", np.zeros((3, 5), np.float32))
    with pytest.raises(DataError, match=r"\(N, 7\)"):
        g.read_rect_labels(tmp_path / "rect.npy")
    np.save(tmp_path / "full.npy", np.eye(3))
    data = (tmp_path / "full.npy").read_bytes()
    (tmp_path / "cut.npy").write_bytes(data[:-10])
    with pytest.raises(DataError, match="npy"):
        g.read_camK(tmp_path / "cut.npy")
    with pytest.raises(DataError, match="truncated"):
        g.npy_header(tmp_path / "cut.npy")


def test_truncated_and_malformed_xml(tmp_path):
    g.write_annotation(tmp_path / "a.xml", [1, 2], random_poses(2))
    text = (tmp_path / "a.xml").read_text()
    (tmp_path / "cut.xml").write_text(text[: len(text) // 2])
    with pytest.raises(DataError, match="malformed XML") as info:
        g.read_annotation(tmp_path / "cut.xml")
    assert_one_line(info.value, tmp_path / "cut.xml")
    for name, obj, message in [  # one <obj>: id, 2 unused, translation, quaternion
        ("four.xml", "<a>1</a><b/><c/><d>0 0 0</d>", "object 0 has 4 children"),
        ("nan.xml", "<a>x</a><b/><c/><d>0 0 0</d><e>1 0 0 0</e>", "object 0: malformed"),
        ("zero.xml", "<a>1</a><b/><c/><d>0 0 0</d><e>0 0 0 0</e>", "zero quaternion"),
        ("nan2.xml", "<a>1</a><b/><c/><d>0 nan 0</d><e>1 0 0 0</e>", "NaN"),
    ]:
        (tmp_path / name).write_text(f"<scene><obj>{obj}</obj></scene>")
        with pytest.raises(DataError, match=message):
            g.read_annotation(tmp_path / name)


def test_bad_meta(tmp_path):
    g.write_meta(tmp_path / "m.mat", random_poses(2), [1, 2], np.eye(3))
    data = (tmp_path / "m.mat").read_bytes()
    (tmp_path / "cut.mat").write_bytes(data[: len(data) // 2])
    with pytest.raises(DataError, match="mat") as info:
        g.read_meta(tmp_path / "cut.mat")
    assert_one_line(info.value, tmp_path / "cut.mat")
    scipy.io.savemat(tmp_path / "nokey.mat", {"poses": np.zeros((3, 4, 1))})
    with pytest.raises(DataError, match="missing key"):
        g.read_meta(tmp_path / "nokey.mat")
    scipy.io.savemat(tmp_path / "shape.mat", {"poses": np.zeros((3, 4, 2)), "cls_indexes": np.array([[1, 2, 3]]),
                                              "intrinsic_matrix": np.eye(3), "factor_depth": np.array([[1000.0]])})
    with pytest.raises(DataError, match=r"poses is float64 \(3, 4, 2\), expected float \(3, 4, 3\)"):
        g.read_meta(tmp_path / "shape.mat")
    scipy.io.savemat(tmp_path / "text.mat", {"poses": np.zeros((3, 4, 1)), "cls_indexes": np.array([[1]]),
                                             "intrinsic_matrix": "K", "factor_depth": np.array([[1000.0]])})
    with pytest.raises(DataError, match="intrinsic_matrix is <U1"):
        g.read_meta(tmp_path / "text.mat")


def test_truncated_and_malformed_npz(tiny_graspnet_root, tmp_path):
    src = g.grasp_label_path(tiny_graspnet_root.root, 2)
    dst = g.grasp_label_path(tmp_path, 2)
    dst.parent.mkdir(parents=True)
    dst.write_bytes(src.read_bytes()[: src.stat().st_size // 2])
    with pytest.raises(DataError, match="truncated or malformed .npz") as info:
        g.read_grasp_label(tmp_path, 2)
    assert_one_line(info.value, dst)
    corrupt = bytearray(src.read_bytes())  # intact zip structure, damaged deflate stream
    middle = len(corrupt) // 2
    corrupt[middle:middle + 64] = bytes(64)
    dst.write_bytes(bytes(corrupt))
    with pytest.raises(DataError, match="truncated or malformed .npz") as info:
        g.read_grasp_label(tmp_path, 2, mmap=False)
    assert_one_line(info.value, dst)
    np.savez(dst, points=np.zeros((2, 3)), offsets=np.zeros((2, 300, 12, 4, 3)), scores=np.zeros((3, 300, 12, 4)),
             collision=np.zeros((2, 300, 12, 4), bool))
    with pytest.raises(DataError, match="scores has 3 points, points has 2"):
        g.read_grasp_label(tmp_path, 2)
    np.savez(dst, points=np.zeros((2, 3)), offsets=np.zeros((2, 300, 12, 4, 3)), scores=np.zeros((2, 300, 12, 4), int),
             collision=np.zeros((2, 300, 12, 4), bool))
    with pytest.raises(DataError, match="scores has dtype int64, expected float"):
        g.read_grasp_label(tmp_path, 2)
    np.savez(dst, points=np.zeros((2, 3)))
    with pytest.raises(DataError, match="missing array"):
        g.read_grasp_label(tmp_path, 2)
    coll = g.collision_label_path(tmp_path, 0)
    coll.parent.mkdir(parents=True)
    np.savez(coll, np.zeros((1, 2, 3, 4), bool), extra=np.zeros(1))
    with pytest.raises(DataError, match="unexpected array 'extra'"):
        g.read_collision_labels(tmp_path, 0)
    shutil.copy(src, tmp_path / "copy.npz")  # an intact file still reads
    assert set(g.npz_headers(tmp_path / "copy.npz")) == set(g.GRASP_LABEL_KEYS)


def test_failed_write_keeps_previous_file(tmp_path):
    g.write_camK(tmp_path / "camK.npy", np.eye(3))
    before = (tmp_path / "camK.npy").read_bytes()
    with pytest.raises(ValueError):
        g.write_camK(tmp_path / "camK.npy", np.eye(4))
    with pytest.raises(ValueError):
        g.write_rgb(tmp_path / "camK.npy", np.zeros((2, 2), np.uint8))
    assert (tmp_path / "camK.npy").read_bytes() == before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["camK.npy"]


def test_malformed_mesh_and_object_list(tmp_path):
    ply = g.model_mesh_path(tmp_path, 3)
    ply.parent.mkdir(parents=True)
    ply.write_bytes(b"ply\nformat binary_little_endian 1.0\nelement vertex 10\n")  # header cut short
    with pytest.raises(DataError) as info:
        g.read_model_mesh(tmp_path, 3)
    assert_one_line(info.value, ply)
    (tmp_path / "ids.txt").write_text("1\ntwo\n")
    with pytest.raises(DataError, match="line 2: expected an integer object id, found 'two'"):
        g.read_object_id_list(tmp_path / "ids.txt")
    g.write_part_ground_truth(tmp_path, 4, np.array([0, 1]), ["a"])
    np.savez(g.part_ground_truth_path(tmp_path, 4), face_labels=np.array([0, 5]), parts=np.array(["a"]))
    with pytest.raises(DataError, match=r"face_labels must lie in \[0, 1\]"):
        g.read_part_ground_truth(tmp_path, 4)
