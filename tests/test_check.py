"""rgtools check: a clean tiny root passes; every planted problem is found and names its file."""

from __future__ import annotations

import json
import shutil

import numpy as np
import pytest

from rgtools import fileio
from rgtools import graspnet as g
from rgtools.errors import ConfigError
from rgtools.testing import run_cli


@pytest.fixture
def root(tiny_graspnet_root, tmp_path):
    """A private copy of the tiny root that a test may damage."""
    dst = tmp_path / "root"
    shutil.copytree(tiny_graspnet_root.root, dst)
    return dst


def check(root, **kw) -> g.CheckReport:
    return g.check_root(g.CheckConfig(root=root, **kw))


def problems_at(report: g.CheckReport, rel: str, severity: str = "error") -> list[str]:
    return [p.message for p in report.problems if p.path == rel and p.severity == severity]



def test_clean_root_passes_with_counts(tiny_graspnet_root):
    t = tiny_graspnet_root
    for kw in ({}, {"deep": True, "poses": True}):
        report = check(t.root, **kw)
        assert report.errors == report.warnings == [], [str(p) for p in report.problems]
        assert report.ok
        # graspnetAPI's hard-coded counts do not hold for a tiny root: said once each, as notes
        notes = [(p.path, p.message) for p in report.problems]
        assert notes == [
            ("scenes", "4 scene camera(s) have 3 frames; graspnetAPI hard-codes 256"),
            ("models", "2 models (ids 0..2); graspnetAPI's completeness check expects ids 0..87"),
            ("models", "2 model(s) have no textured.sdf (only graspnetAPI's dex-net evaluation needs it)")]
        frames = len(t.scene_ids) * t.num_frames
        assert report.counts == {
            "scenes": len(t.scene_ids), "frames": {"kinect": frames, "realsense": frames},
            "models": len(t.obj_ids), "grasp_labels": len(t.obj_ids), "collision_labels": len(t.scene_ids),
            "rect_labels": {"kinect": frames, "realsense": frames}, "part_ground_truth": len(t.obj_ids),
        }


def test_missing_and_truncated_files_are_each_named(root):
    g.frame_path(root, 0, "kinect", "depth", 1).unlink()
    rgb = g.frame_path(root, 1, "realsense", "rgb", 2)
    rgb.write_bytes(rgb.read_bytes()[:100])
    coll = g.collision_label_path(root, 1)
    coll.write_bytes(coll.read_bytes()[:500])
    xml = g.frame_path(root, 0, "realsense", "annotations", 0)
    xml.write_text(xml.read_text()[:80])
    g.model_obj_path(root, 2).unlink()
    report = check(root)
    assert not report.ok
    assert problems_at(report, "scenes/scene_0000/kinect/depth/0001.png") == ["missing file (frame 1 of kinect)"]
    assert "truncated PNG" in problems_at(report, "scenes/scene_0001/realsense/rgb/0002.png")[0]
    assert "truncated or malformed .npz" in problems_at(report, "collision_label/scene_0001/collision_labels.npz")[0]
    assert "malformed XML" in problems_at(report, "scenes/scene_0000/realsense/annotations/0000.xml")[0]
    assert "textured.obj" in problems_at(report, "models/002/textured.obj")[0]
    assert len(report.errors) == 5
    # the same findings in the same order whether frames are checked serially or on threads
    assert check(root, workers=1).problems == check(root, workers=3).problems == report.problems


def test_wrong_kinds_and_shapes(root):
    t_depth = g.frame_path(root, 0, "kinect", "depth", 0)
    g.write_label(t_depth, np.ones((24, 32), int))  # an 8-bit image where 16-bit depth belongs
    g.write_rgb(g.frame_path(root, 0, "kinect", "rgb", 2), np.zeros((10, 10, 3), np.uint8))  # wrong size
    np.save(g.camera_file(root, 1, "kinect", "camK"), np.eye(4))
    np.save(g.frame_path(root, 1, "kinect", "rect", 1), np.zeros((4, 5), np.float32))
    np.save(g.camera_file(root, 1, "realsense", "camera_poses"), np.tile(np.eye(4), (2, 1, 1)))  # 3 frames exist
    report = check(root)
    assert problems_at(report, "scenes/scene_0000/kinect/depth/0000.png") == [
        "expected a 16-bit grayscale PNG, found 8-bit gray"]
    assert "image is 10×10" in problems_at(report, "scenes/scene_0000/kinect/rgb/0002.png")[0]
    assert "(3, 3)" in problems_at(report, "scenes/scene_0001/kinect/camK.npy")[0]
    assert "(N, 7)" in problems_at(report, "scenes/scene_0001/kinect/rect/0001.npy")[0]
    assert "has 2 poses, but frame 2 exists" in problems_at(report, "scenes/scene_0001/realsense/camera_poses.npy")[0]
    assert len(report.errors) == 5


def test_cross_file_consistency(root, tiny_graspnet_root):
    # collision labels that do not match the grasp-label grid of their object
    arrays = g.read_collision_labels(root, 0)
    g.write_collision_labels(root, 0, [arrays[0], arrays[1][:2]])
    # an object list that disagrees with the annotation XML order
    g.write_object_id_list(g.object_id_list_path(root, 1), [2, 0])
    # a scene that uses an object with neither model nor grasp labels
    report = check(root)
    msg = problems_at(report, "collision_label/scene_0000/collision_labels.npz")
    assert msg == [f"arr_1 has shape (2, 300, 12, 4), but the grasp labels of object 2 have "
                   f"({tiny_graspnet_root.num_points[2]}, 300, 12, 4)"]
    xml_errors = [p for p in report.errors if p.path.startswith("scenes/scene_0001/") and "object_id_list" in p.message]
    assert len(xml_errors) == 2 * tiny_graspnet_root.num_frames  # every frame of both cameras
    g.write_object_id_list(g.object_id_list_path(root, 1), [0, 2, 5])
    report = check(root, scenes=(1,))
    assert problems_at(report, "collision_label/scene_0001/collision_labels.npz") == [
        "has 2 arrays, object_id_list.txt lists 3 objects"]
    assert problems_at(report, "models/005") == ["missing model folder (object used by a scene)"]
    assert problems_at(report, "grasp_label/005_labels.npz") == ["missing file (expected the object's grasp labels)"]


def test_pose_invariants_only_on_request(root):
    X = g.read_meta(g.frame_path(root, 0, "kinect", "meta", 1)).poses
    X_moved = X.copy()
    X_moved[0, 0, 3] += 0.05
    g.write_meta(g.frame_path(root, 0, "kinect", "meta", 1), X_moved, [0, 2], np.eye(3))
    ids, Y = g.read_annotation(g.frame_path(root, 1, "realsense", "annotations", 2))
    Y[1, :3, 3] += 0.1
    g.write_annotation(g.frame_path(root, 1, "realsense", "annotations", 2), ids, Y)
    g.write_meta(g.frame_path(root, 1, "realsense", "meta", 2), Y, ids, np.eye(3))
    C = g.read_camera_poses(g.camera_file(root, 1, "kinect", "camera_poses"))
    C[0, 0, 3] = 0.2
    g.write_camera_poses(g.camera_file(root, 1, "kinect", "camera_poses"), C)
    assert check(root).ok  # header-level checks cannot see pose errors
    report = check(root, poses=True)
    assert "poses differ from the annotation XML by 0.0500" in problems_at(
        report, "scenes/scene_0000/kinect/meta/0001.mat")[0]
    assert "scene should be static" in problems_at(report, "scenes/scene_0001/realsense/annotations/0002.xml")[0]
    assert "C_0 = I" in problems_at(report, "scenes/scene_0001/kinect/camera_poses.npy")[0]


def test_cls_indexes_mismatch_and_deep_decoding(root):
    meta = g.frame_path(root, 0, "realsense", "meta", 0)
    g.write_meta(meta, g.read_meta(meta).poses, [0, 3], np.eye(3))
    # a PNG with intact header and IEND but garbage pixel data: only --deep decodes it
    label = g.frame_path(root, 1, "kinect", "label", 1)
    data = bytearray(label.read_bytes())
    data[40:60] = b"\x00" * 20
    label.write_bytes(bytes(data))
    g.write_label(g.frame_path(root, 1, "realsense", "label", 0), np.full((24, 32), 9))
    fast = check(root)  # meta.mat is decoded even by the fast check; the PNGs' pixels only by --deep
    assert [p.path for p in fast.errors] == ["scenes/scene_0000/realsense/meta/0000.mat"]
    deep = check(root, deep=True)
    assert "cls_indexes - 1 = [0, 3]" in problems_at(deep, "scenes/scene_0000/realsense/meta/0000.mat")[0]
    assert problems_at(deep, "scenes/scene_0001/kinect/label/0001.png") == ["corrupt PNG (the decoder failed)"]
    assert problems_at(deep, "scenes/scene_0001/realsense/label/0000.png") == [
        "label values [9] are not obj_id + 1 of any object in object_id_list.txt"]


def test_optional_and_compatibility_findings(root):
    g.frame_path(root, 0, "kinect", "rect", 2).unlink()
    np.save(g.frame_path(root, 0, "kinect", "rect", 0), np.ones((2, 6), np.float32))
    g.rs_wrt_kn_path(root, 1).unlink()
    fileio.write_json(g.catalog_path(root), {"dataset": "t", "objects": [{"id": 0, "name": "box", "category": "box"}]})
    report = check(root)
    # object 2 is in the scenes: without a catalog entry export and stats would drop it, so it is an error
    assert problems_at(report, "catalog.json") == ["object(s) [2] used by scenes have no catalog entry"]
    assert [p.path for p in report.errors] == ["catalog.json"]  # the rest: warnings and notes only
    assert problems_at(report, "scenes/scene_0000/kinect/rect/0002.npy", "warning")
    assert problems_at(report, "scenes/scene_0000/kinect/rect/0000.npy", "note")
    assert "rs_wrt_kn.npy" in problems_at(report, "scenes/scene_0001/rs_wrt_kn.npy", "warning")[0]
    assert report.counts["rect_labels"]["kinect"] == 5


def test_scene_selection_and_missing_folders(root):
    report = check(root, scenes=(1, 7))
    assert report.counts["scenes"] == 1
    assert problems_at(report, "scenes/scene_0007") == ["missing scene folder"]
    shutil.rmtree(root / "grasp_label")
    report = check(root, scenes=(0,))
    assert problems_at(report, "grasp_label") == ["missing folder"]
    assert len(problems_at(report, "grasp_label/000_labels.npz")) == 1
    assert g.parse_scene_ids("0-3,7, 5") == [0, 1, 2, 3, 5, 7]
    assert g.parse_scene_ids("train,160") == [*range(100), 160]
    assert g.parse_scene_ids("test_novel") == list(range(160, 190))
    with pytest.raises(ConfigError, match="--scenes"):
        g.parse_scene_ids("a-b")
    with pytest.raises(ConfigError, match="--root"):
        check(root / "nope")


def test_cli_exit_codes_and_json(root, tiny_graspnet_root, capsys):
    assert run_cli(["check", "--root", str(tiny_graspnet_root.root)]) == 0
    out = capsys.readouterr().out
    assert "0 error(s)" in out and "scenes 2" in out
    g.frame_path(root, 1, "kinect", "meta", 0).unlink()
    g.catalog_path(root).write_text("{not json")
    assert run_cli(["check", "--root", str(root), "--json"]) == 1
    doc = json.loads(capsys.readouterr().out)
    assert doc["ok"] is False and doc["num_errors"] == 2
    errors = [p for p in doc["problems"] if p["severity"] == "error"]
    assert errors[0]["path"] == "catalog.json" and errors[0]["message"].startswith("malformed catalog")
    assert errors[1] == {"severity": "error", "path": "scenes/scene_0001/kinect/meta/0000.mat",
                         "message": "missing file (frame 0 of kinect)"}
    g.catalog_path(root).unlink()
    assert run_cli(["check", "--root", str(root), "--scenes", "0", "--deep", "--poses"]) == 0
    capsys.readouterr()
    assert run_cli(["check", "--root", str(root / "missing")]) == 1
    err = capsys.readouterr().err
    assert "--root" in err and "Traceback" not in err


def test_synthetic_dataset_passes_deep_and_pose_checks(tiny_dataset):
    report = check(tiny_dataset, deep=True, poses=True)
    assert [p for p in report.problems if p.severity != "note"] == [], [str(p) for p in report.problems]
    assert report.counts["scenes"] == len(g.list_scenes(tiny_dataset)) > 0
    assert report.counts["part_ground_truth"] == report.counts["models"] > 0


def test_deep_check_verifies_stored_npz_crc(root):
    label = g.read_grasp_label(root, 0, mmap=False)
    g.write_grasp_label(root, 0, label.points, label.offsets, label.scores, label.collision, compress=False)
    path = g.grasp_label_path(root, 0)
    data = bytearray(path.read_bytes())
    data[len(data) // 2] ^= 0xFF  # one flipped bit pattern inside the offsets array
    path.write_bytes(bytes(data))
    assert check(root).ok  # headers are intact
    deep = check(root, deep=True)
    assert problems_at(deep, "grasp_label/000_labels.npz") == ["member offsets.npy fails its CRC check (corrupt data)"]
